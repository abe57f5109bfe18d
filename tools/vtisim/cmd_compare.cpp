// vtisim compare: a method comparison study (the paper's Tables 2 and 3). Runs, one after
// another in their own processes (`vtisim run`, so each run's CPU and wall time are its own),
//   standard            the standard approach: IDA + KLU track in its own process, DDS exchange
//   implicit-inprocess  Newmark + CHOLMOD track inside the vehicle's loop (no exchange)
//   implicit-inprocess-lumped  (--lumped) the same with the explicit track's lumped mass: what
//                       of the new approach's difference is the mass matrix, not the scheme
//   new-mcM             the new approach, explicit track with mass scaling m_c = M kg
// into OUT/runs/NAME, then writes the study's outputs (runs/study_outputs.hpp: tables,
// figures, index.html).
// On a moving-load scenario (no vehicle) the same three track solvers are run by
// solver.method = implicit | newmark | explicit. `--from DIR...` builds the outputs from runs
// already made.
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "runs/figure_plotter.hpp"
#include "runs/process_launcher.hpp"
#include "runs/run_output.hpp"
#include "runs/study_outputs.hpp"
#include "runs/study_run.hpp"
#include "vtisim/command_registry.hpp"
#include "vtisim/scenario_args.hpp"

namespace vtisim {
namespace {

struct CompareArgs {
  ScenarioArgs scenario;
  std::string window;
  std::string mass_scaling = "0,20,50,100,200";
  std::filesystem::path out;
  std::vector<std::string> from;
  int jobs = 1;
  bool quiet = false;
  bool no_figures = false;
  bool subcycled = false;  // also the unscaled, subcycled new approach (row new-subcycled)
  bool rotary = false;     // also subcycled with rotary-inertia scaling (new-subcycled-rotary)
  bool lumped = false;     // also Newmark with the lumped mass (implicit-inprocess-lumped)
};

vti::runs::StudyOutputOptions output_options(const CompareArgs& a) {
  if (!a.no_figures)
    if (auto why = vti::runs::plotting_unavailable())
      throw std::runtime_error("the study's figures need matplotlib: " + *why +
                               " (--no-figures: tables and index.html only)");
  return {!a.no_figures};
}

std::vector<double> parse_mass_scaling(const std::string& list) {
  std::vector<double> values;
  std::stringstream ss(list);
  std::string item;
  while (std::getline(ss, item, ',')) {
    std::size_t used = 0;
    double v = -1;
    try {
      v = std::stod(item, &used);
    } catch (const std::logic_error&) {
      used = 0;
    }
    if (used == 0 || used != item.size() || !(v >= 0))
      throw std::runtime_error("--mass-scaling " + list + ": '" + item +
                               "' is not a mass >= 0 in kg (expected e.g. 0,20,50,100,200)");
    values.push_back(v);
  }
  if (values.empty()) throw std::runtime_error("--mass-scaling: no values");
  return values;
}

struct PlannedRun {
  std::string name;
  std::vector<std::string> settings;  // vtisim run options after the user's
};

// The runs of a study on this scenario.
std::vector<PlannedRun> plan_runs(const vti::scenario::Scenario& s,
                                  const std::vector<double>& mass_scaling, bool subcycled,
                                  bool rotary, bool lumped) {
  const bool rigid = s.has("track.type") && s.text("track.type") == "rigid";
  if (rigid)
    throw std::runtime_error(s.display_name() + ": track.type is rigid; a method comparison "
                             "needs the FE track (a coupled or a moving-load scenario)");
  auto mc_text = [](double m) { return fmt::format("{:g}", m); };
  std::vector<PlannedRun> runs;
  if (s.has("vehicle")) {
    runs.push_back({"standard", {"--mode", "standard", "--transport", "dds", "--set",
                                 "solver.implicit.method=ida"}});
    runs.push_back({"implicit-inprocess", {"--mode", "standard", "--transport", "inprocess",
                                           "--set", "solver.implicit.method=newmark"}});
    if (lumped)
      runs.push_back({"implicit-inprocess-lumped",
                      {"--mode", "standard", "--transport", "inprocess", "--set",
                       "solver.implicit.method=newmark", "--set", "solver.implicit.mass=lumped"}});
    for (double m : mass_scaling)
      runs.push_back({"new-mc" + mc_text(m),
                      {"--mode", "new", "--set",
                       "solver.mass_scaling.max_added_mass_kg=" + mc_text(m)}});
    if (subcycled)
      runs.push_back({"new-subcycled",
                      {"--mode", "new", "--set", "solver.mass_scaling.max_added_mass_kg=0",
                       "--set", "solver.explicit.subcycling=true"}});
    if (rotary)
      runs.push_back({"new-subcycled-rotary",
                      {"--mode", "new", "--set", "solver.mass_scaling.max_added_mass_kg=0",
                       "--set", "solver.explicit.subcycling=true", "--set",
                       "solver.explicit.rotary_inertia_scaling=true"}});
  } else {
    runs.push_back({"standard", {"--set", "solver.method=implicit"}});
    runs.push_back({"implicit-inprocess", {"--set", "solver.method=newmark"}});
    if (lumped)
      runs.push_back({"implicit-inprocess-lumped",
                      {"--set", "solver.method=newmark", "--set", "solver.implicit.mass=lumped"}});
    for (double m : mass_scaling)
      runs.push_back({"new-mc" + mc_text(m),
                      {"--set", "solver.method=explicit", "--set",
                       "solver.mass_scaling.max_added_mass_kg=" + mc_text(m)}});
    if (subcycled)
      runs.push_back({"new-subcycled",
                      {"--set", "solver.method=explicit", "--set",
                       "solver.mass_scaling.max_added_mass_kg=0", "--set",
                       "solver.explicit.subcycling=true"}});
    if (rotary)
      runs.push_back({"new-subcycled-rotary",
                      {"--set", "solver.method=explicit", "--set",
                       "solver.mass_scaling.max_added_mass_kg=0", "--set",
                       "solver.explicit.subcycling=true", "--set",
                       "solver.explicit.rotary_inertia_scaling=true"}});
  }
  return runs;
}

void check_window(const vti::scenario::Scenario& s, const std::string& window) {
  if (window.empty()) return;
  const std::vector<std::string> names = s.map_keys("windows");
  if (names.empty())
    throw std::runtime_error(s.display_name() + ": --window " + window +
                             ": the scenario names no windows (no `windows:` section)");
  if (std::find(names.begin(), names.end(), window) == names.end()) {
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
    throw std::runtime_error(s.display_name() + ": --window " + window +
                             ": no such window (the scenario names: " + list + ")");
  }
}

// `vtisim run` of one planned run, its stdout and stderr into OUT/runs/NAME.log.
vti::runs::ChildSpec run_spec(const CompareArgs& a, const PlannedRun& p) {
  const auto dir = a.out / "runs" / p.name;
  std::vector<std::string> argv{"/bin/sh", "-c", "exec \"$0\" \"$@\" 2>&1",
                                vti::runs::this_executable().string(), "run"};
  if (!a.scenario.file.empty()) argv.push_back(a.scenario.file);
  if (!a.window.empty()) argv.insert(argv.end(), {"--window", a.window});
  for (const auto& set : a.scenario.sets) argv.insert(argv.end(), {"--set", set});
  argv.insert(argv.end(), p.settings.begin(), p.settings.end());
  argv.insert(argv.end(), {"--out", dir.string(), "--quiet"});
  return {p.name, argv, {}, a.out / "runs" / (p.name + ".log")};
}

int run_study(const CompareArgs& a) {
  const vti::runs::StudyOutputOptions options = output_options(a);
  const auto scenario = a.scenario.load();
  check_window(scenario, a.window);
  const std::vector<PlannedRun> plan =
      plan_runs(scenario, parse_mass_scaling(a.mass_scaling), a.subcycled, a.rotary, a.lumped);
  std::filesystem::create_directories(a.out / "runs");
  // An older study's outputs must not pass for this one's if a run fails.
  for (const char* old : {"index.html", "table.md", "table.json", "figures.json"}) {
    std::error_code ec;
    std::filesystem::remove(a.out / old, ec);
  }
  std::vector<std::filesystem::path> dirs;
  const std::size_t jobs = static_cast<std::size_t>(std::max(1, a.jobs));
  for (std::size_t first = 0; first < plan.size(); first += jobs) {
    vti::runs::ProcessGroup group;
    vti::runs::RunClock clock;
    std::string names;
    for (std::size_t i = first; i < std::min(plan.size(), first + jobs); ++i) {
      std::error_code ec;
      std::filesystem::remove(a.out / "runs" / plan[i].name / "report.json", ec);
      group.start(run_spec(a, plan[i]));
      dirs.push_back(a.out / "runs" / plan[i].name);
      names += (names.empty() ? "" : ", ") + plan[i].name;
    }
    if (!a.quiet) {
      std::printf("vtisim compare: %zu/%zu %s ... ", std::min(plan.size(), first + jobs),
                  plan.size(), names.c_str());
      std::fflush(stdout);
    }
    const vti::runs::LaunchReport report = group.wait();
    if (!report.ok()) {
      if (!a.quiet) std::printf("failed\n");
      const auto& failed = report.children.at(static_cast<std::size_t>(
          std::max(0, report.first_failed)));
      throw std::runtime_error(fmt::format("run '{}' failed ({}); its output: {}", failed.name,
                                           report.summary(),
                                           (a.out / "runs" / (failed.name + ".log")).string()));
    }
    if (!a.quiet) std::printf("%.1f s\n", clock.wall_s());
  }
  std::vector<vti::runs::StudyRun> runs;
  for (const auto& d : dirs) runs.push_back(vti::runs::read_study_run(d));
  vti::runs::write_study_outputs(vti::runs::make_study(std::move(runs), a.jobs), a.out,
                                 options);
  if (!a.quiet)
    std::printf("vtisim compare: wrote %s\n", (a.out / "index.html").string().c_str());
  return 0;
}

int study_from_runs(const CompareArgs& a) {
  const vti::runs::StudyOutputOptions options = output_options(a);
  std::vector<vti::runs::StudyRun> runs;
  for (const auto& d : a.from) runs.push_back(vti::runs::read_study_run(d));
  vti::runs::write_study_outputs(vti::runs::make_study(std::move(runs)), a.out, options);
  if (!a.quiet)
    std::printf("vtisim compare: wrote %s\n", (a.out / "index.html").string().c_str());
  return 0;
}

const CommandRegistration reg{CommandSpec{
    "", "compare",
    "Method comparison study: the standard approach, Newmark in the vehicle's loop and the new "
    "approach at each m_c; writes OUT/table.md, OUT/table.json, figures, OUT/index.html",
    15, [](CLI::App& cmd) -> std::function<int()> {
      auto a = std::make_shared<CompareArgs>();
      a->scenario.add_to(cmd);
      cmd.add_option("--window", a->window,
                     "Run only this window of the scenario (passed to every `vtisim run`)");
      cmd.add_option("--mass-scaling", a->mass_scaling,
                     "Comma-separated m_c values (kg) of the new approach's runs; 0 = unscaled")
          ->capture_default_str();
      cmd.add_flag("--subcycled", a->subcycled,
                   "Also run the new approach unscaled with multi-rate subcycling "
                   "(solver.explicit.subcycling, docs/PHYSICS.md 1.1): the unscaled physics at "
                   "a cost near the scaled runs'");
      cmd.add_flag("--rotary", a->rotary,
                   "Also run the new approach unscaled, subcycled, with the bending rotations' "
                   "inertia raised to their translations' steps "
                   "(solver.explicit.rotary_inertia_scaling, docs/PHYSICS.md 1.1)");
      cmd.add_flag("--lumped", a->lumped,
                   "Also run Newmark in the vehicle's loop with the explicit track's lumped mass "
                   "(solver.implicit.mass: lumped, docs/PHYSICS.md 1.2), row "
                   "implicit-inprocess-lumped: the part of the new approach's difference that is "
                   "the mass matrix, not the time integration");
      cmd.add_option("--out", a->out, "Output folder of the study (runs in OUT/runs/NAME)")
          ->required();
      cmd.add_option("--jobs", a->jobs,
                     "Runs made at a time (> 1 disturbs the timings; the table says so)")
          ->check(CLI::PositiveNumber)
          ->capture_default_str();
      auto* from = cmd.add_option("--from", a->from,
                                  "Build the outputs from these run folders instead of running "
                                  "(each with report.json and wheels.csv)");
      cmd.add_flag("--quiet,-q", a->quiet, "No progress lines");
      cmd.add_flag("--no-figures", a->no_figures,
                   "Tables and index.html only (the figures need python3-matplotlib)");
      return [a, from] {
        if (from->count() > 0) {
          if (!a->scenario.file.empty() || !a->scenario.sets.empty() || !a->window.empty())
            throw std::runtime_error("--from builds the study from run folders: give no "
                                     "SCENARIO, --set or --window with it");
          return study_from_runs(*a);
        }
        return run_study(*a);
      };
    }}};

}  // namespace
}  // namespace vtisim
