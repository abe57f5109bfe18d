#include "runs/study_run.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

namespace vti::runs {

const char* study_role_name(StudyRole role) {
  switch (role) {
    case StudyRole::standard: return "standard";
    case StudyRole::implicit_inprocess: return "implicit-inprocess";
    case StudyRole::new_approach: return "new";
  }
  return "?";
}

namespace {

[[noreturn]] void bad(const std::filesystem::path& file, const std::string& what) {
  throw std::runtime_error(fmt::format("'{}': {}", file.string(), what));
}

double number_at(const nlohmann::json& j, const nlohmann::json::json_pointer& p,
                 const std::filesystem::path& file, std::optional<double> fallback = {}) {
  if (j.contains(p) && j.at(p).is_number()) return j.at(p).get<double>();
  if (fallback) return *fallback;
  bad(file, "no number at '" + p.to_string() + "'");
}

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) cells.push_back(cell);
  return cells;
}

std::map<std::string, WheelSeries> read_wheels_csv(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) bad(file, "missing (a study run needs its wheels.csv)");
  std::string line;
  if (!std::getline(in, line)) bad(file, "empty");
  const auto header = split_csv(line);
  auto column = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) bad(file, "no column '" + name + "' in its header");
    return static_cast<std::size_t>(it - header.begin());
  };
  const std::size_t ct = column("time_s"), cw = column("wheel"), cs = column("position_m"),
                    cq = column("Q_N"), cz = column("rail_dz_m");
  const std::size_t needed = std::max({ct, cw, cs, cq, cz}) + 1;
  std::map<std::string, WheelSeries> wheels;
  long line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    const auto cells = split_csv(line);
    if (cells.size() < needed) bad(file, fmt::format("line {}: {} cells, expected {}", line_no,
                                                     cells.size(), header.size()));
    try {
      WheelSeries& w = wheels[cells[cw]];
      w.t_s.push_back(std::stod(cells[ct]));
      w.position_m.push_back(std::stod(cells[cs]));
      w.Q_N.push_back(std::stod(cells[cq]));
      w.rail_dz_m.push_back(std::stod(cells[cz]));
    } catch (const std::logic_error&) {
      bad(file, fmt::format("line {}: not a number in '{}'", line_no, line));
    }
  }
  if (wheels.empty()) bad(file, "no rows");
  for (auto& [id, w] : wheels)
    if (!std::is_sorted(w.t_s.begin(), w.t_s.end()))
      bad(file, "rows of wheel '" + id + "' not in time order");
  return wheels;
}

std::string solver_name(const std::string& reported, const std::filesystem::path& file) {
  if (reported == "implicit" || reported == "ida") return "ida";
  if (reported == "newmark") return "newmark";
  if (reported == "explicit") return "explicit";
  bad(file, "track solver '" + reported + "' is none of implicit, newmark, explicit");
}

}  // namespace

StudyRun read_study_run(const std::filesystem::path& dir) {
  if (!std::filesystem::is_directory(dir))
    throw std::runtime_error("run folder '" + dir.string() + "' does not exist");
  const auto report_file = dir / "report.json";
  std::ifstream in(report_file);
  if (!in)
    bad(report_file, "missing: the run failed or has not been made (a complete run writes "
                     "report.json last)");
  StudyRun r;
  r.dir = dir;
  r.name = std::filesystem::absolute(dir).lexically_normal().filename().string();
  if (r.name.empty())
    r.name = std::filesystem::absolute(dir).lexically_normal().parent_path().filename().string();
  try {
    r.report = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    bad(report_file, std::string("not JSON: ") + e.what());
  }
  const nlohmann::json& j = r.report;
  using P = nlohmann::json::json_pointer;
  r.mode = j.value("mode", "");
  r.kind = j.value("kind", r.mode == "moving_loads" ? "moving_loads" : "");
  if (r.kind != "vehicle_on_fe_track" && r.kind != "moving_loads")
    bad(report_file, "not a run on the FE track (kind '" + r.kind + "', mode '" + r.mode +
                         "'): a study compares coupled or moving-load runs");
  if (!j.contains("study_hash") || !j["study_hash"].is_string())
    bad(report_file, "no study_hash (made by an older vtisim: run it again)");
  r.study_hash = j["study_hash"].get<std::string>();
  r.scenario = j.value("scenario", "");
  if (j.contains("window") && !j["window"].is_null()) {
    const auto& w = j["window"];
    if (w.is_string()) r.window = w.get<std::string>();
    else if (w.is_object() && w.contains("name")) r.window = w["name"].get<std::string>();
    else bad(report_file, "window: neither a name nor an object with a name");
  }
  r.route = j.contains("route") && j["route"].is_string() ? j["route"].get<std::string>()
                                                          : r.scenario;
  const nlohmann::json& solver = r.kind == "moving_loads" ? j : j.value("track", nlohmann::json());
  if (!solver.is_object() || !solver.contains("solver"))
    bad(report_file, "no track solver figures (track.solver)");
  const P base = r.kind == "moving_loads" ? P("") : P("/track");
  r.track_solver = solver_name(solver["solver"].get<std::string>(), report_file);
  r.role = r.track_solver == "ida"       ? StudyRole::standard
           : r.track_solver == "newmark" ? StudyRole::implicit_inprocess
                                         : StudyRole::new_approach;
  r.linear_solver = solver.value("linear_solver", "klu");  // older reports: KLU was the only one
  // The explicit track's mass is lumped by construction; an implicit one says which (older
  // reports: consistent was the only one).
  r.mass = r.track_solver == "explicit" ? "lumped" : solver.value("mass", "consistent");
  if (r.mass != "consistent" && r.mass != "lumped")
    bad(report_file, "track mass '" + r.mass + "' is neither consistent nor lumped");
  r.transport = j.value("transport", "");
  r.processes = j.value("processes", 1);
  r.dt_s = number_at(j, base / "dt_s", report_file);
  r.end_time_s = number_at(j, P("/end_time_s"), report_file);
  r.wall_s = number_at(j, P("/wall_s"), report_file);
  r.cpu_s = number_at(j, P("/cpu_s"), report_file) +
            number_at(j, P("/track_process/cpu_s"), report_file, 0.0);
  r.max_added_mass_kg = number_at(j, base / "max_added_mass_kg", report_file, 0.0);
  r.added_mass_kg = number_at(j, base / "added_mass_kg", report_file, 0.0);
  r.scaled_nodes = static_cast<long>(number_at(j, base / "scaled_nodes", report_file, 0.0));
  if (const auto sub = j.value(base / "subcycling", nlohmann::json());
      sub.is_object() && sub.contains("classes") && sub["classes"].is_array())
    r.subcycling_classes = static_cast<int>(sub["classes"].size());
  if (const auto rot = j.value(base / "rotary_inertia_scaling", nlohmann::json()); rot.is_object()) {
    r.rotary_scaled = true;
    r.added_rotary_inertia_kgm2 =
        number_at(j, base / "rotary_inertia_scaling" / "added_rotary_inertia_kgm2", report_file);
  }
  r.gapped_supports = static_cast<long>(number_at(j, base / "gapped_supports", report_file, 0.0));
  // The stretch the figures and differences look at: the run's zone of interest, else its
  // window's (route positions of a wheel).
  for (const char* section : {"zone_of_interest", "window"}) {
    if (!j.contains(section) || !j[section].is_object()) continue;
    const auto& z = j[section];
    if (z.value("from_m", nlohmann::json()).is_number()) r.zone.from_m = z["from_m"].get<double>();
    if (z.value("to_m", nlohmann::json()).is_number()) r.zone.to_m = z["to_m"].get<double>();
    if (r.zone.bounded()) break;
  }
  if (j.contains("windows") && j["windows"].is_object())
    for (const auto& [name, w] : j["windows"].items()) {
      const P at("/windows/" + name);
      r.windows[name] = {number_at(j, at / "from_m", report_file),
                         number_at(j, at / "to_m", report_file)};
    }
  r.wheels = read_wheels_csv(dir / "wheels.csv");
  return r;
}

}  // namespace vti::runs
