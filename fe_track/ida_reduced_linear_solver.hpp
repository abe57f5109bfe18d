#pragma once
// IDA's Newton system for the track, solved through the n×n symmetric positive definite matrix
// instead of the 2n×2n one (solver.implicit.linear_solver: cholmod_reduced, docs/PHYSICS.md 1.2).
//
// ImplicitTrackSolver's residual F(y, ẏ) = [ẋ − v ; M v̇ + C v + K x − f − f_gap], y = [x; v],
// gives the Newton matrix J = ∂F/∂y + c_j ∂F/∂ẏ. For a dof with an ẋ = v row (every dof but
// the spring-only massless ones) the first block row reads c_j δx − δv = b_x, so
// δv = c_j δx − b_x, and the force rows become
//     A δx = b_f + (C + c_j M + C_gap) b_x,   A = K + c_j C + c_j² M + K_gap + c_j C_gap,
// (the usual effective stiffness of an implicit FE code). A spring-only massless dof (zero row
// of M and C) keeps δv = b_v from its placeholder row v = 0 and its force row in A with c_j
// weight 0 on its (absent) damping; a closed gap's damper on such a dof moves c·b_v to the
// right-hand side. A is factorised by CHOLMOD (simplicial LLᵀ, its symbolic analysis reused),
// one factor per set of closed gapped supports (docs/PHYSICS.md 1.3) as in Newmark. Simplicial,
// not supernodal: a track's A is nearly banded, its supernodes small, and with Debian's
// reference BLAS the supernodal factor took 36 ms and a solve 3.0 ms CPU at 21,820 dofs
// against 4 ms and 1.4 ms simplicial (vtisim bench track, same run).
//
// A SUNDIALS 6.4 direct linear solver (SUNLINEARSOLVER_DIRECT) on a placeholder SUNMatrix whose
// "Jacobian" evaluation only records c_j: IDA itself decides when to set up (its rule: c_j
// left the band of IDASetDeltaCjLSetup, a convergence failure, the first step), resets its
// Newton rate estimate after each setup, and scales a correction made with an out-of-date
// factor by 2/(1 + c_j/c_j,setup) (idaLsSolve). A setup finds the factor for c_j in a small
// cache (least recently used out) before it factorises: with IDA's step changes restricted to
// halving and doubling (ImplicitTrackSolver, ida_step: coupling) the same few c_j = α_k/h come
// back again and again (order 1 or 2, h = Δt/2^m), so a coupled run factorises a few times in
// all instead of at every change of h. Each cache slot keeps its CHOLMOD symbolic analysis.
// The set of closed gaps is the one of the iterate the residual was last evaluated at (IDA
// evaluates F at an iterate before it solves there), so every Newton step is exact for the
// piecewise-linear gap law.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>

#include "fe_track/force_balance_rows.hpp"
#include "fe_track/track_system.hpp"

namespace vti::fe {

class IdaReducedLinearSolver {
 public:
  // M, C, K and `rows` (the same matrices by rows) must outlive the solver; `spring_only` marks the massless dofs without a damper
  // (x algebraic, v = 0 placeholder), as ImplicitTrackSolver lays out its residual.
  // `cached_factors`: how many factors (c_j, closed gaps) are kept.
  IdaReducedLinearSolver(SUNContext ctx, const Eigen::SparseMatrix<double>& M,
                         const Eigen::SparseMatrix<double>& C, const Eigen::SparseMatrix<double>& K,
                         const std::vector<char>& spring_only, const ForceBalanceRows& rows,
                         const std::vector<GapSupport>& gaps,
                         int cached_factors = kDefaultCachedFactors);
  // Six: order 1 and 2 at h = Δt, Δt/2, Δt/4.
  static constexpr int kDefaultCachedFactors = 6;
  ~IdaReducedLinearSolver();
  IdaReducedLinearSolver(const IdaReducedLinearSolver&) = delete;
  IdaReducedLinearSolver& operator=(const IdaReducedLinearSolver&) = delete;

  // Attaches the solver to IDA (IDASetLinearSolver with the placeholder matrix, IDASetJacFn);
  // returns IDA's flag.
  int attach(void* ida_mem);
  // The residual's iterate: which gapped supports are closed at displacement x (n values).
  void note_gap_state(const double* x);

  long factorisations() const { return factorisations_; }
  long setups() const { return setups_; }          // IDA's setup calls
  long cache_hits() const { return cache_hits_; }  // setups served by a kept factor
  long solves() const { return solves_; }
  double factor_cpu_s() const { return factor_cpu_s_; }
  double solve_cpu_s() const { return solve_cpu_s_; }
  long nonzeros() const { return static_cast<long>(pattern_.nonZeros()); }
  const std::string& last_error() const { return last_error_; }

 private:
  struct Factor;
  int solve(const double* b, double* x);  // b = [b_x; b_v] in, x = [δx; δv] out (SUNLS_* flag)
  Factor& factor_for(double cj);           // for the current closed set
  static int ls_setup(SUNLinearSolver S, SUNMatrix);
  static int ls_solve(SUNLinearSolver S, SUNMatrix, N_Vector x, N_Vector b, double);
  static int record_cj(double t, double cj, N_Vector, N_Vector, N_Vector, SUNMatrix A, void*,
                       N_Vector, N_Vector, N_Vector);

  int n_ = 0;
  std::vector<char> spring_only_;
  std::vector<GapSupport> gaps_;
  const ForceBalanceRows& rows_;  // for (C + c_j M) b_x
  // K, C, M on one pattern (the union of theirs): A = K + c_j C + c_j² M.
  Eigen::SparseMatrix<double> pattern_;
  std::vector<double> k_on_, c_on_, m_on_;
  std::vector<long> gap_diag_;  // position of each gap dof's diagonal in pattern_
  std::vector<std::unique_ptr<Factor>> factors_;  // the cache, at most cached_factors_
  int cached_factors_ = kDefaultCachedFactors;
  std::uint64_t use_clock_ = 0;  // for least-recently-used eviction
  std::vector<char> closed_;     // at the residual's last iterate
  double cj_jacobian_ = 0;       // c_j of IDA's last Jacobian call (its setup follows)
  double cj_setup_ = 0;          // c_j of the last setup (0: none yet): solves use its factor
  Eigen::VectorXd rhs_, dx_;
  SUNLinearSolver ls_ = nullptr;
  SUNMatrix placeholder_ = nullptr;
  long factorisations_ = 0, solves_ = 0, setups_ = 0, cache_hits_ = 0;
  double factor_cpu_s_ = 0, solve_cpu_s_ = 0;
  std::string last_error_;
};

}  // namespace vti::fe
