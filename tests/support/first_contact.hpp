#pragma once
// An independent reference for wheel/rail contact tests: the first point where an S1002
// wheel touches a 60E1 rail, found by brute force (smallest vertical gap between the two
// surfaces on a fine lateral grid), with its own placement of both profiles: rail canted
// about its crown top and placed by the gauge at 14 mm below the canted top (EN 13715 /
// EN 13848 convention), wheel placed by its flange back at half the back-to-back distance.
// Only the profile shapes come from the code (s1002_depth_mm, rail_60e1_profile), which
// tests/mbs/test_wheel_rail_profiles.cpp checks point by point against the Manchester
// benchmark files.
#include <cmath>
#include <limits>
#include <vector>

#include "mbs/profiles/rail_60e1.hpp"
#include "mbs/profiles/s1002_wheel.hpp"

namespace vti::test {

// The left rail, placed as above, as a height function of the track's lateral position.
class PlacedRail60E1 {
 public:
  explicit PlacedRail60E1(double cant_rad = std::atan(1.0 / 40), double gauge_m = 1.435) {
    // Rotate the upright profile counter-clockwise by the cant (head towards the centre).
    const auto upright = vti::mbs::rail_60e1_profile(1e-5).points();
    const double c = std::cos(cant_rad), s = std::sin(cant_rad);
    for (const auto& p : upright) {
      ry_.push_back(p.y_m * c - p.z_m * s);
      rz_.push_back(p.y_m * s + p.z_m * c);
    }
    std::size_t top = 0;
    for (std::size_t i = 0; i < rz_.size(); ++i)
      if (rz_[i] > rz_[top]) top = i;
    const double level = rz_[top] - 0.014;
    double y_gauge = NAN;
    for (std::size_t k = top; k > 0; --k)
      if (rz_[k - 1] <= level && rz_[k] > level) {
        y_gauge = ry_[k - 1] + (level - rz_[k - 1]) / (rz_[k] - rz_[k - 1]) * (ry_[k] - ry_[k - 1]);
        break;
      }
    y_origin_ = gauge_m / 2 - y_gauge;
    z_origin_ = -rz_[top];
  }
  // Rail height at track position Y (linear between 10 µm samples); -inf beside the rail.
  double z(double Y) const {
    const double y = Y - y_origin_;
    if (y <= ry_.front() || y >= ry_.back()) return -std::numeric_limits<double>::infinity();
    std::size_t lo = 0, hi = ry_.size() - 1;
    while (hi - lo > 1) {
      const std::size_t mid = (lo + hi) / 2;
      (ry_[mid] <= y ? lo : hi) = mid;
    }
    return z_origin_ + rz_[lo] + (y - ry_[lo]) / (ry_[hi] - ry_[lo]) * (rz_[hi] - rz_[lo]);
  }

 private:
  std::vector<double> ry_, rz_;
  double y_origin_ = 0, z_origin_ = 0;
};

struct FirstContact {
  double y_track_m = 0;         // lateral position of the contact, track frame (left side)
  double y_wheel_m = 0;         // in the wheel profile (origin on the taping line)
  double rolling_radius_m = 0;  // nominal radius + S1002 depth F at y_wheel
  double rail_slope = 0;        // dz/dy of the rail surface there (track frame, left rail)
  double gap_curvature_1pm = 0; // d²(gap)/dy² there: the relative lateral curvature
};

// Left wheel of a wheelset displaced y_ws to the left, no yaw or roll (the right wheel of a
// wheelset displaced -y_ws, by mirror symmetry). S1002 flange back at -70 mm, back-to-back
// 1360 mm, radius 0.46 m at the taping line.
inline FirstContact s1002_on_60e1_first_contact(double y_ws_m, const PlacedRail60E1& rail = PlacedRail60E1(),
                                                double back_to_back_m = 1.360, double r0_m = 0.46) {
  // Wheel: taping line at lateral position back_to_back/2 + 70 mm (+ the displacement); its
  // surface 0.46 m + F(y) below the axle, i.e. z = -F relative to the taping line.
  const double y_taping = back_to_back_m / 2 + 0.070 + y_ws_m;
  auto gap = [&](double y_w) { return -1e-3 * vti::mbs::s1002_depth_mm(y_w * 1e3) - rail.z(y_taping + y_w); };
  double best_y = 0, best = std::numeric_limits<double>::infinity();
  for (double y_w = -0.069; y_w <= 0.059; y_w += 1e-5)
    if (gap(y_w) < best) best = gap(y_w), best_y = y_w;
  FirstContact f;
  f.y_wheel_m = best_y;
  f.y_track_m = y_taping + best_y;
  f.rolling_radius_m = r0_m + 1e-3 * vti::mbs::s1002_depth_mm(best_y * 1e3);
  // Slope over ±50 µm (the R13 gauge corner turns it by 0.2 per 0.1 mm on the flange);
  // curvature over ±0.5 mm, smooth at the 10 µm sampling (used on the tread).
  const double hs = 5e-5, h = 5e-4;
  f.rail_slope = (rail.z(f.y_track_m + hs) - rail.z(f.y_track_m - hs)) / (2 * hs);
  f.gap_curvature_1pm = (gap(best_y + h) - 2 * gap(best_y) + gap(best_y - h)) / (h * h);
  return f;
}

struct YawedFirstContact {
  double x_m = 0;        // ahead of the centre of the touching wheel circle (on the axle)
  double y_track_m = 0;  // lateral, track frame
  double y_wheel_m = 0;  // profile coordinate of the touching wheel circle
  double axle_height_m = 0;  // height of the axle above the track plane when the wheel first touches
};

// The same left wheel yawed by `yaw_rad` about the vertical through the wheelset centre: the
// wheel is the surface of revolution r(y_w) = r0 + F(y_w) about the yawed axle, the rail a
// prism along x; the first contact is the wheel surface point lowest above the rail, searched
// over the profile coordinate y_w and the angle θ around the axle (grid, then refined).
inline YawedFirstContact s1002_on_60e1_first_contact_yawed(double y_ws_m, double yaw_rad,
                                                           const PlacedRail60E1& rail = PlacedRail60E1(),
                                                           double back_to_back_m = 1.360, double r0_m = 0.46) {
  const double cy = std::cos(yaw_rad), sy = std::sin(yaw_rad);
  const double d0 = back_to_back_m / 2 + 0.070;  // taping line along the axle from the centre
  struct Point { double x, y, gap; };
  auto at = [&](double y_w, double theta) {
    // Axle e = (-sin ψ, cos ψ, 0), forward f = (cos ψ, sin ψ, 0); the point at distance d
    // along the axle and radius r, θ from straight down towards f.
    const double d = d0 + y_w, r = r0_m + 1e-3 * vti::mbs::s1002_depth_mm(y_w * 1e3);
    const double x = -d * sy + r * std::sin(theta) * cy;
    const double y = y_ws_m + d * cy + r * std::sin(theta) * sy;
    const double z = -r * std::cos(theta);
    return Point{x, y, z - rail.z(y)};
  };
  double best_y = 0, best_t = 0, best = std::numeric_limits<double>::infinity();
  auto search = [&](double y0, double y1, double dy, double t0, double t1, double dt) {
    for (double y_w = y0; y_w <= y1; y_w += dy)
      for (double t = t0; t <= t1; t += dt)
        if (const double g = at(y_w, t).gap; g < best) best = g, best_y = y_w, best_t = t;
  };
  search(-0.069, 0.059, 1e-4, -0.1, 0.1, 1e-3);
  search(best_y - 2e-4, best_y + 2e-4, 2e-6, best_t - 2e-3, best_t + 2e-3, 2e-5);
  const Point p = at(best_y, best_t);
  const double x_circle_centre = -(d0 + best_y) * sy;
  return {p.x - x_circle_centre, p.y, best_y, -p.gap};
}

}  // namespace vti::test
