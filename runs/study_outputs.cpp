#include "runs/study_outputs.hpp"

#include <fstream>
#include <stdexcept>

#include <fmt/format.h>

#include "runs/figure_plotter.hpp"
#include "runs/machine_info.hpp"
#include "runs/run_output.hpp"

namespace vti::runs {

namespace {

std::string run_label(const StudyRun& r) {
  switch (r.role) {
    case StudyRole::standard: {
      const char* linear = r.linear_solver == "klu" ? "KLU" : "CHOLMOD on K + cj C + cj^2 M";
      return fmt::format("{} (IDA + {}{})", r.name, linear, r.transport == "dds" ? ", DDS" : "");
    }
    case StudyRole::implicit_inprocess:
      return r.name + (r.mass == "lumped" ? " (Newmark + CHOLMOD, lumped M)" : " (Newmark + CHOLMOD)");
    case StudyRole::new_approach: return fmt::format("{} (explicit, m_c = {:g} kg)", r.name,
                                                     r.max_added_mass_kg);
  }
  return r.name;
}

// A stretch of the route the figures show: the study's window, else each window of the
// scenario (a study of the whole route: the switch-panel transition and the crossing panel
// each get their figures), else the zone of interest.
struct FigureZone {
  std::string name, where;
  RouteZone zone;
};

std::vector<FigureZone> figure_zones(const Study& s) {
  if (s.window) return {{*s.window, "window " + *s.window, s.zone}};
  std::vector<FigureZone> zones;
  for (const auto& [name, w] : s.runs[s.standard].windows)
    zones.push_back({name, fmt::format("window {} ({:g} .. {:g} m)", name, w.from_m, w.to_m), w});
  if (zones.empty()) zones.push_back({"zone", "zone of interest", s.zone});
  return zones;
}

// The wheel with the highest peak Q of the standard run in the zone: the one the figures show.
std::string wheel_to_show(const Study& s, const RouteZone& zone) {
  const StudyRun& ref = s.runs[s.standard];
  std::string best;
  double peak = -1e300;
  for (const auto& [id, w] : ref.wheels)
    for (std::size_t i = 0; i < w.Q_N.size(); ++i)
      if (zone.contains(w.position_m[i]) && w.Q_N[i] > peak) {
        peak = w.Q_N[i];
        best = id;
      }
  return best.empty() ? ref.wheels.begin()->first : best;
}

struct Figure {
  std::string file, caption;
};

// The paper's Table 3 (Fan et al., 21,740-dof turnout, through route; docs/PHYSICS.md 1.1),
// drawn beside the study's own points on the speed-up and error figure.
const nlohmann::json kPaperTable3 = {{"max_added_mass_kg", {20, 50, 100, 200}},
                                     {"dt_s", {0.8e-6, 1.4e-6, 1.9e-6, 2.8e-6}},
                                     {"speedup", {7.5, 11, 16, 23}},
                                     {"max_rel_displacement_diff_pct", {0.43, 0.61, 0.91, 1.53}}};

std::vector<Figure> write_figure_data(const Study& s, const std::filesystem::path& out) {
  nlohmann::json runs = nlohmann::json::array();
  for (const StudyRun& r : s.runs)
    runs.push_back(
        {{"name", r.name}, {"role", study_role_name(r.role)}, {"mass", r.mass}, {"label", run_label(r)}});
  const nlohmann::json formats = {"png", "svg"};
  nlohmann::json figures = nlohmann::json::array();
  std::vector<Figure> listed;
  for (const FigureZone& z : figure_zones(s)) {
    const std::string wheel = wheel_to_show(s, z.zone);
    std::string csv = "run,wheel,time_s,position_m,Q_N,rail_dz_m\n";
    for (const StudyRun& r : s.runs) {
      const auto it = r.wheels.find(wheel);
      if (it == r.wheels.end()) continue;
      const WheelSeries& w = it->second;
      for (std::size_t i = 0; i < w.t_s.size(); ++i)
        if (z.zone.contains(w.position_m[i]))
          csv += fmt::format("{},{},{:.9g},{:.9g},{:.9g},{:.9g}\n", r.name, wheel, w.t_s[i],
                             w.position_m[i], w.Q_N[i], w.rail_dz_m[i]);
    }
    const std::string stem = "fig_" + z.name;
    write_text_file(out / (stem + "_series.csv"), csv);
    figures.push_back({{"kind", "series"}, {"file", stem + "_force"}, {"series", stem + "_series.csv"},
                       {"column", "Q_N"}, {"scale", 1e-3},
                       {"ylabel", "vertical wheel/rail force Q (kN)"},
                       {"title", fmt::format("{}, {}: vertical force of wheel {}", s.scenario,
                                             z.where, wheel)},
                       {"runs", runs}, {"formats", formats}});
    figures.push_back({{"kind", "series"}, {"file", stem + "_displacement"},
                       {"series", stem + "_series.csv"}, {"column", "rail_dz_m"}, {"scale", 1e3},
                       {"ylabel", "vertical rail displacement under the wheel (mm, down)"},
                       {"title", fmt::format("{}, {}: rail displacement under wheel {}",
                                             s.scenario, z.where, wheel)},
                       {"runs", runs}, {"formats", formats}});
    listed.push_back({stem + "_force",
                      fmt::format("Vertical wheel/rail force Q of wheel {} (the wheel with the "
                                  "highest peak in the standard run there) against its position, "
                                  "{}.", wheel, z.where)});
    listed.push_back({stem + "_displacement",
                      fmt::format("Vertical displacement of the rail under wheel {} (positive "
                                  "downwards), {}.", wheel, z.where)});
  }
  figures.push_back({{"kind", "speedup_error"}, {"file", "fig_speedup_error"},
                     {"title", fmt::format("{}: new approach against m_c", s.scenario)},
                     {"paper", kPaperTable3}, {"formats", formats}});
  listed.push_back({"fig_speedup_error",
                    "CPU speed-up against each reference and the differences to the standard "
                    "run (definitions under Table 3) against the largest added mass per node "
                    "m_c; grey: the paper's Table 3 (its turnout, through route)."});
  write_json_file(out / "figures.json", {{"table", "table.json"}, {"figures", figures}});
  return listed;
}

std::string index_html(const Study& s, const MachineInfo& m, const std::vector<TextTable>& tables,
                       const std::vector<Figure>& figures) {
  const std::string title = "Method comparison: " + s.scenario +
                            (s.window ? ", window " + *s.window : std::string());
  std::string h = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" +
                  html_escape(title) + "</title>\n<style>\n"
                  "body{font-family:sans-serif;max-width:1100px;margin:1em auto;padding:0 1em}\n"
                  "table{border-collapse:collapse;margin:0.5em 0}\n"
                  "th,td{border:1px solid #999;padding:0.2em 0.5em;text-align:right}\n"
                  "th:first-child,td:first-child{text-align:left}\n"
                  "p.note{font-size:0.9em;color:#333}\nimg{max-width:100%}\n</style>\n</head>\n"
                  "<body>\n<h1>" + html_escape(title) + "</h1>\n<p>Machine: " +
                  html_escape(m.cpu) + ", " + std::to_string(m.cores) + " cores; commit " +
                  html_escape(m.commit) +
                  ". Data: <a href=\"table.json\">table.json</a>, <a href=\"table.md\">table.md"
                  "</a>, runs in <code>runs/</code>.</p>\n";
  h += to_html(tables);
  if (!figures.empty()) h += "<h2>Figures</h2>\n";
  for (const Figure& f : figures)
    h += "<figure>\n<img src=\"" + f.file + ".png\" alt=\"" + html_escape(f.caption) +
         "\">\n<figcaption>" + html_escape(f.caption) + " (<a href=\"" + f.file +
         ".svg\">SVG</a>)</figcaption>\n</figure>\n";
  h += "</body>\n</html>\n";
  return h;
}

}  // namespace

void write_study_outputs(const Study& study, const std::filesystem::path& out,
                         const StudyOutputOptions& options) {
  std::filesystem::create_directories(out);
  std::error_code ec;
  std::filesystem::remove(out / "index.html", ec);  // marks a complete study: written last
  const MachineInfo machine{cpu_model(), cpu_cores(), source_commit()};
  const nlohmann::json table = study_table_json(study, machine);
  const std::vector<TextTable> tables = study_text_tables(study);
  std::string md = "# Method comparison: " + study.scenario +
                   (study.window ? ", window " + *study.window : std::string()) + "\n\n";
  md += "Machine: " + machine.cpu + ", " + std::to_string(machine.cores) + " cores; commit " +
        machine.commit + ".\n\n";
  md += to_markdown(tables);
  write_json_file(out / "table.json", table);
  write_text_file(out / "table.md", md);

  std::vector<Figure> figures;
  if (options.figures) {
    figures = write_figure_data(study, out);
    plot_study(out);
    for (const Figure& f : figures)
      for (const char* ext : {".png", ".svg"}) {
        const auto file = out / (f.file + ext);
        if (!std::filesystem::exists(file) || std::filesystem::file_size(file) == 0)
          throw std::runtime_error("the plotting script wrote no '" + file.string() + "'");
      }
  }
  write_text_file(out / "index.html", index_html(study, machine, tables, figures));
}

}  // namespace vti::runs
