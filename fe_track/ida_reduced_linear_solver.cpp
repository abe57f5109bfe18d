#include "fe_track/ida_reduced_linear_solver.hpp"

#include <cmath>
#include <ctime>
#include <stdexcept>

#include <fmt/format.h>
#include <ida/ida.h>
#include <ida/ida_ls.h>
#include <nvector/nvector_serial.h>

#include "fe_track/cholmod_llt.hpp"

namespace vti::fe {

namespace {
using SpMat = Eigen::SparseMatrix<double>;

double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// X's values on `pattern` (X's pattern a subset of it, both compressed CSC, rows sorted).
std::vector<double> values_on(const SpMat& pattern, const SpMat& X) {
  std::vector<double> out(static_cast<std::size_t>(pattern.nonZeros()), 0.0);
  for (int c = 0; c < pattern.outerSize(); ++c) {
    long p = pattern.outerIndexPtr()[c];
    for (SpMat::InnerIterator it(X, c); it; ++it) {
      while (pattern.innerIndexPtr()[p] != it.row()) ++p;
      out[static_cast<std::size_t>(p)] += it.value();
    }
  }
  return out;
}
}  // namespace

struct IdaReducedLinearSolver::Factor {
  CholmodLLT llt;               // analysed once, refactorised in place
  double cj = 0;                // the c_j it holds (0: none)
  std::vector<char> closed;     // the closed gaps it holds
  std::uint64_t last_use = 0;
  bool analysed = false;
};

// Two c_j are the same factor if they differ by round-off only (IDA's stop-time clamp scales a
// step by 1 − 4u); IDA's own band (IDASetDeltaCjLSetup) decides anything larger.
static bool same_cj(double a, double b) { return std::abs(a - b) <= 1e-9 * std::abs(b); }

IdaReducedLinearSolver::IdaReducedLinearSolver(SUNContext ctx, const SpMat& M, const SpMat& C,
                                               const SpMat& K, const std::vector<char>& spring_only,
                                               const ForceBalanceRows& rows,
                                               const std::vector<GapSupport>& gaps,
                                               int cached_factors)
    : n_(static_cast<int>(K.rows())), spring_only_(spring_only), gaps_(gaps), rows_(rows),
      cached_factors_(cached_factors) {
  if (cached_factors_ < 1)
    throw std::invalid_argument("IDA (linear_solver cholmod_reduced): at least one cached factor");
  // The elimination needs the spring-only dofs' columns of M and C empty (a zero diagonal of
  // a positive semi-definite matrix empties its row and column).
  for (const SpMat* X : {&M, &C})
    for (int c = 0; c < n_; ++c)
      if (spring_only_[c])
        for (SpMat::InnerIterator it(*X, c); it; ++it)
          if (it.value() != 0)
            throw std::invalid_argument(fmt::format(
                "IDA (linear_solver cholmod_reduced): dof {} has no mass and no damping of its "
                "own but a {} coupling to dof {} ({:.6g}): M and C must be positive "
                "semi-definite", c, X == &M ? "mass" : "damping", it.row(), it.value()));
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(static_cast<std::size_t>(K.nonZeros() + C.nonZeros() + M.nonZeros()) + gaps.size());
  for (const SpMat* X : {&K, &C, &M})
    for (int c = 0; c < n_; ++c)
      for (SpMat::InnerIterator it(*X, c); it; ++it) t.emplace_back(it.row(), c, 0.0);
  for (const GapSupport& g : gaps) t.emplace_back(g.dof, g.dof, 0.0);
  pattern_.resize(n_, n_);
  pattern_.setFromTriplets(t.begin(), t.end());
  pattern_.makeCompressed();
  k_on_ = values_on(pattern_, K);
  c_on_ = values_on(pattern_, C);
  m_on_ = values_on(pattern_, M);
  for (const GapSupport& g : gaps) {
    long pos = pattern_.outerIndexPtr()[g.dof];
    while (pattern_.innerIndexPtr()[pos] != g.dof) ++pos;
    gap_diag_.push_back(pos);
  }
  closed_.assign(gaps.size(), 0);
  rhs_ = dx_ = Eigen::VectorXd::Zero(n_);

  ls_ = SUNLinSolNewEmpty(ctx);
  placeholder_ = SUNMatNewEmpty(ctx);
  if (!ls_ || !placeholder_) throw std::runtime_error("IDA: cannot create the reduced linear solver");
  ls_->content = this;
  ls_->ops->gettype = [](SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; };
  ls_->ops->getid = [](SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; };
  ls_->ops->setup = &IdaReducedLinearSolver::ls_setup;
  ls_->ops->solve = &IdaReducedLinearSolver::ls_solve;
  ls_->ops->free = [](SUNLinearSolver) { return 0; };  // the destructor frees it
  // The placeholder stands for A = K + c_j C + c_j² M: IDA zeroes it before each "Jacobian"
  // evaluation (nothing to do) and hands it to setup and solve, which use the factors.
  placeholder_->content = this;
  placeholder_->ops->getid = [](SUNMatrix) { return SUNMATRIX_CUSTOM; };
  placeholder_->ops->zero = [](SUNMatrix) { return 0; };
}

IdaReducedLinearSolver::~IdaReducedLinearSolver() {
  if (ls_) SUNLinSolFreeEmpty(ls_);
  if (placeholder_) SUNMatFreeEmpty(placeholder_);
}

int IdaReducedLinearSolver::attach(void* ida_mem) {
  int flag = IDASetLinearSolver(ida_mem, ls_, placeholder_);
  if (flag == IDALS_SUCCESS) flag = IDASetJacFn(ida_mem, &IdaReducedLinearSolver::record_cj);
  return flag;
}

int IdaReducedLinearSolver::record_cj(double, double cj, N_Vector, N_Vector, N_Vector, SUNMatrix A,
                                      void*, N_Vector, N_Vector, N_Vector) {
  static_cast<IdaReducedLinearSolver*>(A->content)->cj_jacobian_ = cj;
  return 0;
}

void IdaReducedLinearSolver::note_gap_state(const double* x) {
  for (std::size_t i = 0; i < gaps_.size(); ++i)
    closed_[i] = gaps_[i].closed(x[gaps_[i].dof]) ? 1 : 0;
}

IdaReducedLinearSolver::Factor& IdaReducedLinearSolver::factor_for(double cj) {
  ++use_clock_;
  Factor* lru = nullptr;
  for (auto& f : factors_) {
    if (f->cj > 0 && same_cj(f->cj, cj) && f->closed == closed_) {
      f->last_use = use_clock_;
      return *f;
    }
    if (!lru || f->last_use < lru->last_use) lru = f.get();
  }
  // A miss: a new slot while the cache has room, else the least recently used one, whose
  // symbolic analysis (the same pattern) is kept.
  Factor* f = lru;
  if (static_cast<int>(factors_.size()) < cached_factors_) {
    factors_.push_back(std::make_unique<Factor>());
    f = factors_.back().get();
  }
  const double c0 = thread_cpu_s();
  SpMat A = pattern_;
  double* a = A.valuePtr();
  for (std::size_t p = 0; p < k_on_.size(); ++p) a[p] = k_on_[p] + cj * (c_on_[p] + cj * m_on_[p]);
  for (std::size_t i = 0; i < gaps_.size(); ++i)
    if (closed_[i])
      a[gap_diag_[i]] += gaps_[i].k_N_per_m + (spring_only_[gaps_[i].dof] ? 0.0 : cj * gaps_[i].c_Ns_per_m);
  if (!f->analysed) f->llt.analyzePattern(A);  // a new slot: once (one pattern for all)
  f->analysed = true;
  f->cj = 0;
  f->closed = closed_;
  f->llt.factorize(A);
  if (f->llt.info() != Eigen::Success)
    throw std::runtime_error(
        "K + c_j C + c_j² M is not positive definite (a negative mass, damping or stiffness "
        "in M, C, K, or a track free to move as a rigid body?)");
  f->cj = cj;
  f->last_use = use_clock_;
  ++factorisations_;
  factor_cpu_s_ += thread_cpu_s() - c0;
  return *f;
}

int IdaReducedLinearSolver::ls_setup(SUNLinearSolver S, SUNMatrix) {
  auto& self = *static_cast<IdaReducedLinearSolver*>(S->content);
  const double cj = self.cj_jacobian_;
  if (!(cj > 0)) {
    self.last_error_ = "IDA set up the linear solver without a positive c_j";
    return SUNLS_PACKAGE_FAIL_UNREC;
  }
  ++self.setups_;
  const long before = self.factorisations_;
  try {
    self.factor_for(cj);
  } catch (const std::exception& e) {
    self.last_error_ = e.what();
    return SUNLS_PACKAGE_FAIL_UNREC;
  }
  if (self.factorisations_ == before) ++self.cache_hits_;
  self.cj_setup_ = cj;
  return SUNLS_SUCCESS;
}

int IdaReducedLinearSolver::solve(const double* b, double* x) {
  const double cj = cj_setup_;  // IDA scales the result for its current c_j (idaLsSolve)
  if (!(cj > 0)) {
    last_error_ = "IDA solved before it set up the linear solver";
    return SUNLS_PACKAGE_FAIL_UNREC;
  }
  Factor* f = nullptr;
  try {
    f = &factor_for(cj);  // the closed set may have changed since the setup
  } catch (const std::exception& e) {
    last_error_ = e.what();
    return SUNLS_PACKAGE_FAIL_UNREC;
  }
  const double c0 = thread_cpu_s();
  const int n = n_;
  const double* bx = b;
  const double* bv = b + n;
  // A δx = b_f + (C + c_j M) b_x + closed gaps' dampers (header), the product by rows
  // (fe_track/force_balance_rows.hpp). A spring-only dof's column of C and M is empty
  // (checked at construction), so its b_x, a placeholder row's, enters nothing.
  double* rhs = rhs_.data();
  for (int i = 0; i < n; ++i)
    rhs[i] = (spring_only_[i] ? bx[i] : bv[i]) + rows_.damping_row(i, bx) +
             cj * rows_.mass_row(i, bx);
  for (std::size_t k = 0; k < gaps_.size(); ++k) {
    if (!closed_[k]) continue;
    const int d = gaps_[k].dof;
    rhs[d] += spring_only_[d] ? -gaps_[k].c_Ns_per_m * bv[d] : gaps_[k].c_Ns_per_m * bx[d];
  }
  if (!f->llt.solve_into(rhs, dx_.data())) {
    last_error_ = "CHOLMOD could not solve (out of memory)";
    return SUNLS_PACKAGE_FAIL_UNREC;
  }
  // δv = c_j δx − b_x on differential rows, b_v on the placeholders.
  double sum = 0;  // NaN or Inf anywhere makes it non-finite
  for (int i = 0; i < n; ++i) {
    x[n + i] = spring_only_[i] ? b[n + i] : cj * dx_[i] - b[i];
    x[i] = dx_[i];
    sum += x[i] + x[n + i];
  }
  ++solves_;
  solve_cpu_s_ += thread_cpu_s() - c0;
  if (!std::isfinite(sum)) return SUNLS_PACKAGE_FAIL_REC;
  return SUNLS_SUCCESS;
}

int IdaReducedLinearSolver::ls_solve(SUNLinearSolver S, SUNMatrix, N_Vector x, N_Vector b,
                                     double) {
  auto& self = *static_cast<IdaReducedLinearSolver*>(S->content);
  return self.solve(N_VGetArrayPointer(b), N_VGetArrayPointer(x));
}

}  // namespace vti::fe
