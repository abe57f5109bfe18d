// Contact search of the whole model: rest position, several patches per wheel/rail pair,
// rail motion as relative motion, the shift of the patch by yaw and the yawed wheel's silhouette.
#include <gtest/gtest.h>

#include <cmath>

#include "mbs/contact/hertz.hpp"
#include "mbs/contact/wheelset_contact.hpp"
#include "mbs/profiles/rail_60e1.hpp"
#include "mbs/profiles/s1002_wheel.hpp"
#include "support/first_contact.hpp"

using namespace vti::mbs;

namespace {
const WheelRailMaterial kSteel{82e9, 0.28, 0.3};

WheelsetContactSetup s1002_on_60e1() {
  WheelsetContactSetup s;
  s.wheel_profile = s1002_wheel_profile();
  for (auto& side : s.rails) side.push_back(RailPlacement::at_gauge(rail_60e1_profile(), std::atan(1.0 / 40), 1.435));
  return s;
}

WheelsetKinematics rolling(double z) {
  WheelsetKinematics k;
  k.z_m = z;
  k.speed_mps = 20;
  k.spin_rad_s = 20 / 0.46;
  return k;
}
}  // namespace

TEST(ContactSearch, RestPositionJustTouches) {
  const WheelsetContactModel m(s1002_on_60e1());
  // z = 0 is "wheels just touching": no force; 1 µm lower the wheels are loaded, 1 µm higher not.
  EXPECT_EQ(m.evaluate(rolling(1e-6), {}).wheel[0].patches.size(), 0u);
  const auto f = m.evaluate(rolling(-1e-5), {});
  ASSERT_EQ(f.wheel[0].patches.size(), 1u);
  ASSERT_EQ(f.wheel[1].patches.size(), 1u);
  EXPECT_GT(-f.wheel[0].force_on_rail_N.z(), 0);
  // Nominal rolling radius 0.46 m at the taping line, which sits 0.46 m below the axle:
  // the rest axle height is 0.46 m above the rail top up to S1002's depth at the contact.
  EXPECT_NEAR(m.rest_axle_height_m(), 0.46, 2e-4);
}

TEST(ContactSearch, TwoSeparateRegionsGiveTwoPatches) {
  // A flat wheel on a rail whose head has two R300 crowns 30 mm apart: two patches, each
  // Hertzian and carrying half the load (symmetry), each like Hertz at half the load.
  std::vector<ProfilePoint> w, r;
  for (int i = 0; i <= 1300; ++i) w.push_back({-0.070 + i * 1e-4, 0.0});
  for (int i = 0; i <= 700; ++i) {
    const double y = -0.035 + i * 1e-4, c = y < 0 ? -0.015 : 0.015;
    r.push_back({y, std::sqrt(0.09 - (y - c) * (y - c)) - 0.3});
  }
  for (auto normal : {NormalMethod::semi_hertz, NormalMethod::hertz}) {
    WheelsetContactSetup s;
    s.wheel_profile = Profile(w, "flat wheel");
    for (auto& side : s.rails) side.push_back(RailPlacement{Profile(r, "twin crown"), 0.0, 0.75, 0.0});
    s.normal = normal;
    s.material = kSteel;
    const WheelsetContactModel m(std::move(s));
    const double N = 40e3;
    const auto f = m.evaluate_for_load(rolling(0), N);
    ASSERT_EQ(f.wheel[0].patches.size(), 2u);
    const auto& p = f.wheel[0].patches;
    // Symmetric halves: 1e-3 (the 0.1 mm grid is not symmetric about the crowns to the last sample).
    EXPECT_NEAR(p[0].Fn_N / (N / 2), 1, 1e-3);
    EXPECT_NEAR(p[1].Fn_N / (N / 2), 1, 1e-3);
    EXPECT_NEAR(p[1].y_rail_m - p[0].y_rail_m, 0.030, 2e-4);
    const auto h = hertz_from_load(1 / (2 * 0.46), 1 / (2 * 0.3), N / 2, 82e9 / 0.72);
    EXPECT_NEAR(p[0].semi_axis_a_m / h.a_m, 1, 3e-2);  // as in the toroidal test
    EXPECT_NEAR(p[0].p_max_Pa / h.p_max_Pa, 1, 3e-2);
  }
}

TEST(ContactSearch, RailMotionIsRelativeMotion) {
  const WheelsetContactModel m(s1002_on_60e1());
  // Rails 0.1 mm lower and 2 mm to the left = wheelset 0.1 mm higher and 2 mm to the right.
  RailMotion down_left;
  down_left.uz_m = -1e-4;
  down_left.uy_m = 2e-3;
  const std::array<RailMotion, 1> motion{down_left};
  auto k = rolling(-2e-4);
  const auto moved = m.evaluate(k, {std::span<const RailMotion>(motion), std::span<const RailMotion>(motion)});
  k.z_m += 1e-4;
  k.y_m -= 2e-3;
  const auto same = m.evaluate(k, {});
  for (int w = 0; w < 2; ++w) {
    // 1e-9 of the load: identical geometry up to rounding of the sample positions.
    EXPECT_NEAR(moved.wheel[w].force_on_rail_N.z(), same.wheel[w].force_on_rail_N.z(),
                1e-6 * std::abs(same.wheel[w].force_on_rail_N.z()));
    ASSERT_EQ(moved.wheel[w].patches.size(), same.wheel[w].patches.size());
    EXPECT_NEAR(moved.wheel[w].patches[0].y_rail_m, same.wheel[w].patches[0].y_rail_m, 1e-9);
  }
}

TEST(ContactSearch, YawedFlangeTouchesAtTheWheelsSilhouette) {
  // The benchmark's flange case (7 mm, 16.8 mrad): the rail, a prism along x, meets the yawed
  // wheel's silhouette seen along x, which on the 70° flank lies ρ tan²γ ψ²/2 ≈ 0.47 mm below the
  // lowest points of the profile circles (contact_geometry.hpp). Reference: the 3-D brute-force
  // first contact (tests/support/first_contact.hpp), its axle height when the wheel first touches.
  const WheelsetContactModel m(s1002_on_60e1());
  auto k = rolling(0);
  k.y_m = 0.007;
  k.yaw_rad = 0.0168;
  const vti::test::PlacedRail60E1 rail;
  const auto ref = vti::test::s1002_on_60e1_first_contact_yawed(k.y_m, k.yaw_rad, rail);
  // First touch of the left wheel: bisection on the height of the wheelset.
  double lo = -0.01, hi = 0.01;
  for (int i = 0; i < 60; ++i) {
    k.z_m = 0.5 * (lo + hi);
    (m.evaluate(k, {}).wheel[0].patches.empty() ? hi : lo) = k.z_m;
  }
  const double touch = m.rest_axle_height_m() + k.z_m;
  // Measured: the model's touch 0.3 µm from the reference (the lowest-point curve: 0.45 mm
  // below it). Bound 5 µm: the 0.1 mm sampling of the profiles on a flank of slope 2.7.
  EXPECT_NEAR(touch, ref.axle_height_m, 5e-6);
  // At 1 kN the patch sits at the first contact: its lead (x_m, the exact one of the material
  // point) and profile coordinate. Measured: x 22.13 vs 21.89 mm (+1.1 %), y_wheel -39.10 vs
  // -39.08 mm. The lead follows the patch's normal, the rail's normal on its R13 corner, where the
  // patch centre 0.02 mm from the first contact (0.1 mm sampling) turns it by 0.004 rad, tan γ by
  // 1.1 %. Bounds: 2 % and 0.1 mm (no lead or the wrong sign: 100 %).
  k.z_m = 0;
  const auto f = m.evaluate_for_load(k, 1e3);
  ASSERT_EQ(f.wheel[0].patches.size(), 1u);
  const auto& p = f.wheel[0].patches[0];
  EXPECT_NEAR(p.x_m / ref.x_m, 1, 2e-2) << "x = " << p.x_m * 1e3 << " mm, reference " << ref.x_m * 1e3;
  EXPECT_NEAR(p.y_wheel_m, ref.y_wheel_m, 0.1e-3);
}

TEST(ContactSearch, YawShiftsThePatchAlongTheRail) {
  const WheelsetContactModel m(s1002_on_60e1());
  auto k = rolling(0);
  k.y_m = 0.007;  // flange contact on the left: large contact angle, so a visible shift
  k.yaw_rad = 0.005;
  // Reference: the first contact of the yawed wheel found by brute force in 3-D (the wheel a
  // surface of revolution about the yawed axle, the rail a prism; tests/support/first_contact.hpp):
  // left 6.500 mm ahead of its wheel circle's centre, on S1002's straight flange segment
  // (section E, slope 2.747, 70°) at y_wheel = -38.84 mm; right (tread, slope 0.009)
  // 0.018 mm behind. The first-order r·tan(γ)·ψ gives 6.497 mm: what the model must meet.
  const vti::test::PlacedRail60E1 rail;
  const auto ref_l = vti::test::s1002_on_60e1_first_contact_yawed(k.y_m, k.yaw_rad, rail);
  const auto ref_r = vti::test::s1002_on_60e1_first_contact_yawed(-k.y_m, -k.yaw_rad, rail);  // mirrored
  EXPECT_NEAR(ref_l.x_m, 6.50e-3, 0.01e-3);
  // Light load (1 kN): the patch is small and sits at the first contact. Measured: left x
  // 6.430 mm (-1.1 %: the patch centre 0.036 mm from the first contact on the rail's R13 corner,
  // its normal 0.003 rad flatter; yawed_flange test above), y_wheel -38.80 mm (0.04 mm); right x
  // -0.020 mm (0.002 mm). Bounds: 2 %, 0.1 mm, 0.01 mm (a shift taken from the loaded patch's
  // 68.8°, or the cant's angle, is 6 % or more off; the wrong sign or no shift is 100 %).
  {
    const auto f = m.evaluate_for_load(k, 1e3);
    ASSERT_EQ(f.wheel[0].patches.size(), 1u);
    const auto& p = f.wheel[0].patches[0];
    EXPECT_NEAR(p.x_m / ref_l.x_m, 1, 2e-2) << "x = " << p.x_m * 1e3 << " mm";
    EXPECT_NEAR(p.y_wheel_m, ref_l.y_wheel_m, 0.1e-3);
    const auto& q = f.wheel[1].patches[0];
    EXPECT_NEAR(q.x_m, ref_r.x_m, 0.01e-3) << "x = " << q.x_m * 1e3 << " mm";
  }
  // 50 kN: the patch spreads over the flange root where the angle falls, so its centre
  // carries less shift. Measured: 6.10 mm (-6.2 %) at 1.2009 rad (68.8°); bound: within 10 %
  // of the first contact's shift, and ahead of the axle (> 3 mm).
  const auto f = m.evaluate_for_load(k, 50e3);
  const auto& p = f.wheel[0].patches[0];
  EXPECT_NEAR(p.x_m / ref_l.x_m, 1, 0.10) << "x = " << p.x_m * 1e3 << " mm";
  EXPECT_GT(p.x_m, 3e-3);
  // The patch sits on the flange (S1002: flange flank between y = -45 and -30 mm), and the
  // rolling radius there is the nominal one plus the standard's depth F(y) (docs/PHYSICS.md §4).
  EXPECT_GT(p.y_wheel_m, -0.045);
  EXPECT_LT(p.y_wheel_m, -0.030);
  EXPECT_NEAR(p.rolling_radius_m, 0.46 + 1e-3 * s1002_depth_mm(p.y_wheel_m * 1e3), 1e-9);
  const auto& q = f.wheel[1].patches[0];
  EXPECT_LT(q.x_m, 0);
  EXPECT_NEAR(q.rolling_radius_m, 0.46 + 1e-3 * s1002_depth_mm(q.y_wheel_m * 1e3), 1e-9);
  // Yaw with forward speed is a lateral creepage of -ψ on both wheels (Kalker's sign: the
  // wheel slides sideways relative to the rail as it rolls at an angle).
  EXPECT_NEAR(q.creep_y, -0.005 * std::cos(q.contact_angle_rad), 2e-4);
}
