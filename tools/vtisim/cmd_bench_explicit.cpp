// vtisim bench explicit SCENARIO: cost per 10 µs of simulated time of the track integrators on
// the scenario's FE track, all measured in one run: Newmark (one CHOLMOD factorisation, step
// 10 µs) and the explicit solver unscaled, mass-scaled (m_c given by --mass-cap-kg) and
// sub-cycled (docs/PHYSICS.md 1.1), each on one and on two threads. A bogie's four 54.5 kN
// wheel loads move at 100 km/h on two rails (--rails; 'left'/'right', or a turnout's named
// rails) from the middle of the track or --at-m, from the static pre-load, in coupling steps of
// 10 µs (set_loads + advance), as in a run. Also: the fill of 3×3 and 6×6
// node blocks of K̃, which decides whether block storage could pay (it moves b² values per
// block against 12 bytes per nonzero in compressed rows).
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "runs/run_output.hpp"
#include "fe_track/lumped_mass.hpp"
#include "fe_track/static_preload.hpp"
#include "fe_track/track_solver_factory.hpp"
#include "scenario/track_config.hpp"
#include "vtisim/bench_clock.hpp"
#include "vtisim/command_registry.hpp"
#include "vtisim/scenario_args.hpp"

namespace vtisim {
namespace {

using Clock = std::chrono::steady_clock;

struct BenchArgs {
  std::string json_file;
  double seconds = 2.0;       // timed per case
  double mass_cap_kg = 50;    // the mass-scaled case
  std::vector<std::string> cases{"newmark", "unscaled", "scaled", "subcycled"};
  std::vector<int> threads{1, 2};
  std::vector<std::string> rails{"left", "right"};  // the two rails the bogie runs on
  double at_m = -1;  // leading wheels' arc length on them; < 0: the middle of the longer rail
};

// The Manchester vehicle's bogie wheelbase: the trailing wheels' distance behind the leading ones.
constexpr double kBogieWheelbase_m = 2.56;

std::vector<vti::fe::RailLoad> bogie_loads(const vti::fe::TrackModel& m, const std::vector<std::string>& rails,
                                           double at_m) {
  std::vector<int> index;
  double s0 = 0;
  for (const std::string& name : rails) {
    const int r = m.rail_index(name);
    if (r < 0) {
      std::string known;
      for (const auto& rail : m.rails) known += (known.empty() ? "" : ", ") + rail.name;
      throw std::invalid_argument("bench explicit: --rails: the track has no rail '" + name + "' (it has: " + known +
                                  ")");
    }
    index.push_back(r);
    const auto& s = m.rails[r].s_m;
    s0 = std::max(s0, 0.5 * (s.front() + s.back()));
    if (at_m >= 0 && !(at_m - kBogieWheelbase_m >= s.front() && at_m <= s.back()))
      throw std::invalid_argument(fmt::format(
          "bench explicit: --at-m {:g}: the bogie ({:g} m) must lie on rail '{}', s = {:g} .. {:g} m", at_m,
          kBogieWheelbase_m, name, s.front(), s.back()));
  }
  if (at_m >= 0) s0 = at_m;
  std::vector<vti::fe::RailLoad> loads;
  for (double off : {0.0, -kBogieWheelbase_m})
    for (const int r : index) loads.push_back({r, s0 + off, 0.0, -54.5e3, 0.0});
  return loads;
}

// Fill of node blocks of K̃: nonzeros over the entries of the blocks that hold any. `group`
// maps a reduced dof to its block row (node, or node and translation/rotation).
nlohmann::json block_fill(const Eigen::SparseMatrix<double>& K, const std::vector<long>& group,
                          const std::map<long, int>& size, int b) {
  std::map<std::pair<long, long>, long> blocks;
  for (int c = 0; c < K.outerSize(); ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(K, c); it; ++it)
      ++blocks[{group[it.row()], group[it.col()]}];
  double entries = 0;
  for (const auto& [key, count] : blocks) entries += double(size.at(key.first)) * size.at(key.second);
  const double nnz = static_cast<double>(K.nonZeros());
  // Bytes of the matrix per step: compressed rows 8 + 4 per nonzero; blocks b²·8 + 4 per
  // block (dense b×b, one column index) — of stored blocks each holding b² values.
  const double csr = 12.0 * nnz, bsr = (8.0 * b * b + 4.0) * static_cast<double>(blocks.size());
  return {{"block", std::to_string(b) + "x" + std::to_string(b)},
          {"blocks", blocks.size()},
          {"fill", nnz / entries},
          {"matrix_bytes_csr", csr},
          {"matrix_bytes_blocked", bsr},
          {"blocked_over_csr_bytes", bsr / csr}};
}

nlohmann::json blocks_report(const vti::fe::TrackModel& model, const vti::fe::Condensation& cond) {
  const Eigen::VectorXi node = vti::fe::dof_nodes(model), kind = vti::fe::dof_kinds(model);
  const int n = static_cast<int>(cond.kept.size());
  std::vector<long> g6(n), g3(n);
  std::map<long, int> s6, s3;
  for (int a = 0; a < n; ++a) {
    const int d = cond.kept[a];
    const long nd = node[d] >= 0 ? node[d] : -1 - d;
    g6[a] = nd;
    g3[a] = 2 * nd + (kind[d] >= 0 && vti::fe::is_rotation(kind[d]) ? 1 : 0);
    ++s6[g6[a]];
    ++s3[g3[a]];
  }
  return nlohmann::json::array({block_fill(cond.K, g3, s3, 3), block_fill(cond.K, g6, s6, 6)});
}

struct CaseResult {
  nlohmann::json json;
  double per10us_wall = 0, per10us_cpu = 0;
};

CaseResult time_case(const vti::fe::TrackSystem& system, const vti::fe::TrackSolverSettings& ts,
                     const std::vector<vti::fe::RailLoad>& loads, double seconds) {
  const double dtc = 1e-5, speed = 100 / 3.6;
  auto t0 = Clock::now();
  const auto solver = vti::fe::make_track_solver(system, ts);
  const double setup_s = since(t0);
  solver->reset();
  vti::fe::apply_static_preload(*solver, loads);
  auto moved = loads;
  long k = 0;
  auto coupling_step = [&] {
    for (std::size_t i = 0; i < moved.size(); ++i) moved[i].s_m = loads[i].s_m + speed * k * dtc;
    solver->set_loads(moved);
    solver->advance((k + 1) * dtc);
    ++k;
  };
  for (int w = 0; w < 3; ++w) coupling_step();  // warm-up
  double best = 1e300;
  long n = 0;
  t0 = Clock::now();
  const double c0 = cpu_now();
  while (since(t0) < seconds || n < 3) {
    const auto tc = Clock::now();
    coupling_step();
    best = std::min(best, since(tc));
    ++n;
  }
  CaseResult r;
  r.per10us_wall = since(t0) / static_cast<double>(n);
  r.per10us_cpu = (cpu_now() - c0) / static_cast<double>(n);
  double peak = 0;
  for (const auto& l : moved) peak = std::max(peak, -solver->sample(l.rail, l.s_m).uz_m);
  nlohmann::json rep = solver->report();
  r.json = {{"setup_s", setup_s},         {"coupling_steps_timed", n},
            {"per_10us_wall_s", r.per10us_wall}, {"per_10us_cpu_s", r.per10us_cpu},
            {"per_10us_best_s", best},    {"rail_dz_under_leading_wheel_m", peak},
            {"solver", rep}};
  if (!std::isfinite(peak)) throw std::runtime_error("bench explicit: non-finite state");
  return r;
}

int run_bench(const ScenarioArgs& args, const BenchArgs& a) {
  if (!(a.seconds > 0)) throw std::invalid_argument("--seconds must be positive");
  const vti::scenario::Scenario sc = args.load();
  const vti::fe::TrackModel model = vti::scenario::load_track_model(sc);
  const vti::fe::TrackSystem system(model);
  if (a.rails.empty() || a.rails.size() > 2) throw std::invalid_argument("bench explicit: --rails takes one or two rail names");
  const auto loads = bogie_loads(model, a.rails, a.at_m);

  nlohmann::json out = {{"benchmark", "explicit"},
                        {"version", VTISIM_VERSION},
                        {"scenario", sc.display_name()},
                        {"dofs_model", model.dof_count},
                        {"seconds_per_case", a.seconds},
                        {"load_rails", a.rails},
                        {"leading_load_start_m", loads.front().s_m},
                        {"note", "cost per 10 us of simulated time: one coupling step of 10 us "
                                 "(set_loads + advance) with a bogie's loads moving at 100 km/h"}};
  std::printf("%s: %d dofs; cost per 10 us of simulated time\n", sc.display_name().c_str(),
              model.dof_count);
  std::printf("%-22s %8s %12s %12s %12s %10s\n", "case", "threads", "wall ms", "cpu ms", "best ms",
              "dt us");
  bool blocks_done = false;
  for (const std::string& c : a.cases) {
    for (int th : a.threads) {
      if (c == "newmark" && th != 1) continue;  // CHOLMOD's solve: not this kernel's threads
      vti::fe::TrackSolverSettings ts;
      if (c == "newmark") {
        ts.integrator = vti::fe::Integrator::newmark;
        ts.newmark.dt_s = 1e-5;
      } else {
        ts.integrator = vti::fe::Integrator::explicit_lumped;
        ts.explicit_lumped.threads = th;
        if (c == "scaled") ts.explicit_lumped.max_added_mass_kg = a.mass_cap_kg;
        else if (c == "subcycled") ts.explicit_lumped.subcycling = true;
        else if (c != "unscaled")
          throw std::invalid_argument("--cases: '" + c + "' is not newmark|unscaled|scaled|subcycled");
      }
      const CaseResult r = time_case(system, ts, loads, a.seconds);
      const std::string name = c + (c == "newmark" ? "" : "_threads" + std::to_string(th));
      out["cases"][name] = r.json;
      const double dt = r.json["solver"].value("dt_s", 1e-5);
      std::printf("%-22s %8d %12.3f %12.3f %12.3f %10.4f\n", c.c_str(), th, 1e3 * r.per10us_wall,
                  1e3 * r.per10us_cpu, 1e3 * r.json["per_10us_best_s"].get<double>(), 1e6 * dt);
      std::fflush(stdout);
      if (!blocks_done && c != "newmark") {
        const vti::fe::ExplicitTrackSolver probe(system, ts.explicit_lumped);
        out["node_blocks_of_reduced_K"] = blocks_report(model, probe.condensation());
        blocks_done = true;
      }
    }
  }
  if (out.contains("node_blocks_of_reduced_K"))
    for (const auto& b : out["node_blocks_of_reduced_K"])
      std::printf("node blocks %s of K~: fill %.2f, blocked storage would move %.2fx the bytes of "
                  "compressed rows\n", b["block"].get<std::string>().c_str(),
                  b["fill"].get<double>(), b["blocked_over_csr_bytes"].get<double>());
  if (!a.json_file.empty()) vti::runs::write_json_file(a.json_file, out);
  return 0;
}

const CommandRegistration reg{CommandSpec{
    "bench", "explicit",
    "Cost per 10 us of simulated time of Newmark and of the explicit track solver (unscaled, "
    "mass-scaled, sub-cycled; one and two threads) on a scenario's FE track, in one run",
    12, [](CLI::App& cmd) -> std::function<int()> {
      auto args = std::make_shared<ScenarioArgs>();
      auto a = std::make_shared<BenchArgs>();
      args->add_to(cmd, true);
      cmd.add_option("--json", a->json_file, "Also write the figures to this JSON file");
      cmd.add_option("--seconds", a->seconds, "Wall time timed per case")->capture_default_str();
      cmd.add_option("--mass-cap-kg", a->mass_cap_kg, "m_c of the mass-scaled case")
          ->capture_default_str();
      cmd.add_option("--cases", a->cases, "Cases: newmark unscaled scaled subcycled")
          ->capture_default_str();
      cmd.add_option("--threads", a->threads, "Thread counts of the explicit cases")
          ->capture_default_str();
      cmd.add_option("--rails", a->rails,
                     "The rails the bogie's wheel loads run on (names as `vtisim model` lists them; a turnout's "
                     "e.g. closure_left closure_right)")
          ->capture_default_str();
      cmd.add_option("--at-m", a->at_m, "Leading wheels' arc length on those rails at the start (default: the middle)");
      return [args, a] { return run_bench(*args, *a); };
    }}};

}  // namespace
}  // namespace vtisim
