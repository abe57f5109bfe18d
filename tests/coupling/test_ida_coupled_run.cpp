// IDA as the standard approach's track solver in a coupled run (docs/PHYSICS.md 1.2): the
// Manchester vehicle on a short, coarse tangent FE track (scenarios/vehicle_tangent_fe.yaml
// shortened as in test_coupled_runs.cpp), the track in the vehicle's process, IDA at the
// scenario's tolerances (rtol 1e-4, atol 1e-8 m). The contact forces are not smooth, so IDA's
// error test cuts some steps; with the step held at the coupling step and changed only by
// halving and doubling, and the reduced solver's factors kept per c_j, a run factorises a few
// times in all (before: 0.32–0.77 factorisations per coupling step on the turnout and the
// refined track). Counts, not times: speed is measured by `vtisim bench`.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "coupling/coupled_run_files.hpp"
#include "support/run_vtisim.hpp"

namespace {

using vti::test::read_json;
using vti::test::run_vtisim;
using vti::test::TempDir;

const std::string kScenario = VTI_SOURCE_DIR "/scenarios/vehicle_tangent_fe.yaml";
const std::string kShort =
    " --quiet --mode standard --transport inprocess --set end_time_s=0.03 --set track.length_m=42"
    " --set track.mesh.element_length_m=0.3 --set vehicle.start_position_m=30"
    " --set output.zone_of_interest_m=[30.3,40]";

nlohmann::json run(const std::string& extra, const TempDir& dir, const std::string& tag) {
  const auto out = dir.path / tag;
  const auto r = run_vtisim("run " + kScenario + kShort + extra + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  if (r.exit_code != 0) return {};
  return read_json(out / "report.json");
}

const nlohmann::json& ida_run() {
  static const TempDir dir("ida_coupled");
  static const nlohmann::json r = run("", dir, "ida");
  return r;
}

}  // namespace

namespace {
struct Counts {
  double ida_steps, solves;
  long factorisations, setups, error_test_failures;
};
Counts counts(const nlohmann::json& r) {
  const auto& t = r["track"];
  const double n = t["steps"].get<double>();
  Counts c{t["ida_steps"].get<double>() / n, t["linear_solves"].get<double>() / n,
           t["factorisations"].get<long>(), t["linear_solver_setups"].get<long>(),
           t["ida_error_test_failures"].get<long>()};
  std::printf("per coupling step: %.4f IDA steps, %.4f solves; %ld factorisations in all, %ld "
              "setups, %ld error test failures\n",
              c.ida_steps, c.solves, c.factorisations, c.setups, c.error_test_failures);
  return c;
}
}  // namespace

TEST(IdaCoupledRun, HoldsTheCouplingStepAndFactorisesAFewTimesInAll) {
  const nlohmann::json& r = ida_run();
  ASSERT_FALSE(r.is_null());
  ASSERT_EQ(r["track"]["ida_step"], "coupling");
  ASSERT_EQ(r["track"]["linear_solver"], "cholmod_reduced");
  // Default tolerances, 3,000 coupling steps. Measured: 1.0000 IDA steps and 1.0050 solves per
  // coupling step, 2 factorisations (order 1 and 2 at the coupling step), no error test
  // failure. A third factorisation means a c_j outside the halving/doubling set.
  const Counts c = counts(r);
  EXPECT_LE(c.factorisations, 2);
  EXPECT_LT(c.ida_steps, 1.005);
  EXPECT_LT(c.solves, 1.01);
  // The velocity tolerance of before (1e-5 m/s) makes the error test cut steps. Measured: 3
  // error test failures, 20 setups served by 6 factorisations, 1.029 IDA steps per coupling
  // step. Refactorising at every setup (the solver before) would be 20; a step that did not
  // double back would keep about 2 IDA steps per coupling step.
  TempDir dir("ida_coupled_strict");
  const Counts strict = counts(run(" --set solver.implicit.atol_m_per_s=1e-5", dir, "strict"));
  EXPECT_GT(strict.error_test_failures, 0);
  EXPECT_LE(strict.factorisations, 7);
  EXPECT_GT(strict.setups, 2 * strict.factorisations);
  EXPECT_LT(strict.ida_steps, 1.05);
}

TEST(IdaCoupledRun, PeakRailDeflectionAndWheelForceAgreeWithNewmark) {
  const nlohmann::json& ida = ida_run();
  ASSERT_FALSE(ida.is_null());
  TempDir dir("ida_coupled_newmark");
  const nlohmann::json nm = run(" --set solver.implicit.method=newmark", dir, "newmark");
  ASSERT_FALSE(nm.is_null());
  const double dz_ida = ida["zone_of_interest"]["peak_rail_dz_m"];
  const double dz_nm = nm["zone_of_interest"]["peak_rail_dz_m"];
  const double Q_ida = ida["zone_of_interest"]["peak_Q_N"];
  const double Q_nm = nm["zone_of_interest"]["peak_Q_N"];
  std::printf("peak rail deflection: IDA %.9g m, Newmark %.9g m (%.3g); peak Q: IDA %.9g N, "
              "Newmark %.9g N (%.3g)\n",
              dz_ida, dz_nm, dz_ida / dz_nm - 1, Q_ida, Q_nm, Q_ida / Q_nm - 1);
  // Two second-order integrators of the same consistent-mass track at the same coupling step
  // (IDA's BDF2 under its error test, Newmark's trapezoidal rule). Measured: deflection
  // −8.1e-7, peak Q 1.2e-5. Bounds 3e-6 and 5e-5, well inside the 0.1 % asked of the
  // standard approach (issue 10); IDA before this change differed by 5.6e-4 (deflection) and
  // 7.2e-3 (Q) on the turnout's switch window.
  EXPECT_NEAR(dz_ida / dz_nm, 1.0, 3e-6);
  EXPECT_NEAR(Q_ida / Q_nm, 1.0, 5e-5);
}
