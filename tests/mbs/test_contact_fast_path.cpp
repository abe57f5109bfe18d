// The contact evaluation after its speed-up (interleaved FastSim strips, the search's pose constants
// hoisted, buffers reused) against the results of the code before it: `vtisim contact` of main at
// 2823cf9, stored in tests/data/contact_fast_path/reference.json with the command that regenerates
// them (regenerate.py there). Centred tread, flange at 7 mm, yawed flange (16.8 mrad), one wheel on
// a stock and a switch rail, and a lateral sweep from the tread onto the flange and back evaluated
// one after the other on one model (what one model's reused buffers see when the patch jumps).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "mbs/contact/wheelset_contact.hpp"
#include "mbs/profiles/rail_60e1.hpp"
#include "mbs/profiles/s1002_wheel.hpp"

using namespace vti::mbs;

namespace {

nlohmann::json reference() {
  const std::string file = std::string(VTI_TEST_DATA_DIR) + "/contact_fast_path/reference.json";
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot open " + file);
  return nlohmann::json::parse(in);
}

TangentialMethod tangential_of(const nlohmann::json& args) {
  const std::string t = args.value("tangential", "fastsim_3flex");
  return t == "fastsim" ? TangentialMethod::fastsim_strip : TangentialMethod::fastsim_3flex;
}

// The set-up `vtisim contact` builds from the same options (tools/vtisim/cmd_contact.cpp): S1002,
// 60E1 at 1:40, by gauge on both sides, or the given rails under one wheel.
WheelsetContactModel model_for(const nlohmann::json& args) {
  WheelsetContactSetup s;
  s.wheel_profile = s1002_wheel_profile();
  const Profile rail = rail_60e1_profile();
  const double cant = std::atan(1.0 / 40.0);
  if (args.contains("wheel")) {
    const double sg = args["wheel"] == "right" ? -1.0 : 1.0;
    std::vector<RailPlacement> placed;
    for (std::size_t k = 0; k < args["rail_y_mm"].size(); ++k) {
      RailPlacement r;
      r.profile = rail;
      r.cant_rad = cant;
      r.y_origin_m = sg * args["rail_y_mm"][k].get<double>() * 1e-3;
      r.z_origin_m = 1e-3 * args["rail_z_mm"][k].get<double>();
      placed.push_back(std::move(r));
    }
    for (auto& side : s.rails) side = placed;
  } else {
    for (auto& side : s.rails) side.push_back(RailPlacement::at_gauge(rail, cant, 1.435, 0.014));
  }
  s.tangential = tangential_of(args);
  // The discretisation the references were made with (every 0.1 mm sample a strip): this test
  // keeps the fine path's speed-ups checked; the standard resolution is checked against the
  // converged fine grid in test_contact_resolution.cpp.
  s.resolution = ContactResolution::fine;
  return WheelsetContactModel(std::move(s));
}

WheelsetKinematics kinematics_of(const nlohmann::json& args) {
  WheelsetKinematics k;
  k.y_m = args["lateral_mm"].get<double>() * 1e-3;
  k.yaw_rad = args["yaw_rad"].get<double>();
  k.speed_mps = 20;
  k.spin_rad_s = 20 / 0.46;
  return k;
}

// Relative 1e-6 (the brief's "same results"), against a floor for quantities that pass through
// zero (a creepage, Fx on the tread): 1e-6 of the patch's normal force for forces, 1 nm for
// positions, 1 nrad for angles, 1e-12 for creepages. Measured: 0 on every quantity (the same
// arithmetic in the same order); the bound catches any change of the samples, strips or cells
// the fast path integrates (one sample more or less moves Fn by ~1e-3 relative).
void expect_patch(const ContactPatch& p, const nlohmann::json& r, const std::string& what) {
  auto close = [&](double got, const char* key, double scale, double floor) {
    const double want = r[key].get<double>();
    EXPECT_NEAR(got * scale, want, 1e-6 * std::abs(want) + floor) << what << ": " << key;
  };
  const double fn = r["Fn_N"].get<double>();
  EXPECT_EQ(p.rail, r["rail"].get<int>()) << what;
  close(p.Fn_N, "Fn_N", 1, 0);
  close(p.force_on_rail_N.x(), "Fx_N", 1, 1e-6 * fn);
  close(p.force_on_rail_N.y(), "Fy_N", 1, 1e-6 * fn);
  close(p.force_on_rail_N.z(), "Fz_N", 1, 1e-6 * fn);
  close(p.contact_angle_rad, "contact_angle_rad", 1, 1e-9);
  close(p.y_track_m, "y_track_mm", 1e3, 1e-6);
  close(p.z_track_m, "z_track_mm", 1e3, 1e-6);
  close(p.y_rail_m, "y_rail_mm", 1e3, 1e-6);
  close(p.x_m, "x_mm", 1e3, 1e-6);
  close(p.penetration_m, "penetration_mm", 1e3, 1e-6);
  close(p.semi_axis_a_m, "semi_axis_a_mm", 1e3, 1e-6);
  close(p.semi_axis_b_m, "semi_axis_b_mm", 1e3, 1e-6);
  close(p.p_max_Pa, "p_max_Pa", 1, 0);
  close(p.creep_x, "creep_x", 1, 1e-12);
  close(p.creep_y, "creep_y", 1, 1e-12);
  close(p.spin_1_per_m, "spin_1_per_m", 1, 1e-12);
}

void expect_wheel(const WheelContact& c, const nlohmann::json& r, const std::string& what) {
  ASSERT_EQ(c.patches.size(), r["patches"].size()) << what;
  for (std::size_t p = 0; p < c.patches.size(); ++p) expect_patch(c.patches[p], r["patches"][p], what);
  const double fz = std::abs(r["Fz_N"].get<double>());
  EXPECT_NEAR(c.force_on_rail_N.x(), r["Fx_N"].get<double>(), 1e-6 * fz) << what;
  EXPECT_NEAR(c.force_on_rail_N.y(), r["Fy_N"].get<double>(), 1e-6 * fz) << what;
  EXPECT_NEAR(c.force_on_rail_N.z(), r["Fz_N"].get<double>(), 1e-6 * fz) << what;
}

// Both wheels (or the one asked for) of one case, as `vtisim contact --approach-mm` evaluates them.
void expect_case(const WheelsetContactModel& model, const nlohmann::json& c) {
  const auto& args = c["args"];
  const std::string what = args["name"].get<std::string>() + " (" + c["command"].get<std::string>() + ")";
  const auto k = kinematics_of(args);
  const double approach = args["approach_mm"].get<double>() * 1e-3;
  const char* names[2] = {"left", "right"};
  for (int w = 0; w < 2; ++w) {
    if (!c["result"].contains(names[w])) continue;
    const Side side = static_cast<Side>(w);
    expect_wheel(model.evaluate_wheel_for_approach(side, k, model.setup().rails[w], approach), c["result"][names[w]],
                 what + ", " + names[w]);
  }
}

}  // namespace

TEST(ContactFastPath, SinglePositionsMatchTheCodeBefore) {
  const auto ref = reference();
  int cases = 0;
  for (const auto& c : ref["cases"]) {
    if (c["args"].value("sweep", false)) continue;
    expect_case(model_for(c["args"]), c);
    ++cases;
  }
  EXPECT_EQ(cases, 5);  // tread (two tangential methods), flange, yawed flange, two rails
}

TEST(ContactFastPath, LateralSweepOnOneModelMatchesTheCodeBefore) {
  const auto ref = reference();
  std::vector<nlohmann::json> sweep;
  for (const auto& c : ref["cases"])
    if (c["args"].value("sweep", false)) sweep.push_back(c);
  ASSERT_EQ(sweep.size(), 19u);
  // The patch jumps from the tread (contact angle 0.04 rad) to the flange (1.2 rad) between 6.5 and
  // 7 mm: checked in the reference itself, so the sweep crosses it.
  EXPECT_LT(sweep.front()["result"]["left"]["patches"][0]["contact_angle_rad"].get<double>(), 0.1);
  EXPECT_GT(sweep.back()["result"]["left"]["patches"][0]["contact_angle_rad"].get<double>(), 1.0);
  const auto model = model_for(sweep.front()["args"]);
  for (const auto& c : sweep) expect_case(model, c);                                     // tread -> flange
  for (auto it = sweep.rbegin(); it != sweep.rend(); ++it) expect_case(model, *it);       // and back
}
