#pragma once
// The standard approach's track solver (docs/PHYSICS.md 1.2): SUNDIALS 6.4 IDA on the residual
//     F(t, y, ẏ) = [ẋ − v ; M v̇ + C v + K x − f(t) − f_gap(x, v)] = 0,   y = [x; v],
// consistent M, BDF order ≤ 2 (orders 3–5 are not A-stable), Newton matrix
// J = ∂F/∂y + c_j ∂F/∂ẏ supplied through IDASetJacFn into a CSC SUNSparseMatrix and solved
// by SUNLinSol_KLU (solver.implicit.linear_solver: klu, the paper's configuration), or the same
// Newton system reduced to the n×n SPD matrix K + c_j C + c_j² M and factorised by CHOLMOD
// (cholmod_reduced, fe_track/ida_reduced_linear_solver.hpp). One IDASolve to the stop time per coupling step (IDASetStopTime set
// again every step).
//
// Massless dofs (zero row of M) are algebraic (IDASetId), IDACalcIC makes the initial
// values consistent:
//  - with a damper of their own (C_ii > 0): x_i stays differential (ẋ_i = v_i) and v_i is
//    algebraic, its equation C v + K x = f being a first-order law for x_i;
//  - spring-only (C_ii = 0, so v_i appears nowhere): x_i is algebraic with the force balance
//    K x = f as its equation, and v_i = 0 is a placeholder equation.
// Gapped supports (voided sleepers, docs/PHYSICS.md 1.3) are in the residual and the Jacobian;
// IDA's Newton iterations (and Jacobian updates on convergence failure) handle the contact
// switching.
//
// Load timing (track_solver.hpp): f(t) ramps linearly from the loads reached by the last
// advance to those of set_loads(), reached at the stop time. f(t) is continuous, so IDA's BDF
// history stays valid from one coupling step to the next and no IDAReInit is needed (a
// reinit every step would restart IDA at order 1 with a fresh initial step). A hold of the
// loads over the step would make v̇ jump at every step boundary; IDA then resolves the
// transient of the stiffest rail modes at every step (measured 37.6 IDA steps and 2.1
// Jacobians per 0.01 ms coupling step at 20k dofs, against 1.25 and 0.32 with the ramp).
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "fe_track/track_solver.hpp"

namespace vti::fe {

// How IDA chooses its step (solver.implicit.ida_step, docs/PHYSICS.md 1.2):
//   adaptive: IDA's own choice under its error test, as in the paper (the step shrinks to a
//             few µs where it likes, and every change of the step changes c_j and so the
//             Newton matrix, re-factorised each time);
//   coupling: first step and largest step = the coupling step, so on a linear track one IDA
//             step per coupling step with one Newton matrix for as long as c_j holds; the
//             error test still runs and cuts the step where accuracy needs it, by halving
//             (and h doubles back), so the few c_j = α_k/h recur and their factors are kept.
enum class IdaStepControl { adaptive, coupling };

// How IDA's Newton system is solved (solver.implicit.linear_solver, docs/PHYSICS.md 1.2):
//   klu:             the 2n×2n Jacobian J = ∂F/∂y + c_j ∂F/∂ẏ by KLU (the paper's set-up);
//   cholmod_reduced: the velocity block eliminated, A = K + c_j C + c_j² M by CHOLMOD. The same
//                    Newton iteration, error control and results to round-off (same IDA).
enum class IdaLinearSolver { klu, cholmod_reduced };

struct ImplicitSettings {
  // Defaults: about one IDA step per 0.01 ms coupling step on a rail track (measured on
  // the hand-built 60E1 track: rtol 1e-6/atol 1e-10 took 22 steps per coupling step).
  // 1e-8 m is 1e-5 of a typical 1 mm rail deflection.
  double rtol = 1e-4;    // solver.implicit.rtol
  double atol_m = 1e-8;  // solver.implicit.atol_m
  // solver.implicit.atol_m_per_s, on velocities; default atol_m × 10⁴ s⁻¹: a mode at
  // ω = 10⁴ s⁻¹ (1.6 kHz, the top of the wheel/rail range) with a velocity error of atol_m·ω
  // is a displacement error of atol_m, so velocities are held no tighter than displacements
  // up to there (docs/PHYSICS.md 1.2; with 1000 s⁻¹ coupled runs cut steps for velocity
  // errors worth a tenth of atol_m at 1.6 kHz).
  double atol_m_per_s = 1e-4;
  long max_num_steps = 100000;  // IDA steps per coupling step
  IdaStepControl step_control = IdaStepControl::coupling;  // solver.implicit.ida_step
  IdaLinearSolver linear_solver = IdaLinearSolver::cholmod_reduced;  // solver.implicit.linear_solver
};

class ImplicitTrackSolver final : public TrackSolver {
 public:
  ImplicitTrackSolver(const TrackSystem& system, const ImplicitSettings& settings);
  ~ImplicitTrackSolver() override;

  void reset() override;
  void set_loads(std::span<const RailLoad> loads) override;
  void advance(double t_next_s) override;
  double time_s() const override { return t_; }
  double displacement(int dof) const override;
  double velocity(int dof) const override;
  void set_displacement(const Eigen::VectorXd& x_full) override;
  nlohmann::json report() const override;
  // Checkpoint state, one list of members (fe_track/*_state.cpp or the .cpp's end).
  void write_state(state_io::StateWriter& out) const override;
  void read_state(state_io::StateReader& in) override;

  // Added beyond TrackSolver.
  int algebraic_dofs() const { return n_algebraic_; }

  struct Impl;  // SUNDIALS objects and callbacks (implicit_track_solver.cpp)

 private:
  ImplicitSettings settings_;
  std::unique_ptr<Impl> impl_;
  double t_ = 0;
  int n_algebraic_ = 0;
  long coupling_steps_ = 0;
  double last_dt_ = 0;
};

}  // namespace vti::fe
