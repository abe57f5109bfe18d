// Routes over the generated 60E1-R760-1:15 turnout (coupling/turnout_route.hpp): which rails lie
// under each wheel, at which arc length and where across the route, and the load passing
// from rail to rail through the cross-sections' geometry alone (a centred wheelset on rigid
// rails carrying its static load).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "coupling/turnout_route.hpp"
#include "fe_track/turnout_builder.hpp"
#include "fe_track/turnout_layout.hpp"
#include "mbs/contact/wheelset_contact.hpp"
#include "mbs/profiles/rail_60e1.hpp"
#include "mbs/profiles/rail_inclination.hpp"
#include "mbs/profiles/s1002_wheel.hpp"

namespace {

using namespace vti;
using coupling::RailsNearWheel;
using coupling::TurnoutRoute;
using coupling::TurnoutRouteName;

struct Fixture {
  fe::TurnoutParams params;
  fe::TurnoutLayout layout;
  explicit Fixture(bool diverging = false) {
    params.geometry.set_for_diverging = diverging;
    layout = fe::make_turnout_layout(params);
  }
};

const coupling::RailNearWheel* find(const RailsNearWheel& near, const TurnoutRoute& route,
                                    int side, const std::string& name) {
  for (std::size_t i = 0; i < near.rails.size(); ++i)
    if (near.rails[i].rail >= 0 && route.rail_names(side)[near.rails[i].rail] == name)
      return &near.rails[i];
  return nullptr;
}

// The rails each wheel can touch, as WheelsetContactModel::evaluate takes them.
std::array<std::span<const mbs::RailPlacement>, 2> touching_rails(const RailsNearWheel (&near)[2]) {
  return {std::span<const mbs::RailPlacement>(near[0].placements.data(), near[0].touching),
          std::span<const mbs::RailPlacement>(near[1].placements.data(), near[1].touching)};
}

// A wheelset rolling at 1 m/s (r0 = 0.46 m), lowered by `z_m`.
mbs::WheelsetKinematics rolling_at_1mps(double z_m) {
  mbs::WheelsetKinematics kin;
  kin.speed_mps = 1.0;
  kin.spin_rad_s = 1.0 / 0.46;
  kin.z_m = z_m;
  return kin;
}

TEST(TurnoutRoute, ThroughRouteRailsArcLengthsAndBladeWidth) {
  Fixture f;
  const TurnoutRoute route(f.layout, f.params.geometry, TurnoutRouteName::through);
  const auto& F = f.layout.figures;
  RailsNearWheel near;
  // Run-in: one rail a side, at its plain-track place (0.75 m: docs/PHYSICS.md 2), s = x.
  route.rails_near(1, 5.0, near);
  ASSERT_EQ(near.touching, 1u);
  EXPECT_EQ(route.rail_names(1)[near.rails[0].rail], "plain_right");
  EXPECT_NEAR(near.rails[0].s_rail_m, 5.0, 1e-9);
  EXPECT_NEAR(near.rails[0].axis_eta_m, 0.75, 1e-9);
  // Behind the model: a rigid rail, nothing for the track.
  route.rails_near(0, -3.0, near);
  ASSERT_EQ(near.rails.size(), 1u);
  EXPECT_EQ(near.rails[0].rail, -1);
  // Switch panel: stock and straight blade under the right wheel. The blade is as wide as the
  // gap to its stock rail: 5 mm at its tip (docs/PHYSICS.md 2), 72 mm (a 60E1 head) where the
  // gap first reaches it (TURNOUT.md 3: x = 12.649 m). Tolerance 0.1 mm: the 2 cm sampling of
  // the rails' lines (the gap is quadratic in x, its error below 1e-6 m).
  route.rails_near(1, F.x_blade_tip_right_m + 1e-6, near);
  const auto* blade = find(near, route, 1, "switch_right");
  ASSERT_NE(blade, nullptr);
  ASSERT_NE(find(near, route, 1, "stock_right"), nullptr);
  EXPECT_NEAR(blade->head_width_m, 0.005, 1e-4);
  EXPECT_NEAR(blade->lowering_m, 0.0045, 1e-4);
  route.rails_near(1, 12.7, near);
  blade = find(near, route, 1, "switch_right");
  ASSERT_NE(blade, nullptr);
  EXPECT_NEAR(blade->head_width_m, 0.072, 1e-9);
  EXPECT_EQ(blade->lowering_m, 0.0);
  // Crossing: the wing rail leaves the through line at the crossing angle from the knuckle,
  // so its own arc length is (x − x_knuckle)/cos α and it lies (x − x_knuckle)·tan α further
  // out; the nose (its V 10 mm wide at its tip) is (x − x_tip)/cos(α/2) along its bisector.
  const double x = F.x_nose_tip_m + 0.5, a = F.alpha_rad;
  route.rails_near(1, x, near);
  const auto* wing = find(near, route, 1, "wing_right");
  const auto* nose = find(near, route, 1, "nose");
  ASSERT_NE(wing, nullptr);
  ASSERT_NE(nose, nullptr);
  const double dx = x - F.x_knuckle_right_m;
  EXPECT_NEAR(wing->s_rail_m, dx / std::cos(a), 1e-6);
  EXPECT_NEAR(wing->axis_eta_m, 0.75 + dx * std::tan(a), 1e-6);
  EXPECT_NEAR(nose->s_rail_m, 0.5 / std::cos(a / 2), 1e-6);
  // Its V: 10 mm + 2·s·tan(α/2); its gauge face on the through gauge line. Tolerance 2e-5 m:
  // the width is the V's across its bisector, the route's section cuts it at α/2 (0.06 % wider).
  EXPECT_NEAR(nose->head_width_m, 0.010 + 2 * nose->s_rail_m * std::tan(a / 2), 1e-9);
  EXPECT_NEAR(nose->axis_eta_m - 0.5 * nose->head_width_m, 0.7175, 2e-5);
  // The open curved blade is on the left wheel's list only (searched against its flange back).
  EXPECT_EQ(std::count(route.rail_names(0).begin(), route.rail_names(0).end(), "switch_left"), 1);
  EXPECT_EQ(std::count(route.rail_names(1).begin(), route.rail_names(1).end(), "switch_left"), 0);
}

TEST(TurnoutRoute, OpenBladeIsSearchedAndCarriesNothingAtNormalGauge) {
  // Through route: the curved blade (switch_left) stands open, its back at least 58 mm from
  // stock_left's gauge face (TURNOUT.md 3: min 58.3 mm, the open flangeway). Where that gap is
  // below the 70 mm window it is searched as a check face against the back of the left
  // wheel's flange, which lies 717.5 − 680 = 37.5 mm inside the gauge line (S1002 wheelset,
  // flange backs 1360 mm apart): about 21 mm of play, more than the wheelset's flange play.
  Fixture f;
  const TurnoutRoute route(f.layout, f.params.geometry, TurnoutRouteName::through);
  const auto& F = f.layout.figures;
  mbs::WheelsetContactSetup setup;
  setup.wheel_profile = mbs::s1002_wheel_profile();
  for (int side = 0; side < 2; ++side)
    setup.rails[side].push_back(mbs::RailPlacement::at_gauge(mbs::rail_60e1_profile(), 0.025, 1.435));
  const mbs::WheelsetContactModel model(setup);
  // The open blade's back across the route: the smallest gap to the gauge line and where.
  double min_gap = 1, x_min = 0, searched_from = -1, searched_to = -1;
  RailsNearWheel near[2];
  for (double x = F.x_blade_tip_left_m + 0.005; x < F.x_blade_tip_left_m + 7.5; x += 0.01) {
    route.rails_near(0, x, near[0]);
    const auto* blade = find(near[0], route, 0, "switch_left");
    if (!blade) continue;
    const std::size_t k = static_cast<std::size_t>(blade - near[0].rails.data());
    ASSERT_LT(k, near[0].touching);
    EXPECT_EQ(near[0].placements[k].face, mbs::RailFace::check);
    if (searched_from < 0) searched_from = x;
    searched_to = x;
    // Its back: the head width outside its gauge face (e inside its axis), against the
    // straight stock_left's gauge face at 717.5 mm.
    const double gap = 0.7175 - (blade->axis_eta_m - 0.0325 + blade->head_width_m);
    if (gap < min_gap) {
      min_gap = gap;
      x_min = x;
    }
  }
  std::printf("open switch_left searched from x = %.2f to %.2f m; smallest gap to the gauge "
              "line %.1f mm at x = %.2f m\n", searched_from, searched_to, min_gap * 1e3, x_min);
  ASSERT_GT(searched_from, 0) << "the open blade is never searched";
  // The open flangeway of the layout (TURNOUT.md 3): 58.3 mm; tolerance 0.3 mm, the 1 cm scan.
  EXPECT_NEAR(min_gap, 0.0583, 3e-4);
  // There, the wheelset centred and shifted towards the right rail (its flange play at the
  // gauge: 1435 − 1426 (S1002 flange faces) = 9 mm; up to 10 mm): the open blade carries
  // nothing, the left wheel's back of flange stays clear of it.
  route.rails_near(0, x_min, near[0]);
  route.rails_near(1, x_min, near[1]);
  const auto* blade = find(near[0], route, 0, "switch_left");
  ASSERT_NE(blade, nullptr);
  const std::size_t k = static_cast<std::size_t>(blade - near[0].rails.data());
  const auto rails = touching_rails(near);
  auto kin = rolling_at_1mps(-1e-4);
  for (double shift = 0; shift <= 10e-3 + 1e-12; shift += 1e-3) {
    kin.y_m = -shift;
    const auto r = model.evaluate(kin, {}, rails);
    EXPECT_EQ(r.wheel[0].force_on_each_rail_N[k].norm(), 0.0) << "shift " << shift;
  }
  // Shifted far enough, the flange back does meet it: the face is real, not out of reach.
  double first_touch = 0;
  for (double shift = 0.010; shift <= 0.030 + 1e-12; shift += 2e-4) {
    kin.y_m = -shift;
    if (model.evaluate(kin, {}, rails).wheel[0].force_on_each_rail_N[k].norm() > 0) {
      first_touch = shift;
      break;
    }
  }
  std::printf("the left flange back first touches the open blade at a shift of %.1f mm\n",
              first_touch * 1e3);
  // 58.3 − 37.5 = 20.8 mm where the flange back is vertical, a little more on its fillet:
  // measured 21.2 mm (0.2 mm steps).
  EXPECT_GT(first_touch, 0.0205);
  EXPECT_LT(first_touch, 0.0225);
}

TEST(TurnoutRoute, DivergingRouteRailArcLengthIsNotRouteArcLength) {
  Fixture f(true);
  const TurnoutRoute route(f.layout, f.params.geometry, TurnoutRouteName::diverging);
  const auto& F = f.layout.figures;
  const double R = f.params.geometry.radius_m;
  // On the R760 curve the outer (left) rails lie at R + 0.75 m and the inner (right) ones at
  // R − 0.75 m: their arc lengths grow (R ± 0.75)/R times as fast as the route's.
  const double s1 = route.route_s_at_x(20.0), s2 = s1 + 5.0;
  RailsNearWheel a, b;
  route.rails_near(1, s1, a);
  route.rails_near(1, s2, b);
  const auto* ra = find(a, route, 1, "closure_diverging_right");
  const auto* rb = find(b, route, 1, "closure_diverging_right");
  ASSERT_NE(ra, nullptr);
  ASSERT_NE(rb, nullptr);
  // Tolerance: 1e-5 of 5 m, the bend's offset from the layout's kink (β·L_b²/R-order) and the
  // 2 cm sampling.
  EXPECT_NEAR(rb->s_rail_m - ra->s_rail_m, 5.0 * (R - 0.75) / R, 5e-5);
  // The layout's diverging centre line starts G/2·(1 − cos β) = 0.24 mm right of the through
  // one (it is defined by its gauge lines, TURNOUT.md 2); the route keeps to y = 0 up to the
  // bend, so its rails lie that much off 0.75 m. Tolerance 0.3 mm (measured 0.237 mm).
  EXPECT_NEAR(ra->axis_eta_m, 0.75, 3e-4);
  route.rails_near(0, s1, a);
  route.rails_near(0, s2, b);
  ra = find(a, route, 0, "closure_diverging_left");
  rb = find(b, route, 0, "closure_diverging_left");
  ASSERT_NE(ra, nullptr);
  ASSERT_NE(rb, nullptr);
  EXPECT_NEAR(rb->s_rail_m - ra->s_rail_m, 5.0 * (R + 0.75) / R, 5e-5);
  // Crossing on the diverging side: wing_left then the nose under the left wheel.
  route.rails_near(0, route.route_s_at_x(F.x_nose_tip_m + 0.5), a);
  EXPECT_NE(find(a, route, 0, "wing_left"), nullptr);
  EXPECT_NE(find(a, route, 0, "nose"), nullptr);
}

TEST(TurnoutRoute, CheckRailTakesTheBackOfTheFlangeOfAWheelsetShiftedTowardsTheFlangeway) {
  // Through route, crossing panel (x = 42.0 m, where check_left runs parallel at its flangeway
  // f_c = 41.5 mm from closure_left, TURNOUT.md 4): a wheelset moved to the right (towards the
  // nose's flangeway) meets check_left with the back of its left wheel's flange. Geometry: the
  // flange backs are 1360 mm apart (S1002 wheelset), so the left one lies 680 mm out; the check
  // face at the gauge height lies 717.5 − 41.5 = 676 mm out: 4.0 mm of play where the flange
  // back is vertical; it curves away (R20.5) below the taping line, so the first touch comes
  // after a little more.
  Fixture f;
  const TurnoutRoute route(f.layout, f.params.geometry, TurnoutRouteName::through);
  mbs::WheelsetContactSetup setup;
  setup.wheel_profile = mbs::s1002_wheel_profile();
  for (int side = 0; side < 2; ++side)
    setup.rails[side].push_back(mbs::RailPlacement::at_gauge(mbs::rail_60e1_profile(), 0.025, 1.435));
  const mbs::WheelsetContactModel model(setup);
  RailsNearWheel near[2];
  for (int side = 0; side < 2; ++side) route.rails_near(side, 42.0, near[side]);
  const auto* check = find(near[0], route, 0, "check_left");
  ASSERT_NE(check, nullptr);
  EXPECT_TRUE(check->can_touch);
  EXPECT_EQ(near[0].placements[check - near[0].rails.data()].face, mbs::RailFace::check);
  const std::size_t k = static_cast<std::size_t>(check - near[0].rails.data());
  ASSERT_LT(k, near[0].touching);
  const auto rails = touching_rails(near);
  auto kin = rolling_at_1mps(-1e-4);
  double first_touch = 0;
  Eigen::Vector3d on_wheel = Eigen::Vector3d::Zero();
  for (double shift = 0; shift <= 8e-3 + 1e-12; shift += 1e-4) {
    kin.y_m = -shift;
    const auto r = model.evaluate(kin, {}, rails);
    const Eigen::Vector3d f_check = r.wheel[0].force_on_each_rail_N[k];
    if (f_check.norm() > 0) {
      first_touch = shift;
      on_wheel = -f_check;
      break;
    }
  }
  std::printf("check_left first touches the left flange back at a shift of %.1f mm (on the wheel "
              "Fy = %.0f N, Fz = %.0f N)\n", first_touch * 1e3, on_wheel.y(), on_wheel.z());
  EXPECT_GE(first_touch, 4.0e-3);
  EXPECT_LE(first_touch, 4.8e-3);  // measured 4.4 mm (0.1 mm steps)
  // It pushes the wheelset back to the left (+y), away from the nose.
  EXPECT_GT(on_wheel.y(), 0);
  // Centred, the check rail carries nothing.
  kin.y_m = 0;
  EXPECT_EQ(model.evaluate(kin, {}, rails).wheel[0].force_on_each_rail_N[k].norm(), 0.0);
}

// The blade tip lowering's design rule (TURNOUT.md 8): wherever the curved blade guides the left
// flange on the diverging route, the flange first bears on it on its straight 70° flank (or
// above it, at its root, from where pressing it further runs the contact up the flank), never
// on its rounded tip below the flank, where the contact is flatter and Nadal's limit lower.
// Reference: the S1002 profile's own flank (docs/PHYSICS.md 4 section E, y = −39.764 .. −38.427
// mm, 12.0 .. 15.7 mm below the taping line) and its angle, atan 2.747 = 70.0° (Nadal 1.34 at
// μ = 0.3). Along the blade from its tip to full height, every 0.1 m, the wheelset is moved
// towards the blade in 0.05 mm steps, its left wheel at the height carrying W (rigid rails).
struct FlangeOnBlade {
  std::string first_rail;       // the rail the flange first bears on (a patch steeper than 40°)
  double width = 0, lowering = 0;
  double y_wheel_first = 0;     // where on the wheel profile it first bears (m)
  double angle_first = 0;       // its contact angle there
  double angle_steepest = 0;    // the steepest contact on the blade until it passes the flank
};

FlangeOnBlade flange_on_blade(const TurnoutRoute& route, const mbs::WheelsetContactModel& model,
                              double x) {
  const double W = 44482 * 9.81 / 8, flank_end = -39.764473993e-3;
  FlangeOnBlade out;
  RailsNearWheel near[2];
  for (int side = 0; side < 2; ++side) route.rails_near(side, route.route_s_at_x(x), near[side]);
  const auto* blade = find(near[0], route, 0, "switch_left");
  EXPECT_NE(blade, nullptr) << x;
  if (!blade) return out;
  const int kb = static_cast<int>(blade - near[0].rails.data());
  out.width = blade->head_width_m;
  out.lowering = blade->lowering_m;
  const auto rails = touching_rails(near);
  auto kin = rolling_at_1mps(0);
  // From 5 mm: a centred S1002 wheelset's flange first bears on a plain 60E1 at 6.4 mm.
  double z = 0, span = 5e-3;
  for (double shift = 5e-3; shift <= 0.016; shift += 5e-5) {
    kin.y_m = shift;
    double lo = z - span, hi = z + span;
    for (int it = 0; it < 26; ++it) {
      kin.z_m = 0.5 * (lo + hi);
      (-model.evaluate(kin, {}, rails).wheel[0].force_on_rail_N.z() > W ? lo : hi) = kin.z_m;
    }
    z = 0.5 * (lo + hi);
    span = 1e-3;
    kin.z_m = z;
    bool passed = false;
    const auto forces = model.evaluate(kin, {}, rails);
    for (const auto& p : forces.wheel[0].patches) {
      if (p.Fn_N <= 0 || p.contact_angle_rad < 40 * M_PI / 180) continue;
      if (out.first_rail.empty()) {
        out.first_rail = route.rail_names(0)[near[0].rails[p.rail].rail];
        out.y_wheel_first = p.y_wheel_m;
        out.angle_first = p.contact_angle_rad;
      }
      if (p.rail != kb) continue;
      out.angle_steepest = std::max(out.angle_steepest, p.contact_angle_rad);
      passed = passed || p.y_wheel_m < flank_end;
    }
    if (passed) break;
  }
  return out;
}

TEST(TurnoutRoute, CurvedBladeGuidesTheFlangeOnItsStraightFlankWhereverItGuides) {
  Fixture f(true);
  const auto& F = f.layout.figures;
  mbs::WheelsetContactSetup setup;
  setup.wheel_profile = mbs::s1002_wheel_profile();
  for (int side = 0; side < 2; ++side)
    setup.rails[side].push_back(mbs::RailPlacement::at_gauge(mbs::rail_60e1_profile(), 0.025, 1.435));
  const mbs::WheelsetContactModel model(setup);
  // The flank from the standard's closed form: its ends and its angle.
  const double y0 = -38.426669071, y1 = -39.764473993;
  const double flank = std::atan((mbs::s1002_depth_mm(y1 + 1e-6) - mbs::s1002_depth_mm(y0 - 1e-6)) / (y0 - y1));
  EXPECT_NEAR(flank * 180 / M_PI, 70.0, 0.01);
  const double mu = 0.3;
  auto nadal = [&](double a) { return (std::tan(a) - mu) / (1 + mu * std::tan(a)); };
  std::printf("S1002 flank %.2f deg from %.2f to %.2f mm below the taping line, Nadal %.3f\n",
              flank * 180 / M_PI, mbs::s1002_depth_mm(y0), mbs::s1002_depth_mm(y1), nadal(flank));

  // The closed form of the rule: the canted 60E1 corner (the blade keeps it at every width)
  // turns 70° steep d70 below its top; the flange's flank ends F(y1) below its taping line,
  // which runs at the stock rail's top: lowered at most F(y1) − d70.
  const auto rail = mbs::inclined_profile(mbs::rail_60e1_profile(), 0.025);
  const auto top = mbs::highest_point(rail);
  double d70 = 0;
  for (std::size_t i = 1; i < rail.points().size() && d70 == 0; ++i) {
    const auto &a = rail.points()[i - 1], &b = rail.points()[i];
    if (b.y_m < top.y_m && std::atan2(b.z_m - a.z_m, b.y_m - a.y_m) <= flank) d70 = top.z_m - b.z_m;
  }
  const double bound = mbs::s1002_depth_mm(y1) * 1e-3 - d70;
  std::printf("canted 60E1: 70 deg at %.2f mm below its top; lowering at most %.2f mm\n",
              d70 * 1e3, bound * 1e3);
  EXPECT_NEAR(d70, 11.05e-3, 0.2e-3);  // measured 11.05 mm (points every 0.1 mm)
  const coupling::TurnoutSectionSettings defaults;
  EXPECT_EQ(defaults.blade_tip_lowering_m, 0.0045);
  EXPECT_LE(defaults.blade_tip_lowering_m, bound);
  const TurnoutRoute route(f.layout, f.params.geometry, TurnoutRouteName::diverging);
  double steepest_min = 10, first_min = 10;
  for (double past = 0.0; past <= 1.75; past += 0.1) {
    const FlangeOnBlade b = flange_on_blade(route, model, F.x_blade_tip_left_m + past + 1e-4);
    std::printf("%.1f m past the tip: %.2f mm wide, lowered %.2f mm: the flange first bears on %s "
                "at y = %.2f mm of the wheel, %.2f deg; steepest on the blade %.2f deg\n", past,
                b.width * 1e3, b.lowering * 1e3, b.first_rail.c_str(), b.y_wheel_first * 1e3,
                b.angle_first * 180 / M_PI, b.angle_steepest * 180 / M_PI);
    // The blade guides from its tip on: the flange meets it before the stock rail (16 mm ..
    // 5 mm further out) everywhere.
    EXPECT_EQ(b.first_rail, "switch_left") << past;
    // On the flank or above it (0.1 mm strips: no tolerance).
    EXPECT_GE(b.y_wheel_first, y1 * 1e-3) << past;
    // Pressed further, on the flank: measured 69.5 .. 70.0° where it first bears on the flank,
    // 68.65° where it first bears at the root (w ≥ 37 mm, as on a plain 60E1: the contact runs
    // over the 1.3 mm wide flank within one 0.05 mm step). Bound: the flank less 1.5°
    // (Nadal 1.27, where the 14 mm of the former default gave 58.8°, Nadal 0.89).
    EXPECT_GT(b.angle_steepest, flank - 1.5 * M_PI / 180) << past;
    steepest_min = std::min(steepest_min, b.angle_steepest);
    if (b.y_wheel_first < y0 * 1e-3) first_min = std::min(first_min, b.angle_first);
  }
  std::printf("4.5 mm: steepest contact on the blade at least %.2f deg (Nadal %.3f); first "
              "bearing on the flank at least %.2f deg\n", steepest_min * 180 / M_PI,
              nadal(steepest_min), first_min * 180 / M_PI);
  // The largest half millimetre: lowered 5 mm the flange first bears below the flank at the
  // tip (measured y = −39.80 mm, 69.2°); 14 mm (the former default) 0.4 m past the tip on its
  // rounded tip at 58.8°, the climb of TURNOUT.md 10.
  coupling::TurnoutSectionSettings five, fourteen;
  five.blade_tip_lowering_m = 0.005;
  fourteen.blade_tip_lowering_m = 0.014;
  const TurnoutRoute route5(f.layout, f.params.geometry, TurnoutRouteName::diverging, five);
  const TurnoutRoute route14(f.layout, f.params.geometry, TurnoutRouteName::diverging, fourteen);
  const FlangeOnBlade b5 = flange_on_blade(route5, model, F.x_blade_tip_left_m + 1e-4);
  const FlangeOnBlade b14 = flange_on_blade(route14, model, F.x_blade_tip_left_m + 0.4);
  std::printf("5 mm at the tip: first at y = %.2f mm, %.2f deg; 14 mm 0.4 m on: %.2f mm, %.2f "
              "deg\n", b5.y_wheel_first * 1e3, b5.angle_first * 180 / M_PI,
              b14.y_wheel_first * 1e3, b14.angle_first * 180 / M_PI);
  EXPECT_LT(b5.y_wheel_first, y1 * 1e-3);
  EXPECT_LT(b14.y_wheel_first, y1 * 1e-3);
  EXPECT_NEAR(b14.angle_steepest, 58.8 * M_PI / 180, 1.0 * M_PI / 180);
  EXPECT_LT(nadal(b14.angle_steepest), 1.0);
}

TEST(TurnoutRoute, RouteTheTurnoutIsNotSetForIsRefused) {
  Fixture f;
  try {
    TurnoutRoute(f.layout, f.params.geometry, TurnoutRouteName::diverging);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("set_for: diverging"), std::string::npos) << e.what();
  }
}

// A centred right wheel on rigid rails lowered until it carries the static wheel load W: its
// height and the share of its load on each rail, from the geometry alone.
struct Share {
  double z = 0;      // the wheel's height carrying W (m, z up from its rest position)
  double total = 0;  // the sum over its rails (W within the bisection's resolution)
  std::map<std::string, double> by_rail;
};
Share right_wheel_share(const TurnoutRoute& route, const mbs::WheelsetContactModel& model,
                        double s, double W) {
  RailsNearWheel near[2];
  for (int side = 0; side < 2; ++side) route.rails_near(side, s, near[side]);
  const auto rails = touching_rails(near);
  auto kin = rolling_at_1mps(0);
  // The right wheel alone lowered until it carries W (as a wheelset free to roll would);
  // 80 halvings of 23 mm: the root to round-off.
  auto eval = [&](double z) {
    kin.z_m = z;
    return model.evaluate(kin, {}, rails);
  };
  double lo = -15e-3, hi = 8e-3;
  for (int it = 0; it < 80; ++it) {
    const double mid = 0.5 * (lo + hi);
    (-eval(mid).wheel[1].force_on_rail_N.z() > W ? lo : hi) = mid;
  }
  Share sh;
  sh.z = 0.5 * (lo + hi);
  const auto f = eval(sh.z);
  for (std::size_t i = 0; i < near[1].touching; ++i) {
    const double q = -f.wheel[1].force_on_each_rail_N[i].z();
    sh.total += q;
    if (near[1].rails[i].rail >= 0) sh.by_rail[route.rail_names(1)[near[1].rails[i].rail]] += q;
  }
  return sh;
}

TEST(TurnoutRoute, LoadPassesFromStockToBladeAndFromWingToNoseByGeometry) {
  Fixture f;
  const TurnoutRoute route(f.layout, f.params.geometry, TurnoutRouteName::through);
  mbs::WheelsetContactSetup setup;
  setup.wheel_profile = mbs::s1002_wheel_profile();
  for (int side = 0; side < 2; ++side)
    setup.rails[side].push_back(mbs::RailPlacement::at_gauge(mbs::rail_60e1_profile(), 0.025, 1.435));
  const mbs::WheelsetContactModel model(setup);
  const double W = 44482 * 9.81 / 8;  // Manchester vehicle's static wheel load (docs/PHYSICS.md 3)
  const auto& F = f.layout.figures;
  auto scan = [&](double x0, double x1, const std::string& from, const std::string& to) {
    double first_to = -1, all_to = -1;
    for (double x = x0; x <= x1 + 1e-9; x += 0.05) {
      const Share sh = right_wheel_share(route, model, x, W);
      const double q_from = sh.by_rail.count(from) ? sh.by_rail.at(from) : 0.0;
      const double q_to = sh.by_rail.count(to) ? sh.by_rail.at(to) : 0.0;
      std::printf("x = %6.2f m: %s %8.0f N, %s %8.0f N, sum %8.0f N\n", x, from.c_str(), q_from,
                  to.c_str(), q_to, sh.total);
      if (first_to < 0 && q_to > 0.01 * W) first_to = x;
      if (all_to < 0 && q_to > 0.99 * sh.total) all_to = x;
    }
    EXPECT_GT(first_to, x0) << to << " carries load from the start";
    EXPECT_GT(all_to, first_to) << to << " never takes the whole load";
    return std::pair{first_to, all_to};
  };
  const auto sw = scan(F.x_blade_tip_right_m, F.x_blade_tip_right_m + 3.0, "stock_right", "switch_right");
  const auto cr = scan(F.x_knuckle_right_m, F.x_nose_tip_m + 1.5, "wing_right", "nose");
  std::printf("switch: blade from x = %.2f, all from %.2f; nose from %.2f, all from %.2f\n",
              sw.first, sw.second, cr.first, cr.second);
  // The blade takes the load where its top comes within ≈ 2.1–2.3 mm of the stock rail's top
  // (the S1002 tread falls that much from its contact on the stock rail to above the blade's
  // crest). Its top: the lowering L(w) = 4.5 mm·(50 − w)/45 mm (TURNOUT.md 8) and the ridge of
  // a head narrower than 72 mm. Measured (5 cm grid): first at x = 11.49 m (w = 39.7 mm, top
  // 2.12 mm below the stock rail's), all from 11.54; with the former 14 mm: 11.69 (w = 45.0 mm,
  // 2.34 mm) and 11.74. Bounds: one grid step.
  EXPECT_NEAR(sw.first, 11.49, 0.03);
  EXPECT_NEAR(sw.second, 11.54, 0.03);
}

// TURNOUT.md 8.1: the crossing designed for the wheel's path (crossing_heights: wheel_path)
// against the plain one, on the through route. Reference: the wheel's path on the plain
// crossing turns through 28 mrad at the handover (TURNOUT.md 8, 2 cm steps); a wheel path that
// turns through at most ≈ 2.4 mrad is what the 2 % load target at 5 km/h needs (TURNOUT.md 9).
TEST(TurnoutRoute, WheelPathCrossingKeepsTheWheelLevelThroughTheTransfer) {
  Fixture f;
  const TurnoutRoute plain(f.layout, f.params.geometry, TurnoutRouteName::through);
  coupling::TurnoutSectionSettings designed_settings;
  designed_settings.crossing_heights = coupling::CrossingHeights::wheel_path;
  const TurnoutRoute designed(f.layout, f.params.geometry, TurnoutRouteName::through,
                              designed_settings);
  mbs::WheelsetContactSetup setup;
  setup.wheel_profile = mbs::s1002_wheel_profile();
  for (int side = 0; side < 2; ++side)
    setup.rails[side].push_back(mbs::RailPlacement::at_gauge(mbs::rail_60e1_profile(), 0.025, 1.435));
  const mbs::WheelsetContactModel model(setup);
  const double W = 44482 * 9.81 / 8;  // as the design's (docs/PHYSICS.md 3)
  const auto& F = f.layout.figures;
  const auto& d = designed.crossing_design();
  ASSERT_EQ(d.side, 1);
  const double x_h = d.s_handover_m;
  // The handover where the nose is 39 mm wide: (39 − 10) mm / (2 tan(α/2)) past its tip
  // along the bisector (cos(α/2) from the route's x: 1e-4 of it, below the 1 mm tolerance).
  EXPECT_NEAR(x_h - F.x_nose_tip_m, 0.029 / (2 * std::tan(F.alpha_rad / 2)), 1e-3);
  struct Scan {
    double slope_min = 1, slope_max = -1, nose_first = -1, wing_last = -1, worst_sum = 0;
    double off_level = 0, x_off_level = 0;  // largest distance from the wheel's plain-track height
  };
  // From the knuckle to where the nose is a full head wide (past it both crossings are the
  // same: the nose's wider flat top, the wheel 0.12 mm above its plain-track height at 42.37 m).
  const double step = 0.01, x0 = F.x_knuckle_right_m, x1 = d.s_nose.back();
  auto scan = [&](const TurnoutRoute& route, const char* label) {
    Scan sc;
    std::vector<double> z;
    for (double x = x0; x <= x1 + 1e-9; x += step) {
      const Share p = right_wheel_share(route, model, x, W);
      z.push_back(p.z);
      if (std::fabs(p.z - d.wheel_height_m) > sc.off_level) {
        sc.off_level = std::fabs(p.z - d.wheel_height_m);
        sc.x_off_level = x;
      }
      const double wing = p.by_rail.count("wing_right") ? p.by_rail.at("wing_right") : 0;
      const double nose = p.by_rail.count("nose") ? p.by_rail.at("nose") : 0;
      if (sc.nose_first < 0 && nose > 0.01 * W) sc.nose_first = x;
      if (wing > 0.01 * W) sc.wing_last = x;
      sc.worst_sum = std::max(sc.worst_sum, std::fabs(p.total - W));
      if (z.size() > 2) {  // over 2 cm chords, as TURNOUT.md 8 measured the plain crossing
        const double slope = (p.z - z[z.size() - 3]) / (2 * step);
        sc.slope_min = std::min(sc.slope_min, slope);
        sc.slope_max = std::max(sc.slope_max, slope);
      }
      if (std::fabs(x - x_h) < 0.155)
        std::printf("%s x = %.2f m: z = %7.3f mm, wing %6.0f N, nose %6.0f N\n", label, x,
                    p.z * 1e3, wing, nose);
    }
    std::printf("%s: path slope %.1f .. %.1f mrad (turn %.1f mrad); nose carries from x = %.2f, "
                "wing until %.2f m (handover %.3f m); |sum - W| <= %.2g N; off level by up to %.3f mm at x = %.2f m\n",
                label, sc.slope_min * 1e3, sc.slope_max * 1e3, (sc.slope_max - sc.slope_min) * 1e3,
                sc.nose_first, sc.wing_last, x_h, sc.worst_sum, sc.off_level * 1e3, sc.x_off_level);
    return sc;
  };
  const Scan before = scan(plain, "plain");
  const Scan after = scan(designed, "wheel_path");
  // Plain: the 28 mrad turn of TURNOUT.md 8 (measured here 29.0 mrad, the wheel 5.54 mm below
  // its plain-track height at the handover).
  EXPECT_GT(before.slope_max - before.slope_min, 0.025);
  EXPECT_GT(before.off_level, 5e-3);
  // Designed: measured a 1.1 mrad turn (the contact's ripple as the nose's width passes its
  // 1 mm profile slices; 1.2 with the fine contact cut) and 0.010 mm off level (0.011); 2.4 mrad is what the 2 % target needs
  // (TURNOUT.md 9), a 0.1 mm step or a 2 mrad ramp left in the design fails these.
  EXPECT_LT(after.slope_max - after.slope_min, 0.0016);
  EXPECT_LT(after.off_level, 0.02e-3);
  // The load passes from wing to nose within 4 cm before and 6 cm after the handover (measured
  // with the standard contact cut, docs/PHYSICS.md 4: the nose carries from 3 cm before it, the
  // wing more than 1 % of W until 5 cm after, 1 cm steps; the fine 0.1 mm cut gave 3 cm after: its
  // few strips on the wing's narrow last patch carry 8-23 % too little, as on a flange; the plain
  // crossing's passes within 1 cm, 41.70 .. 41.71 m).
  EXPECT_GE(after.nose_first, x_h - 0.04);
  EXPECT_LE(after.wing_last, x_h + 0.06);
  EXPECT_GT(after.wing_last, after.nose_first + 0.03);
  // The two rails' vertical loads make up the wheel's W (bisected to 23 mm / 2^50): measured
  // within 1e-7 N.
  EXPECT_LT(after.worst_sum, 1e-3 * W);
}

// The diverging route meets the nose's other face and wing_left as the through route meets its
// face and wing_right, mirrored (TURNOUT.md 4: the wing rails parallel to the nose faces,
// knuckles 1 mm apart): its own design must give the nose the same heights at the same width,
// the nose being one rail for both routes.
TEST(TurnoutRoute, WheelPathCrossingOfTheDivergingRouteGivesTheNoseTheSameHeights) {
  coupling::TurnoutSectionSettings designed;
  designed.crossing_heights = coupling::CrossingHeights::wheel_path;
  Fixture ft, fd(true);
  const TurnoutRoute through(ft.layout, ft.params.geometry, TurnoutRouteName::through, designed);
  const TurnoutRoute diverging(fd.layout, fd.params.geometry, TurnoutRouteName::diverging,
                               designed);
  ASSERT_EQ(diverging.crossing_design().side, 0);
  // Nose lowering and wing lift against the nose's width, scanned every 1 mm of route.
  auto by_width = [](const TurnoutRoute& route, int side, const char* wing_name) {
    std::vector<std::array<double, 3>> rows;  // width, nose lowering, wing lowering
    const auto& d = route.crossing_design();
    RailsNearWheel near;
    for (double s = d.s_nose.front(); s < d.s_nose.back(); s += 0.001) {
      route.rails_near(side, s, near);
      const auto* nose = find(near, route, side, "nose");
      const auto* wing = find(near, route, side, wing_name);
      if (nose && nose->can_touch)
        rows.push_back({nose->head_width_m, nose->lowering_m, wing ? wing->lowering_m : 0.0});
    }
    return rows;
  };
  const auto t = by_width(through, 1, "wing_right"), dv = by_width(diverging, 0, "wing_left");
  ASSERT_GT(t.size(), 100u);
  ASSERT_GT(dv.size(), 100u);
  double worst_nose = 0, worst_wing = 0, w_worst_wing = 0;
  for (const auto& row : dv) {
    const auto it = std::lower_bound(t.begin(), t.end(), row[0],
                                     [](const auto& a, double w) { return a[0] < w; });
    if (it == t.begin() || it == t.end()) continue;
    const auto& a = *(it - 1);
    const auto& b = *it;
    const double u = (row[0] - a[0]) / (b[0] - a[0]);
    const double dn = std::fabs(row[1] - (a[1] + u * (b[1] - a[1])));
    worst_nose = std::max(worst_nose, dn);
    if (row[0] < 0.042) {  // the wing near the wheel: up to 2 cm past the handover
      const double dw = std::fabs(row[2] - (a[2] + u * (b[2] - a[2])));
      if (dw > worst_wing) {
        worst_wing = dw;
        w_worst_wing = row[0];
      }
    }
  }
  std::printf("diverging vs through design at the same nose width: nose heights differ by up to "
              "%.4f mm, wing heights (nose < 42 mm wide) by up to %.4f mm (nose %.1f mm wide)\n",
              worst_nose * 1e3, worst_wing * 1e3, w_worst_wing * 1e3);
  // Measured 0.132 mm (nose) and 0.131 mm (wing), not zero: the diverging route's rails lie
  // 0.24 mm across from their place on the through route's mirror (TURNOUT.md 8: its centre
  // line keeps to y = 0 up to the bend), which on the rounded heads shifts the wheel's height
  // by about that much (not derived further). A design that mixed up the sides or routes (the
  // nose's lowering at the tip is 9 mm larger on the plain law) fails the 0.16 mm bound.
  EXPECT_LT(worst_nose, 0.16e-3);
  EXPECT_LT(worst_wing, 0.16e-3);
}

}  // namespace
