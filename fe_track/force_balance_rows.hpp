// The rows of the track's force balance M a + C v + K x, stored row by row for the implicit
// integrators' per-step products (IDA's residual, the reduced solver's right-hand side, Newmark's
// right-hand side).
//
// Why: M, C and K are column-major (compressed sparse column), and a column-major product is a
// scatter: y += A(:, j) x_j column after column, one pass over y per matrix and a dependent
// store per entry. Stored by rows, a product is a gather (y_i = A(i, :) x, summed in a register),
// and M and K on one merged pattern share their index array, so M a + K x is one pass over the
// two matrices' memory instead of two. C (ballast dampers, a few per cent of K's entries) keeps
// its own rows: carried on the merged pattern it would add a mostly zero value per entry.
#pragma once

#include <vector>

#include <Eigen/SparseCore>

namespace vti::fe {

class ForceBalanceRows {
 public:
  ForceBalanceRows() = default;
  // M, C, K: the system's n × n matrices (any pattern; the rows keep their values exactly).
  ForceBalanceRows(const Eigen::SparseMatrix<double>& M, const Eigen::SparseMatrix<double>& C,
                   const Eigen::SparseMatrix<double>& K);

  int rows() const { return n_; }

  // Row i of M a (first) and K x (second), in one pass over the merged row.
  void mass_and_stiffness_row(int i, const double* a, const double* x, double& Ma,
                              double& Kx) const {
    double ma = 0, kx = 0;
    for (int p = mk_start_[i]; p < mk_start_[i + 1]; ++p) {
      const int j = mk_col_[p];
      ma += m_[p] * a[j];
      kx += k_[p] * x[j];
    }
    Ma = ma;
    Kx = kx;
  }

  // Row i of M a.
  double mass_row(int i, const double* a) const {
    double s = 0;
    for (int p = mk_start_[i]; p < mk_start_[i + 1]; ++p) s += m_[p] * a[mk_col_[p]];
    return s;
  }

  // Row i of (α M + β K) x + γ M v: Newmark's combination of its state (one pass).
  double combined_row(int i, double alpha, double beta, double gamma, const double* x,
                      const double* v) const {
    double s = 0;
    for (int p = mk_start_[i]; p < mk_start_[i + 1]; ++p) {
      const int j = mk_col_[p];
      s += (alpha * m_[p] + beta * k_[p]) * x[j] + gamma * m_[p] * v[j];
    }
    return s;
  }

  // Row i of C v.
  double damping_row(int i, const double* v) const {
    double s = 0;
    for (int p = c_start_[i]; p < c_start_[i + 1]; ++p) s += c_[p] * v[c_col_[p]];
    return s;
  }

 private:
  int n_ = 0;
  std::vector<int> mk_start_, mk_col_;  // merged pattern of M and K, by rows
  std::vector<double> m_, k_;           // M's and K's values on it (0 where one has no entry)
  std::vector<int> c_start_, c_col_;
  std::vector<double> c_;
};

}  // namespace vti::fe
