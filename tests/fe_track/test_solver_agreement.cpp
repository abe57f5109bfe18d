// The three track solvers — explicit (lumped mass, docs/PHYSICS.md 1.1), IDA+KLU (consistent
// mass, 1.2) and Newmark/CHOLMOD — on the same hand-built 60E1 beam on sleepers
// (hand_built_tracks.hpp): the static deflection against K⁻¹F, and the peak rail
// displacement under a moving 80 kN wheel load against each other. Every integrator gets
// the loads of t_n held over [t_n, t_{n+1}) (zero-order hold, fe_track/track_solver.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <memory>

#include <Eigen/SparseCholesky>

#include "fe_track/static_preload.hpp"
#include "fe_track/track_builder.hpp"
#include "fe_track/track_solver_factory.hpp"
#include "fe_track/hand_built_tracks.hpp"

using namespace vti;

namespace {
constexpr double kQ = 80e3;     // wheel load, N
constexpr double kDt = 1e-5;    // coupling step (the paper's 0.01 ms)

const fe::TrackModel& track() {
  static const fe::TrackModel t = test::beam_on_sleepers({});
  return t;
}

const fe::TrackSystem& system() {
  static const fe::TrackSystem s(track());
  return s;
}

std::unique_ptr<fe::TrackSolver> make(const std::string& method,
                                      fe::IdaStepControl ida_step = fe::IdaStepControl::coupling,
                                      fe::IdaLinearSolver ida_ls = fe::IdaLinearSolver::cholmod_reduced) {
  fe::TrackSolverSettings ts;
  ts.ida.step_control = ida_step;
  ts.ida.linear_solver = ida_ls;
  ts.integrator = method == "explicit"   ? fe::Integrator::explicit_lumped
                  : method == "implicit" ? fe::Integrator::ida
                                         : fe::Integrator::newmark;
  ts.newmark.dt_s = kDt;
  return fe::make_track_solver(system(), ts);
}

// Load ramped in over `ramp` s (docs/PHYSICS.md 1.4) at s(t) = s0 + speed·t, the loads of t_n
// held over each step; returns the largest downward rail displacement under the load at
// t_{n+1} while it is in [zone0, zone1].
double run(fe::TrackSolver& s, double s0, double speed, double t_end, double ramp, double zone0,
           double zone1) {
  s.reset();
  double peak = 0;
  const long n = std::lround(t_end / kDt);
  for (long k = 0; k < n; ++k) {
    const double t = k * kDt;
    const fe::RailLoad load{0, s0 + speed * t, 0, -kQ * std::min(1.0, t / ramp), 0};
    s.set_loads({&load, 1});
    s.advance(t + kDt);
    const double pos = s0 + speed * (t + kDt);
    if (pos >= zone0 && pos <= zone1) peak = std::max(peak, -s.sample(0, pos).uz_m);
  }
  return peak;
}
}  // namespace

TEST(SolverAgreement, StaticDeflectionMatchesKinvF) {
  // Load mid-way between sleepers at x = 6.0 m, ramped over 20 ms, held to 150 ms: the
  // track's modes (≤ 1 kHz, ξ ≳ 5 %) have decayed below 0.1 % by then.
  const double s_load = 6.0;
  const fe::RailLoad load{0, s_load, 0, -kQ, 0};
  Eigen::VectorXd F;
  system().load_vector({&load, 1}, F);
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(track().K);
  const Eigen::VectorXd x = ldlt.solve(F);
  const double w_ref = -fe::sample_section(track(), 0, s_load, [&](int d) { return x[d]; },
                                           [](int) { return 0.0; }).uz_m;
  // Sanity of the model itself: 80 kN on this track gives about 1 mm (pads and ballast in
  // series ≈ 54.5 MN/m per seat, load shared by ~3 seats).
  EXPECT_GT(w_ref, 0.5e-3);
  EXPECT_LT(w_ref, 1.5e-3);
  for (const char* m : {"explicit", "implicit", "newmark"}) {
    auto s = make(m);
    const double w = run(*s, s_load, 0.0, 0.15, 0.02, s_load, s_load);
    const double now = -s->sample(0, s_load).uz_m;
    // 0.2 %: residual vibration after 150 ms plus IDA's tolerance (rtol 1e-4).
    std::printf("%s: static %.6g m against K^-1 F %.6g m\n", m, now, w_ref);
    EXPECT_NEAR(now / w_ref, 1.0, 2e-3) << m;
    // The 20 ms ramp excites the track a little: all three solvers overshoot by 2.7 %.
    EXPECT_LT(w / w_ref, 1.05) << m << ": the ramp must not overshoot much";
  }
}

TEST(SolverAgreement, PeakUnderAMovingLoadAgrees) {
  // 100 km/h from s = 3 m, ramped over 20 ms; peak taken while the load runs from 5 to 7 m
  // (0.07–0.14 s), far from the ends and after the ramp transient.
  const double v = 100 / 3.6;
  std::map<std::string, double> peak;
  for (const char* m : {"explicit", "implicit", "newmark"}) {
    auto s = make(m);
    peak[m] = run(*s, 3.0, v, 0.145, 0.02, 5.0, 7.0);
    EXPECT_GT(peak[m], 0.5e-3) << m;
  }
  // 1 %: lumped against consistent mass and three different integrators; at 100 km/h the
  // response is nearly quasi-static, the dynamic part being a few per cent of it.
  std::printf("peak rail deflection: explicit %.6g m, implicit %.6g m, newmark %.6g m\n",
              peak["explicit"], peak["implicit"], peak["newmark"]);
  EXPECT_NEAR(peak["explicit"] / peak["implicit"], 1.0, 0.01);
  EXPECT_NEAR(peak["newmark"] / peak["implicit"], 1.0, 0.01);
}

TEST(SolverAgreement, IdaAtTheCouplingStepMatchesNewmarkOnThePeak) {
  // solver.implicit.ida_step: coupling holds IDA's step at the 0.01 ms coupling step (BDF2),
  // Newmark takes the same step (trapezoidal rule): two second-order integrators of the same
  // consistent-mass model, so their peaks agree far closer than the 1 % above (the
  // requirement is 0.1 %). Measured (KLU and the reduced CHOLMOD solve alike): coupling
  // 5.3e-7, adaptive 2.2e-7 (KLU) and -7.5e-7 (reduced: its own refactorisation test per
  // solve, IDA's at the start of a step); the bound 2e-6 would catch an IDA step error of a
  // few 1e-6 (e.g. a BDF1 step held, or the error test off).
  // The two linear solvers solve the same Newton system (fe_track/ida_reduced_linear_solver.hpp),
  // so with the step held they give the same peak to round-off: measured 3e-15 apart (adaptive
  // 1e-6: the step sequence differs, see above); 1e-12 would catch a wrong sign or a missing
  // c_j term in the elimination (those change every Newton step by far more).
  const double v = 100 / 3.6;
  auto nm = make("newmark");
  const double peak_nm = run(*nm, 3.0, v, 0.145, 0.02, 5.0, 7.0);
  for (auto control : {fe::IdaStepControl::coupling, fe::IdaStepControl::adaptive}) {
    std::map<fe::IdaLinearSolver, double> peak;
    for (auto ls : {fe::IdaLinearSolver::klu, fe::IdaLinearSolver::cholmod_reduced}) {
      auto ida = make("implicit", control, ls);
      peak[ls] = run(*ida, 3.0, v, 0.145, 0.02, 5.0, 7.0);
      std::printf("peak rail deflection: IDA (%s, %s) %.10g m, Newmark %.10g m, ratio - 1 = %.3g\n",
                  control == fe::IdaStepControl::coupling ? "coupling" : "adaptive",
                  ls == fe::IdaLinearSolver::klu ? "klu" : "cholmod_reduced", peak[ls], peak_nm,
                  peak[ls] / peak_nm - 1);
      EXPECT_NEAR(peak[ls] / peak_nm, 1.0, 2e-6);
    }
    const double apart = peak[fe::IdaLinearSolver::cholmod_reduced] / peak[fe::IdaLinearSolver::klu] - 1;
    std::printf("reduced against KLU: %.3g\n", apart);
    if (control == fe::IdaStepControl::coupling) {
      EXPECT_NEAR(apart, 0.0, 1e-12);
    }
  }
}

// The builder's model (fe_track/track_builder.hpp) with 1.2 cm rail elements at the seats,
// as in scenarios/tangent_track_fine.yaml: without mass scaling the explicit step is tiny
// (docs/PHYSICS.md 1.1: ≈ 0.00003 ms); with m_c = 50 kg it is some 20 times longer, and the rail
// deflection under a moving load must stay close to the unscaled reference (here Newmark
// on the consistent, unscaled mass). The paper reports 0.61 % at m_c = 50 kg.
namespace {
// Largest |w − w_ref| over the peak w_ref under an 80 kN load moving at 100 km/h from
// s = 4.0 m for 20 ms from the static deflection: explicit with cap m_c against Newmark.
double mass_scaling_error(const fe::TrackModel& model, double mc) {
  const int left = model.rail_index("left");
  const fe::TrackSystem sys(model);
  fe::ExplicitSettings es;
  es.max_added_mass_kg = mc;
  fe::ExplicitTrackSolver ex(sys, es);
  EXPECT_LT(ex.unscaled_stable_step().dt_s(), 1e-7);  // docs/PHYSICS.md 1.1: ≈ 0.00003 ms
  EXPECT_GT(ex.dt_s(), 5 * ex.unscaled_stable_step().dt_s());
  fe::NewmarkTrackSolver nm(sys, fe::NewmarkSettings{kDt});
  const double v = 100 / 3.6, s0 = 4.0;
  fe::RailLoad load{left, s0, 0, -kQ, 0};
  ex.reset();
  nm.reset();
  fe::apply_static_preload(ex, {&load, 1});
  fe::apply_static_preload(nm, {&load, 1});
  double worst = 0, peak = 0;
  for (long k = 0; k < 2000; ++k) {
    const double t = k * kDt;
    load.s_m = s0 + v * t;  // both: the load of t_n held over the step
    ex.set_loads({&load, 1});
    ex.advance(t + kDt);
    nm.set_loads({&load, 1});
    nm.advance(t + kDt);
    const double s1 = s0 + v * (t + kDt);
    const double w_ref = -nm.sample(left, s1).uz_m;
    peak = std::max(peak, w_ref);
    worst = std::max(worst, std::abs(-ex.sample(left, s1).uz_m - w_ref));
  }
  std::printf("m_c = %g kg: dt %.3g s (unscaled %.3g s), added %.0f kg on %d nodes, "
              "max |w - w_ref| / max w_ref = %.3g %%\n", mc, ex.dt_s(),
              ex.unscaled_stable_step().dt_s(), ex.mass_scaling().added_mass_kg,
              ex.mass_scaling().scaled_nodes, 100 * worst / peak);
  return worst / peak;
}
}  // namespace

TEST(SolverAgreement, MassScaledExplicitConvergesToTheUnscaledAnswer) {
  fe::TrackParams p;
  p.length_m = 9.6;  // 16 sleepers
  p.mesh.element_length_m = 0.12;
  p.mesh.refined_halfwidth_m = 0.06;
  p.mesh.refined_element_length_m = 0.012;
  p.end_damping.length_m = 1.2;
  const fe::TrackModel model = fe::build_track_model(p);
  ASSERT_GE(model.rail_index("left"), 0);
  // Measured 0.25 % at 5 kg and 2.1 % at 50 kg (every seat of this track is refined, so
  // 352 nodes carry the cap: 15.8 t added at 50 kg, far more than the paper's locally
  // refined turnout, which reports 0.61 %). Asserted: the error shrinks with the cap and
  // stays within 0.5 % and 3 %.
  const double e5 = mass_scaling_error(model, 5), e50 = mass_scaling_error(model, 50);
  EXPECT_LT(e5, 0.005);
  EXPECT_LT(e50, 0.03);
  EXPECT_LT(e5, 0.5 * e50);
}

// solver.implicit.mass: lumped (fe_track/newmark_track_solver.hpp). A wheel load put on at once
// at s = 5 m rings the rail up to the highest modes, where lumped and consistent mass differ
// most. Newmark at 1 µs with the lumped mass integrates the explicit solver's model, so its rail
// deflection history under the load follows the explicit solver's (the other integrator of the
// same equations) much closer than Newmark with the consistent mass does.
TEST(SolverAgreement, NewmarkWithTheLumpedMassFollowsTheExplicitSolver) {
  auto history = [](fe::TrackSolver& s) {
    s.reset();
    std::vector<double> uz;
    const fe::RailLoad load{0, 5.0, 0, -kQ, 0};
    for (int k = 0; k < 500; ++k) {  // 5 ms
      s.set_loads({&load, 1});
      s.advance((k + 1) * kDt);
      uz.push_back(s.sample(0, 5.0).uz_m);
    }
    return uz;
  };
  fe::TrackSolverSettings ts;
  ts.integrator = fe::Integrator::explicit_lumped;
  const std::vector<double> ex = history(*fe::make_track_solver(system(), ts));
  ts.integrator = fe::Integrator::newmark;
  ts.newmark.dt_s = 1e-6;
  const std::vector<double> consistent = history(*fe::make_track_solver(system(), ts));
  ts.newmark.lumped_mass = true;
  auto lumped_solver = fe::make_track_solver(system(), ts);
  EXPECT_EQ("lumped", lumped_solver->report().value("mass", ""));
  const std::vector<double> lumped = history(*lumped_solver);
  double peak = 0, d_consistent = 0, d_lumped = 0;
  for (std::size_t k = 0; k < ex.size(); ++k) {
    peak = std::max(peak, std::abs(ex[k]));
    d_consistent = std::max(d_consistent, std::abs(consistent[k] - ex[k]));
    d_lumped = std::max(d_lumped, std::abs(lumped[k] - ex[k]));
  }
  std::printf("sudden load, 5 ms: peak %.6g m; largest difference to explicit: Newmark "
              "consistent %.3g m, lumped %.3g m\n", peak, d_consistent, d_lumped);
  // Measured: peak 0.808 mm; consistent 9.28e-7 m, lumped 2.08e-7 m (0.22 of it, and 2.01e-7 at
  // 0.25 µs: what is left is not Newmark's step but the two solvers' other differences, e.g.
  // the explicit one's massless dofs condensed and its load held over the first step). 0.3
  // fails if the lumped option integrated the consistent M (ratio 1).
  EXPECT_GT(peak, 0.5e-3);
  EXPECT_LT(d_lumped, 0.3 * d_consistent);
}
