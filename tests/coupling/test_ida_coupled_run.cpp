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

TEST(IdaCoupledRun, HoldsTheCouplingStepAndFactorisesAFewTimesInAll) {
  const nlohmann::json& r = ida_run();
  ASSERT_FALSE(r.is_null());
  const auto& t = r["track"];
  ASSERT_EQ(t["ida_step"], "coupling");
  ASSERT_EQ(t["linear_solver"], "cholmod_reduced");
  const double steps = t["steps"].get<double>();
  const double ida_steps = t["ida_steps"].get<double>() / steps;
  const double factorisations = t["factorisations"].get<double>() / steps;
  const double solves = t["linear_solves"].get<double>() / steps;
  std::printf("per coupling step: %.4f IDA steps, %.5f factorisations (%ld in all, %ld setups, "
              "%ld from the cache), %.4f solves, %ld error test failures\n",
              ida_steps, factorisations, t["factorisations"].get<long>(),
              t["linear_solver_setups"].get<long>(), t["factor_cache_hits"].get<long>(), solves,
              t["ida_error_test_failures"].get<long>());
  // Measured (3,000 coupling steps): MEASURED. The bounds would catch a return to
  // refactorising at every change of h (then about one factorisation per error test failure
  // and per regrowth, > 0.01 per coupling step) or a step that no longer grows back.
  EXPECT_LE(t["factorisations"].get<long>(), 12);
  EXPECT_LT(ida_steps, 1.2);
  EXPECT_LT(solves, 1.3);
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
  // (IDA's BDF2 under its error test, Newmark's trapezoidal rule). Measured: MEASURED. The
  // 0.1 % asked of the standard approach (issue 10) is the bound on the deflection.
  EXPECT_NEAR(dz_ida / dz_nm, 1.0, 1e-3);
  EXPECT_NEAR(Q_ida / Q_nm, 1.0, 1e-3);
}
