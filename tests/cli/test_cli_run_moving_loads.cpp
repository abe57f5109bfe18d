// `vtisim run` of moving wheel loads on the FE track (coupling/moving_load_run.hpp), as a
// user meets it: scenarios/tangent_track.yaml, overrides, outputs and refusals.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/run_vtisim.hpp"

using vti::test::run_vtisim;
using vti::test::TempDir;

// The moving-load tangent track (no longer the embedded default, which is the turnout).
const std::string kRunTangent = "run " VTI_SOURCE_DIR "/scenarios/tangent_track.yaml";

namespace {
std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
bool has_non_finite(const std::string& text) {
  for (const char* bad : {"nan", "NaN", "inf", "Inf"})
    if (text.find(bad) != std::string::npos) return true;
  return false;
}
}  // namespace

TEST(CliRunMovingLoads, TangentScenarioWritesReportAndWheels) {
  TempDir dir("ml_default");
  const auto out = dir.path / "out";
  auto r = run_vtisim(kRunTangent + " --set end_time_s=0.002 --quiet --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto report = nlohmann::json::parse(slurp(out / "report.json"));
  for (const char* key : {"solver", "dofs_active", "dofs_eliminated", "dt_s", "dt_cfl_estimate_s",
                          "dt_power_iteration_s", "added_mass_kg", "scaled_nodes", "steps",
                          "wall_s", "cpu_s", "peak_rss_mb", "scenario", "scenario_hash", "version", "max_rail_dz_m"})
    EXPECT_TRUE(report.contains(key)) << key;
  EXPECT_EQ(report["solver"], "explicit");
  EXPECT_EQ(report["scenario"], "tangent_track");
  // The step used is the smaller of the two estimates, and the run took end_time/dt steps.
  const double dt = report["dt_s"], cfl = report["dt_cfl_estimate_s"], pi = report["dt_power_iteration_s"];
  EXPECT_DOUBLE_EQ(dt, std::min(cfl, pi));
  EXPECT_EQ(report["steps"].get<long>(), static_cast<long>(std::ceil(0.002 / dt - 1e-9)));
  // Reference: the infinite Euler–Bernoulli beam on a Winkler foundation (docs/PHYSICS.md 5), from
  // the scenario's published inputs: 60E1 EI = 210 GPa · 3038.3 cm⁴; per rail seat the pad
  // (120 MN/m) in series with the ballast (100 MN/m), 54.5 MN/m over the 0.6 m spacing;
  // w(x) = (Pβ/2k) e^(-β|x|)(cos βx + sin β|x|), β = (k/4EI)^¼, superposed for the two wheels
  // 2.56 m apart, 54.5 kN each: 0.412 mm under a wheel alone, 0.396 mm with the neighbour
  // (which lifts the rail: β·2.56 m = 3.5 lies past the first zero of w).
  const double EI = 210e9 * 3038.3e-8, k = 1 / (1 / 120e6 + 1 / 100e6) / 0.6, P = 54.5e3;
  const double beta = std::pow(k / (4 * EI), 0.25);
  auto w = [&](double x) {
    x = std::fabs(x);
    return P * beta / (2 * k) * std::exp(-beta * x) * (std::cos(beta * x) + std::sin(beta * x));
  };
  const double w_ref = w(0) + w(2.56);
  // The FE track is stiffer on a sleeper and softer mid-span than the smeared foundation, and
  // its sleepers bend: measured 4.4-5.1 % above Winkler under the wheels (max 0.416 mm);
  // bound 8 %, which a wrong pad/ballast combination (in parallel instead of in series:
  // -55 %) or EI (a factor 10: +78 %) would break.
  const double wmax = report["max_rail_dz_m"];
  EXPECT_NEAR(wmax / w_ref, 1, 0.08) << "max rail deflection " << wmax * 1e3 << " mm, Winkler " << w_ref * 1e3 << " mm";

  const std::string csv = slurp(out / "wheels.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "time_s,wheel,position_m,Q_N,Y_N,rail_dz_m,rail_dy_m");
  EXPECT_FALSE(has_non_finite(csv));
  // Rows: 4 wheels (2 loads × 2 rails), at t = 0 and every output step (1e-4 s) to 2e-3 s.
  std::istringstream rows(csv);
  std::string line;
  std::getline(rows, line);
  std::map<std::string, std::vector<std::array<double, 5>>> wheels;  // t, position, Q, Y, dz
  while (std::getline(rows, line)) {
    std::stringstream ss(line);
    std::string cell, id;
    std::array<double, 5> v{};
    std::getline(ss, cell, ',');
    v[0] = std::stod(cell);
    std::getline(ss, id, ',');
    for (int c = 1; c < 5; ++c) {
      std::getline(ss, cell, ',');
      v[c] = std::stod(cell);
    }
    wheels[id].push_back(v);
  }
  ASSERT_EQ(wheels.size(), 4u);
  for (const auto& [id, rows_of] : wheels) {
    EXPECT_EQ(rows_of.size(), static_cast<std::size_t>(std::lround(0.002 / 1e-4)) + 1) << id;
    // Constant loads as given; rail_dz_m positive downwards and near the Winkler deflection
    // under every wheel (same band as above) all along the 2 ms.
    for (const auto& v : rows_of) {
      EXPECT_EQ(v[2], 54.5e3) << id;
      EXPECT_NEAR(v[4] / w_ref, 1, 0.08) << id << " at t = " << v[0];
    }
  }
  // Left and right rails carry the same loads on a symmetric track: same deflection (1e-9 m).
  for (const char* ws : {"1", "2"})
    for (std::size_t i = 0; i < wheels[std::string(ws) + "L"].size(); ++i)
      EXPECT_NEAR(wheels[std::string(ws) + "L"][i][4], wheels[std::string(ws) + "R"][i][4], 1e-9) << ws;
}

TEST(CliRunMovingLoads, ImplicitAgreesWithExplicit) {
  // Same scenario with IDA: the largest rail deflection within 1 % (lumped against
  // consistent mass over 1 ms from the same static state).
  TempDir dir("ml_implicit");
  double wmax[2];
  int i = 0;
  for (const char* m : {"explicit", "implicit"}) {
    const auto out = dir.path / m;
    auto r = run_vtisim(std::string(kRunTangent + " --set end_time_s=0.001 --set solver.method=") + m +
                        (std::string(m) == "implicit" ? " --set solver.dt_s=1e-5" : "") +
                        " --quiet --out " + out.string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto report = nlohmann::json::parse(slurp(out / "report.json"));
    EXPECT_EQ(report["solver"], m);
    wmax[i++] = report["max_rail_dz_m"];
  }
  EXPECT_NEAR(wmax[0] / wmax[1], 1.0, 0.01);
}

TEST(CliRunMovingLoads, StepAboveTheStableLimitIsRefused) {
  TempDir dir("ml_unstable");
  const auto out = dir.path / "out";
  // The default track's stable step is 2.54e-6 s: ask for ten times it.
  auto r = run_vtisim(kRunTangent + " --set end_time_s=0.002 --set solver.dt_s=2.54e-5 --quiet --out " +
                      out.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("solver.dt_s"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("2.54e-05"), std::string::npos) << r.err;  // requested
  EXPECT_NE(r.err.find("2.539e-06"), std::string::npos) << r.err; // stable
  EXPECT_FALSE(std::filesystem::exists(out / "report.json"));
  if (std::filesystem::exists(out)) {
    for (const auto& f : std::filesystem::directory_iterator(out)) {
      EXPECT_FALSE(has_non_finite(slurp(f.path()))) << f.path();
    }
  }
}

TEST(CliRunMovingLoads, BadLoadInputIsAClearError) {
  TempDir dir("ml_bad");
  {
    // A scenario of its own (the track section left at its defaults).
    const auto file = dir.file("neg.yaml", "name: neg\nend_time_s: 0.001\nloads:\n  - {offset_m: 0, Q_N: -5}\n");
    auto r = run_vtisim("run " + file.string() + " --quiet --out " + (dir.path / "a").string());
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("neg.yaml:4"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("loads.0.Q_N"), std::string::npos) << r.err;
  }
  {
    auto r = run_vtisim(kRunTangent + " --set start_position_m=71.9 --quiet --out " + (dir.path / "b").string());
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("off rail"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir.path / "b" / "report.json"));
  }
  {
    auto r = run_vtisim(kRunTangent + " --set solver.methd=implicit --quiet --out " + (dir.path / "c").string());
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("solver.methd"), std::string::npos) << r.err;
  }
}

// solver.implicit.mass (fe_track/newmark_track_solver.hpp): Newmark integrates the lumped mass
// on request and says so in report.json; IDA has the consistent mass only, and a lumped request
// for it is refused naming the key, before anything is written.
TEST(CliRunMovingLoads, ImplicitMassChoice) {
  TempDir dir("ml_mass");
  {
    const auto out = dir.path / "newmark";
    auto r = run_vtisim(kRunTangent + " --set end_time_s=0.0002 --set solver.method=newmark" +
                        " --set solver.dt_s=1e-5 --set solver.implicit.mass=lumped --quiet --out " +
                        out.string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto report = nlohmann::json::parse(slurp(out / "report.json"));
    EXPECT_EQ(report.value("mass", ""), "lumped") << report.dump(1);
  }
  {
    const auto out = dir.path / "ida";
    auto r = run_vtisim(kRunTangent + " --set end_time_s=0.0002 --set solver.method=implicit" +
                        " --set solver.dt_s=1e-5 --set solver.implicit.mass=lumped --quiet --out " +
                        out.string());
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("solver.implicit.mass"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("newmark"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out / "report.json"));
  }
}

// Issue 12, item 7: --mode and --transport choose how a vehicle and the FE track are coupled;
// a moving-load or rigid-track scenario ignored them silently and ran. Now refused, naming the
// kind of scenario, before anything is written.
TEST(CliRunMovingLoads, ModeOptionIsRefusedWithoutAVehicleOnTheFeTrack) {
  TempDir dir("ml_mode");
  const std::string rigid = "run " VTI_SOURCE_DIR "/scenarios/vehicle_rigid_tangent.yaml";
  const std::pair<std::string, std::string> cases[] = {
      {kRunTangent + " --mode standard", "this scenario has no vehicle (moving loads)"},
      {kRunTangent + " --transport inprocess", "this scenario has no vehicle (moving loads)"},
      {rigid + " --mode new", "this scenario has a vehicle on rigid track"}};
  int k = 0;
  for (const auto& [args, kind] : cases) {
    const auto out = dir.path / std::to_string(k++);
    auto r = run_vtisim(args + " --set end_time_s=0.0001 --quiet --out " + out.string());
    EXPECT_EQ(r.exit_code, 1) << args;
    EXPECT_NE(r.err.find("--mode and --transport choose how a vehicle and the FE track are "
                         "coupled; " + kind + ": remove the option"),
              std::string::npos)
        << args << "\n" << r.err;
    EXPECT_FALSE(std::filesystem::exists(out / "report.json")) << args;
  }
}
