#include "fe_track/implicit_track_solver.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <ctime>

#include <fmt/format.h>
#include <ida/ida.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include "fe_track/force_balance_rows.hpp"
#include "fe_track/ida_reduced_linear_solver.hpp"
#include "fe_track/serial_vector_ops.hpp"
#include "fe_track/solver_errors.hpp"

namespace vti::fe {

using SpMat = Eigen::SparseMatrix<double>;
using Vec = Eigen::VectorXd;
using MapV = Eigen::Map<Vec>;
using CMapV = Eigen::Map<const Vec>;

struct ImplicitTrackSolver::Impl {
  int n = 0;
  const SpMat *M = nullptr, *C = nullptr, *K = nullptr;  // the system's
  std::vector<char> spring_only;  // massless dof without damper: x algebraic, v = 0
  struct Gap {
    GapSupport support;   // the system's force law and Jacobian
    int slot;             // the residual row of its force balance
    long pk, pc;          // Jacobian entries (x column, v column) in that row
  };
  std::vector<Gap> gaps;
  // Newton matrix J = B + c_j·A on a fixed CSC pattern (jac_ptr, jac_idx).
  std::vector<sunindextype> jac_ptr, jac_idx;
  std::vector<double> jac_a, jac_b;
  // The loads ramp over a coupling step (track_solver.hpp): f(t) = f0 + (f1 − f0)·w(t),
  // w = (t − ta)/(tb − ta) clamped to [0, 1]; f0 the loads reached by the last step. f(t) is
  // continuous, so IDA's BDF history stays valid across steps and no IDAReInit is needed.
  Vec f0, f1;
  ForceBalanceRows rows;  // M, C, K by rows for the residual
  double ta = 0, tb = 0;
  bool need_ic = false;
  // Step control `coupling`: the largest step set (0: none yet) and whether the next IDASolve
  // is the first after an (re)initialisation, where IDASetInitStep applies.
  double max_step = 0;
  bool fresh_start = true;
  // KLU's work, counted by wrapping its setup (numeric factorisation) and solve.
  long factorisations = 0, solves = 0;
  double factor_cpu_s = 0, solve_cpu_s = 0;
  SUNLinearSolver klu = nullptr;  // the KLU solver that LS (a counting decorator) forwards to
  std::unique_ptr<IdaReducedLinearSolver> reduced;  // linear_solver cholmod_reduced, instead

  SUNContext ctx = nullptr;
  void* ida = nullptr;
  N_Vector y = nullptr, yp = nullptr, id = nullptr, atol = nullptr;
  double rtol = 0;
  SUNMatrix J = nullptr;
  SUNLinearSolver LS = nullptr;
  std::string last_error;

  ~Impl() {
    if (ida) IDAFree(&ida);
    reduced.reset();
    if (LS) SUNLinSolFreeEmpty(LS);
    if (klu) SUNLinSolFree(klu);
    if (J) SUNMatDestroy(J);
    for (N_Vector* v : {&y, &yp, &id, &atol})
      if (*v) N_VDestroy(*v);
    if (ctx) SUNContext_Free(&ctx);
  }

  double load_weight(double t) const {
    const double span = tb - ta;
    return span > 0 ? std::clamp((t - ta) / span, 0.0, 1.0) : 1.0;
  }

  static int residual(realtype t, N_Vector yy, N_Vector ypv, N_Vector rr, void* user) {
    auto& s = *static_cast<Impl*>(user);
    const int n = s.n;
    const double* y = N_VGetArrayPointer(yy);
    const double* yd = N_VGetArrayPointer(ypv);
    double* r = N_VGetArrayPointer(rr);
    const double* x = y;
    const double* v = y + n;
    const double* xd = yd;
    const double* vd = yd + n;
    const double w = s.load_weight(t);
    // One pass over the rows (fe_track/force_balance_rows.hpp): M v̇ + K x on the merged
    // pattern, C v, and the ramped load f0 + w (f1 − f0) of section 6.
    double sum = 0;  // NaN or Inf anywhere makes it non-finite
    for (int i = 0; i < n; ++i) {
      double Mvd, Kx;
      s.rows.mass_and_stiffness_row(i, vd, x, Mvd, Kx);
      const double load = s.f0[i] + w * (s.f1[i] - s.f0[i]);
      const double force = Mvd + s.rows.damping_row(i, v) + Kx - load;
      if (s.spring_only[i]) {
        r[i] = force;
        r[n + i] = v[i];
      } else {
        r[i] = xd[i] - v[i];
        r[n + i] = force;
      }
      sum += r[i] + r[n + i];
    }
    // Voided sleepers (docs/PHYSICS.md 1.3): the ballast force, upwards while the gap is closed.
    for (const Gap& g : s.gaps) {
      const int d = g.support.dof;
      r[g.slot] -= g.support.force_N(x[d], v[d]);
      sum += r[g.slot];
    }
    if (s.reduced) s.reduced->note_gap_state(y);  // the iterate IDA solves at next
    if (!std::isfinite(sum)) return 1;  // recoverable: IDA cuts the step
    return 0;
  }

  static int error_weights(N_Vector y, N_Vector ewt, void* user) {
    auto& s = *static_cast<Impl*>(user);
    return vti::fe::error_weights(y, ewt, s.rtol, s.atol);
  }

  static int jacobian(realtype, realtype cj, N_Vector yy, N_Vector, N_Vector, SUNMatrix Jm,
                      void* user, N_Vector, N_Vector, N_Vector) {
    auto& s = *static_cast<Impl*>(user);
    // IDA zeroes the matrix (pattern included) before calling: write pattern and values.
    std::memcpy(SUNSparseMatrix_IndexPointers(Jm), s.jac_ptr.data(),
                s.jac_ptr.size() * sizeof(sunindextype));
    std::memcpy(SUNSparseMatrix_IndexValues(Jm), s.jac_idx.data(),
                s.jac_idx.size() * sizeof(sunindextype));
    double* d = SUNSparseMatrix_Data(Jm);
    const std::size_t nnz = s.jac_a.size();
    for (std::size_t p = 0; p < nnz; ++p) d[p] = s.jac_b[p] + cj * s.jac_a[p];
    const double* y = N_VGetArrayPointer(yy);
    for (const Gap& g : s.gaps) {
      const double x = y[g.support.dof];
      d[g.pk] += g.support.stiffness_N_per_m(x);
      d[g.pc] += g.support.damping_Ns_per_m(x);
    }
    return 0;
  }

  // The counting decorator around KLU: every setup is one numeric factorisation (KLU reuses its
  // symbolic analysis after the first, SUNLinSol_KLU's refactor path).
  static Impl& owner(SUNLinearSolver S) { return *static_cast<Impl*>(S->content); }
  static SUNLinearSolver_Type ls_type(SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; }
  static SUNLinearSolver_ID ls_id(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }
  static int ls_initialize(SUNLinearSolver S) { return SUNLinSolInitialize(owner(S).klu); }
  static int ls_setup(SUNLinearSolver S, SUNMatrix A) {
    Impl& s = owner(S);
    const double c0 = cpu_seconds();
    const int flag = SUNLinSolSetup(s.klu, A);
    s.factor_cpu_s += cpu_seconds() - c0;
    ++s.factorisations;
    return flag;
  }
  static int ls_solve(SUNLinearSolver S, SUNMatrix A, N_Vector x, N_Vector b, realtype tol) {
    Impl& s = owner(S);
    const double c0 = cpu_seconds();
    const int flag = SUNLinSolSolve(s.klu, A, x, b, tol);
    s.solve_cpu_s += cpu_seconds() - c0;
    ++s.solves;
    return flag;
  }
  static sunindextype ls_lastflag(SUNLinearSolver S) { return SUNLinSolLastFlag(owner(S).klu); }
  static int ls_free(SUNLinearSolver) { return 0; }  // the Impl frees both

  static double cpu_seconds() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
  }

  void build_jacobian_pattern();  // KLU's J on a fixed CSC pattern

  static void error_handler(int code, const char* module, const char* function, char* msg,
                            void* user) {
    auto& s = *static_cast<Impl*>(user);
    s.last_error = fmt::format("{} {} (code {}): {}", module, function, code, msg);
  }
};

namespace {
void check(int flag, const char* what) {
  if (flag < 0) throw SolverFailure(fmt::format("IDA set-up failed in {} (flag {})", what, flag));
}
}  // namespace

void ImplicitTrackSolver::Impl::build_jacobian_pattern() {
  Impl& s = *this;
  const int n = s.n;
  // Jacobian pattern: entries pushed with their (c_j coefficient, constant) pair.
  std::vector<Eigen::Triplet<double>> ta, tb;
  auto put = [&](int r, int c, double a, double b) {
    ta.emplace_back(r, c, a);
    tb.emplace_back(r, c, b);
  };
  for (int col = 0; col < n; ++col) {
    for (SpMat::InnerIterator it(*s.K, col); it; ++it) {
      const int i = static_cast<int>(it.row());
      put(s.spring_only[i] ? i : n + i, col, 0, it.value());
    }
    for (SpMat::InnerIterator it(*s.C, col); it; ++it) {
      const int i = static_cast<int>(it.row());
      put(s.spring_only[i] ? i : n + i, n + col, 0, it.value());
    }
    for (SpMat::InnerIterator it(*s.M, col); it; ++it) {
      const int i = static_cast<int>(it.row());
      if (!s.spring_only[i]) put(n + i, n + col, it.value(), 0);
    }
  }
  for (int i = 0; i < n; ++i) {
    if (s.spring_only[i]) {
      put(n + i, n + i, 0, 1);  // v_i = 0
      put(i, i, 0, 0);
    } else {
      put(i, i, 1, 0);       // c_j·ẋ_i
      put(i, n + i, 0, -1);  // −v_i
      put(n + i, i, 0, 0);
      put(n + i, n + i, 0, 0);
    }
  }
  for (const Gap& g : s.gaps) {
    put(g.slot, g.support.dof, 0, 0);
    put(g.slot, n + g.support.dof, 0, 0);
  }
  SpMat A(2 * n, 2 * n), B(2 * n, 2 * n);
  A.setFromTriplets(ta.begin(), ta.end());
  B.setFromTriplets(tb.begin(), tb.end());
  A.makeCompressed();
  B.makeCompressed();
  const long nnz = A.nonZeros();
  s.jac_ptr.assign(A.outerIndexPtr(), A.outerIndexPtr() + 2 * n + 1);
  s.jac_idx.assign(A.innerIndexPtr(), A.innerIndexPtr() + nnz);
  s.jac_a.assign(A.valuePtr(), A.valuePtr() + nnz);
  s.jac_b.assign(B.valuePtr(), B.valuePtr() + nnz);
  auto entry = [&](int r, int c) -> long {
    const auto* b = s.jac_idx.data() + s.jac_ptr[c];
    const auto* e = s.jac_idx.data() + s.jac_ptr[c + 1];
    const auto* it = std::lower_bound(b, e, static_cast<sunindextype>(r));
    return static_cast<long>(it - s.jac_idx.data());
  };
  for (auto& g : s.gaps) {
    g.pk = entry(g.slot, g.support.dof);
    g.pc = entry(g.slot, n + g.support.dof);
  }
}

ImplicitTrackSolver::ImplicitTrackSolver(const TrackSystem& system, const ImplicitSettings& settings)
    : TrackSolver(system), settings_(settings), impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  const int n = s.n = system.dof_count();
  if (!(settings.rtol > 0) || !(settings.atol_m > 0) || !(settings.atol_m_per_s > 0))
    throw std::invalid_argument("implicit solver: rtol, atol_m and atol_m_per_s must be > 0");
  s.M = &system.M();
  s.C = &system.C();
  s.K = &system.K();
  const Vec cdiag = s.C->diagonal();
  const std::vector<char>& massless = system.massless();
  s.spring_only.assign(n, 0);
  for (int i = 0; i < n; ++i) s.spring_only[i] = massless[i] && !(cdiag[i] > 0);

  for (const GapSupport& g : system.gaps())
    s.gaps.push_back({g, s.spring_only[g.dof] ? g.dof : n + g.dof, -1, -1});

  s.f0 = s.f1 = Vec::Zero(n);
  s.rows = ForceBalanceRows(*s.M, *s.C, *s.K);
  check(SUNContext_Create(nullptr, &s.ctx), "SUNContext_Create");
  s.y = N_VNew_Serial(2 * n, s.ctx);
  s.yp = N_VNew_Serial(2 * n, s.ctx);
  s.id = N_VNew_Serial(2 * n, s.ctx);
  s.atol = N_VNew_Serial(2 * n, s.ctx);
  if (!s.y || !s.yp || !s.id || !s.atol) throw SolverFailure("IDA: cannot allocate vectors");
  // IDA's predictor and error estimate combine up to 4 history vectors of 2n values: fused,
  // each combination is one pass over memory instead of one per term (IDA clones y's ops).
  check(N_VEnableFusedOps_Serial(s.y, SUNTRUE), "N_VEnableFusedOps_Serial");
  // The per-step operations compiled with optimisation, bit-identical to the library's, which
  // Debian builds unoptimised (fe_track/serial_vector_ops.hpp).
  for (N_Vector v : {s.y, s.yp, s.id, s.atol}) use_compiled_serial_ops(v);
  double* idp = N_VGetArrayPointer(s.id);
  double* at = N_VGetArrayPointer(s.atol);
  for (int i = 0; i < n; ++i) {
    idp[i] = s.spring_only[i] ? 0.0 : 1.0;
    idp[n + i] = massless[i] ? 0.0 : 1.0;
    at[i] = settings.atol_m;
    at[n + i] = settings.atol_m_per_s;
  }
  for (int i = 0; i < 2 * n; ++i) n_algebraic_ += idp[i] == 0.0;
  N_VConst(0.0, s.y);
  N_VConst(0.0, s.yp);

  s.ida = IDACreate(s.ctx);
  if (!s.ida) throw SolverFailure("IDACreate failed");
  check(IDASetErrHandlerFn(s.ida, &Impl::error_handler, &s), "IDASetErrHandlerFn");
  check(IDAInit(s.ida, &Impl::residual, 0.0, s.y, s.yp), "IDAInit");
  // rtol |y| + atol as IDASVtolerances would weigh it, in one pass (serial_vector_ops.hpp).
  s.rtol = settings.rtol;
  check(IDAWFtolerances(s.ida, &Impl::error_weights), "IDAWFtolerances");
  check(IDASetUserData(s.ida, &s), "IDASetUserData");
  check(IDASetMaxOrd(s.ida, 2), "IDASetMaxOrd");
  check(IDASetMaxNumSteps(s.ida, settings.max_num_steps), "IDASetMaxNumSteps");
  check(IDASetId(s.ida, s.id), "IDASetId");
  if (settings.linear_solver == IdaLinearSolver::klu) {
    s.build_jacobian_pattern();
    const auto nnz = static_cast<sunindextype>(s.jac_idx.size());
    s.J = SUNSparseMatrix(2 * n, 2 * n, nnz, CSC_MAT, s.ctx);
    s.klu = SUNLinSol_KLU(s.y, s.J, s.ctx);
    s.LS = SUNLinSolNewEmpty(s.ctx);
    if (!s.J || !s.klu || !s.LS)
      throw SolverFailure("IDA: cannot create the sparse matrix or KLU solver");
    s.LS->content = &s;
    s.LS->ops->gettype = &Impl::ls_type;
    s.LS->ops->getid = &Impl::ls_id;
    s.LS->ops->initialize = &Impl::ls_initialize;
    s.LS->ops->setup = &Impl::ls_setup;
    s.LS->ops->solve = &Impl::ls_solve;
    s.LS->ops->lastflag = &Impl::ls_lastflag;
    s.LS->ops->free = &Impl::ls_free;
    check(IDASetLinearSolver(s.ida, s.LS, s.J), "IDASetLinearSolver");
    check(IDASetJacFn(s.ida, &Impl::jacobian), "IDASetJacFn");
  } else {
    // IDA's default δ for keeping a Newton matrix is 0.25 (advance() narrows it when the step
    // is held at the coupling step).
    s.reduced = std::make_unique<IdaReducedLinearSolver>(s.ctx, *s.M, *s.C, *s.K, s.spring_only,
                                                         s.rows, system.gaps());
    check(s.reduced->attach(s.ida), "IDASetLinearSolver");
  }
  if (settings.step_control == IdaStepControl::coupling) {
    // Step changes by halving and doubling only, as DASSL does (Brenan, Campbell & Petzold
    // 1996, 5.4): IDA still picks the order and whether to change h from its error estimate,
    // but the step stays h = Δt/2^m, so c_j = α_k/h takes a few values whose factors the
    // reduced solver keeps (fe_track/ida_reduced_linear_solver.hpp). A successful step never
    // shrinks h (eta_min_fx 0); it doubles when the estimate allows twice the step (eta ≥ 2,
    // IDA's default threshold; eta_max 2), up to the coupling step (IDASetMaxStep). After an
    // error test or a convergence failure h halves (IDA's defaults: 0.25 … 0.9 and 0.25).
    check(IDASetEtaFixedStepBounds(s.ida, 0.0, 2.0), "IDASetEtaFixedStepBounds");
    check(IDASetEtaMax(s.ida, 2.0), "IDASetEtaMax");
    check(IDASetEtaLow(s.ida, 0.5), "IDASetEtaLow");
    check(IDASetEtaMinErrFail(s.ida, 0.5), "IDASetEtaMinErrFail");
    check(IDASetEtaConvFail(s.ida, 0.5), "IDASetEtaConvFail");
    // Twice IDA's 10 failures in a row, so that halving reaches as far down as its quartering.
    check(IDASetMaxErrTestFails(s.ida, 20), "IDASetMaxErrTestFails");
    check(IDASetMaxConvFails(s.ida, 20), "IDASetMaxConvFails");
    // A Newton matrix for the c_j it was built with: on this linear system Newton then
    // converges in one iteration. KLU refactorises in place, so it keeps a matrix while c_j
    // stays within 5 % (IDA's default 0.6–1.67 would keep the order-1 matrix at order 2, c_j
    // × 1.5, for a second Newton iteration at every step). The reduced solver finds any
    // earlier c_j among its factors, so it is set up at every change beyond round-off.
    check(IDASetDeltaCjLSetup(s.ida, s.reduced ? 1e-6 : 0.05), "IDASetDeltaCjLSetup");
  }
  reset();
}

ImplicitTrackSolver::~ImplicitTrackSolver() = default;

void ImplicitTrackSolver::reset() {
  Impl& s = *impl_;
  N_VConst(0.0, s.y);
  N_VConst(0.0, s.yp);
  s.f0.setZero();
  s.f1.setZero();
  s.ta = s.tb = 0;
  t_ = 0;
  coupling_steps_ = 0;
  check(IDAReInit(s.ida, 0.0, s.y, s.yp), "IDAReInit");
  s.need_ic = n_algebraic_ > 0;
  s.fresh_start = true;
}

void ImplicitTrackSolver::set_loads(std::span<const RailLoad> loads) {
  Impl& s = *impl_;
  s.f1.setZero();
  system_.spread(loads, [&](int dof, double f) { s.f1[dof] += f; });
}

void ImplicitTrackSolver::set_displacement(const Eigen::VectorXd& x_full) {
  Impl& s = *impl_;
  double* y = N_VGetArrayPointer(s.y);
  for (int i = 0; i < s.n; ++i) y[i] = x_full[i], y[s.n + i] = 0;
  N_VConst(0.0, s.yp);
  s.f0 = s.f1;  // the current loads count as applied: no ramp from zero
  check(IDAReInit(s.ida, t_, s.y, s.yp), "IDAReInit");
  s.need_ic = n_algebraic_ > 0;
  s.fresh_start = true;
}

void ImplicitTrackSolver::advance(double t_next_s) {
  Impl& s = *impl_;
  if (!(t_next_s > t_)) return;
  s.ta = t_;
  s.tb = t_next_s;
  const double dt = t_next_s - t_;
  double t_stop = t_next_s;
  if (settings_.step_control == IdaStepControl::coupling) {
    // Hold IDA's step at the coupling step (header): the first step and the largest one.
    if (s.fresh_start) check(IDASetInitStep(s.ida, dt), "IDASetInitStep");
    // Only a real change of the coupling step reaches IDA's h_max, not the round-off of
    // t_next − t (the coupler's times are sums): IDA caps a doubled step at h_max as
    // 2h / (2h·(1/h_max)), so each new h_max moves h, and c_j = α/h, by an ulp, and a new c_j
    // restarts IDA's Newton rate estimate (ss = 100 in IDANls): a second Newton iteration at
    // one step in four on the refined tangent track.
    if (!(std::abs(dt - s.max_step) <= 1e-8 * s.max_step)) {
      check(IDASetMaxStep(s.ida, dt), "IDASetMaxStep");
      s.max_step = dt;
    }
    // Where IDA's next step ends at the stop time up to round-off, stop exactly there (its own
    // t_n + h): else IDA clamps h to (t_stop − t_n)(1 − 4u), c_j changes by 1e-16 and IDA
    // restarts its Newton rate estimate, a second iteration for nothing. The coupler's time
    // stays t_next_s; the two differ by less than 1e-6 Δt.
    double tn = 0, h = 0;
    if (!s.fresh_start && IDAGetCurrentTime(s.ida, &tn) == IDA_SUCCESS &&
        IDAGetCurrentStep(s.ida, &h) == IDA_SUCCESS && h > 0 &&
        std::abs(tn + h - t_next_s) <= 1e-6 * dt)
      t_stop = tn + h;
  }
  s.fresh_start = false;
  if (s.need_ic) {
    const int flag = IDACalcIC(s.ida, IDA_YA_YDP_INIT, t_next_s);
    if (flag < 0)
      throw SolverFailure(fmt::format("IDACalcIC failed at t = {:.6g} s: {}", t_, s.last_error));
    s.need_ic = false;
  }
  check(IDASetStopTime(s.ida, t_stop), "IDASetStopTime");
  realtype tret = t_;
  const int flag = IDASolve(s.ida, t_stop, &tret, s.y, s.yp, IDA_NORMAL);
  if (flag < 0)
    throw SolverFailure(fmt::format("IDA failed between t = {:.6g} s and {:.6g} s (flag {}): {}",
                                    t_, t_next_s, flag, s.last_error));
  s.f0 = s.f1;  // reached
  last_dt_ = t_next_s - t_;
  t_ = t_next_s;
  ++coupling_steps_;
  const double* y = N_VGetArrayPointer(s.y);
  double xmax = 0;
  for (int i = 0; i < s.n; ++i) xmax = std::isnan(y[i]) ? y[i] : std::max(xmax, std::abs(y[i]));
  system_.check_displacement(xmax, t_, "implicit", "");
}

double ImplicitTrackSolver::displacement(int dof) const {
  return N_VGetArrayPointer(impl_->y)[dof];
}
double ImplicitTrackSolver::velocity(int dof) const {
  const Impl& s = *impl_;
  // A spring-only massless dof carries the placeholder v = 0; its true rate is ẋ.
  return s.spring_only[dof] ? N_VGetArrayPointer(s.yp)[dof] : N_VGetArrayPointer(s.y)[s.n + dof];
}

nlohmann::json ImplicitTrackSolver::report() const {
  const Impl& s = *impl_;
  long nsteps = 0, nres = 0, njac = 0, nni = 0, ncf = 0, netf = 0;
  IDAGetNumSteps(s.ida, &nsteps);
  IDAGetNumResEvals(s.ida, &nres);
  IDAGetNumJacEvals(s.ida, &njac);
  IDAGetNumNonlinSolvIters(s.ida, &nni);
  IDAGetNumNonlinSolvConvFails(s.ida, &ncf);
  IDAGetNumErrTestFails(s.ida, &netf);
  const double per = coupling_steps_ > 0 ? 1.0 / static_cast<double>(coupling_steps_) : 0.0;
  const bool klu = !s.reduced;
  const long factorisations = klu ? s.factorisations : s.reduced->factorisations();
  const long solves = klu ? s.solves : s.reduced->solves();
  return {
      {"solver", "implicit"},
      {"integrator", klu ? "SUNDIALS IDA (BDF order <= 2) + KLU on the 2n x 2n Newton matrix "
                           "(docs/PHYSICS.md 1.2)"
                         : "SUNDIALS IDA (BDF order <= 2) + CHOLMOD on K + cj C + cj^2 M "
                           "(docs/PHYSICS.md 1.2)"},
      {"linear_solver", klu ? "klu" : "cholmod_reduced"},
      {"ida_step", settings_.step_control == IdaStepControl::coupling ? "coupling" : "adaptive"},
      {"dofs_model", system_.dof_count()},
      {"dofs_active", system_.dof_count()},
      {"dofs_eliminated", 0},
      {"algebraic_unknowns", n_algebraic_},
      {"gapped_supports", static_cast<long>(s.gaps.size())},
      {"rtol", settings_.rtol},
      {"atol_m", settings_.atol_m},
      {"atol_m_per_s", settings_.atol_m_per_s},
      {"dt_s", last_dt_},
      {"steps", coupling_steps_},
      {"ida_steps", nsteps},
      {"ida_residual_evaluations", nres},
      {"ida_jacobian_evaluations", njac},
      {"ida_newton_iterations", nni},
      {"ida_convergence_failures", ncf},
      {"ida_error_test_failures", netf},
      {"factorisations", factorisations},
      {"linear_solves", solves},
      {"linear_solver_setups", klu ? s.factorisations : s.reduced->setups()},
      {"factor_cache_hits", klu ? 0L : s.reduced->cache_hits()},
      {"factor_cpu_s", klu ? s.factor_cpu_s : s.reduced->factor_cpu_s()},
      {"solve_cpu_s", klu ? s.solve_cpu_s : s.reduced->solve_cpu_s()},
      {"per_coupling_step",
       {{"ida_steps", static_cast<double>(nsteps) * per},
        {"jacobian_evaluations", static_cast<double>(njac) * per},
        {"factorisations", static_cast<double>(factorisations) * per},
        {"linear_solves", static_cast<double>(solves) * per},
        {"error_test_failures", static_cast<double>(netf) * per},
        {"newton_iterations", static_cast<double>(nni) * per}}},
      {"matrix_nonzeros", klu ? static_cast<long>(s.jac_idx.size()) : s.reduced->nonzeros()},
  };
}

}  // namespace vti::fe

// Checkpoint state (track_solver.hpp, docs/CHECKPOINT.md): y = [x; v], y' and the loads the
// last step reached. IDA's BDF history (order, step, past values) is not written: read_state
// re-initialises IDA from (t, y, y') by IDAReInit, so it restarts at order 1 with its first
// step, as after the static pre-load. A resumed run therefore differs from an uninterrupted
// one within IDA's error test (measured in tests/runs/test_checkpoint_resume.cpp).
namespace vti::fe {

void ImplicitTrackSolver::write_state(state_io::StateWriter& out) const {
  const Impl& s = *impl_;
  out.put("ida.t_s", t_);
  out.put("ida.coupling_steps", coupling_steps_);
  out.put("ida.last_dt_s", last_dt_);
  out.put("ida.y", std::span<const double>(N_VGetArrayPointer(s.y), 2 * static_cast<std::size_t>(s.n)));
  out.put("ida.yp", std::span<const double>(N_VGetArrayPointer(s.yp), 2 * static_cast<std::size_t>(s.n)));
  out.put("ida.f0", s.f0);  // the loads the last step reached (first-order hold)
}

void ImplicitTrackSolver::read_state(state_io::StateReader& in) {
  Impl& s = *impl_;
  in.get("ida.t_s", t_);
  in.get("ida.coupling_steps", coupling_steps_);
  in.get("ida.last_dt_s", last_dt_);
  in.get_fixed("ida.y", std::span<double>(N_VGetArrayPointer(s.y), 2 * static_cast<std::size_t>(s.n)));
  in.get_fixed("ida.yp", std::span<double>(N_VGetArrayPointer(s.yp), 2 * static_cast<std::size_t>(s.n)));
  in.get_fixed("ida.f0", s.f0);
  s.f1 = s.f0;
  s.ta = s.tb = t_;
  check(IDAReInit(s.ida, t_, s.y, s.yp), "IDAReInit");
  s.need_ic = false;  // y, y' were IDA's own at t: consistent
  s.fresh_start = true;
}

}  // namespace vti::fe
