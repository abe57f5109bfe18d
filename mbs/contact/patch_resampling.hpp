#pragma once
// The standard resolution's cut of one patch (docs/PHYSICS.md §4, "Discretisation"): the samples
// of a region and its two zero-crossing neighbours, whatever their spacing (every 0.1 mm sample
// of a 3-sample flange patch, or every n-th of a 22 mm tread patch), interpolated onto `cells`
// strips of equal width between the region's ends, so every patch is cut into the same number
// of strips whatever its width.
//
// The interpenetration d(s) is interpolated by cubic Hermite segments with the three-point
// slopes of non-uniform samples (exact for a parabola, so a Hertzian gap is reproduced from any
// three samples, and its ends, where d crosses zero, are found on the curve, not on the chord
// between the last sample inside and the first outside, which for a patch three samples wide
// cuts 2b short by a sample); the rolling curvature and the rail's normal linearly.
#include <span>
#include <vector>

#include "mbs/contact/semi_hertz.hpp"

namespace vti::mbs {

struct PatchSample {
  double s_m = 0, d_m = 0, A_1pm = 0;  // as InterpenetrationSample (d normal, > 0 inside)
  double cos_gamma = 1, sin_gamma = 0;  // the rail surface's normal there
};

struct ResampledPatch {
  std::vector<InterpenetrationSample> samples;  // `cells` midpoints of equal strips
  std::vector<double> cos_gamma, sin_gamma;     // per sample
  double s_start_m = 0, s_end_m = 0;            // where d crosses zero (the strips' outer edges)
};

// points: in s order; [inside_begin, inside_end) the region (d > 0 at its first and last), the
// others its neighbours outside (none when the region reaches the end of the grid: its end then
// lies end_margin_m beyond its last sample, as in the fine cut).
void resample_patch(std::span<const PatchSample> points, std::size_t inside_begin, std::size_t inside_end,
                    double end_margin_m, int cells, ResampledPatch& out);

}  // namespace vti::mbs
