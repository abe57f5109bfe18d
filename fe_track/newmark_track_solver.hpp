#pragma once
// A second implicit option (docs/PHYSICS.md 1.2, last paragraph): Newmark's average-acceleration
// rule (β = 1/4, γ = 1/2: unconditionally stable, no numerical damping) with ONE CHOLMOD
// factorisation of K_eff = K + (2/Δt)C + (4/Δt²)M for the whole run, consistent M.
//
// Gapped (voided-sleeper) supports, docs/PHYSICS.md 1.3: their force enters the trapezoidal
// rule at both ends of the step like the loads; within one set of closed gaps the step is
// linear, and the set is iterated to a fixed point (Newton on the piecewise-linear law), with
// one factorisation per set met, kept for the rest of the run.
// advance(t_next) takes (t_next − t)/Δt steps, which must be a whole number (the factor
// belongs to one Δt).
// Load timing (track_solver.hpp): the loads ramp linearly over an advance. Average
// acceleration is the trapezoidal rule on [x; v], which takes the loads F_n, F_{n+1} at the
// two ends of each step,
//     K_eff x_{n+1} = F_n + F_{n+1} + M (4/Δt² x_n + 4/Δt v_n) + (2/Δt) C x_n − K x_n,
//     v_{n+1} = (2/Δt)(x_{n+1} − x_n) − v_n,
// and so integrates the impulse of a linear ramp exactly; no acceleration is carried over.
#include <memory>
#include <span>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "fe_track/force_balance_rows.hpp"
#include "fe_track/track_solver.hpp"

namespace vti::fe {

class CholmodLLT;  // fe_track/cholmod_llt.hpp

struct NewmarkSettings {
  double dt_s = 1e-5;  // solver.dt_s
  // solver.implicit.mass: the model's consistent M (default), or the explicit solver's lumped
  // diagonal (fe_track/lumped_mass.hpp), so that a comparison of the two approaches can tell the
  // mass matrix's share of a difference from the time integration's.
  bool lumped_mass = false;
};

class NewmarkTrackSolver final : public TrackSolver {
 public:
  NewmarkTrackSolver(const TrackSystem& system, const NewmarkSettings& settings);
  ~NewmarkTrackSolver() override;

  void reset() override;
  void set_loads(std::span<const RailLoad> loads) override;
  void advance(double t_next_s) override;
  double time_s() const override { return t_; }
  double displacement(int dof) const override { return x_[dof]; }
  double velocity(int dof) const override { return v_[dof]; }
  void set_displacement(const Eigen::VectorXd& x_full) override;
  nlohmann::json report() const override;
  // Checkpoint state, one list of members (fe_track/*_state.cpp or the .cpp's end).
  void write_state(state_io::StateWriter& out) const override;
  void read_state(state_io::StateReader& in) override;

  void step();  // one step of dt_s

 private:
  struct Factor;
  void solve(CholmodLLT& factor, const Eigen::VectorXd& rhs);  // into x_new_
  NewmarkSettings settings_;
  ForceBalanceRows rows_;  // M, C, K by rows for the right-hand side
  std::unique_ptr<Factor> factor_;
  // Loads: f_from_ in effect at the start of the advance, f_to_ reached at its end
  // (track_solver.hpp); f_a_, f_b_ at the ends of the current Newmark step.
  Eigen::VectorXd x_, v_, f_from_, f_to_, f_a_, f_b_, rhs_, tmp_, x_new_;
  std::vector<char> closed_;  // per gapped support: closed at the current state
  double t_ = 0;
  long steps_ = 0;
  long active_set_passes_ = 0;  // solves, 1 per step while no gap opens or closes
};

}  // namespace vti::fe
