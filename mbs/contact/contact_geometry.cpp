#include "mbs/contact/contact_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <span>
#include <stdexcept>

#include "mbs/profiles/rail_inclination.hpp"

namespace vti::mbs {

namespace {
void index_blocks(WheelSamples& w) {
  const std::size_t n = w.h_m.size(), blocks = (n + WheelSamples::kBlock - 1) / WheelSamples::kBlock;
  if (w.slope.size() != n) w.slope.assign(n, 0.0);
  w.max_abs_slope = 0, w.max_abs_h_m = 0;
  for (std::size_t j = 0; j < n; ++j) {
    w.max_abs_slope = std::max(w.max_abs_slope, std::abs(w.slope[j]));
    w.max_abs_h_m = std::max(w.max_abs_h_m, std::abs(w.h_m[j]));
  }
  w.block_h_min_m.assign(blocks, 0.0);
  w.block_h_max_m.assign(blocks, 0.0);
  w.block_max_abs_slope.assign(blocks, 0.0);
  for (std::size_t b = 0; b < blocks; ++b) {
    const auto first = w.h_m.begin() + b * WheelSamples::kBlock;
    const auto [lo, hi] = std::minmax_element(first, w.h_m.begin() + std::min(n, (b + 1) * WheelSamples::kBlock));
    w.block_h_min_m[b] = *lo;
    w.block_h_max_m[b] = *hi;
    for (std::size_t j = b * WheelSamples::kBlock; j < std::min(n, (b + 1) * WheelSamples::kBlock); ++j)
      w.block_max_abs_slope[b] = std::max(w.block_max_abs_slope[b], std::abs(w.slope[j]));
  }
  std::vector<double> minus_h_min(blocks);
  for (std::size_t b = 0; b < blocks; ++b) minus_h_min[b] = -w.block_h_min_m[b];
  w.h_max_over_blocks = RangeMaxTable(w.block_h_max_m);
  w.minus_h_min_over_blocks = RangeMaxTable(minus_h_min);
  w.abs_slope_over_blocks = RangeMaxTable(w.block_max_abs_slope);
}
}  // namespace

WheelSamples sample_wheel(const WheelsetContactSetup& s) {
  const Profile& p = s.wheel_profile;
  const int n = static_cast<int>(std::ceil((p.y_max() - p.y_min()) / s.grid_step_m));
  WheelSamples w;
  w.e_m.reserve(n + 1);
  for (int i = 0; i <= n; ++i) {
    const double y = std::min(p.y_max(), p.y_min() + i * (p.y_max() - p.y_min()) / n);
    w.y_profile_m.push_back(y);
    w.e_m.push_back(0.5 * s.back_to_back_m + (y - s.flange_back_pos_m));
    w.h_m.push_back(p.z_at(y) - s.nominal_radius_m);
  }
  // dh/de by central differences over the samples (one-sided at the ends).
  w.slope.resize(w.h_m.size());
  for (std::size_t i = 0; i < w.h_m.size(); ++i) {
    const std::size_t a = i > 0 ? i - 1 : i, b = std::min(w.h_m.size() - 1, i + 1);
    w.slope[i] = b > a ? (w.h_m[b] - w.h_m[a]) / (w.e_m[b] - w.e_m[a]) : 0.0;
  }
  index_blocks(w);
  return w;
}

RailShape sample_rail_shape(const Profile& profile, double cant_rad, double step, RailFace face) {
  RailShape g;
  g.search_rotation_rad = face == RailFace::check ? 0.5 * M_PI : 0.0;
  const double turn = cant_rad + g.search_rotation_rad;
  // The canted points as inclined_profile makes them (rail_inclination.hpp), without the copy.
  const double c = std::cos(turn), s = std::sin(turn);
  const auto& all = profile.points();
  std::span<const ProfilePoint> pts(all);
  auto y_of = [&](std::size_t i) { return c * pts[i].y_m - s * pts[i].z_m; };
  auto z_of = [&](std::size_t i) { return s * pts[i].y_m + c * pts[i].z_m; };
  if (face == RailFace::check) {
    // The face side only: the longest tail whose turned lateral coordinate increases (from the
    // highest point of the upright profile outwards, for a check rail without cant).
    std::size_t first = pts.size() - 1;
    while (first > 0 && c * pts[first - 1].y_m - s * pts[first - 1].z_m < c * pts[first].y_m - s * pts[first].z_m)
      --first;
    if (pts.size() - first < 3)
      throw std::invalid_argument(profile.source() + ": as a check rail, the profile has no working face at its "
                                  "outer (+y) side (its height must fall from its highest point outwards)");
    pts = pts.subspan(first);
  }
  for (std::size_t i = 1; i < pts.size(); ++i)
    if (!(y_of(i) > y_of(i - 1)))
      throw std::invalid_argument(profile.source() + ": inclined by " + std::to_string(cant_rad) +
                                  " rad the profile folds back in y at point " + std::to_string(i + 1) +
                                  " (a flank steeper than the cant allows)");
  g.step_m = step;
  g.cant_rad = turn;
  g.y0_m = y_of(0);
  const double y_end = y_of(pts.size() - 1);
  const int n = static_cast<int>(std::floor((y_end - g.y0_m) / step));
  g.z_m.resize(n + 1);
  // Linear between points, as Profile::z_at: the segment [j, j+1] with y_j <= y < y_j+1.
  std::size_t j = 0;
  for (int i = 0; i <= n; ++i) {
    const double y = g.y0_m + i * step;
    while (j + 2 < pts.size() && y_of(j + 1) <= y) ++j;
    const double ya = y_of(j), yb = y_of(j + 1), za = z_of(j), zb = z_of(j + 1);
    g.z_m[i] = y >= yb ? zb : za + (zb - za) * (y - ya) / (yb - ya);
  }
  g.slope.resize(n + 1);
  for (int i = 0; i <= n; ++i) {
    const int a = std::max(0, i - 1), b = std::min(n, i + 1);
    g.slope[i] = (g.z_m[b] - g.z_m[a]) / ((b - a) * step);
  }
  g.block_max_z_m.assign((g.z_m.size() + RailShape::kBlock - 1) / RailShape::kBlock, -INFINITY);
  for (std::size_t i = 0; i < g.z_m.size(); ++i)
    g.block_max_z_m[i / RailShape::kBlock] = std::max(g.block_max_z_m[i / RailShape::kBlock], g.z_m[i]);
  g.max_z_over_blocks = RangeMaxTable(g.block_max_z_m);
  g.max_z_over_points = RangeMaxTable(g.z_m);
  return g;
}

WheelSamples sample_wheel_back(const WheelsetContactSetup& s) {
  const Profile& p = s.wheel_profile;
  const auto& pts = p.points();
  // The flange top: the profile's lowest point on the flange side of the taping line.
  std::size_t tip = 0;
  for (std::size_t i = 0; i < pts.size() && pts[i].y_m <= 0; ++i)
    if (pts[i].z_m < pts[tip].z_m) tip = i;
  const double y_back = std::clamp(s.flange_back_pos_m, p.y_min(), pts[tip].y_m);
  const double z_back = p.z_at(y_back), y_tip = pts[tip].y_m, z_tip = pts[tip].z_m;
  WheelSamples w;
  const int n = static_cast<int>(std::ceil((z_back + s.back_face_height_m - z_tip) / s.grid_step_m));
  for (int i = 0; i <= n; ++i) {
    const double z = z_back + s.back_face_height_m - i * (z_back + s.back_face_height_m - z_tip) / n;
    double y = y_back;
    if (z < z_back) {  // on the flange back: bisection for z(y) = z between the back and the top
      double lo = y_back, hi = y_tip;
      for (int it = 0; it < 60; ++it) {
        const double mid = 0.5 * (lo + hi);
        (p.z_at(mid) > z ? lo : hi) = mid;
      }
      y = 0.5 * (lo + hi);
    }
    w.y_profile_m.push_back(y);
    w.e_m.push_back(0.5 * s.back_to_back_m + (y - s.flange_back_pos_m));
    w.h_m.push_back(z - s.nominal_radius_m);
  }
  index_blocks(w);
  return w;
}

RailGrid place_rail(const RailShape& shape, double origin_eta_m, double origin_z_m) {
  RailGrid g;
  g.search_rotation_rad = shape.search_rotation_rad;
  g.shape = &shape;
  g.step_m = shape.step_m;
  g.origin_eta_m = origin_eta_m;
  g.origin_z_m = origin_z_m;
  g.cant_rad = shape.cant_rad;
  g.eta0_m = origin_eta_m + shape.y0_m;
  return g;
}

WheelOnRail::WheelOnRail(const WheelSamples& w, const RailGrid& g, const SidePose& pose)
    : wheel(&w), rail(&g) {
  cr = std::cos(pose.roll_rad), sr = std::sin(pose.roll_rad), cy = std::cos(pose.yaw_rad);
  tan_yaw = std::tan(pose.yaw_rad), sin_yaw = std::sin(pose.yaw_rad);
  // Wheel point into the displaced rail's rest frame: P = o + R(-ρ)(W - o - u).
  cq = std::cos(pose.rail_roll_rad), sq = std::sin(pose.rail_roll_rad);
  ox = g.origin_eta_m + pose.rail_u_eta_m, oz = g.origin_z_m + pose.rail_u_z_m;
  inv_step = 1.0 / g.step_m;
  pose_eta = pose.eta_m, pose_z = pose.z_axle_m;
  last = g.last();
  // Only wheel samples that can lie over the rail: e is increasing, so two binary searches on
  // e against the rail grid's span (widened by what roll and rail motion can shift, 20 mm + |h|·|roll|).
  const double margin = 0.02 + 0.6 * (std::abs(sr) + std::abs(sq)) + w.max_abs_h_m * std::abs(sin_yaw) / cy;
  const double e_lo = (g.eta0_m - pose.eta_m) / cy - margin;
  const double e_hi = (g.eta0_m + g.step_m * last - pose.eta_m) / cy + margin;
  // (A check rail's grid runs over heights: every sample of the wheel's back is tried.)
  const bool sideways = g.search_rotation_rad != 0;
  j_begin = sideways ? std::size_t{0} : static_cast<std::size_t>(
      std::lower_bound(w.e_m.begin(), w.e_m.end(), e_lo) - w.e_m.begin());
  j_end = sideways ? w.e_m.size() : static_cast<std::size_t>(
      std::upper_bound(w.e_m.begin(), w.e_m.end(), e_hi) - w.e_m.begin());
}

void interpenetration(const WheelSamples& w, const RailGrid& g, const SidePose& pose,
                      std::vector<GapSample>& out) {
  out.clear();
  // Hot loop (every wheel, every step): no transcendental functions per sample; the arc
  // length and the slope angle are worked out by the patch code for the few samples in contact.
  const WheelOnRail map(w, g, pose);
  FarGapThinning thin;
  GapSample q;
  for (std::size_t j = map.j_begin; j < map.j_end; ++j)
    if (map.sample(j, q)) thin.add(q, out);
  thin.finish(out);
}

void complete_region(const RailGrid& g, std::span<GapSample> gap, std::size_t j0, std::size_t j1) {
  const double inv_step = 1.0 / g.step_m;
  const int last = g.last();
  const auto& slope = g.shape->slope;
  double s = 0;
  for (std::size_t j = j0; j < j1; ++j) {
    auto& q = gap[j];
    const double u = (q.eta_m - g.eta0_m) * inv_step;
    const double uc = u >= 0 ? std::min(u, double(last)) : 0.0;  // NaN -> 0, never an index
    const int k = std::min(static_cast<int>(uc), last - 1);
    const double t = std::clamp(uc - k, 0.0, 1.0);
    const double sl = slope[k] + t * (slope[k + 1] - slope[k]);
    q.cos_gamma = 1.0 / std::sqrt(1.0 + sl * sl);
    q.sin_gamma = sl * q.cos_gamma;
    if (j > j0) {
      const double de = q.eta_m - gap[j - 1].eta_m, dz = (q.z_m + q.d_m) - (gap[j - 1].z_m + gap[j - 1].d_m);
      s += std::sqrt(de * de + dz * dz);
    }
    q.s_m = s;
  }
}

}  // namespace vti::mbs
