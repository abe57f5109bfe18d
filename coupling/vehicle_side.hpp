#pragma once
// The vehicle's half of a coupling step (docs/DESIGN.md, "Data flow of one coupling step", steps
// 1, 2 and 5): the vehicle, its wheelsets' contact with the displaced rails, and the loads it
// hands to the track. The same object serves `vtisim run` (both modes) and `vtisim mbs`.
//
// Lifecycle:
//   static_loads()            loads of the vehicle at rest on rigid rails (docs/PHYSICS.md 1.4)
//   place_on_rails(states)    static equilibrium on the rails deflected by those loads
//   every step:  loads = contact(t) ... track ... set_rail_states(states at t+Δt); advance(Δt)
#include <array>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "coupling/contact_load_mapping.hpp"
#include "coupling/exchange.hpp"
#include "coupling/turnout_route.hpp"
#include "mbs/contact/wheelset_contact.hpp"
#include "mbs/vehicle/vehicle.hpp"

namespace vti::coupling {

struct VehicleSideSettings {
  double speed_mps = 0;
  double start_position_m = 0;  // route position of the leading wheelset at t = 0
  double rail_top_above_axis_m = kRailTopAboveBeamAxis_m;
  // Creep relaxation length l (docs/PHYSICS.md 4, "Creep relaxation"): the creepages see the
  // wheel's and the rail's velocities through one first-order lag of time constant l / V, so the
  // creep force follows its steady-rolling value as a patch does after rolling about l.
  // 0: the steady-rolling creep law at every instant.
  double creep_relaxation_length_m = 0;
};

// One wheel on one rail it touches at this step (contacts.csv, report.json's peaks per rail).
struct WheelOnRail {
  int wheel = 0;
  const std::string* rail = nullptr;  // the FE rail's name (dofs.json)
  double s_rail_m = 0;
  double y_contact_m = 0;        // lateral track position of the contact (load-weighted)
  double Q_N = 0, Y_N = 0;       // vertical (> 0 pressing) and lateral (> 0 to the field side)
  double contact_angle_rad = 0;  // of the patch carrying most of the load
  double rail_dz_m = 0;          // that rail's deflection under the wheel, > 0 downwards
};

// A wheel's totals over its rails (wheels.csv).
struct WheelTotals {
  double position_m = 0, Q_N = 0, Y_N = 0, rail_dz_m = 0, rail_dy_m = 0, rail_roll_rad = 0;
};

class VehicleSide {
 public:
  // Plain track: the rails of contact.rails, the same at every position.
  VehicleSide(const mbs::VehicleParams& params, mbs::TrackFollowingFrame route,
              mbs::WheelsetContactSetup contact, const VehicleSideSettings& settings);
  // A route over a turnout: the vehicle follows its centre line; every step each wheel's
  // contact searches the rails near it (TurnoutRoute::rails_near), and its loads go to those
  // rails at their own arc length (ContactLoad::rail: the position in the side's route list).
  VehicleSide(const mbs::VehicleParams& params, std::shared_ptr<const TurnoutRoute> turnout,
              mbs::WheelsetContactSetup contact, const VehicleSideSettings& settings);

  // The vehicle at rest on rigid rails, every wheelset lowered until its two wheels carry the
  // share of the total weight (total mass · g / 4 per wheelset); the contact loads of that
  // state. Also places the vehicle's suspension in static equilibrium on it.
  std::span<const ContactLoad> static_loads();
  // Moves every wheelset by the rail deflection under it (mean of its two wheels), so that
  // contact on the deflected rails carries the same static loads; the bogies and car body
  // follow (Vehicle::place_in_static_equilibrium with the mean wheelset height).
  void place_on_rails(std::span<const RailState> states);

  // Step 2: contact of every wheel with the rails as last given by set_rail_states(); the
  // forces go to the vehicle (held over the next advance) and the loads to the track.
  std::span<const ContactLoad> contact();
  // Step 4 -> 5: the rail states under the wheels, one per load of contact() in its order
  // (per wheel, wheel = wheelset*2 + side, one per rail of the wheel's side).
  // dt_s: the time since the states last given (the coupling step), for the creep relaxation;
  // 0 takes the rail's velocities as given.
  void set_rail_states(std::span<const RailState> states, double dt_s = 0);
  void advance(double dt_s);

  double time_s() const { return vehicle_.time_s(); }
  double leading_position_m() const { return vehicle_.wheelset_position_m(0); }
  double wheel_position_m(int wheel) const { return vehicle_.wheelset_position_m(wheel / 2); }
  int wheel_count() const { return 2 * mbs::kWheelsetCount; }
  // Loads (and rail states) per step: every wheel once per rail of its side.
  int load_count() const { return static_cast<int>(states_.size()); }
  const std::vector<ContactLoad>& loads() const { return loads_; }
  const std::vector<RailState>& rail_states() const { return states_; }
  const mbs::Vehicle& vehicle() const { return vehicle_; }
  double speed_mps() const { return settings_.speed_mps; }
  double static_wheel_load_N() const;
  double wheelset_z_static_m() const { return z_contact_m_; }
  double start_position_m() const { return settings_.start_position_m; }
  double creep_relaxation_length_m() const { return settings_.creep_relaxation_length_m; }
  const TurnoutRoute* turnout() const { return turnout_.get(); }

  // Of the last contact(): every wheel on every rail that carries load, and a wheel's totals.
  void wheels_on_rails(std::vector<WheelOnRail>& out) const;
  WheelTotals wheel_totals(int wheel) const;

  // Checkpoints (docs/CHECKPOINT.md): the vehicle's state and the rail motion under the wheels
  // the next contact() will use (vehicle_side_state.cpp). Everything contact() recomputes is
  // left out.
  void write_state(state_io::StateWriter& out) const;
  void read_state(state_io::StateReader& in);

 private:
  mbs::WheelsetContactForces evaluate(int wheelset) const;
  mbs::WheelsetContactForces evaluate_on_turnout(int wheelset) const;
  void turnout_loads(int wheelset);
  // Every wheelset lowered (and on a turnout rolled) until it carries 2·W on the rails as they
  // are; the bogies and car body on their mean height.
  void settle_wheelsets();
  // The wheelset's kinematics for its contact: positions as the vehicle has them, velocities
  // relaxed (relaxed_velocity_) once the run steps with creep_relaxation_length_m > 0.
  mbs::WheelsetKinematics contact_kinematics(int wheelset) const;
  // The weight 1 − exp(−V·Δt/l) by which relaxed velocities move towards the present ones.
  double relaxation_weight(double dt_s) const;

  mbs::Vehicle vehicle_;
  mbs::WheelsetContactModel contact_;
  VehicleSideSettings settings_;
  std::vector<ContactLoad> loads_;
  std::vector<RailState> states_;
  // Per wheel and rail of its side, in load order; first_[wheel] is the wheel's first entry.
  std::vector<mbs::RailMotion> motion_;
  std::array<int, 2 * mbs::kWheelsetCount + 1> first_{};
  std::vector<mbs::WheelsetContactForces> forces_;  // per wheelset
  double z_contact_m_ = 0;
  // Per wheelset, the relaxed vy, vz, roll rate, yaw rate and spin the contact sees.
  std::array<std::array<double, 5>, mbs::kWheelsetCount> relaxed_velocity_{};
  bool relaxing_ = false;  // from the first advance() on
  std::array<std::vector<std::string>, 2> rail_names_{{{"left"}, {"right"}}};

  // Turnout: per wheel the rails near it at the last contact() and the last known motion of
  // each rail of its side's route list (zero until the track first answers for it).
  std::shared_ptr<const TurnoutRoute> turnout_;
  mutable std::array<RailsNearWheel, 2 * mbs::kWheelsetCount> near_;
  mutable std::array<std::vector<mbs::RailMotion>, 2 * mbs::kWheelsetCount> near_motion_;
  std::array<std::vector<mbs::RailMotion>, 2 * mbs::kWheelsetCount> motion_by_rail_;
};

}  // namespace vti::coupling
