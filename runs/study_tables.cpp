#include "runs/study_tables.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace vti::runs {

namespace {

// Linear interpolation of y(t) at t, t inside [t.front(), t.back()] (sorted).
double interpolate(const std::vector<double>& t, const std::vector<double>& y, double at) {
  const auto hi = std::lower_bound(t.begin(), t.end(), at);
  if (hi == t.begin()) return y.front();
  if (hi == t.end()) return y.back();
  const std::size_t j = static_cast<std::size_t>(hi - t.begin()), i = j - 1;
  const double span = t[j] - t[i];
  const double w = span > 0 ? (at - t[i]) / span : 1.0;
  return y[i] + w * (y[j] - y[i]);
}

std::string seconds(double s) { return s >= 100 ? fmt::format("{:.0f}", s) : fmt::format("{:.3g}", s); }
std::string microseconds(double s) { return fmt::format("{:.4g}", s * 1e6); }
std::string ratio(std::optional<double> r) { return r ? fmt::format("{:.2f}", *r) : "–"; }
std::string percent(double p) { return fmt::format("{:.3g}", p); }

std::string zone_text(const RouteZone& z) {
  if (!z.bounded()) return "the whole run";
  return fmt::format("wheel positions {} .. {} m along the route",
                     z.from_m > -1e299 ? fmt::format("{:g}", z.from_m) : "start",
                     z.to_m < 1e299 ? fmt::format("{:g}", z.to_m) : "end");
}

}  // namespace

RunDifference difference_to_reference(const StudyRun& run, const StudyRun& ref,
                                      const RouteZone& zone) {
  RunDifference d;
  double max_dz_diff = 0, max_ref_dz = 0;
  for (const auto& [id, r] : ref.wheels) {
    const auto it = run.wheels.find(id);
    if (it == run.wheels.end())
      throw std::runtime_error(fmt::format("run '{}' has no wheel '{}' of the reference '{}'",
                                           run.name, id, ref.name));
    const WheelSeries& x = it->second;
    double peak_ref = -1e300, peak_run = -1e300;
    for (std::size_t i = 0; i < r.t_s.size(); ++i) {
      if (!zone.contains(r.position_m[i])) continue;
      peak_ref = std::max(peak_ref, r.Q_N[i]);
      max_ref_dz = std::max(max_ref_dz, std::abs(r.rail_dz_m[i]));
      // Only where the run has rows on both sides (a run that stopped early is not extended).
      if (r.t_s[i] < x.t_s.front() - 1e-12 || r.t_s[i] > x.t_s.back() + 1e-12) continue;
      max_dz_diff = std::max(max_dz_diff,
                             std::abs(interpolate(x.t_s, x.rail_dz_m, r.t_s[i]) - r.rail_dz_m[i]));
      ++d.rows_compared;
    }
    for (std::size_t i = 0; i < x.t_s.size(); ++i)
      if (zone.contains(x.position_m[i])) peak_run = std::max(peak_run, x.Q_N[i]);
    if (peak_ref > 0 && peak_run > -1e300)
      d.max_rel_force_pct =
          std::max(d.max_rel_force_pct, 100.0 * std::abs(peak_run - peak_ref) / peak_ref);
  }
  if (d.rows_compared == 0 && max_ref_dz == 0)
    throw std::runtime_error(fmt::format(
        "the reference run '{}' has no wheel rows in {} (output.zone_of_interest_m, "
        "vehicle.start_position_m and end_time_s decide where the wheels are)",
        ref.name, zone_text(zone)));
  if (d.rows_compared == 0)
    throw std::runtime_error(fmt::format(
        "runs '{}' and '{}' share no wheel rows in {} (different times?)", run.name, ref.name,
        zone_text(zone)));
  d.max_rel_displacement_pct = max_ref_dz > 0 ? 100.0 * max_dz_diff / max_ref_dz : 0.0;
  return d;
}

Study make_study(std::vector<StudyRun> runs, int jobs) {
  if (runs.empty()) throw std::runtime_error("a study needs at least one run");
  Study s;
  s.jobs = jobs;
  const StudyRun& first = runs.front();
  for (const StudyRun& r : runs) {
    if (r.study_hash != first.study_hash)
      throw std::runtime_error(fmt::format(
          "run '{}' ({}) is of another case than run '{}' ({}): study_hash {} against {} "
          "(the scenarios differ in more than the solver, output and coupling mode keys)",
          r.dir.string(), r.scenario, first.dir.string(), first.scenario, r.study_hash,
          first.study_hash));
    if (r.window != first.window)
      throw std::runtime_error(fmt::format("run '{}' covers window '{}', run '{}' window '{}'",
                                           r.dir.string(), r.window.value_or("(none)"),
                                           first.dir.string(), first.window.value_or("(none)")));
  }
  bool found_standard = false;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (runs[i].role == StudyRole::standard && !found_standard) {
      s.standard = i;
      found_standard = true;
    }
    if (runs[i].role == StudyRole::implicit_inprocess && runs[i].mass == "consistent" &&
        !s.implicit_inprocess)
      s.implicit_inprocess = i;
  }
  // The CPU reference is Newmark with the consistent mass; with the lumped one alone, that one.
  for (std::size_t i = 0; i < runs.size() && !s.implicit_inprocess; ++i)
    if (runs[i].role == StudyRole::implicit_inprocess) s.implicit_inprocess = i;
  if (!found_standard)
    throw std::runtime_error("no `standard` reference among the runs (a run with the IDA + KLU "
                             "track, report.json track.solver = implicit)");
  s.scenario = first.scenario;
  s.study_hash = first.study_hash;
  s.window = first.window;
  s.zone = runs[s.standard].zone;
  s.runs = std::move(runs);
  return s;
}

std::vector<StudyRow> study_rows(const Study& s) {
  const StudyRun& std_ref = s.runs[s.standard];
  const StudyRun* impl = s.implicit_inprocess ? &s.runs[*s.implicit_inprocess] : nullptr;
  std::vector<StudyRow> rows;
  for (const StudyRun& r : s.runs) {
    StudyRow row{r.name,  r.role,  r.mode, r.track_solver, r.max_added_mass_kg,
                 r.dt_s,  r.cpu_s,  r.wall_s, r.subcycling_classes > 0, std_ref.cpu_s / r.cpu_s,
                 std::nullopt, {}};
    if (impl) row.speedup_vs_implicit_inprocess = impl->cpu_s / r.cpu_s;
    row.difference = difference_to_reference(r, std_ref, s.zone);
    rows.push_back(row);
  }
  return rows;
}

nlohmann::json study_table_json(const Study& s, const MachineInfo& m) {
  nlohmann::json rows = nlohmann::json::array();
  const std::vector<StudyRow> study = study_rows(s);
  for (std::size_t i = 0; i < study.size(); ++i) {
    const StudyRow& r = study[i];
    rows.push_back({{"name", r.name},
                    {"mode", r.mode},
                    {"track_solver", r.track_solver},
                    {"mass", s.runs[i].mass},
                    {"max_added_mass_kg", r.max_added_mass_kg},
                    {"subcycling", r.subcycled},
                    {"dt_s", r.dt_s},
                    {"cpu_s", r.cpu_s},
                    {"wall_s", r.wall_s},
                    {"speedup_vs_standard", r.speedup_vs_standard},
                    {"speedup_vs_implicit_inprocess",
                     r.speedup_vs_implicit_inprocess ? nlohmann::json(*r.speedup_vs_implicit_inprocess)
                                                     : nlohmann::json()},
                    {"max_rel_displacement_diff_pct", r.difference.max_rel_displacement_pct},
                    {"max_rel_force_diff_pct", r.difference.max_rel_force_pct},
                    {"rotary_inertia_scaling", s.runs[i].rotary_scaled},
                    {"added_rotary_inertia_kgm2", s.runs[i].added_rotary_inertia_kgm2}});
  }
  return {{"scenario", s.scenario},
          {"window", s.window ? nlohmann::json(*s.window) : nlohmann::json()},
          {"machine", {{"cpu", m.cpu}, {"cores", m.cores}}},
          {"commit", m.commit},
          {"rows", rows}};
}

std::vector<TextTable> study_text_tables(const Study& s) {
  const std::vector<StudyRow> rows = study_rows(s);
  const std::string timing_note =
      s.jobs > 1
          ? fmt::format("Runs were made {} at a time (--jobs {}): their CPU and wall times "
                        "include interference between them; the speed-ups are indicative only.",
                        s.jobs, s.jobs)
          : "Runs were made one after another (no interference between them).";
  const std::string cpu_note =
      "CPU: process CPU time of every process of a run, summed (a standard run over DDS: "
      "the vehicle's and the track's); wall: the run's elapsed time.";

  TextTable t2;
  t2.title = "Table 2 – references";
  t2.header = {"run", "method", "route", "track", "Δt (µs)", "simulated time (s)", "CPU (s)",
               "wall (s)", "Δz vs standard (%)", "peak Q vs standard (%)"};
  TextTable t3;
  t3.title = "Table 3 – new approach (explicit track, mass scaling)";
  t3.header = {"run", "m_c (kg)", "Δt (µs)", "added mass (kg)", "scaled nodes", "CPU (s)",
               "CPU_standard / CPU", "CPU_implicit-inprocess / CPU", "max rel. Δz (%)",
               "max rel. peak Q (%)"};
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const StudyRow& row = rows[i];
    const StudyRun& r = s.runs[i];
    if (row.role == StudyRole::new_approach) {
      const std::string mc =
          (row.subcycled ? fmt::format("{:g}, subcycled ({} classes)", r.max_added_mass_kg,
                                       r.subcycling_classes)
                         : fmt::format("{:g}", r.max_added_mass_kg)) +
          (r.rotary_scaled ? fmt::format(", rotary inertia +{:.3g} kg·m²", r.added_rotary_inertia_kgm2)
                           : std::string());
      t3.rows.push_back({row.name, mc, microseconds(r.dt_s),
                         fmt::format("{:.4g}", r.added_mass_kg), std::to_string(r.scaled_nodes),
                         seconds(row.cpu_s), ratio(row.speedup_vs_standard),
                         ratio(row.speedup_vs_implicit_inprocess),
                         percent(row.difference.max_rel_displacement_pct),
                         percent(row.difference.max_rel_force_pct)});
    } else {
      const std::string method =
          (r.track_solver != "ida"       ? std::string("Newmark + CHOLMOD")
           : r.linear_solver == "klu"    ? std::string("IDA + KLU")
                                         : std::string("IDA + reduced CHOLMOD solve")) +
          (r.mass == "lumped" ? ", lumped mass (the explicit track's)" : "") +
          (r.kind == "moving_loads" ? ", moving loads"
           : r.transport == "dds"   ? ", own process, DDS exchange"
                                    : ", in the vehicle's loop");
      t2.rows.push_back({row.name, method, r.route,
                         r.gapped_supports > 0
                             ? fmt::format("nonlinear ({} gapped supports)", r.gapped_supports)
                             : std::string("linear"),
                         microseconds(r.dt_s), fmt::format("{:g}", r.end_time_s),
                         seconds(row.cpu_s), seconds(row.wall_s),
                         percent(row.difference.max_rel_displacement_pct),
                         percent(row.difference.max_rel_force_pct)});
    }
  }
  const std::string zone = zone_text(s.zone);
  const std::string std_name = s.runs[s.standard].name;
  t2.notes = {fmt::format("Δt: the track solver's step (IDA: the coupling step it is advanced "
                          "by; its own steps are adaptive). Track: linear unless it has gapped "
                          "(voided-sleeper) supports."),
              cpu_note, timing_note};
  t3.notes = {
      fmt::format("max rel. Δz: 100 · max over all wheels and over the rows of the standard "
                  "run '{}' with the wheel in the zone ({}) of |dz_run(t) − dz_standard(t)|, "
                  "divided by the largest |dz_standard| over the same wheels and rows. dz is "
                  "rail_dz_m of wheels.csv: the vertical displacement (positive downwards) of "
                  "the rail the wheel runs on, under its contact point (weighted by the "
                  "vertical loads where a wheel touches two rails); dz_run is interpolated "
                  "linearly in time to the standard run's rows (every "
                  "output.wheels_interval_s).",
                  std_name, zone),
      fmt::format("max rel. peak Q: 100 · max over all wheels of |peak Q_run − peak Q_standard| "
                  "/ peak Q_standard, Q the wheel's vertical wheel/rail force (Q_N of "
                  "wheels.csv, summed over its contact patches), each peak over that run's own "
                  "rows with the wheel in the zone ({}).",
                  zone),
      "CPU_ref / CPU: the reference's CPU time over this run's (> 1: faster); CPU as in "
      "Table 2."};
  if (std::any_of(rows.begin(), rows.end(), [](const StudyRow& r) { return r.subcycled; }))
    t3.notes.push_back(
        "subcycled: no mass scaling; the explicit track is multi-rate (nodal-partition "
        "subcycling, docs/PHYSICS.md 1.1): each dof advances at the step of its class, "
        "h0·2^k, and Δt is the largest class's step.");
  if (std::any_of(s.runs.begin(), s.runs.end(), [](const StudyRun& r) { return r.rotary_scaled; }))
    t3.notes.push_back(
        "rotary inertia: the bending rotations' lumped inertia raised until each one's own "
        "step reaches its target (solver.explicit.rotary_inertia_scaling, docs/PHYSICS.md "
        "1.1); translational mass unchanged.");
  return {t2, t3};
}

std::string html_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string to_markdown(const std::vector<TextTable>& tables) {
  std::string md;
  for (const TextTable& t : tables) {
    md += "## " + t.title + "\n\n|";
    for (const auto& h : t.header) md += " " + h + " |";
    md += "\n|";
    // Text columns left, numbers right (by the first row).
    for (std::size_t i = 0; i < t.header.size(); ++i) {
      const std::string& c = t.rows.empty() ? std::string() : t.rows.front().at(i);
      const bool number = !c.empty() && (std::isdigit(static_cast<unsigned char>(c[0])) ||
                                         c == "–" || c[0] == '-');
      md += number ? "---:|" : "---|";
    }
    md += "\n";
    for (const auto& row : t.rows) {
      md += "|";
      for (const auto& c : row) md += " " + c + " |";
      md += "\n";
    }
    if (t.rows.empty()) md += "| (no runs) |\n";
    md += "\n";
    for (const auto& n : t.notes) md += n + "\n\n";
  }
  return md;
}

std::string to_html(const std::vector<TextTable>& tables) {
  std::string h;
  for (const TextTable& t : tables) {
    h += "<h2>" + html_escape(t.title) + "</h2>\n<table>\n<thead><tr>";
    for (const auto& c : t.header) h += "<th>" + html_escape(c) + "</th>";
    h += "</tr></thead>\n<tbody>\n";
    for (const auto& row : t.rows) {
      h += "<tr>";
      for (const auto& c : row) h += "<td>" + html_escape(c) + "</td>";
      h += "</tr>\n";
    }
    h += "</tbody>\n</table>\n";
    for (const auto& n : t.notes) h += "<p class=\"note\">" + html_escape(n) + "</p>\n";
  }
  return h;
}

}  // namespace vti::runs
