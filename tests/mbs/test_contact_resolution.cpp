// The standard resolution (every patch cut into strips_per_patch equal strips, docs/PHYSICS.md §4,
// "Discretisation") against the converged fine cut: every sample a strip on a 12.5 µm grid of
// profiles generated at 12.5 µm (eight times finer than the 0.1 mm default, where the flange patch,
// 2b ≈ 0.65 mm, has 22 samples instead of 3). Tread, tread at 3 mm, flange, yawed flange and one
// wheel on a stock and a switch rail, S1002 on 60E1 1:40, FastSim with three flexibilities.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <utility>
#include <string>

#include "mbs/contact/wheelset_contact.hpp"
#include "mbs/profiles/rail_60e1.hpp"
#include "mbs/profiles/s1002_wheel.hpp"

using namespace vti::mbs;

namespace {

struct Case {
  const char* name;
  double lateral_mm, yaw_rad, approach_mm;
  bool two_rails = false;  // the right wheel on rails 753 mm (z 0) and 750.5 mm (z -0.2 mm) out
};

WheelsetContactModel model_for(const Case& c, ContactResolution resolution, double step_m) {
  WheelsetContactSetup s;
  s.grid_step_m = step_m;
  s.wheel_profile = s1002_wheel_profile(step_m);
  const Profile rail = rail_60e1_profile(step_m);
  const double cant = std::atan(1.0 / 40.0);
  if (c.two_rails) {
    std::vector<RailPlacement> placed;
    for (const auto& [y, z] : {std::pair{0.753, 0.0}, std::pair{0.7505, -0.2e-3}}) {
      RailPlacement r;
      r.profile = rail;
      r.cant_rad = cant;
      r.y_origin_m = y;
      r.z_origin_m = z;
      placed.push_back(r);
    }
    for (auto& side : s.rails) side = placed;
  } else {
    for (auto& side : s.rails) side.push_back(RailPlacement::at_gauge(rail, cant, 1.435, 0.014));
  }
  s.resolution = resolution;
  return WheelsetContactModel(std::move(s));
}

WheelContact wheel_of(const Case& c, ContactResolution resolution, double step_m) {
  const auto model = model_for(c, resolution, step_m);
  WheelsetKinematics k;
  k.y_m = c.lateral_mm * 1e-3;
  k.yaw_rad = c.yaw_rad;
  k.speed_mps = 20;
  k.spin_rad_s = 20 / 0.46;
  const Side side = c.two_rails ? Side::right : Side::left;
  return model.evaluate_wheel_for_approach(side, k, model.setup().rails[static_cast<int>(side)], c.approach_mm * 1e-3);
}

// Measured (32 strips, 12 cells; `vtisim contact --grid-step-mm 0.0125 --resolution fine` beside the
// default): worst Fn 1.09 % and b 3.4 % (yawed flange), tangential force |ΔFt|/|Ft| 1.19 % (tread
// at 3 mm); the fine cut at 0.1 mm is off by 8 % (flange) and 23 % (yawed flange) on Fn and Ft.
// The bounds sit a quarter above the worst; the fine cut at 0.1 mm fails them by five to
// fifteen times on the flanges.
constexpr double kFnBound = 0.014, kFtBound = 0.015, kBBound = 0.042;

}  // namespace

TEST(ContactResolution, StandardCutAgreesWithTheConvergedFineCut) {
  const Case cases[] = {{"tread centred", 0.0, 1e-3, 0.05},
                        {"tread at 3 mm", 3.0, 4e-3, 0.05},
                        {"flange at 7 mm", 7.0, 1e-3, 0.05},
                        {"yawed flange, 16.8 mrad", 7.0, 0.0168, 0.05},
                        {"stock + switch rail", 0.0, 2e-3, 0.06, true}};
  for (const auto& c : cases) {
    const auto ref = wheel_of(c, ContactResolution::fine, 12.5e-6);
    const auto got = wheel_of(c, ContactResolution::standard, 1e-4);
    ASSERT_EQ(got.patches.size(), ref.patches.size()) << c.name;
    for (std::size_t p = 0; p < ref.patches.size(); ++p) {
      const auto &r = ref.patches[p], &g = got.patches[p];
      const double dn = (g.Fn_N - r.Fn_N) / r.Fn_N;
      const Eigen::Vector2d ft_ref = r.force_on_rail_N.head<2>(), ft = g.force_on_rail_N.head<2>();
      const double dt = (ft - ft_ref).norm() / ft_ref.norm();
      const double db = (g.semi_axis_b_m - r.semi_axis_b_m) / r.semi_axis_b_m;
      std::printf("%-26s patch %zu: Fn %+.3f %%  Ft %.3f %%  b %+.2f %%\n", c.name, p, 100 * dn, 100 * dt, 100 * db);
      EXPECT_LT(std::abs(dn), kFnBound) << c.name << " patch " << p;
      EXPECT_LT(dt, kFtBound) << c.name << " patch " << p;
      EXPECT_LT(std::abs(db), kBBound) << c.name << " patch " << p;
    }
  }
}
