#include "mbs/contact/patch_resampling.hpp"

#include <algorithm>
#include <cmath>

namespace vti::mbs {

namespace {

// dd/ds at point k: the derivative of the parabola through k and its two neighbours (one-sided
// at the ends), the secant where there are only two points.
double slope_at(std::span<const PatchSample> p, std::size_t k) {
  const std::size_t n = p.size();
  if (n < 2) return 0;
  if (n == 2) return (p[1].d_m - p[0].d_m) / (p[1].s_m - p[0].s_m);
  const std::size_t c = std::clamp<std::size_t>(k, 1, n - 2);  // the middle point of the parabola
  const double h0 = p[c].s_m - p[c - 1].s_m, h1 = p[c + 1].s_m - p[c].s_m;
  const double q0 = (p[c].d_m - p[c - 1].d_m) / h0, q1 = (p[c + 1].d_m - p[c].d_m) / h1;
  const double curvature = 2 * (q1 - q0) / (h0 + h1);  // d''
  const double centre_slope = (h1 * q0 + h0 * q1) / (h0 + h1);
  return centre_slope + curvature * (p[k].s_m - p[c].s_m);
}

struct Hermite {
  std::span<const PatchSample> p;
  std::span<const double> m;
  // d on segment [k, k+1] at s.
  double at(std::size_t k, double s) const {
    const double h = p[k + 1].s_m - p[k].s_m, t = (s - p[k].s_m) / h, t2 = t * t, t3 = t2 * t;
    return (2 * t3 - 3 * t2 + 1) * p[k].d_m + (t3 - 2 * t2 + t) * h * m[k] + (-2 * t3 + 3 * t2) * p[k + 1].d_m +
           (t3 - t2) * h * m[k + 1];
  }
  // Where d crosses zero on segment [k, k+1] (d changes sign between its ends): bisection to 1e-3 of it.
  double zero(std::size_t k) const {
    double lo = p[k].s_m, hi = p[k + 1].s_m;
    const bool rising = p[k].d_m <= 0;
    for (int it = 0; it < 10; ++it) {
      const double mid = 0.5 * (lo + hi);
      ((at(k, mid) > 0) == rising ? hi : lo) = mid;
    }
    return 0.5 * (lo + hi);
  }
};

}  // namespace

void resample_patch(std::span<const PatchSample> p, std::size_t inside_begin, std::size_t inside_end,
                    double end_margin_m, int cells, ResampledPatch& out) {
  out.samples.clear();
  out.cos_gamma.clear();
  out.sin_gamma.clear();
  thread_local std::vector<double> slopes;
  slopes.resize(p.size());
  for (std::size_t k = 0; k < p.size(); ++k) slopes[k] = slope_at(p, k);
  const Hermite curve{p, slopes};
  out.s_start_m = inside_begin > 0 ? curve.zero(inside_begin - 1) : p[inside_begin].s_m - end_margin_m;
  out.s_end_m = inside_end < p.size() ? curve.zero(inside_end - 1) : p[inside_end - 1].s_m + end_margin_m;
  const double width = (out.s_end_m - out.s_start_m) / cells;
  std::size_t k = 0;
  for (int i = 0; i < cells; ++i) {
    const double s = out.s_start_m + (i + 0.5) * width;
    while (k + 2 < p.size() && p[k + 1].s_m < s) ++k;
    double d = 0, t = 0;
    if (p.size() == 1) {
      d = p[0].d_m;
    } else {
      t = std::clamp((s - p[k].s_m) / (p[k + 1].s_m - p[k].s_m), 0.0, 1.0);
      d = curve.at(k, std::clamp(s, p[k].s_m, p[k + 1].s_m));
    }
    const PatchSample& a = p[k];
    const PatchSample& b = p.size() > 1 ? p[k + 1] : p[k];
    const double cg = a.cos_gamma + t * (b.cos_gamma - a.cos_gamma), sg = a.sin_gamma + t * (b.sin_gamma - a.sin_gamma);
    const double norm = 1 / std::sqrt(cg * cg + sg * sg);
    out.samples.push_back({s, d, a.A_1pm + t * (b.A_1pm - a.A_1pm)});
    out.cos_gamma.push_back(cg * norm);
    out.sin_gamma.push_back(sg * norm);
  }
}

}  // namespace vti::mbs
