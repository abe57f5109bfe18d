#pragma once
// The new approach's track solver (docs/PHYSICS.md 1.1): lumped mass, massless dofs condensed,
// optional mass scaling, symplectic Euler
//     a = M_l⁻¹(F − C v − K x);  v += Δt·a;  x += Δt·v
// as one fused pass over the active rows (blocked dofs are never numbered, eliminated ones are
// gone): per row the internal force from the sparse rows of K and C, the velocity update and
// the displacement update. The state is stored interleaved, z = (x_0, v_0, x_1, v_1, ...),
// and K and C are merged into one compressed-row operator over z (each row: its K entries,
// then its C entries), so a row reads one index array and the x and v of a neighbour share a
// cache line. Rows read the old state z and write the new one z' (two buffers, swapped), so
// the pass needs no second sweep and its rows are independent: with two OpenMP threads
// (ExplicitSettings::threads) every row does the same operations in the same order and the
// result is bit-identical to one thread. The gapped supports (docs/PHYSICS.md 1.3) are added in
// the same pass, in their rows.
//
// Subcycling (ExplicitSettings::subcycling, docs/PHYSICS.md 1.1 "Subcycling"): the dofs are
// grouped by their own stable step into classes of steps h_0·2^k (subcycling.hpp) and each
// class is kicked at its own step; a step of the solver is then the major step 2^K h_0, at
// which every dof is synchronous, and dt_s caps it (0: kSubcyclingMaxStep).
//
// Step size: `dt_s` (0 = the stable step). A requested step above the stable limit is
// refused at construction with an UnstableStepError naming both steps. advance(t_next)
// divides the interval into the fewest equal steps not longer than dt, so every coupling
// step is integrated exactly and no step exceeds dt.
// Loads: ramped linearly over advance() (track_solver.hpp), evaluated at the start of every
// sub-step, where symplectic Euler takes its forces.
// Divergence guard (TrackSystem::check_displacement): every 1024 steps and at the end of
// advance().
#include <span>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "fe_track/explicit_active_set.hpp"
#include "fe_track/mass_scaling.hpp"
#include "fe_track/massless_dofs.hpp"
#include "fe_track/rotary_inertia_scaling.hpp"
#include "fe_track/stable_time_step.hpp"
#include "fe_track/subcycling.hpp"
#include "fe_track/track_solver.hpp"

namespace vti::fe {

struct ExplicitSettings {
  double dt_s = 0;                 // requested step; 0: the stable step
  double max_added_mass_kg = 0;    // mass-scaling cap m_c per node; 0: no scaling
  bool enforce_stable_step = true; // false only to test the divergence guard
  // Threads of the step kernel (1 or 2). Two pay only on a model of at least
  // threaded_from_dofs active dofs and only when two cores are free: on a loaded machine every
  // step's barrier waits for a descheduled thread (docs/PHYSICS.md 1.1, "Step kernel").
  int threads = 1;
  int threaded_from_dofs = 20000;  // measured break-even (tests lower it)
  bool subcycling = false;         // multi-rate classes instead of one step for all dofs
  static constexpr double kSubcyclingMaxStep = 1e-5;  // the paper's coupling step
  // Class steps at this fraction of each dof's own limit: the interfaces lower the limit
  // (tests/fe_track/test_subcycling.cpp: 0.7 holds, 0.8 diverges on the refined track).
  double subcycling_margin = 0.6;
  // Bending-rotation inertia raised to a target step (rotary_inertia_scaling.hpp), before the
  // mass scaling; with or without subcycling.
  RotaryInertiaSettings rotary;
  // Rows at rest left out of the loop (explicit_active_set.hpp); one thread, no subcycling.
  ActiveSetSettings active_set;
  StableStepSettings stable;
  CondensationLimits condensation;
};

class ExplicitTrackSolver final : public TrackSolver {
 public:
  ExplicitTrackSolver(const TrackSystem& system, const ExplicitSettings& settings);

  void reset() override;
  void set_loads(std::span<const RailLoad> loads) override;
  void advance(double t_next_s) override;
  double time_s() const override { return t_; }
  double displacement(int dof) const override;  // eliminated dofs recovered
  double velocity(int dof) const override;
  void set_displacement(const Eigen::VectorXd& x_full) override;
  nlohmann::json report() const override;
  // Checkpoint state, one list of members (fe_track/*_state.cpp or the .cpp's end).
  void write_state(state_io::StateWriter& out) const override;
  void read_state(state_io::StateReader& in) override;

  // Added beyond TrackSolver: one symplectic Euler step of length h (h ≤ dt_s()).
  void step(double h);
  double dt_s() const { return dt_; }
  long steps() const { return steps_; }
  const StableStep& stable_step() const { return stable_; }
  const StableStep& unscaled_stable_step() const { return unscaled_; }
  const MassScaling& mass_scaling() const { return scaling_; }
  const RotaryInertiaScaling& rotary_scaling() const { return rotary_; }
  const Condensation& condensation() const { return cond_; }
  // Kinetic + strain energy of the reduced system (supports excluded), for tests.
  double energy() const;
  int threads() const { return threads_; }
  // The reduced state (x and v of the kept dofs, by reduced index), for tests and benches.
  Eigen::VectorXd reduced_displacement() const;
  Eigen::VectorXd reduced_velocity() const;
  const Eigen::VectorXd& lumped_mass() const { return m_; }
  // Empty (no classes) without subcycling.
  const SubcyclingPartition& subcycling() const { return partition_; }

 private:
  void check_state() const;
  void build_operator();
  // Rows [lo, hi) of one step of length h from z_ into z_next_.
  void step_rows(int lo, int hi, double h);
  // One major step of length h in 2^levels sub-steps (classes above `levels` merged into it);
  // the loads ramp from w0 to w0 + dw over it when `ramp`.
  void cycle(double h, int levels, bool ramp, double w0, double dw);
  void build_cycle_order();
  nlohmann::json subcycling_report() const;
  nlohmann::json rotary_report() const;
  double x(int r) const { return z_[2 * r]; }
  double v(int r) const { return z_[2 * r + 1]; }

  ExplicitSettings settings_;
  Condensation cond_;
  MassScaling scaling_;
  RotaryInertiaScaling rotary_;
  std::vector<int> class_rotations_;  // subcycling: rotation dofs per class (report)
  StableStep stable_, unscaled_;
  Eigen::VectorXd m_, inv_m_;
  Eigen::SparseMatrix<double, Eigen::RowMajor> K_, C_;
  std::vector<GapSupport> gaps_;  // the system's, dof renumbered to the reduced index
  void ramp_loads(double w);
  void loads_reached();         // F_from_ = F_to_ after an advance or a static pre-load     // F_ = F_from_ + w (F_to_ − F_from_) on load_rows_

  // The step operator over z (see the top): row i is −(K_i x + C_i v) = −Σ op_val·z[op_col].
  std::vector<int> op_ptr_, op_col_;
  std::vector<double> op_val_;
  std::vector<int> gap_rows_;     // gaps_[k].dof, gaps_ sorted by dof
  int threads_ = 1;
  int split_row_ = 0;             // two threads: rows [0, split) and [split, n), equal nonzeros
  Eigen::VectorXd z_, z_next_;    // interleaved state (x_i at 2i, v_i at 2i+1)
  // Subcycling: rows ordered by class (the rows due at a sub-step are a prefix), per position
  // the row, its class and whether it drifts every sub-step (an interface row: a finer
  // neighbour reads its displacement between its own steps) or jumps at its kick.
  SubcyclingPartition partition_;
  std::vector<int> order_, order_class_, class_end_, drift_rows_;
  std::vector<char> order_drifts_;
  std::vector<int> order_gap_;    // first index into gaps_ of the row, or -1
  std::vector<double> acc_;       // accelerations of the due rows, by position
  std::vector<int> cyc_ptr_, cyc_col_;  // the step operator's rows by position (cycle order)
  std::vector<double> cyc_val_;
  ExplicitActiveSet active_set_;  // rows in the loop (explicit_active_set.hpp), if enabled
  // Loads on the reduced dofs (track_solver.hpp): F_from_ in effect at the start of the
  // advance, F_to_ reached at its end, F_ the ramp's value in the current sub-step. They are
  // non-zero only on load_rows_ (from_rows_ ∪ to_rows_), so ramping costs a few dozen rows.
  Eigen::VectorXd F_, F_from_, F_to_;
  std::vector<int> from_rows_, to_rows_, load_rows_;
  std::vector<char> in_rows_;     // scratch for the union
  Eigen::VectorXd F_full_;        // used only when dofs were eliminated
  std::vector<int> touched_;      // full-model dofs of F_full_ written by the last set_loads
  double dt_ = 0, t_ = 0;
  long steps_ = 0;
};

}  // namespace vti::fe
