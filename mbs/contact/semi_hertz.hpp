#pragma once
// Semi-Hertzian normal problem (Ayasse & Chollet, VSD 43(3), 2005; docs/PHYSICS.md §4), with a
// Hertz-equivalent correction that makes it exact on Hertzian geometry.
//
// Input: the virtual interpenetration d(s) of the undeformed profiles across one connected
// region (s: lateral arc length in the contact plane), the rolling-direction relative
// curvature A(s) = 1/(2 R_x) of every sample, and the ends of the region (d = 0).
// Steps:
//  1. δ = max d; the equivalent lateral curvature B = δ / (W/2)² from the region width W and
//     A at the maximum give the Hertz ellipse shape (hertz.hpp: ε_x, ε_y, K, b/a).
//  2. The contact strips are where h = d - (1 - ε_y) δ > 0 (Hertz: exactly |y| < b).
//  3. Each strip has its own half-length from its curvature and interpenetration,
//     a_i = sqrt((ε_x/ε_y) h_i / A_i) (Hertz: a sqrt(1 - y²/b²)),
//  4. and the semi-elliptic peak pressure p0_i = E* κ h_i / a_i with
//     κ = max(1, a/b) / (ε_y K(e)) (Hertz: p0 sqrt(1 - y²/b²)).
//  5. N = Σ (π/2) a_i p0_i w_i.
// On a non-elliptic region the strips follow the real interpenetration: the multi-lobed,
// conformal and S&C contacts Hertz cannot represent.
#include <span>

#include "mbs/contact/contact_strips.hpp"

namespace vti::mbs {

struct InterpenetrationSample {
  double s_m = 0;     // lateral arc length in the contact plane (increasing)
  double d_m = 0;     // normal interpenetration, > 0 inside the region
  double A_1pm = 0;   // 1 / (2 R_x), R_x the rolling radius in the normal plane
};

// samples: the points of one region (d > 0, except in the gaps of merged regions, which carry no
// strip: wheelset_contact_model.cpp), s_start/s_end: where d crosses zero at its ends.
// Strips come out in the order of the samples; strip.y_m is s - (force-weighted centre),
// and the centre is returned in centre_s_m.
PatchStrips semi_hertz_patch(std::span<const InterpenetrationSample> samples, double s_start_m,
                             double s_end_m, double E_star_Pa, double* centre_s_m = nullptr);
// The same into `out` (its strips replaced), reusing its buffer: the per-step contact allocates none.
// interpolated_edges (the standard resolution's few strips, docs/PHYSICS.md §4, "Discretisation"):
// a strip next to an unloaded sample (h <= 0) ends where h crosses zero between the two (linear),
// and carries the load of that end piece by the trapezoid rule, half its width at its sample's h
// (the strip's load (π/2) a p0 = (π/2) E* κ h is linear in h); else each strip reaches half-way
// to its neighbours, which on a coarse cut puts up to half a strip too much or too little at
// each edge.
void semi_hertz_patch(std::span<const InterpenetrationSample> samples, double s_start_m, double s_end_m,
                      double E_star_Pa, PatchStrips& out, double* centre_s_m = nullptr,
                      bool interpolated_edges = false);

}  // namespace vti::mbs
