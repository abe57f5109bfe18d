#pragma once
// The tables of a method comparison study (`vtisim compare`), as the paper reports them:
//   Table 2  the references (standard: IDA + KLU; implicit-inprocess: Newmark + CHOLMOD in the
//            vehicle's loop): route, linear or not, Δt, simulated time, CPU and wall time;
//   Table 3  the new approach at each m_c: Δt, added mass, scaled nodes, the CPU speed-up
//            against each reference, and the differences to the `standard` reference:
//     max_rel_displacement_diff_pct = 100 · max over wheels w and rows i in the zone of
//         |dz_run,w(t_i) − dz_std,w(t_i)|  /  max over the same w, i of |dz_std,w(t_i)|
//       (dz: rail_dz_m of wheels.csv, the vertical displacement of the rail under the wheel's
//       contact; t_i the standard run's rows; the run's series linearly interpolated in time);
//     max_rel_force_diff_pct = 100 · max over wheels w of
//         |max_i Q_run,w − max_i Q_std,w| / max_i Q_std,w
//       (Q: the wheel's vertical wheel/rail force; each run's peak over its own rows in the
//       zone).
//   The zone: the standard run's output.zone_of_interest_m, else its window, else the whole
//   run; a row is in it when the wheel's route position is.
// All runs must share study_hash and window (study_identity.hpp); one must be `standard`.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "runs/study_run.hpp"

namespace vti::runs {

struct RunDifference {
  double max_rel_displacement_pct = 0;
  double max_rel_force_pct = 0;
  long rows_compared = 0;
};
// Throws std::runtime_error when the runs share no wheel rows in the zone.
RunDifference difference_to_reference(const StudyRun& run, const StudyRun& reference,
                                      const RouteZone& zone);

struct Study {
  std::string scenario, study_hash;
  std::optional<std::string> window;
  RouteZone zone;
  std::vector<StudyRun> runs;  // in the order given
  std::size_t standard = 0;    // index of the standard reference (the first IDA run)
  std::optional<std::size_t> implicit_inprocess;  // the first Newmark run with the consistent mass (else the first)
  int jobs = 1;                // > 1: runs were made this many at a time (timings disturbed)
};
// Checks that the runs belong to one study and finds the references; throws
// std::runtime_error naming the run that does not fit and why.
Study make_study(std::vector<StudyRun> runs, int jobs = 1);

struct StudyRow {
  std::string name;
  StudyRole role;
  std::string mode, track_solver;
  double max_added_mass_kg, dt_s, cpu_s, wall_s;
  bool subcycled;  // the explicit track multi-rate (then dt_s is its major step)
  double speedup_vs_standard;
  std::optional<double> speedup_vs_implicit_inprocess;
  RunDifference difference;  // to the standard reference (zero for itself)
};
std::vector<StudyRow> study_rows(const Study& study);

struct MachineInfo {
  std::string cpu;
  int cores = 0;
  std::string commit;
};
// table.json: {"scenario", "window", "machine": {"cpu", "cores"}, "commit", "rows": [...]}.
nlohmann::json study_table_json(const Study& study, const MachineInfo& machine);

// A table with its caption and the notes written under it (definitions).
struct TextTable {
  std::string title;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> notes;
};
std::vector<TextTable> study_text_tables(const Study& study);  // Table 2, Table 3
std::string to_markdown(const std::vector<TextTable>& tables);
std::string to_html(const std::vector<TextTable>& tables);  // <table> elements, escaped
std::string html_escape(const std::string& text);           // & < > " as entities

}  // namespace vti::runs
