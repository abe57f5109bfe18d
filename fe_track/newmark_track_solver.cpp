#include "fe_track/newmark_track_solver.hpp"

#include <cmath>
#include <map>
#include <vector>

#include <fmt/format.h>

#include "fe_track/cholmod_llt.hpp"
#include "fe_track/lumped_mass.hpp"
#include "fe_track/solver_errors.hpp"

namespace vti::fe {

// The factors of K_eff, one per active set of the gapped supports (closed ones add
// k + (2/Δt)c on their diagonal): the linear track has one; a voided sleeper adds one for
// each set of closed gaps met, kept so that a gap opening and closing again costs no new
// factorisation (each set analysed and factorised once).
struct NewmarkTrackSolver::Factor {
  // Simplicial: the track's K_eff is nearly banded (small supernodes), and with reference BLAS
  // the supernodal solve was the slower (fe_track/ida_reduced_linear_solver.hpp).
  using LLT = CholmodLLT;
  Eigen::SparseMatrix<double> Keff;  // without the gapped supports
  std::vector<long> diag;            // position of each gap dof's diagonal in Keff's values
  std::map<std::vector<char>, std::unique_ptr<LLT>> by_active_set;
  long factorisations = 0;

  LLT& factor_for(const std::vector<char>& closed, const std::vector<GapSupport>& gaps, double dt) {
    auto it = by_active_set.find(closed);
    if (it != by_active_set.end()) return *it->second;
    Eigen::SparseMatrix<double> A = Keff;
    for (std::size_t i = 0; i < gaps.size(); ++i)
      if (closed[i]) A.valuePtr()[diag[i]] += gaps[i].k_N_per_m + (2.0 / dt) * gaps[i].c_Ns_per_m;
    auto llt = std::make_unique<LLT>();
    llt->analyzePattern(A);
    llt->factorize(A);
    ++factorisations;
    if (llt->info() != Eigen::Success)
      throw SolverFailure(
          "Newmark solver: the track model's K + (2/Δt)C + (4/Δt²)M is not positive definite (a "
          "negative mass, damping or stiffness in M, C, K, or a track free to move as a rigid "
          "body?)");
    return *by_active_set.emplace(closed, std::move(llt)).first->second;
  }
};

NewmarkTrackSolver::NewmarkTrackSolver(const TrackSystem& system, const NewmarkSettings& settings)
    : TrackSolver(system), settings_(settings), factor_(std::make_unique<Factor>()) {
  const double dt = settings.dt_s;
  if (!(dt > 0)) throw std::invalid_argument("Newmark solver: the step must be > 0");
  // The mass matrix integrated: consistent, or lumped as the explicit solver's (header).
  Eigen::SparseMatrix<double> M = system.M();
  if (settings.lumped_mass) {
    const Eigen::VectorXd m = lump_mass(system.model()).m;
    M = Eigen::SparseMatrix<double>(m.size(), m.size());
    std::vector<Eigen::Triplet<double>> diag;
    for (int i = 0; i < m.size(); ++i)
      if (m[i] != 0) diag.emplace_back(i, i, m[i]);
    M.setFromTriplets(diag.begin(), diag.end());
  }
  Eigen::SparseMatrix<double>& Keff = factor_->Keff;
  Keff = system.K() + (2.0 / dt) * system.C() + (4.0 / (dt * dt)) * M;
  Keff.makeCompressed();
  for (const GapSupport& g : system.gaps()) {
    const int d = g.dof;
    long pos = -1;
    for (long p = Keff.outerIndexPtr()[d]; p < Keff.outerIndexPtr()[d + 1]; ++p)
      if (Keff.innerIndexPtr()[p] == d) pos = p;
    if (pos < 0)
      throw std::invalid_argument(fmt::format(
          "Newmark solver: the gapped support at node {} acts on a dof with no stiffness", g.node));
    factor_->diag.push_back(pos);
  }
  closed_.assign(system.gaps().size(), 0);
  factor_->factor_for(closed_, system.gaps(), dt);  // the open set: the linear track's factor
  rows_ = ForceBalanceRows(M, system.C(), system.K());
  const int n = system.dof_count();
  x_ = v_ = f_from_ = f_to_ = f_a_ = f_b_ = rhs_ = tmp_ = x_new_ = Eigen::VectorXd::Zero(n);
}

NewmarkTrackSolver::~NewmarkTrackSolver() = default;

void NewmarkTrackSolver::reset() {
  closed_.assign(system_.gaps().size(), 0);
  x_.setZero();
  v_.setZero();
  f_from_.setZero();
  f_to_.setZero();
  t_ = 0;
  steps_ = 0;
}

void NewmarkTrackSolver::set_loads(std::span<const RailLoad> loads) {
  f_to_.setZero();  // f_from_ keeps the loads reached by the last advance
  system_.spread(loads, [&](int dof, double f) { f_to_[dof] += f; });
}

void NewmarkTrackSolver::set_displacement(const Eigen::VectorXd& x_full) {
  x_ = x_full;
  for (std::size_t i = 0; i < system_.gaps().size(); ++i)
    closed_[i] = system_.gaps()[i].closed(x_[system_.gaps()[i].dof]) ? 1 : 0;
  v_.setZero();
  f_from_ = f_to_;  // the current loads count as applied: no ramp from zero
}

void NewmarkTrackSolver::solve(CholmodLLT& factor, const Eigen::VectorXd& rhs) {
  if (!factor.solve_into(rhs.data(), x_new_.data()))
    throw SolverFailure(
        fmt::format("Newmark solver: CHOLMOD could not solve at t = {:.6g} s (out of memory)", t_));
}

void NewmarkTrackSolver::step() {
  const double dt = settings_.dt_s;
  const int n = static_cast<int>(x_.size());
  const auto& gaps = system_.gaps();
  // K_eff x_{n+1} = F_n + F_{n+1} + M(4/Δt² x_n + 4/Δt v_n) + C(2/Δt x_n) − K x_n (header),
  // row by row in one pass (fe_track/force_balance_rows.hpp).
  {
    const double* x = x_.data();
    const double* v = v_.data();
    for (int i = 0; i < n; ++i)
      rhs_[i] = f_a_[i] + f_b_[i] + rows_.combined_row(i, 4.0 / (dt * dt), -1.0, 4.0 / dt, x, v) +
                (2.0 / dt) * rows_.damping_row(i, x);
  }
  if (gaps.empty()) {
    solve(*factor_->by_active_set.begin()->second, rhs_);
  } else {
    // Gapped supports (docs/PHYSICS.md 1.3) by the same trapezoidal rule: their force at
    // both ends of the step, f_gap(x_n, v_n) known, f_gap(x_{n+1}, v_{n+1}) linear in x_{n+1}
    // for a given set of closed gaps (v_{n+1} = 2/Δt (x_{n+1} − x_n) − v_n): closed, it is
    // −(k + 2c/Δt) x_{n+1} − k g + c (2/Δt x_n + v_n). The set is found by iterating to a
    // fixed point — Newton's method on the piecewise-linear law, exact once the set is
    // right; each set's factor is kept (Factor).
    for (std::size_t i = 0; i < gaps.size(); ++i) {
      const GapSupport& g = gaps[i];
      rhs_[g.dof] += g.force_N(x_[g.dof], v_[g.dof]);
    }
    std::vector<char> closed = closed_;
    for (int pass = 0;; ++pass) {
      tmp_ = rhs_;
      for (std::size_t i = 0; i < gaps.size(); ++i) {
        if (!closed[i]) continue;
        const GapSupport& g = gaps[i];
        tmp_[g.dof] += -g.k_N_per_m * g.gap_m +
                       g.c_Ns_per_m * ((2.0 / dt) * x_[g.dof] + v_[g.dof]);
      }
      solve(factor_->factor_for(closed, gaps, dt), tmp_);
      ++active_set_passes_;
      bool same = true;
      for (std::size_t i = 0; i < gaps.size(); ++i) {
        const char now = gaps[i].closed(x_new_[gaps[i].dof]) ? 1 : 0;
        same = same && now == closed[i];
        closed[i] = now;
      }
      if (same) break;
      if (pass == 50)
        throw SolverFailure(fmt::format(
            "Newmark solver: the set of closed gapped supports did not settle in 50 passes at "
            "t = {:.6g} s (take a shorter step)", t_));
    }
    closed_ = closed;
  }
  // v_{n+1} = 2/Δt (x_{n+1} − x_n) − v_n
  for (int i = 0; i < n; ++i) v_[i] = (2.0 / dt) * (x_new_[i] - x_[i]) - v_[i];
  x_.swap(x_new_);
  t_ += dt;
  ++steps_;
}

void NewmarkTrackSolver::advance(double t_next_s) {
  const double span = t_next_s - t_;
  if (span <= 0) return;
  const double dt = settings_.dt_s;
  const long n = std::lround(span / dt);
  if (n < 1 || std::abs(n * dt - span) > 1e-6 * dt)
    throw std::invalid_argument(fmt::format(
        "Newmark solver: the coupling step {:.6g} s is not a whole number of steps "
        "of {:.6g} s (its factorisation belongs to one step)", span, dt));
  const double t0 = t_;
  // The loads ramp from f_from_ to f_to_ over the advance (track_solver.hpp); each step takes
  // their values at its two ends.
  f_b_ = f_from_;
  for (long k = 0; k < n; ++k) {
    f_a_.swap(f_b_);  // the end of one step is the start of the next
    f_b_ = f_from_ + (static_cast<double>(k + 1) / n) * (f_to_ - f_from_);
    step();
  }
  t_ = t0 + span;
  f_from_ = f_to_;
  system_.check_displacement(x_.cwiseAbs().maxCoeff(), t_, "Newmark", "");
}

nlohmann::json NewmarkTrackSolver::report() const {
  return {
      {"solver", "newmark"},
      {"integrator", "Newmark average acceleration, CHOLMOD, one factorisation per set of closed "
                     "gapped supports (docs/PHYSICS.md 1.2)"},
      {"mass", settings_.lumped_mass ? "lumped" : "consistent"},
      {"gapped_supports", static_cast<long>(system_.gaps().size())},
      {"factorisations", factor_->factorisations},
      {"active_set_passes", active_set_passes_},
      {"dofs_model", system_.dof_count()},
      {"dofs_active", system_.dof_count()},
      {"dofs_eliminated", 0},
      {"dt_s", settings_.dt_s},
      {"steps", steps_},
  };
}

}  // namespace vti::fe
