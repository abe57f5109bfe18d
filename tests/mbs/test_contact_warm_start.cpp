// The warm start of the standard contact search (contact_region_search.hpp, SearchWindow;
// docs/PHYSICS.md §4, "Warm start") against the full scan: a wheelset moved as in a time loop,
// a few µm per call, from the tread onto the flange (a second patch comes up on the left wheel)
// and back, the right wheel on a stock rail and a switch rail beside it (two rails), then jumps
// (across the track, onto the flange, up off the rails and down again). Two models that differ
// only in setup.warm_start must give the same forces, moments and contact positions, bit for
// bit: the window is used only where the bound proves the rest of the wheel clear, and then the
// regions are the full scan's sample for sample (so any difference is a bug, not rounding).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "mbs/contact/contact_geometry.hpp"
#include "mbs/contact/contact_region_search.hpp"
#include "mbs/contact/wheelset_contact.hpp"
#include "mbs/profiles/rail_60e1.hpp"
#include "mbs/profiles/s1002_wheel.hpp"

using namespace vti::mbs;

namespace {

WheelsetContactModel model(bool warm_start) {
  WheelsetContactSetup s;
  s.wheel_profile = s1002_wheel_profile();
  const Profile rail = rail_60e1_profile();
  const double cant = std::atan(1.0 / 40.0);
  s.rails[0].push_back(RailPlacement::at_gauge(rail, cant, 1.435));
  s.rails[1].push_back(RailPlacement::at_gauge(rail, cant, 1.435));
  // A switch rail 2.5 mm inboard of the right stock rail, 0.2 mm lower (a blade rising against
  // it, as in `vtisim bench contact`).
  RailPlacement blade = s.rails[1].back();
  blade.y_origin_m -= 2.5e-3;
  blade.z_origin_m -= 0.2e-3;
  s.rails[1].push_back(blade);
  s.warm_start = warm_start;
  return WheelsetContactModel(std::move(s));
}

struct Step {
  WheelsetKinematics k;
  RailMotion left_rail;
};

// The path: 1800 steps of 5 µm across (0 → 9 mm, the left flange closes from about 6 mm), with
// the wheelset bouncing 20 µm and yawing, and the left rail displaced by the track; then back
// to -4 mm in 4 µm steps (the right wheel onto its switch rail and off it); then jumps.
std::vector<Step> path() {
  std::vector<Step> steps;
  auto add = [&](double y, double z, double yaw, double t) {
    Step s;
    s.k.y_m = y;
    s.k.z_m = z;
    s.k.yaw_rad = yaw;
    s.k.roll_rad = 2e-4 * std::sin(0.7 * t);
    s.k.speed_mps = 30;
    s.k.spin_rad_s = 30 / 0.46;
    s.k.vy_mps = 0.05;
    s.left_rail.uy_m = 3e-5 * std::sin(0.3 * t);
    s.left_rail.uz_m = -5e-4 + 2e-5 * std::cos(0.3 * t);
    steps.push_back(s);
  };
  for (int i = 0; i < 1800; ++i) add(5e-6 * i, -1e-4 + 2e-5 * std::sin(0.05 * i), 1e-3 * std::cos(0.01 * i), i);
  for (int i = 0; i < 3250; ++i) add(9e-3 - 4e-6 * i, -1e-4, 1e-3, i);
  for (const double y : {0.0, 7.5e-3, -4e-3, 8.5e-3, 0.0, 0.0, 2e-3})
    for (int i = 0; i < 20; ++i) add(y + 1e-6 * i, i < 10 ? -1e-4 : 5e-3 /* lifted off */, 1e-3, i);
  return steps;
}

void expect_same(const WheelsetContactForces& a, const WheelsetContactForces& b, std::size_t step) {
  ASSERT_EQ(a.force_on_wheelset_N, b.force_on_wheelset_N) << "step " << step;
  ASSERT_EQ(a.moment_on_wheelset_Nm, b.moment_on_wheelset_Nm) << "step " << step;
  for (int s = 0; s < 2; ++s) {
    ASSERT_EQ(a.wheel[s].patches.size(), b.wheel[s].patches.size()) << "step " << step << " side " << s;
    for (std::size_t p = 0; p < a.wheel[s].patches.size(); ++p) {
      const auto &x = a.wheel[s].patches[p], &y = b.wheel[s].patches[p];
      ASSERT_EQ(x.rail, y.rail);
      ASSERT_EQ(x.Fn_N, y.Fn_N) << "step " << step;
      ASSERT_EQ(x.force_on_rail_N, y.force_on_rail_N) << "step " << step;
      ASSERT_EQ(x.y_track_m, y.y_track_m) << "step " << step;
      ASSERT_EQ(x.z_track_m, y.z_track_m) << "step " << step;
      ASSERT_EQ(x.point_m, y.point_m) << "step " << step;
    }
    ASSERT_EQ(a.wheel[s].y_on_each_rail_m, b.wheel[s].y_on_each_rail_m) << "step " << step;
  }
}

}  // namespace

TEST(ContactWarmStart, SameForcesAsTheFullScanAlongAMovingWheelset) {
  const auto warm = model(true), cold = model(false);
  const auto steps = path();
  std::size_t flange_steps = 0, two_rail_steps = 0;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const std::array<std::span<const RailMotion>, 2> motion{std::span(&steps[i].left_rail, 1), {}};
    const auto a = warm.evaluate(steps[i].k, motion), b = cold.evaluate(steps[i].k, motion);
    expect_same(a, b, i);
    for (const auto& p : a.wheel[0].patches) flange_steps += p.contact_angle_rad > 0.5;
    for (const auto& p : a.wheel[1].patches) two_rail_steps += p.rail == 1;
  }
  // The path must reach what it is meant to cover: the left wheel on its flange (contact angle
  // above 0.5 rad), and the right wheel on the switch rail.
  std::printf("flange patches %zu, switch-rail patches %zu of %zu steps\n", flange_steps, two_rail_steps, steps.size());
  EXPECT_GT(flange_steps, 800u);
  EXPECT_GT(two_rail_steps, 1300u);
  // Measured: 1102 flange patches and 1797 on the switch rail over the 5190 steps; the bounds
  // (800, 1300) catch a path that no longer reaches either.
  // And the window must have been used on most calls (three rails per call): else the equality
  // above would hold trivially. Measured 15408 of 15570 searches (99.0 %; the full scans: the
  // first call, the jumps, a patch coming up); 0.95 catches a window that stops being kept.
  // (Without the proof, the window kept unchanged, the patches differ from step 863 on.)
  const double total = double(warm.windowed_searches() + warm.full_searches());
  std::printf("windowed %llu, full %llu of %.0f searches\n", (unsigned long long)warm.windowed_searches(),
              (unsigned long long)warm.full_searches(), total);
  EXPECT_EQ(cold.windowed_searches(), 0u);
  EXPECT_GT(double(warm.windowed_searches()), 0.95 * total);
}

// The search alone: after a jump of the wheel the last window cannot be proven and the full
// scan runs (and finds the patch where it now is); a window handed to a different rail is
// proven or refused on that rail's own bound.
TEST(ContactWarmStart, AJumpFallsBackToTheFullScan) {
  WheelsetContactSetup s;
  s.wheel_profile = s1002_wheel_profile();
  const auto wheel = sample_wheel(s);
  const auto shape = sample_rail_shape(rail_60e1_profile(), std::atan(1.0 / 40.0), s.grid_step_m);
  const auto placed = RailPlacement::at_gauge(rail_60e1_profile(), std::atan(1.0 / 40.0), 1.435);
  const auto grid = place_rail(shape, placed.y_origin_m, placed.z_origin_m);
  SidePose pose;
  pose.yaw_rad = 1e-3;
  // Pressed 0.05 mm below first touch.
  auto press = [&](double eta) {
    pose.eta_m = eta;
    std::vector<GapSample> gap;
    pose.z_axle_m = 0;
    interpenetration(wheel, grid, pose, gap);
    double top = -1;
    for (const auto& q : gap) top = std::max(top, q.d_m);
    pose.z_axle_m = top - 5e-5;
  };
  ContactRegions warm_out, cold_out;
  SearchWindow window, next;
  WarmStartUse use;
  press(0);
  find_contact_regions_resampled(wheel, grid, pose, s.patch_merge_gap_m, 32, warm_out, nullptr, &window, &use);
  ASSERT_TRUE(window.valid);
  EXPECT_FALSE(use.windowed);
  // A few µm on: the window is proven and kept.
  pose.eta_m += 4e-6;
  find_contact_regions_resampled(wheel, grid, pose, s.patch_merge_gap_m, 32, warm_out, &window, &next, &use);
  EXPECT_TRUE(use.windowed);
  EXPECT_EQ(next.block_lo, window.block_lo);
  EXPECT_EQ(next.block_hi, window.block_hi);
  // 6 mm across: the patch moves onto blocks outside the window; refused, the full scan's regions.
  press(6e-3);
  find_contact_regions_resampled(wheel, grid, pose, s.patch_merge_gap_m, 32, warm_out, &window, &next, &use);
  EXPECT_FALSE(use.windowed);
  find_contact_regions_resampled(wheel, grid, pose, s.patch_merge_gap_m, 32, cold_out);
  ASSERT_EQ(warm_out.regions.size(), cold_out.regions.size());
  ASSERT_EQ(warm_out.samples.size(), cold_out.samples.size());
  for (std::size_t i = 0; i < cold_out.samples.size(); ++i) {
    EXPECT_EQ(warm_out.samples[i].wheel_index, cold_out.samples[i].wheel_index);
    EXPECT_EQ(warm_out.samples[i].d_m, cold_out.samples[i].d_m);
  }
  EXPECT_TRUE(next.valid);
  EXPECT_TRUE(next.block_lo != window.block_lo || next.block_hi != window.block_hi);
}
