#include "fe_track/explicit_track_solver.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

#include <fmt/format.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "fe_track/lumped_mass.hpp"
#include "fe_track/solver_errors.hpp"
#include "fe_track/step_count.hpp"

namespace vti::fe {

ExplicitTrackSolver::ExplicitTrackSolver(const TrackSystem& system, const ExplicitSettings& settings)
    : TrackSolver(system), settings_(settings) {
  const TrackModel& model = system.model();
  const LumpedMass lumped = lump_mass(model);
  cond_ = condense_massless_dofs(system.K(), system.C(), lumped.m, settings.condensation);
  const int na = static_cast<int>(cond_.kept.size());

  const Eigen::VectorXi kind = dof_kinds(model), node = dof_nodes(model);
  Eigen::VectorXi kind_r(na), node_r(na);
  for (int a = 0; a < na; ++a) kind_r[a] = kind[cond_.kept[a]], node_r[a] = node[cond_.kept[a]];

  // Gapped supports, and the stiffest (closed) state for the stable step.
  Eigen::SparseMatrix<double> K_closed = cond_.K, C_closed = cond_.C;
  std::vector<Eigen::Triplet<double>> sk, sc;
  for (GapSupport g : system.gaps()) {
    const int r = cond_.reduced_of[g.dof];
    if (r < 0)
      throw std::invalid_argument(fmt::format(
          "explicit solver: the gapped support at node {} acts on a massless dof, which is "
          "condensed away; give that dof a mass", g.node));
    g.dof = r;
    gaps_.push_back(g);
    sk.emplace_back(r, r, g.k_N_per_m);
    sc.emplace_back(r, r, g.c_Ns_per_m);
  }
  if (!sk.empty()) {
    Eigen::SparseMatrix<double> dK(na, na), dC(na, na);
    dK.setFromTriplets(sk.begin(), sk.end());
    dC.setFromTriplets(sc.begin(), sc.end());
    K_closed += dK;
    C_closed += dC;
  }

  const std::vector<double> lengths = rotary_cap_lengths(model);
  m_ = cond_.m;
  unscaled_ = stable_time_step(m_, K_closed, C_closed, settings.stable);
  if (settings.rotary.enabled) {  // the bending rotations first, then the mass scaling on top
    const double ceiling =
        !settings.subcycling ? 0.0
        : settings.dt_s > 0  ? settings.dt_s
                             : ExplicitSettings::kSubcyclingMaxStep;
    rotary_ = scale_rotary_inertia(m_, K_closed, C_closed, kind_r, node_r, settings.rotary,
                                   settings.subcycling_margin, ceiling);
    m_ += rotary_.added;
  }
  MassScalingInput in{&m_, &K_closed, &node_r, &kind_r, &lengths, settings.max_added_mass_kg};
  scaling_ = scale_mass(in);
  if (settings.max_added_mass_kg > 0 || settings.rotary.enabled) {
    m_ += scaling_.added;
    stable_ = stable_time_step(m_, K_closed, C_closed, settings.stable);
  } else {
    stable_ = unscaled_;
  }
  if ((m_.array() <= 0).any())
    throw std::invalid_argument("explicit solver: a dof kept zero mass after condensation");
  inv_m_ = m_.cwiseInverse();

  const double dt_stable = stable_.dt_s();
  if (settings.subcycling) {
    partition_ = subcycling_partition(
        m_, K_closed, C_closed, node_r, dt_stable,
        settings.dt_s > 0 ? settings.dt_s : ExplicitSettings::kSubcyclingMaxStep,
        settings.subcycling_margin);
    dt_ = partition_.major_step_s();
    class_rotations_.assign(partition_.classes.size(), 0);
    for (int a = 0; a < na; ++a)
      if (kind_r[a] >= 0 && is_rotation(kind_r[a])) ++class_rotations_[partition_.class_of[a]];
  } else if (settings.dt_s > 0) {
    if (settings.dt_s > dt_stable && settings.enforce_stable_step)
      throw UnstableStepError(fmt::format(
          "requested explicit step {:.4g} s is above the stable step {:.4g} s "
          "(CFL estimate {:.4g} s, Lanczos {:.4g} s): lower the step or raise the "
          "mass-scaling cap",
          settings.dt_s, dt_stable, stable_.dt_cfl_s, stable_.dt_power_iteration_s));
    dt_ = settings.dt_s;
  } else {
    dt_ = dt_stable;
  }
  if (!(dt_ > 0) || !std::isfinite(dt_))
    throw std::invalid_argument("explicit solver: no finite stable step (the model has no stiffness?)");
  if (dt_ < kSmallestStep_s)
    throw UnstableStepError(fmt::format(
        "explicit step {:.4g} s is below the smallest step {:.0e} s{}", dt_, kSmallestStep_s,
        settings.dt_s > 0 ? "" : " (the model's stable step: a mass or stiffness far off?)"));

  K_ = cond_.K;
  C_ = cond_.C;
  K_.makeCompressed();
  C_.makeCompressed();
  build_operator();
#ifdef _OPENMP
  // Below the break-even one thread whatever was asked: the fork/join costs more than it saves.
  threads_ = settings.threads >= 2 && na >= settings.threaded_from_dofs ? 2 : 1;
#else
  threads_ = 1;
#endif
  if (settings.active_set.enabled && (settings.subcycling || settings.threads > 1))
    throw std::invalid_argument(
        "explicit solver: the active set (solver.explicit.active_set) runs on one thread "
        "without subcycling");
  active_set_ = ExplicitActiveSet(settings.active_set, na, op_ptr_, op_col_, dt_);
  z_ = z_next_ = Eigen::VectorXd::Zero(2 * na);
  F_ = F_from_ = F_to_ = Eigen::VectorXd::Zero(na);
  if (settings.subcycling) build_cycle_order();
  in_rows_.assign(static_cast<std::size_t>(na), 0);
  if (!cond_.eliminated.empty()) F_full_ = Eigen::VectorXd::Zero(model.dof_count);
  touched_.reserve(64);
  reset();
}

void ExplicitTrackSolver::build_operator() {
  const int n = static_cast<int>(K_.rows());
  op_ptr_.assign(static_cast<std::size_t>(n) + 1, 0);
  op_col_.clear();
  op_val_.clear();
  op_col_.reserve(static_cast<std::size_t>(K_.nonZeros() + C_.nonZeros()));
  op_val_.reserve(op_col_.capacity());
  // K entries first, then C entries, each in CSR order: the operations of the former
  // two-loop row (r −= K x, then r −= C v) in the same order, so the sums are unchanged.
  for (int i = 0; i < n; ++i) {
    for (int p = K_.outerIndexPtr()[i]; p < K_.outerIndexPtr()[i + 1]; ++p)
      op_col_.push_back(2 * K_.innerIndexPtr()[p]), op_val_.push_back(K_.valuePtr()[p]);
    for (int p = C_.outerIndexPtr()[i]; p < C_.outerIndexPtr()[i + 1]; ++p)
      op_col_.push_back(2 * C_.innerIndexPtr()[p] + 1), op_val_.push_back(C_.valuePtr()[p]);
    op_ptr_[i + 1] = static_cast<int>(op_col_.size());
  }
  std::stable_sort(gaps_.begin(), gaps_.end(),
                   [](const GapSupport& a, const GapSupport& b) { return a.dof < b.dof; });
  gap_rows_.clear();
  for (const GapSupport& g : gaps_) gap_rows_.push_back(g.dof);
  // Two threads: split where half the nonzeros (the memory traffic) lie on each side.
  const auto half = static_cast<int>(op_col_.size() / 2);
  split_row_ = static_cast<int>(std::lower_bound(op_ptr_.begin(), op_ptr_.end(), half) -
                                op_ptr_.begin());
  split_row_ = std::clamp(split_row_, 0, n);
}

void ExplicitTrackSolver::reset() {
  z_.setZero();
  z_next_.setZero();
  F_.setZero();
  F_from_.setZero();
  F_to_.setZero();
  from_rows_.clear();
  to_rows_.clear();
  load_rows_.clear();
  if (F_full_.size()) F_full_.setZero();
  touched_.clear();
  t_ = 0;
  steps_ = 0;
  active_set_.activate_all();
}

void ExplicitTrackSolver::set_loads(std::span<const RailLoad> loads) {
  // The new target F_to_; F_from_ keeps the loads the last advance reached.
  for (int r : to_rows_) F_to_[r] = 0;
  to_rows_.clear();
  if (cond_.eliminated.empty()) {
    system_.spread(loads, [&](int dof, double f) {
      const int r = cond_.reduced_of[dof];
      F_to_[r] += f;
      to_rows_.push_back(r);
    });
  } else {
    for (int d : touched_) F_full_[d] = 0;
    touched_.clear();
    system_.spread(loads, [&](int dof, double f) {
      F_full_[dof] += f;
      touched_.push_back(dof);
    });
    cond_.reduce_load(F_full_, F_to_);  // condensed loads reach the neighbours of a group
    for (int r = 0; r < F_to_.size(); ++r)
      if (F_to_[r] != 0) to_rows_.push_back(r);
  }
  load_rows_.clear();
  for (const std::vector<int>* rows : {&from_rows_, &to_rows_})
    for (int r : *rows)
      if (!in_rows_[r]) in_rows_[r] = 1, load_rows_.push_back(r);
  for (int r : load_rows_) in_rows_[r] = 0;
  active_set_.wake_rows(load_rows_);
}

void ExplicitTrackSolver::ramp_loads(double w) {
  for (int r : load_rows_) F_[r] = F_from_[r] + w * (F_to_[r] - F_from_[r]);
}

void ExplicitTrackSolver::step_rows(int lo, int hi, double h) {
  const int* rp = op_ptr_.data();
  const int* col = op_col_.data();
  const double* val = op_val_.data();
  const double* F = F_.data();
  const double* im = inv_m_.data();
  const double* z = z_.data();
  double* zn = z_next_.data();
  // Symplectic Euler per row (docs/PHYSICS.md 1.1 b, c): a = M_l⁻¹(F − K x − C v + f_gap),
  // v' = v + h a, x' = x + h v'.
  auto row = [&](int i) {
    double r = F[i];
    for (int p = rp[i]; p < rp[i + 1]; ++p) r -= val[p] * z[col[p]];
    return r * im[i];
  };
  auto update = [&](int i, double a) {
    const double vn = z[2 * i + 1] + h * a;
    zn[2 * i + 1] = vn;
    zn[2 * i] = z[2 * i] + h * vn;
  };
  std::size_t g = static_cast<std::size_t>(
      std::lower_bound(gap_rows_.begin(), gap_rows_.end(), lo) - gap_rows_.begin());
  int i = lo;
  while (i < hi) {
    const int stop = g < gap_rows_.size() && gap_rows_[g] < hi ? gap_rows_[g] : hi;
    for (; i < stop; ++i) update(i, row(i));
    if (i == hi) break;
    // A row with voided-sleeper supports (docs/PHYSICS.md 1.3), the system's force law.
    double a = row(i);
    for (; g < gap_rows_.size() && gap_rows_[g] == i; ++g)
      a += gaps_[g].force_N(z[2 * i], z[2 * i + 1]) * im[i];
    update(i, a);
    ++i;
  }
}

void ExplicitTrackSolver::build_cycle_order() {
  const int n = static_cast<int>(F_.size());
  order_.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) order_[i] = i;
  std::stable_sort(order_.begin(), order_.end(), [&](int a, int b) {
    return partition_.class_of[a] < partition_.class_of[b];
  });
  order_class_.resize(order_.size());
  order_drifts_.resize(order_.size());
  order_gap_.assign(order_.size(), -1);
  class_end_.assign(partition_.classes.size(), 0);
  drift_rows_.clear();
  for (int p = 0; p < n; ++p) {
    const int i = order_[p];
    order_class_[p] = partition_.class_of[i];
    order_drifts_[p] = partition_.interface[i];
    class_end_[order_class_[p]] = p + 1;
    const auto g = std::lower_bound(gap_rows_.begin(), gap_rows_.end(), i);
    if (g != gap_rows_.end() && *g == i) order_gap_[p] = static_cast<int>(g - gap_rows_.begin());
  }
  for (std::size_t k = 1; k < class_end_.size(); ++k)
    class_end_[k] = std::max(class_end_[k], class_end_[k - 1]);
  for (int i : order_)  // by class: the rows to move at a sub-step are a prefix
    if (partition_.interface[i]) drift_rows_.push_back(i);
  acc_.assign(order_.size(), 0.0);
  // The operator's rows in the same order, so a sub-step streams through a prefix of it
  // (same entries, same order within a row: the sums are unchanged to the bit).
  cyc_ptr_.assign(order_.size() + 1, 0);
  cyc_col_.clear();
  cyc_val_.clear();
  cyc_col_.reserve(op_col_.size());
  cyc_val_.reserve(op_val_.size());
  for (int p = 0; p < n; ++p) {
    const int i = order_[p];
    cyc_col_.insert(cyc_col_.end(), op_col_.begin() + op_ptr_[i], op_col_.begin() + op_ptr_[i + 1]);
    cyc_val_.insert(cyc_val_.end(), op_val_.begin() + op_ptr_[i], op_val_.begin() + op_ptr_[i + 1]);
    cyc_ptr_[p + 1] = static_cast<int>(cyc_col_.size());
  }
}

// Nodal-partition subcycling (docs/PHYSICS.md 1.1 "Subcycling"). Sub-step s of length hb at
// t + s·hb: the rows of the classes k with 2^k | s are due. Their accelerations are all taken
// from the state at that time (a row of a coarser class is not due and stands where its
// linear motion x + (t − t_k)·v over its own step puts it), then each due row is kicked with
// its own step h_k = 2^k hb, v += h_k a; a row no finer row reads jumps to x + h_k v at once,
// an interface row moves along that linear motion in steps of h_{k−1}, the times its finer
// neighbours read it.
void ExplicitTrackSolver::cycle(double h, int levels, bool ramp, double w0, double dw) {
  const int S = 1 << levels;
  const double hb = h / S;
  const int* rp = cyc_ptr_.data();  // by position p, not by row
  const int* col = cyc_col_.data();
  const double* val = cyc_val_.data();
  const double* F = F_.data();
  const double* im = inv_m_.data();
  double* z = z_.data();
  const int n = static_cast<int>(order_.size());
  for (int s = 0; s < S; ++s) {
    if (ramp) ramp_loads(w0 + dw * static_cast<double>(s) / S);
    const int due_class = s == 0 ? levels : std::min(std::countr_zero(static_cast<unsigned>(s)), levels);
    const int due_end = due_class >= levels ? n : class_end_[due_class];
    for (int p = 0; p < due_end; ++p) {
      const int i = order_[p];
      double r = F[i];
      for (int q = rp[p]; q < rp[p + 1]; ++q) r -= val[q] * z[col[q]];
      double a = r * im[i];
      if (order_gap_[p] >= 0)
        for (std::size_t g = static_cast<std::size_t>(order_gap_[p]); g < gaps_.size() && gaps_[g].dof == i; ++g)
          a += gaps_[g].force_N(z[2 * i], z[2 * i + 1]) * im[i];
      acc_[p] = a;
    }
    for (int p = 0; p < due_end; ++p) {
      const int i = order_[p];
      const double hk = hb * static_cast<double>(1 << std::min(order_class_[p], levels));
      const double vn = z[2 * i + 1] + hk * acc_[p];
      z[2 * i + 1] = vn;
      if (!order_drifts_[p]) z[2 * i] += hk * vn;
    }
    // An interface row of class k is read only by rows of class k − 1 (the classes are
    // graded), at their sub-steps: it moves on to their next time, by h_{k−1}·v.
    for (int i : drift_rows_) {
      const int k = std::min(partition_.class_of[i], levels);
      if (k > due_class + 1) break;
      z[2 * i] += (k > 0 ? hb * static_cast<double>(1 << (k - 1)) : hb) * z[2 * i + 1];
    }
  }
}

void ExplicitTrackSolver::step(double h) {
  const int n = static_cast<int>(F_.size());
  if (!partition_.classes.empty()) {
    cycle(h, partition_.levels(), false, 0, 0);
    t_ += h;
    ++steps_;
    if ((steps_ & 1023) == 0) check_state();
    return;
  }
  if (active_set_.enabled()) {
    for (const auto& [lo, hi] : active_set_.ranges()) step_rows(lo, hi, h);
    z_.swap(z_next_);
    active_set_.after_step(z_.data(), z_next_.data(), h);
    t_ += h;
    ++steps_;
    if ((steps_ & 1023) == 0) check_state();
    return;
  }
#ifdef _OPENMP
  if (threads_ > 1) {
#pragma omp parallel num_threads(2)
    {
      if (omp_get_thread_num() == 0)
        step_rows(0, split_row_, h);
      else
        step_rows(split_row_, n, h);
    }
  } else {
    step_rows(0, n, h);
  }
#else
  step_rows(0, n, h);
#endif
  z_.swap(z_next_);
  t_ += h;
  ++steps_;
  if ((steps_ & 1023) == 0) check_state();
}

void ExplicitTrackSolver::advance(double t_next_s) {
  const double span = t_next_s - t_;
  if (span <= 1e-15 * std::max(1.0, std::abs(t_))) return;
  const double t0 = t_;
  if (!partition_.classes.empty()) {
    // Levels such that the major step fits the interval: classes above them are merged.
    int levels = partition_.levels();
    while (levels > 0 && std::ldexp(partition_.base_step_s, levels) > span * (1 + 1e-12)) --levels;
    const double major = std::ldexp(partition_.base_step_s, levels);
    const long n = whole_steps(span, major);
    const double h = span / static_cast<double>(n);
    for (long k = 0; k < n; ++k) {
      cycle(h, levels, true, static_cast<double>(k) / static_cast<double>(n),
            1.0 / static_cast<double>(n));
      t_ += h;
      ++steps_;
      if ((steps_ & 1023) == 0) check_state();
    }
  } else {
    const long n = whole_steps(span, dt_);
    const double h = span / static_cast<double>(n);
    for (long k = 0; k < n; ++k) {
      ramp_loads(static_cast<double>(k) / static_cast<double>(n));  // at the sub-step's start
      step(h);
    }
  }
  t_ = t0 + span;  // no round-off drift of the clock
  ramp_loads(1.0);
  loads_reached();
  check_state();
}

void ExplicitTrackSolver::loads_reached() {
  for (int r : from_rows_) F_from_[r] = 0;
  for (int r : to_rows_) F_from_[r] = F_to_[r];
  from_rows_ = to_rows_;
}

void ExplicitTrackSolver::check_state() const {
  double xmax = 0;
  for (Eigen::Index r = 0; r < F_.size(); ++r) xmax = std::max(xmax, std::abs(z_[2 * r]));
  if (!std::isfinite(z_.sum())) xmax = std::numeric_limits<double>::quiet_NaN();
  if (!system_.within_guard(xmax))  // the message is built only on failure
    system_.check_displacement(
        xmax, t_, "explicit",
        fmt::format("{} steps of {:.4g} s (stable step {:.4g} s){}", steps_, dt_, stable_.dt_s(),
                    dt_ <= stable_.dt_s()
                        ? ": the step is stable, so a load, a stiffness or a support far off "
                          "is the likelier cause"
                        : ": the step is above the stable one"));
}

double ExplicitTrackSolver::displacement(int dof) const {
  const int r = cond_.reduced_of[dof];
  if (r >= 0) return x(r);
  const int e = cond_.eliminated_of[dof];
  double x0 = 0;  // x_0 = K_00⁻¹ F_0 − G x_a
  for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(cond_.G, e); it; ++it)
    x0 -= it.value() * x(static_cast<int>(it.col()));
  if (F_full_.size())
    for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(cond_.H, e); it; ++it)
      x0 += it.value() * F_full_[cond_.eliminated[it.col()]];
  return x0;
}

double ExplicitTrackSolver::velocity(int dof) const {
  const int r = cond_.reduced_of[dof];
  if (r >= 0) return v(r);
  double v0 = 0;  // quasi-static: v_0 = −G v_a (loads held constant over a step)
  for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(cond_.G, cond_.eliminated_of[dof]); it; ++it)
    v0 -= it.value() * v(static_cast<int>(it.col()));
  return v0;
}

void ExplicitTrackSolver::set_displacement(const Eigen::VectorXd& x_full) {
  z_.setZero();
  for (std::size_t a = 0; a < cond_.kept.size(); ++a) z_[2 * a] = x_full[cond_.kept[a]];
  active_set_.activate_all();  // z_next_ is stale: every row is written at the next step
  ramp_loads(1.0);  // the current loads count as applied: no ramp from zero
  loads_reached();
}

Eigen::VectorXd ExplicitTrackSolver::reduced_displacement() const {
  return Eigen::Map<const Eigen::VectorXd, 0, Eigen::InnerStride<2>>(z_.data(), F_.size());
}

Eigen::VectorXd ExplicitTrackSolver::reduced_velocity() const {
  return Eigen::Map<const Eigen::VectorXd, 0, Eigen::InnerStride<2>>(z_.data() + 1, F_.size());
}

double ExplicitTrackSolver::energy() const {
  const Eigen::VectorXd xr = reduced_displacement(), vr = reduced_velocity();
  return 0.5 * vr.dot(m_.cwiseProduct(vr)) + 0.5 * xr.dot(K_ * xr);
}

nlohmann::json ExplicitTrackSolver::subcycling_report() const {
  if (partition_.classes.empty()) return nullptr;
  nlohmann::json classes = nlohmann::json::array();
  for (std::size_t k = 0; k < partition_.classes.size(); ++k) {
    const SubcyclingClass& c = partition_.classes[k];
    classes.push_back({{"class", k}, {"step_s", c.step_s}, {"dofs", c.dofs}, {"nodes", c.nodes},
                       {"interface_dofs", c.interface_dofs},
                       {"rotation_dofs", class_rotations_.at(k)}});
  }
  return {{"scheme", "nodal-partition subcycling, classes h0*2^k (docs/PHYSICS.md 1.1)"},
          {"base_step_s", partition_.base_step_s},
          {"major_step_s", partition_.major_step_s()},
          {"classes", classes},
          {"work_ratio_to_single_rate_at_base_step", partition_.work_ratio()}};
}

nlohmann::json ExplicitTrackSolver::rotary_report() const {
  if (!settings_.rotary.enabled) return nullptr;
  const RotaryInertiaScaling& r = rotary_;
  nlohmann::json largest = nullptr;  // where the largest factor is
  if (r.max_factor_dof >= 0) {
    const int d = cond_.kept[static_cast<std::size_t>(r.max_factor_dof)];
    for (const Node& nd : system_.model().nodes)
      for (int k = 0; k < 6; ++k)
        if (nd.dof[k] == d)
          largest = {{"node", nd.id}, {"dof", kDofNames[k]}, {"x_m", nd.xyz_m.x()},
                     {"y_m", nd.xyz_m.y()}, {"z_m", nd.xyz_m.z()},
                     {"inertia_kgm2", m_[r.max_factor_dof] - scaling_.added[r.max_factor_dof]}};
  }
  return {{"scheme", "bending rotations (ry, rz) only, own Gershgorin step raised to the target "
                     "(docs/PHYSICS.md 1.1)"},
          {"target", settings_.rotary.target_step_s > 0 ? "target_step_s"
                                                        : "own step of the translation bending with it"},
          {"target_step_s", settings_.rotary.target_step_s},
          {"max_added_radius_of_gyration_m_cap", settings_.rotary.max_added_radius_of_gyration_m},
          {"bending_rotations", r.bending_rotations},
          {"scaled_dofs", r.scaled_dofs},
          {"capped_dofs", r.capped_dofs},
          {"passes", r.passes},
          {"added_rotary_inertia_kgm2", r.added_kgm2},
          {"max_inertia_factor", r.max_factor},
          {"max_inertia_factor_at", largest},
          {"max_added_radius_of_gyration_m", r.max_added_radius_m},
          {"min_rotation_own_step_before_s", r.min_rotation_step_before_s},
          {"min_rotation_own_step_after_s", r.min_rotation_step_after_s},
          {"min_translation_own_step_after_s", r.min_translation_step_after_s}};
}

nlohmann::json ExplicitTrackSolver::report() const {
  nlohmann::json scaled = nlohmann::json::array();
  for (std::size_t i = 0; i < std::min<std::size_t>(scaling_.nodes.size(), 20); ++i) {
    const auto& sn = scaling_.nodes[i];
    const auto& xyz = system_.model().nodes.at(static_cast<std::size_t>(sn.node)).xyz_m;
    scaled.push_back({{"node", sn.node}, {"added_kg", sn.added_kg}, {"x_m", xyz.x()},
                      {"y_m", xyz.y()}, {"z_m", xyz.z()}});
  }
  return {
      {"solver", "explicit"},
      {"integrator", "symplectic Euler, lumped mass (docs/PHYSICS.md 1.1)"},
      {"dofs_model", system_.dof_count()},
      {"dofs_active", static_cast<long>(cond_.kept.size())},
      {"dofs_eliminated", static_cast<long>(cond_.eliminated.size())},
      {"condensed_groups", cond_.groups},
      {"reduced_stiffness_fill_ratio", cond_.fill_ratio()},
      {"dt_s", dt_},
      {"dt_stable_s", stable_.dt_s()},
      {"dt_cfl_estimate_s", stable_.dt_cfl_s},
      {"dt_power_iteration_s", stable_.dt_power_iteration_s},
      {"omega_max_rad_s", stable_.omega_max_rad_s},
      {"xi_max", stable_.xi_max},
      {"dt_unscaled_cfl_estimate_s", unscaled_.dt_cfl_s},
      {"dt_unscaled_power_iteration_s", unscaled_.dt_power_iteration_s},
      {"max_added_mass_kg", settings_.max_added_mass_kg},
      {"dt_mass_scaling_target_s", scaling_.dt_target_s},
      {"added_mass_kg", scaling_.added_mass_kg},
      {"added_rotary_inertia_kgm2", scaling_.added_inertia_kgm2},
      {"scaled_nodes", scaling_.scaled_nodes},
      {"scaled_nodes_largest", scaled},
      {"gapped_supports", static_cast<long>(gaps_.size())},
      {"steps", steps_},
      {"kernel", "fused row pass over the interleaved state (docs/PHYSICS.md 1.1)"},
      {"threads", threads_},
      {"subcycling", subcycling_report()},
      {"rotary_inertia_scaling", rotary_report()},
      {"active_set",
       active_set_.enabled()
           ? nlohmann::json{{"threshold", settings_.active_set.threshold},
                            {"block_rows", ExplicitActiveSet::kBlockRows},
                            {"blocks", active_set_.blocks()},
                            {"checks", active_set_.checks()},
                            {"mean_active_fraction", active_set_.mean_active_fraction()},
                            {"active_fraction_now", active_set_.active_fraction()},
                            {"x_scale_m", active_set_.x_scale_m()},
                            {"bound_per_10us_m", 1.5 * settings_.active_set.threshold *
                                                     active_set_.x_scale_m()}}
           : nlohmann::json(nullptr)},
  };
}

}  // namespace vti::fe
