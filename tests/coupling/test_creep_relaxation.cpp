// Creep relaxation (docs/PHYSICS.md 4, "Creep relaxation"): without it the lateral creep force,
// a damper f/V between the wheelset and the rail's light head fed the rail's velocity one
// coupling step late, chatters between ±μQ once (f/V)·Δt is large against the head's mass; at
// 5 km/h that is the case at the paper's 10 µs. Reference: the same run without relaxation at a
// step five times smaller, where the loop is stable. Run: the coarse turnout of test_turnout_runs
// (0.12 m rail elements, m_c 200 kg), leading wheelset from x = 11.395 m (the stock rail bent by
// the entry angle pushes the wheelsets sideways), 20 ms, new approach.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <map>
#include <vector>

#include "coupling/coupled_run_files.hpp"
#include "support/run_vtisim.hpp"

namespace {

using vti::test::read_lines;
using vti::test::run_vtisim;
using vti::test::split_csv;
using vti::test::TempDir;

struct WheelSeries {
  std::vector<double> Q_N, Y_N;
  double mean(const std::vector<double>& v) const {
    double s = 0;
    for (double x : v) s += x;
    return s / static_cast<double>(v.size());
  }
  // Standard deviation of Y's change from one output row to the next: a chattering force
  // changes by kN from row to row, a smooth one by a few N.
  double y_step_std_N() const {
    std::vector<double> d;
    for (std::size_t i = 1; i < Y_N.size(); ++i) d.push_back(Y_N[i] - Y_N[i - 1]);
    const double m = mean(d);
    double s = 0;
    for (double x : d) s += (x - m) * (x - m);
    return std::sqrt(s / static_cast<double>(d.size()));
  }
};

std::map<std::string, WheelSeries> run(const TempDir& dir, const std::string& tag, double dt_s,
                                       double relaxation_m) {
  const auto out = dir.path / tag;
  const auto r = run_vtisim(
      "run " VTI_SOURCE_DIR "/scenarios/turnout_through.yaml --quiet --mode new --set speed_kmh=5"
      " --set track.mesh.element_length_m=0.12 --set track.mesh.fine_element_length_m=0.12"
      " --set track.mesh.seat_halfwidth_m=0 --set track.mesh.tip_length_m=0"
      " --set solver.mass_scaling.max_added_mass_kg=200 --set vehicle.start_position_m=11.395"
      " --set end_time_s=0.02 --set output.wheels_interval_s=2e-4 --set coupling.dt_s=" +
      std::to_string(dt_s) + " --set contact.creep_relaxation_length_m=" +
      std::to_string(relaxation_m) + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::map<std::string, WheelSeries> by_wheel;
  const auto rows = read_lines(out / "wheels.csv");
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const auto f = split_csv(rows[i]);
    by_wheel[f[1]].Q_N.push_back(std::stod(f[3]));
    by_wheel[f[1]].Y_N.push_back(std::stod(f[4]));
  }
  return by_wheel;
}

TEST(CreepRelaxation, RemovesTheLateralChatterOfTheStaggeredCouplingAtLowSpeed) {
  TempDir dir("creep_relaxation");
  const auto chatter = run(dir, "none_10us", 1e-5, 0);
  const auto reference = run(dir, "none_2us", 2e-6, 0);
  const auto relaxed = run(dir, "relaxed_10us", 1e-5, 0.005);
  for (const char* w : {"1L", "1R", "2L", "2R"}) {
    ASSERT_EQ(relaxed.at(w).Y_N.size(), reference.at(w).Y_N.size()) << w;
    std::printf("%s: Y step std %.0f N (10 us, none), %.0f N (2 us, none), %.0f N (10 us, "
                "relaxed); mean Q %.1f / %.1f N, mean Y %.1f / %.1f N (2 us / relaxed)\n",
                w, chatter.at(w).y_step_std_N(), reference.at(w).y_step_std_N(),
                relaxed.at(w).y_step_std_N(), reference.at(w).mean(reference.at(w).Q_N),
                relaxed.at(w).mean(relaxed.at(w).Q_N), reference.at(w).mean(reference.at(w).Y_N),
                relaxed.at(w).mean(relaxed.at(w).Y_N));
  }
  // The chatter, on every wheel but 1R (measured over the 20 ms: 20.3 kN row to row on 1L,
  // 21.9 on 2L, 22.0 on 2R, 2.1 on 1R; the small-step run 8 … 24 N). 5 kN: a quarter of it.
  EXPECT_GT(chatter.at("1L").y_step_std_N(), 5e3);
  EXPECT_GT(chatter.at("2L").y_step_std_N(), 5e3);
  EXPECT_GT(chatter.at("2R").y_step_std_N(), 5e3);
  for (const char* w : {"1L", "1R", "2L", "2R"}) {
    // Relaxed at 10 µs: smooth (measured 50 … 192 N row to row; bound 0.3 kN, a seventieth of
    // the chatter) and the small-step run's forces: mean Q within 27 N = 0.05 % of W (measured
    // 6 … 20 N), mean Y within 60 N (measured 10 … 35 N).
    EXPECT_LT(relaxed.at(w).y_step_std_N(), 300.0) << w;
    EXPECT_NEAR(relaxed.at(w).mean(relaxed.at(w).Q_N), reference.at(w).mean(reference.at(w).Q_N),
                0.0005 * 54.5e3)
        << w;
    EXPECT_NEAR(relaxed.at(w).mean(relaxed.at(w).Y_N), reference.at(w).mean(reference.at(w).Y_N),
                60.0)
        << w;
  }
}

// A relaxation length beyond 0.1 m (a patch is millimetres long; 0.1 m would delay the creep
// forces by a tenth of a wheel turn) or below 0 is refused, naming the key, the value and the
// range, before anything is written.
TEST(CreepRelaxation, ALengthOutOfRangeIsAClearError) {
  TempDir dir("creep_relax_bad");
  for (const char* value : {"0.5", "-0.001"}) {
    const auto out = dir.path / (std::string("v") + value);
    const auto r = run_vtisim("run " VTI_SOURCE_DIR "/scenarios/vehicle_tangent_fe.yaml --quiet"
                              " --set end_time_s=0.0001 --set contact.creep_relaxation_length_m=" +
                              std::string(value) + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 1) << value;
    EXPECT_NE(r.err.find("contact.creep_relaxation_length_m"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(value), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out / "report.json")) << value;
  }
}

}  // namespace
