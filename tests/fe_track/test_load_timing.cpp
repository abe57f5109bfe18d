// One load-timing convention for every integrator (fe_track/track_solver.hpp, docs/PHYSICS.md 6):
// the loads given to set_loads() are reached at the end of the next advance(), ramped linearly
// from the loads in effect before (a first-order hold). Checked on a single-dof oscillator
// m ẍ + c ẋ + k x = F(t) under a load that changes at every coupling step, against the closed
// form of piecewise-linear forcing (the exact response, step by step). The explicit, IDA and
// Newmark integrators must all follow it within their truncation error; the same integrators
// fed the loads with another timing (one step late, or held over the step) must miss it by
// far more — so a solver that slips into another convention fails here.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

#include "fe_track/hand_built_tracks.hpp"
#include "fe_track/track_solver_factory.hpp"

using namespace vti;

namespace {
constexpr double kMass = 100, kStiff = 4e6, kXi = 0.02;  // ω = 200 rad/s
constexpr double kDt = 1e-4;                             // coupling step, ωΔt = 0.02
constexpr long kSteps = 2000;                            // 0.2 s, 6.4 periods
const double kOmega = std::sqrt(kStiff / kMass);
const double kDamp = 2 * kXi * std::sqrt(kStiff * kMass);

// The prescribed history: a sine near resonance plus a jump pattern, changing every step.
double load_N(long n) {
  if (n < 0) return 0.0;  // at rest, unloaded, before the first step
  const double t = n * kDt;
  const double jumps = (n * 7919 % 13) / 13.0 - 0.5;  // deterministic, ±0.5
  return -2e3 * (1 + 0.6 * std::sin(0.9 * kOmega * t) + 0.3 * jumps);
}

// Exact response when the load ramps from load_N(n − 1) at t_n to load_N(n) at t_{n+1}, from
// rest at x = 0: per step, the particular solution of f0 + r·τ, x_p = (f0 + r·τ)/k − c·r/k²,
// plus the damped free response that matches x and v at the step's start.
std::vector<double> closed_form() {
  const double wd = kOmega * std::sqrt(1 - kXi * kXi), s = kXi * kOmega;
  const double e = std::exp(-s * kDt), c = std::cos(wd * kDt), sn = std::sin(wd * kDt);
  std::vector<double> x(kSteps + 1, 0.0);
  double xn = 0, vn = 0;
  for (long n = 0; n < kSteps; ++n) {
    const double f0 = load_N(n - 1), r = (load_N(n) - f0) / kDt;
    const double xp0 = f0 / kStiff - kDamp * r / (kStiff * kStiff), vp = r / kStiff;
    const double A = xn - xp0, B = (vn - vp + s * A) / wd;
    xn = xp0 + vp * kDt + e * (A * c + B * sn);
    vn = vp + e * ((-s * A + wd * B) * c + (-s * B - wd * A) * sn);
    x[n + 1] = xn;
  }
  return x;
}

fe::TrackSolverSettings settings(fe::Integrator integrator,
                                 fe::IdaStepControl ida_step = fe::IdaStepControl::adaptive) {
  fe::TrackSolverSettings ts;
  ts.integrator = integrator;
  ts.ida.step_control = ida_step;
  ts.explicit_lumped.dt_s = kDt / 20;  // amplitude wobble ωh/2 = 5e-4
  ts.ida.rtol = 1e-8;
  ts.ida.atol_m = 1e-13;
  ts.ida.atol_m_per_s = 1e-10;
  ts.newmark.dt_s = kDt / 2;
  return ts;
}

// Largest |x − x_exact| over the run, relative to the largest |x_exact|. `feed(n, solver)`
// applies the loads of coupling step n and advances to t_{n+1}.
double error_of(fe::Integrator integrator,
                const std::function<void(long, fe::TrackSolver&)>& feed,
                fe::IdaStepControl ida_step = fe::IdaStepControl::adaptive) {
  const fe::TrackModel model = test::spring_mass_chain(1, kMass, kStiff / 2, kDamp);
  const fe::TrackSystem system(model);
  auto solver = fe::make_track_solver(system, settings(integrator, ida_step));
  solver->reset();
  const std::vector<double> ref = closed_form();
  double worst = 0, peak = 0;
  for (long n = 0; n < kSteps; ++n) {
    feed(n, *solver);
    const double x = solver->displacement(0);
    worst = std::max(worst, std::abs(x - ref[n + 1]));
    peak = std::max(peak, std::abs(ref[n + 1]));
  }
  return worst / peak;
}

void set_load(fe::TrackSolver& s, double F) {
  fe::RailLoad l;
  l.Fz_N = F;
  s.set_loads({&l, 1});
}

// The convention: the loads of step n, reached at t_{n+1}.
void ramped(long n, fe::TrackSolver& s) {
  set_load(s, load_N(n));
  s.advance((n + 1) * kDt);
}
// Another timing: one step late (the loads of step n − 1 reached at t_{n+1}).
void one_step_late(long n, fe::TrackSolver& s) {
  set_load(s, load_N(n - 1));
  s.advance((n + 1) * kDt);
}
// Another timing: the loads of step n held over the step (zero-order hold), in 20 pieces:
// the first piece reaches them, the others keep them.
void held(long n, fe::TrackSolver& s) {
  for (int j = 0; j < 20; ++j) {
    set_load(s, load_N(n));
    s.advance((n + (j + 1) / 20.0) * kDt);
  }
}
}  // namespace

TEST(LoadTiming, EveryIntegratorFollowsTheRampToTheNewLoads) {
  const double e_explicit = error_of(fe::Integrator::explicit_lumped, ramped);
  const double e_ida = error_of(fe::Integrator::ida, ramped);
  const double e_newmark = error_of(fe::Integrator::newmark, ramped);
  const double e_ida_held =
      error_of(fe::Integrator::ida, ramped, fe::IdaStepControl::coupling);
  std::printf("ramp to the new loads, max |x - x_exact| / max |x_exact|: explicit %.3g, "
              "IDA %.3g (ida_step coupling: %.3g), Newmark %.3g\n", e_explicit, e_ida,
              e_ida_held, e_newmark);
  // Truncation errors, measured: explicit 1.45e-4 (h = Δt/20, symplectic Euler's phase and
  // amplitude error), IDA 1.0e-5 (rtol 1e-8), Newmark 1.16e-4 (h = Δt/2, phase error (ωh)²/12
  // per radian over ~40 rad). Bounds 1.5-2x those, 30 or more times below the timing errors
  // of the next test (0.74 % for a hold, 1.55 % for a one-step lag).
  EXPECT_LT(e_explicit, 2.5e-4);
  EXPECT_LT(e_ida, 2e-5);
  EXPECT_LT(e_newmark, 2e-4);
  // IDA with its step held at the coupling step (ida_step: coupling): a successful step is
  // never shrunk, but h doubles back only when the estimate allows twice the step, so at rtol
  // 1e-8 its error stays near adaptive's: measured 1.0e-5 (9.3e-5 when h grew back at any
  // estimate below the tolerance). Bound 2x that; still far below the timing errors.
  EXPECT_LT(e_ida_held, 2e-5);
}

TEST(LoadTiming, AnotherConventionIsMeasurablyDifferent) {
  // A one-step lag shifts the response by Δt (about ωΔt = 2 % of it): measured 1.55-1.56 %;
  // a hold over the step leads the ramp by half a step: measured 0.74 % (explicit and IDA).
  // Bounds 80 % of those, 20 or more times the truncation errors above.
  for (fe::Integrator i :
       {fe::Integrator::explicit_lumped, fe::Integrator::ida, fe::Integrator::newmark}) {
    const double late = error_of(i, one_step_late);
    // Newmark cannot take pieces of its own step, so the hold is fed to the other two.
    const double hold = i == fe::Integrator::newmark ? 1.0 : error_of(i, held);
    std::printf("%s: one step late %.3g, held %.3g\n", std::string(fe::integrator_name(i)).c_str(),
                late, hold);
    EXPECT_GT(late, 1.2e-2) << fe::integrator_name(i);
    EXPECT_GT(hold, 6e-3) << fe::integrator_name(i);
  }
}
