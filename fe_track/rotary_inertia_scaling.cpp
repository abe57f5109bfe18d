#include "fe_track/rotary_inertia_scaling.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

#include "fe_track/subcycling.hpp"
#include "fe_track/track_model.hpp"

namespace vti::fe {

namespace {

// Row i's own step with mass mi and its neighbours at their current masses: ω² and 2ξω are
// a/m + b/sqrt(m) (a the diagonal, b the scaled off-diagonal sum), hence monotone in m.
struct RowSums {
  double ka = 0, kb = 0, ca = 0, cb = 0;
  double step(double mi, double margin) const {
    const double s = 1 / std::sqrt(mi);
    return own_stable_step(ka * s * s + kb * s, ca * s * s + cb * s, margin);
  }
};

RowSums row_sums(int i, const Eigen::VectorXd& m, const Eigen::SparseMatrix<double>& K,
                 const Eigen::SparseMatrix<double>& C) {
  RowSums r;  // K and C are symmetric: column i is row i
  for (Eigen::SparseMatrix<double>::InnerIterator it(K, i); it; ++it) {
    if (it.row() == i) r.ka += std::abs(it.value());
    else r.kb += std::abs(it.value()) / std::sqrt(m[it.row()]);
  }
  for (Eigen::SparseMatrix<double>::InnerIterator it(C, i); it; ++it) {
    if (it.row() == i) r.ca += std::abs(it.value());
    else r.cb += std::abs(it.value()) / std::sqrt(m[it.row()]);
  }
  return r;
}

}  // namespace

RotaryInertiaScaling scale_rotary_inertia(const Eigen::VectorXd& m0, const Eigen::SparseMatrix<double>& K,
                                          const Eigen::SparseMatrix<double>& C,
                                          const Eigen::VectorXi& kind_of, const Eigen::VectorXi& node_of,
                                          const RotaryInertiaSettings& settings, double margin,
                                          double ceiling_step_s) {
  const int n = static_cast<int>(m0.size());
  if (!(settings.target_step_s >= 0))
    throw std::invalid_argument("rotary-inertia scaling: the target step must be >= 0 s");
  if (!(settings.max_added_radius_of_gyration_m >= 0))
    throw std::invalid_argument("rotary-inertia scaling: the radius cap must be >= 0 m");
  RotaryInertiaScaling out;
  out.added = Eigen::VectorXd::Zero(n);
  const double inf = std::numeric_limits<double>::infinity();

  // Bending rotations and the translation bending with each (ry–uz, rz–uy) at the same node.
  std::map<std::pair<int, int>, int> dof_at;  // (node, kind) -> reduced dof
  for (int i = 0; i < n; ++i)
    if (node_of[i] >= 0 && kind_of[i] >= 0) dof_at[{node_of[i], kind_of[i]}] = i;
  std::vector<std::pair<int, int>> pairs;  // (rotation, translation)
  for (int i = 0; i < n; ++i) {
    const int k = kind_of[i];
    if (k != static_cast<int>(DofKind::ry) && k != static_cast<int>(DofKind::rz)) continue;
    const int partner = static_cast<int>(k == static_cast<int>(DofKind::ry) ? DofKind::uz : DofKind::uy);
    const auto t = dof_at.find({node_of[i], partner});
    if (t != dof_at.end()) pairs.emplace_back(i, t->second);
  }
  out.bending_rotations = static_cast<int>(pairs.size());

  auto min_over = [&](const std::vector<double>& h, bool rotation) {
    double v = inf;
    for (auto [r, t] : pairs) v = std::min(v, h[rotation ? r : t]);
    return v;
  };
  const std::vector<double> before = own_stable_steps(m0, K, C, margin);
  out.min_rotation_step_before_s = min_over(before, true);

  std::vector<char> bending(static_cast<std::size_t>(n), 0);
  for (auto [r, t] : pairs) bending[r] = 1;
  // No step above the ceiling pays: with subcycling the coarsest class; single-rate the
  // shortest own step of every dof that is not a bending rotation (recomputed every pass).
  auto ceiling = [&](const std::vector<double>& h) {
    if (ceiling_step_s > 0) return ceiling_step_s;
    double c = inf;
    for (int i = 0; i < n; ++i)
      if (!bending[i]) c = std::min(c, h[i]);
    return c;
  };
  Eigen::VectorXd m = m0;
  std::vector<char> capped(static_cast<std::size_t>(n), 0);
  if (settings.enabled && !pairs.empty()) {
    const double rcap2 = std::pow(settings.max_added_radius_of_gyration_m, 2);
    for (int pass = 0; pass < 12; ++pass) {
      ++out.passes;
      const std::vector<double> h = pass == 0 ? before : own_stable_steps(m, K, C, margin);
      double grew = 0;
      const double top = ceiling(h);
      for (auto [r, t] : pairs) {
        const double target =
            std::min(settings.target_step_s > 0 ? settings.target_step_s : h[t], top);
        if (!std::isfinite(target)) continue;
        const RowSums row = row_sums(r, m, K, C);
        if (row.step(m[r], margin) >= target) continue;
        double lo = m[r], hi = 2 * m[r];
        while (row.step(hi, margin) < target) {
          lo = hi, hi *= 2;
          if (hi > 1e12 * m0[r])
            throw std::invalid_argument(
                "rotary-inertia scaling: a rotation cannot reach the target step (its row is "
                "limited by its neighbours' masses, not by its own inertia): lower the target");
        }
        for (int it = 0; it < 60 && hi - lo > 1e-9 * hi; ++it) {
          const double mid = 0.5 * (lo + hi);
          (row.step(mid, margin) >= target ? hi : lo) = mid;
        }
        double J = hi;  // the upper end: the target holds
        if (rcap2 > 0 && J > m0[r] + rcap2 * m[t]) J = m0[r] + rcap2 * m[t], capped[r] = 1;
        if (J > m[r]) {
          grew = std::max(grew, J / m[r] - 1);
          m[r] = J;
        }
      }
      if (grew < 1e-3 || settings.target_step_s > 0) break;  // a fixed target: one pass holds
    }
  }

  const std::vector<double> after = own_stable_steps(m, K, C, margin);
  out.min_rotation_step_after_s = min_over(after, true);
  out.min_translation_step_after_s = min_over(after, false);
  for (auto [r, t] : pairs) {
    const double dJ = m[r] - m0[r];
    if (!(dJ > 0)) continue;
    out.added[r] = dJ;
    out.added_kgm2 += dJ;
    ++out.scaled_dofs;
    if (m[r] / m0[r] > out.max_factor) out.max_factor = m[r] / m0[r], out.max_factor_dof = r;
    out.max_added_radius_m = std::max(out.max_added_radius_m, std::sqrt(dJ / m[t]));
    out.capped_dofs += capped[r];
  }
  return out;
}

}  // namespace vti::fe
