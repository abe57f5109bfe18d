#include "fe_track/subcycling.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

namespace vti::fe {

double SubcyclingPartition::work_ratio() const {
  if (classes.empty()) return 1.0;
  const int K = levels();
  double updates = 0, total = 0;
  for (int k = 0; k <= K; ++k) {
    updates += classes[k].dofs * std::ldexp(1.0, K - k);
    total += classes[k].dofs * std::ldexp(1.0, K);
  }
  return total > 0 ? updates / total : 1.0;
}

double own_stable_step(double wk, double wc, double margin) {
  if (!(wk > 0)) return std::numeric_limits<double>::infinity();  // no stiffness of its own
  const double w = std::sqrt(wk), xi = wc / (2 * w);
  return margin * 2.0 / w * (std::sqrt(1 + xi * xi) - xi);
}

std::vector<double> own_stable_steps(const Eigen::VectorXd& m, const Eigen::SparseMatrix<double>& K,
                                     const Eigen::SparseMatrix<double>& C, double margin) {
  const int n = static_cast<int>(m.size());
  const Eigen::VectorXd s = m.cwiseSqrt().cwiseInverse();
  Eigen::VectorXd wk = Eigen::VectorXd::Zero(n), wc = Eigen::VectorXd::Zero(n);
  for (int c = 0; c < K.outerSize(); ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(K, c); it; ++it)
      wk[it.row()] += std::abs(it.value()) * s[it.row()] * s[it.col()];
  for (int c = 0; c < C.outerSize(); ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(C, c); it; ++it)
      wc[it.row()] += std::abs(it.value()) * s[it.row()] * s[it.col()];
  std::vector<double> own(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) own[i] = own_stable_step(wk[i], wc[i], margin);
  return own;
}

SubcyclingPartition subcycling_partition(const Eigen::VectorXd& m, const Eigen::SparseMatrix<double>& K,
                                         const Eigen::SparseMatrix<double>& C,
                                         const Eigen::VectorXi& node_of, double global_step_s,
                                         double max_step_s, double margin) {
  const int n = static_cast<int>(m.size());
  if (!(max_step_s > 0)) throw std::invalid_argument("subcycling: the coarsest step must be positive");
  const std::vector<double> own = own_stable_steps(m, K, C, margin);
  double h0 = global_step_s > 0 ? global_step_s : std::numeric_limits<double>::infinity();
  for (double h : own) h0 = std::min(h0, h);
  if (!std::isfinite(h0)) throw std::invalid_argument("subcycling: no dof has stiffness");
  h0 = std::min(h0, max_step_s);
  // Coarsest class: the largest 2^K h_0 ≤ max_step_s (1e-12: a ratio of exactly 2^K stays K).
  const int kmax = static_cast<int>(std::floor(std::log2(max_step_s / h0) + 1e-12));

  SubcyclingPartition p;
  p.base_step_s = h0;
  p.class_of.assign(static_cast<std::size_t>(n), 0);
  int top = 0;
  for (int i = 0; i < n; ++i) {
    const double r = own[i] / h0;
    const int k = std::isfinite(r) ? static_cast<int>(std::floor(std::log2(r) + 1e-12)) : kmax;
    p.class_of[i] = std::clamp(k, 0, kmax);
    top = std::max(top, p.class_of[i]);
  }
  // Graded classes: K̃-neighbours differ by at most one class (a step ratio of 2 at every
  // interface), by lowering the coarser side until it holds.
  for (bool changed = true; changed;) {
    changed = false;
    for (int c = 0; c < K.outerSize(); ++c)
      for (Eigen::SparseMatrix<double>::InnerIterator it(K, c); it; ++it) {
        int& ki = p.class_of[it.row()];
        const int kj = p.class_of[it.col()];
        if (ki > kj + 1) ki = kj + 1, changed = true;
      }
  }
  top = 0;
  for (int k : p.class_of) top = std::max(top, k);
  p.interface.assign(static_cast<std::size_t>(n), 0);
  for (int c = 0; c < K.outerSize(); ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(K, c); it; ++it)
      if (p.class_of[it.col()] < p.class_of[it.row()]) p.interface[it.row()] = 1;
  p.classes.resize(static_cast<std::size_t>(top) + 1);
  std::vector<std::set<int>> nodes(p.classes.size());
  for (int k = 0; k <= top; ++k) p.classes[k].step_s = std::ldexp(h0, k);
  for (int i = 0; i < n; ++i) {
    SubcyclingClass& c = p.classes[p.class_of[i]];
    ++c.dofs;
    c.interface_dofs += p.interface[i];
    if (node_of[i] >= 0) nodes[p.class_of[i]].insert(node_of[i]);
  }
  for (std::size_t k = 0; k < nodes.size(); ++k) p.classes[k].nodes = static_cast<int>(nodes[k].size());
  return p;
}

}  // namespace vti::fe
