// A CHOLMOD Cholesky factor (Eigen's CholmodSimplicialLLT) whose solve reuses its workspace.
//
// Why: Eigen's solve() calls cholmod_solve, which allocates the solution and CHOLMOD's
// workspace at every call; for a track of 20k dofs those are blocks above malloc's mmap
// threshold, so each solve also paid fresh pages (page faults, zeroing). The implicit
// integrators solve once or twice per coupling step with a factor kept for the whole run;
// cholmod_solve2 keeps the solution and workspace between calls (CHOLMOD user guide,
// "cholmod_solve2").
#pragma once

#include <Eigen/CholmodSupport>

namespace vti::fe {

class CholmodLLT : public Eigen::CholmodSimplicialLLT<Eigen::SparseMatrix<double>, Eigen::Lower> {
 public:
  CholmodLLT() = default;
  CholmodLLT(const CholmodLLT&) = delete;
  CholmodLLT& operator=(const CholmodLLT&) = delete;
  ~CholmodLLT();

  // x = A⁻¹ b for the factorised A (n values each; x and b may not overlap). False if CHOLMOD
  // failed (out of memory).
  bool solve_into(const double* b, double* x);

 private:
  cholmod_dense* x_ = nullptr;  // CHOLMOD's solution and workspace, kept between calls
  cholmod_dense* y_ = nullptr;
  cholmod_dense* e_ = nullptr;
};

}  // namespace vti::fe
