#include "scenario/coupling_config.hpp"

#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "fe_track/step_count.hpp"
#include "scenario/contact_config.hpp"
#include "scenario/time_step_config.hpp"
#include "scenario/route_config.hpp"
#include "scenario/turnout_config.hpp"
#include "scenario/vehicle_config.hpp"

namespace vti::scenario {


coupling::TimeStepZones read_time_step_zones(const Scenario& sc) {
  const double base = read_time_step_s(sc, "coupling.dt_s", 1e-5);
  std::vector<coupling::TimeStepZone> zones;
  const std::size_t n = sc.sequence_size("coupling.dt_zones");
  for (std::size_t i = 0; i < n; ++i) {
    const std::string k = "coupling.dt_zones." + std::to_string(i);
    coupling::TimeStepZone z{sc.number(k + ".from_m"), sc.number(k + ".to_m"),
                             read_time_step_s(sc, k + ".dt_s")};
    if (!(z.to_m > z.from_m)) sc.fail(k + ".to_m", "a zone end after its start from_m");
    zones.push_back(z);
  }
  try {
    return coupling::TimeStepZones(base, std::move(zones));
  } catch (const std::invalid_argument& e) {
    sc.fail("coupling.dt_zones", e.what());
  }
}

void read_dds_settings(const Scenario& scenario, coupling::DdsSettings& settings) {
  // Durations become int64 nanoseconds for Cyclone DDS: bounded to a day, and a lease to at
  // least 10 ms (an absurd value gave "handshake writer failed: Bad Parameter").
  auto duration = [&](const char* key, double fallback, double lo) {
    const double v = scenario.positive(key, fallback);
    if (v < lo || v > 86400.0)
      scenario.fail(key, fmt::format("a duration of {} .. 86400 s", lo));
    return v;
  };
  settings.timeout_s = duration("coupling.dds.timeout_s", settings.timeout_s, 1e-3);
  settings.startup_timeout_s =
      duration("coupling.dds.startup_timeout_s", settings.startup_timeout_s, 1e-3);
  settings.liveliness_lease_s =
      duration("coupling.dds.liveliness_lease_s", settings.liveliness_lease_s, 0.01);
}

coupling::VehicleSide make_vehicle_side(const Scenario& sc) {
  const mbs::VehicleParams params = vehicle_params_from_scenario(sc);
  coupling::VehicleSideSettings s;
  // The same keys and defaults as the rigid-track run (runs/rigid_track_run.cpp).
  s.speed_mps = sc.non_negative("speed_kmh", 100.0) / 3.6;
  s.start_position_m = sc.number("vehicle.start_position_m", 30.0);
  s.creep_relaxation_length_m = sc.non_negative("contact.creep_relaxation_length_m", 0.005);
  if (s.creep_relaxation_length_m > 0.1)
    sc.fail("contact.creep_relaxation_length_m",
            "a length in m of the order of a contact patch (0 .. 0.1; 0: no relaxation)");
  mbs::WheelsetContactSetup contact = contact_setup_from_scenario(sc, params);
  if (is_turnout(sc)) {
    // Every turnout rail canted as the contact's plain rails (contact.rail_inclination).
    auto route = read_turnout_route(sc, contact.rails[0].front().cant_rad);
    return coupling::VehicleSide(params, std::move(route), std::move(contact), s);
  }
  return coupling::VehicleSide(params, route_from_scenario(sc), std::move(contact), s);
}

fe::ExplicitSettings read_explicit_settings(const Scenario& sc) {
  fe::ExplicitSettings es;
  es.dt_s = sc.non_negative("solver.dt_s", 0.0);
  if (es.dt_s > 0 && es.dt_s < fe::kSmallestStep_s)
    sc.fail("solver.dt_s",
            fmt::format("0 (the stable step) or a step of at least {:.0e} s", fe::kSmallestStep_s));
  es.max_added_mass_kg = sc.non_negative("solver.mass_scaling.max_added_mass_kg", 0.0);
  es.subcycling = sc.flag("solver.explicit.subcycling", false);
  es.rotary.enabled = sc.flag("solver.explicit.rotary_inertia_scaling", false);
  es.rotary.target_step_s = sc.non_negative("solver.explicit.rotary_inertia_target_step_s", 0.0);
  es.rotary.max_added_radius_of_gyration_m =
      sc.non_negative("solver.explicit.rotary_inertia_max_radius_m", 0.0);
  es.threads = static_cast<int>(sc.integer("solver.explicit.threads", es.threads));
  if (es.threads != 1 && es.threads != 2) sc.fail("solver.explicit.threads", "1 or 2");
  es.active_set.enabled = sc.flag("solver.explicit.active_set.enabled", false);
  es.active_set.threshold = sc.positive("solver.explicit.active_set.threshold", es.active_set.threshold);
  if (!(es.active_set.threshold < 1))
    sc.fail("solver.explicit.active_set.threshold", "a fraction below 1 (e.g. 1e-6)");
  if (es.active_set.enabled && (es.subcycling || es.threads != 1))
    sc.fail("solver.explicit.active_set.enabled", "false with subcycling or two threads");
  return es;
}

fe::ImplicitSettings read_implicit_settings(const Scenario& sc) {
  fe::ImplicitSettings is;
  is.rtol = sc.positive("solver.implicit.rtol", is.rtol);
  is.atol_m = sc.positive("solver.implicit.atol_m", is.atol_m);
  is.atol_m_per_s = sc.positive("solver.implicit.atol_m_per_s", 1e4 * is.atol_m);
  is.max_num_steps = sc.integer("solver.implicit.max_num_steps", is.max_num_steps);
  if (is.max_num_steps < 1) sc.fail("solver.implicit.max_num_steps", "a positive count");
  is.step_control = sc.choice("solver.implicit.ida_step", {"coupling", "adaptive"}, "coupling") ==
                            "coupling"
                        ? fe::IdaStepControl::coupling
                        : fe::IdaStepControl::adaptive;
  is.linear_solver =
      sc.choice("solver.implicit.linear_solver", {"cholmod_reduced", "klu"}, "cholmod_reduced") ==
              "klu"
          ? fe::IdaLinearSolver::klu
          : fe::IdaLinearSolver::cholmod_reduced;
  return is;
}

fe::TrackSolverSettings read_track_solver_settings(const Scenario& sc, fe::Integrator integrator) {
  fe::TrackSolverSettings ts;
  ts.integrator = integrator;
  ts.explicit_lumped = read_explicit_settings(sc);
  ts.ida = read_implicit_settings(sc);
  ts.newmark.dt_s = ts.explicit_lumped.dt_s > 0 ? ts.explicit_lumped.dt_s : 1e-5;
  // The implicit track's mass matrix (fe_track/newmark_track_solver.hpp): IDA integrates the
  // consistent M only.
  const bool lumped =
      sc.choice("solver.implicit.mass", {"consistent", "lumped"}, "consistent") == "lumped";
  if (lumped && integrator == fe::Integrator::ida)
    sc.fail("solver.implicit.mass",
            "consistent with solver.implicit.method ida (lumped is available with newmark)");
  ts.newmark.lumped_mass = lumped;
  return ts;
}

}  // namespace vti::scenario
