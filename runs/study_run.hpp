#pragma once
// One run of a method comparison study (`vtisim compare`), read back from its output folder:
// report.json (what ran, what it cost) and wheels.csv (wheel_record.hpp). Any run kind with
// these two files can take part: a coupled vehicle/track run or a moving-load run.
//
// Which method it is, from the report (so `compare --from` needs nothing else):
//   track solver  report.track.solver (coupled) or report.solver (moving loads):
//                 "implicit" -> ida, "newmark" -> newmark, "explicit" -> explicit;
//   role          ida -> the `standard` reference, newmark -> the `implicit-inprocess`
//                 reference, explicit -> a row of the new approach;
//   mass          report.track.mass (report.mass): "consistent" | "lumped" (Newmark with the
//                 explicit track's lumped mass: a reference row, never the CPU reference
//                 while a consistent-mass Newmark run is there).
// CPU time counts every process of the run: report.cpu_s (the vehicle's, or the only one)
// plus report.track_process.cpu_s of a two-process standard run.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace vti::runs {

enum class StudyRole { standard, implicit_inprocess, new_approach };
const char* study_role_name(StudyRole role);  // "standard" | "implicit-inprocess" | "new"

// A wheel's (or moving load's) rows of wheels.csv, in time order.
struct WheelSeries {
  std::vector<double> t_s, position_m, Q_N, rail_dz_m;
};

// A stretch of route positions of a wheel; unbounded ends are ±1e300.
struct RouteZone {
  double from_m = -1e300, to_m = 1e300;
  bool contains(double s) const { return s >= from_m && s <= to_m; }
  bool bounded() const { return from_m > -1e299 || to_m < 1e299; }
};

struct StudyRun {
  std::string name;  // the folder's name
  std::filesystem::path dir;
  nlohmann::json report;
  StudyRole role = StudyRole::new_approach;
  std::string kind;          // "vehicle_on_fe_track" | "moving_loads"
  std::string mode;          // "new" | "standard" | "moving_loads"
  std::string transport;     // "dds" | "inprocess" | "" (moving loads)
  std::string track_solver;  // "ida" | "newmark" | "explicit"
  std::string linear_solver;  // IDA's: "klu" | "cholmod_reduced" (report track.linear_solver)
  std::string mass = "consistent";  // the track's mass matrix: "consistent" | "lumped" (explicit: always)
  std::string scenario, study_hash;
  std::optional<std::string> window;  // report.window (a name, or an object with "name")
  std::string route;                  // report.route when it names one, else the scenario
  int processes = 1;
  double dt_s = 0;                 // the track solver's step (IDA: the coupling step)
  double end_time_s = 0;           // simulated time
  double cpu_s = 0, wall_s = 0;    // all processes' CPU; the run's wall time
  double max_added_mass_kg = 0;    // m_c (0: no mass scaling)
  double added_mass_kg = 0;
  long scaled_nodes = 0;
  int subcycling_classes = 0;      // > 0: the explicit track ran multi-rate (report subcycling)
  bool rotary_scaled = false;      // bending-rotation inertia scaled (track.rotary_inertia_scaling)
  double added_rotary_inertia_kgm2 = 0;  // its Σ ΔJ
  long gapped_supports = 0;        // > 0: a nonlinear track (voided sleepers)
  RouteZone zone;                  // report.zone_of_interest, else the window's stretch
  std::map<std::string, RouteZone> windows;  // report.windows: every window of the scenario
  std::map<std::string, WheelSeries> wheels;  // by wheel id ("1L", ...)
};

// Reads DIR/report.json and DIR/wheels.csv. Throws std::runtime_error naming the folder or
// file and what is missing or wrong (no report.json: the run failed or never ran).
StudyRun read_study_run(const std::filesystem::path& dir);

}  // namespace vti::runs
