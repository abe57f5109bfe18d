#include "mbs/contact/semi_hertz.hpp"

#include <algorithm>
#include <cmath>

#include "mbs/contact/hertz.hpp"

namespace vti::mbs {

PatchStrips semi_hertz_patch(std::span<const InterpenetrationSample> samples, double s_start,
                             double s_end, double E_star, double* centre_s) {
  PatchStrips out;
  semi_hertz_patch(samples, s_start, s_end, E_star, out, centre_s);
  return out;
}

void semi_hertz_patch(std::span<const InterpenetrationSample> samples, double s_start, double s_end,
                      double E_star, PatchStrips& out, double* centre_s, bool interpolated_edges) {
  out.strips.clear();
  out.normal_force_N = out.a_m = out.b_m = out.loaded_width_m = 0;
  if (samples.empty() || !(s_end > s_start)) return;
  std::size_t imax = 0;
  for (std::size_t i = 1; i < samples.size(); ++i)
    if (samples[i].d_m > samples[imax].d_m) imax = i;
  const double delta = samples[imax].d_m;
  const double half_width = 0.5 * (s_end - s_start);
  const double A = samples[imax].A_1pm, B = delta / (half_width * half_width);
  const HertzShape shape = hertz_shape(A, B);
  const double kappa = std::max(1.0, 1.0 / shape.b_over_a) / (shape.eps_y * shape.K);
  const double cut = (1.0 - shape.eps_y) * delta;

  out.strips.reserve(samples.size());
  double force = 0, moment = 0;
  // h at the region's ends (d = 0 there) and at sample i.
  auto h_at = [&](std::ptrdiff_t i) {
    return i < 0 || i >= static_cast<std::ptrdiff_t>(samples.size()) ? -cut : samples[i].d_m - cut;
  };
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const double h = samples[i].d_m - cut;
    if (!(h > 0)) continue;
    // Strip i covers the half-way points to its neighbours, clipped to the region.
    double lo = i == 0 ? s_start : 0.5 * (samples[i - 1].s_m + samples[i].s_m);
    double hi = i + 1 == samples.size() ? s_end : 0.5 * (samples[i].s_m + samples[i + 1].s_m);
    double extent = hi - lo;
    if (interpolated_edges) {
      const auto k = static_cast<std::ptrdiff_t>(i);
      const double s_lo = i == 0 ? s_start : samples[i - 1].s_m, s_hi = i + 1 == samples.size() ? s_end : samples[i + 1].s_m;
      extent = 0;
      if (const double hp = h_at(k - 1); hp <= 0) {
        const double edge = samples[i].s_m - (samples[i].s_m - s_lo) * h / (h - hp);
        lo = samples[i].s_m - 0.5 * (samples[i].s_m - edge);
        extent += samples[i].s_m - edge;
      } else {
        extent += samples[i].s_m - lo;
      }
      if (const double hn = h_at(k + 1); hn <= 0) {
        const double edge = samples[i].s_m + (s_hi - samples[i].s_m) * h / (h - hn);
        hi = samples[i].s_m + 0.5 * (edge - samples[i].s_m);
        extent += edge - samples[i].s_m;
      } else {
        extent += hi - samples[i].s_m;
      }
    }
    ContactStrip st;
    st.y_m = samples[i].s_m;
    st.width_m = hi - lo;
    out.loaded_width_m += extent;
    st.a_m = std::sqrt(shape.eps_x / shape.eps_y * h / samples[i].A_1pm);
    st.p0_Pa = E_star * kappa * h / st.a_m;
    st.sample = static_cast<int>(i);
    const double f = 0.5 * M_PI * st.a_m * st.p0_Pa * st.width_m;
    force += f;
    moment += f * st.y_m;
    out.strips.push_back(st);
  }
  const double centre = force > 0 ? moment / force : samples[imax].s_m;
  for (auto& st : out.strips) st.y_m -= centre;
  if (centre_s) *centre_s = centre;
  out.normal_force_N = force;
  out.a_m = std::sqrt(shape.eps_x * delta / A);
  out.b_m = std::sqrt(shape.eps_y) * half_width;
}

}  // namespace vti::mbs
