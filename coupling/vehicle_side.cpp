#include "coupling/vehicle_side.hpp"

#include "mbs/contact/wheelset_kinematics_check.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>


namespace vti::coupling {

VehicleSide::VehicleSide(const mbs::VehicleParams& params, mbs::TrackFollowingFrame route,
                         mbs::WheelsetContactSetup contact, const VehicleSideSettings& settings)
    : vehicle_(params, std::move(route), settings.speed_mps, settings.start_position_m),
      contact_(std::move(contact)),
      settings_(settings) {
  const int wheels = wheel_count();
  forces_.resize(mbs::kWheelsetCount);
  for (int w = 0; w < wheels; ++w) {
    const int rails = static_cast<int>(contact_.setup().rails[w % 2].size());
    first_[w + 1] = first_[w] + rails;
    for (int k = 0; k < rails; ++k) states_.push_back(RailState{w, k});
  }
  loads_.reserve(states_.size());
  motion_.resize(states_.size());
}

VehicleSide::VehicleSide(const mbs::VehicleParams& params, std::shared_ptr<const TurnoutRoute> turnout,
                         mbs::WheelsetContactSetup contact, const VehicleSideSettings& settings)
    : VehicleSide(params, turnout->frame(), std::move(contact), settings) {
  turnout_ = std::move(turnout);
  for (int side = 0; side < 2; ++side) rail_names_[side] = turnout_->rail_names(side);
  for (int w = 0; w < wheel_count(); ++w) motion_by_rail_[w].assign(rail_names_[w % 2].size(), {});
  // Loads and states follow the rails near each wheel, step by step.
  states_.clear();
  motion_.clear();
}

double VehicleSide::static_wheel_load_N() const {
  return vehicle_.total_mass_kg() * mbs::kGravity_m_per_s2 / (2.0 * mbs::kWheelsetCount);
}

namespace {

std::array<double, 5> velocities(const mbs::WheelsetKinematics& k) {
  return {k.vy_mps, k.vz_mps, k.roll_rate_rad_s, k.yaw_rate_rad_s, k.spin_rad_s};
}

// The rail's motion the creepages see (docs/PHYSICS.md 4, "Creep relaxation"): positions as the
// track gives them (the normal problem), velocities moved from those seen at the last step
// (`seen`) towards the track's by the weight `toward`.
mbs::RailMotion relaxed_rail_motion(const RailState& s, const mbs::RailMotion& seen, double toward) {
  mbs::RailMotion m = to_rail_motion(s);
  if (toward >= 1) return m;
  m.vy_mps = seen.vy_mps + toward * (m.vy_mps - seen.vy_mps);
  m.vz_mps = seen.vz_mps + toward * (m.vz_mps - seen.vz_mps);
  m.roll_rate_rad_s = seen.roll_rate_rad_s + toward * (m.roll_rate_rad_s - seen.roll_rate_rad_s);
  return m;
}

}  // namespace

double VehicleSide::relaxation_weight(double dt_s) const {
  const double l = settings_.creep_relaxation_length_m;
  return l > 0 && dt_s > 0 ? -std::expm1(-settings_.speed_mps * dt_s / l) : 1.0;
}

mbs::WheelsetKinematics VehicleSide::contact_kinematics(int ws) const {
  mbs::WheelsetKinematics k = vehicle_.wheelset_kinematics(ws);
  if (relaxing_) {
    const auto& v = relaxed_velocity_[ws];
    k.vy_mps = v[0];
    k.vz_mps = v[1];
    k.roll_rate_rad_s = v[2];
    k.yaw_rate_rad_s = v[3];
    k.spin_rad_s = v[4];
  }
  return k;
}

mbs::WheelsetContactForces VehicleSide::evaluate_on_turnout(int ws) const {
  const mbs::WheelsetKinematics k = contact_kinematics(ws);
  const double s = vehicle_.wheelset_position_m(ws);
  std::array<std::span<const mbs::RailMotion>, 2> motion;
  std::array<std::span<const mbs::RailPlacement>, 2> rails;
  for (int side = 0; side < 2; ++side) {
    const int w = 2 * ws + side;
    RailsNearWheel& near = near_[w];
    turnout_->rails_near(side, s, near);
    auto& m = near_motion_[w];
    m.resize(near.touching);
    for (std::size_t i = 0; i < near.touching; ++i) {
      const int r = near.rails[i].rail;
      m[i] = r >= 0 ? motion_by_rail_[w][r] : mbs::RailMotion{};
    }
    motion[side] = std::span<const mbs::RailMotion>(m.data(), m.size());
    rails[side] = std::span<const mbs::RailPlacement>(near.placements.data(), near.touching);
  }
  return contact_.evaluate(k, motion, rails);
}

void VehicleSide::turnout_loads(int ws) {
  const double h = settings_.rail_top_above_axis_m;
  for (int side = 0; side < 2; ++side) {
    const int w = 2 * ws + side;
    const RailsNearWheel& near = near_[w];
    const mbs::WheelContact& wc = forces_[ws].wheel[side];
    for (std::size_t i = 0; i < near.rails.size(); ++i) {
      const RailNearWheel& r = near.rails[i];
      if (r.rail < 0) continue;  // rigid, beyond the model
      ContactLoad l;
      l.wheel = w;
      l.rail = r.rail;
      l.s_m = r.s_rail_m;
      if (i < near.touching) {
        const Eigen::Vector3d& f = wc.force_on_each_rail_N[i];
        // Profile y points to the field side; the rail's beam axis may lie off the profile
        // origin (the nose: its axis is its V's centre line).
        const double y = wc.y_on_each_rail_m[i] + r.origin_from_axis_m;
        l.y_m = side == 0 ? y : -y;
        l.fx_N = f.x();
        l.fy_N = f.y();
        l.fz_N = f.z();
        l.mx_Nm = rail_roll_moment_Nm(l.y_m, h, l.fy_N, l.fz_N);
      }
      loads_.push_back(l);
    }
  }
}

mbs::WheelsetContactForces VehicleSide::evaluate(int ws) const {
  if (turnout_) return evaluate_on_turnout(ws);
  const mbs::WheelsetKinematics k = contact_kinematics(ws);
  // A diverged vehicle stops the run here, before the contact search sees the state.
  if (const std::string bad = mbs::non_finite_field(k); !bad.empty())
    throw std::runtime_error(fmt::format(
        "vehicle: the state of wheelset {} (wheels {}L, {}R) is not finite at t = {:.6g} s "
        "({}): the run diverged and was stopped", ws + 1, ws + 1, ws + 1, vehicle_.time_s(), bad));
  auto rails_of = [&](int wheel) {
    return std::span<const mbs::RailMotion>(motion_.data() + first_[wheel],
                                            static_cast<std::size_t>(first_[wheel + 1] - first_[wheel]));
  };
  const std::array<std::span<const mbs::RailMotion>, 2> motion{rails_of(2 * ws), rails_of(2 * ws + 1)};
  return contact_.evaluate(k, motion);
}

std::span<const ContactLoad> VehicleSide::static_loads() {
  // The vertical force of a centred wheelset on rigid rails grows monotonically as it is
  // lowered (z < 0): bisection for the height carrying 2·W, W = m·g/8, to 1e-7 relative.
  const double target = 2.0 * static_wheel_load_N();
  mbs::WheelsetKinematics k;
  k.speed_mps = settings_.speed_mps;
  k.spin_rad_s = settings_.speed_mps / contact_.setup().nominal_radius_m;
  auto vertical = [&](double z) {
    k.z_m = z;
    // The upward push of the rails on the wheelset (> 0 in contact).
    return contact_.evaluate(k, {}).force_on_wheelset_N.z();
  };
  double lo = -5e-3, hi = 0;  // 5 mm approach is far beyond any wheel load
  if (!(vertical(lo) > target))
    throw std::runtime_error(fmt::format(
        "static equilibrium: the wheelset cannot carry its share {:.0f} N of the weight "
        "within 5 mm of approach (contact setup?)", target));
  for (int it = 0; it < 200 && hi - lo > 1e-12; ++it) {
    const double mid = 0.5 * (lo + hi);
    (vertical(mid) > target ? lo : hi) = mid;
  }
  z_contact_m_ = 0.5 * (lo + hi);
  vehicle_.place_in_static_equilibrium(z_contact_m_);
  for (auto& m : motion_) m = mbs::RailMotion{};
  for (auto& rails : motion_by_rail_)
    for (auto& m : rails) m = mbs::RailMotion{};
  if (turnout_) {
    // A wheelset standing in a switch or crossing: each one settled (height and roll) on the
    // rigid rails under it, so the pre-load carries each wheel's share.
    loads_.clear();
    states_.clear();
    settle_wheelsets();
  }
  return contact();
}

void VehicleSide::place_on_rails(std::span<const RailState> states) {
  set_rail_states(states);
  settle_wheelsets();
}

namespace {

// Root of f on [lo, hi] where f(lo) > 0 > f(hi) (Illinois regula falsi: a few evaluations
// where bisection needs forty; f is smooth, the contact's load-approach law), to |hi − lo|
// below tol or f within f_tol of zero.
template <class F>
double root_between(F&& f, double lo, double hi, double f_lo, double f_hi, double tol,
                    double f_tol) {
  int side = 0;
  double x = lo;
  for (int it = 0; it < 100 && hi - lo > tol; ++it) {
    x = (lo * f_hi - hi * f_lo) / (f_hi - f_lo);
    if (!(x > lo && x < hi)) x = 0.5 * (lo + hi);
    const double fx = f(x);
    if (std::fabs(fx) < f_tol) return x;
    if (fx > 0) {
      lo = x;
      f_lo = fx;
      if (side == +1) f_hi *= 0.5;
      side = +1;
    } else {
      hi = x;
      f_hi = fx;
      if (side == -1) f_lo *= 0.5;
      side = -1;
    }
  }
  return x;
}

}  // namespace

void VehicleSide::settle_wheelsets() {
  // Each wheelset is lowered again, now onto its deflected (and slightly rolled) rails, until
  // it carries its share 2·W: the rail roll under the static Mx moves the contact point by a
  // few µm, which is a few per cent of the load if ignored. Solved to 1e-12 m (or 1e-9 of the
  // load), within ±1 mm of the rigid-rail height shifted by the mean rail deflection.
  const double target = 2.0 * static_wheel_load_N();
  std::array<double, mbs::kWheelsetCount> z{}, rolls{}, dz{};
  for (int ws = 0; ws < mbs::kWheelsetCount; ++ws) {
    // The rail deflection under each wheel, weighted by the static load each of its rails
    // carries (loads_ still holds the rest position's loads on rigid rails).
    // (states_ answer loads_ one by one; a wheel on rigid rails beyond the model has none.)
    for (int side = 0; side < 2; ++side) {
      const int wheel = 2 * ws + side;
      double q = 0, qz = 0, first = 0;
      bool any = false;
      for (std::size_t i = 0; i < loads_.size() && states_.size() == loads_.size(); ++i) {
        if (loads_[i].wheel != wheel) continue;
        if (!any) first = states_[i].uz_m;
        any = true;
        q += -loads_[i].fz_N;
        qz += -loads_[i].fz_N * states_[i].uz_m;
      }
      dz[ws] += 0.5 * (q > 0 ? qz / q : first);
    }
  }
  auto wheelset_body = [](int ws) {
    return static_cast<mbs::BodyIndex>(static_cast<int>(mbs::BodyIndex::wheelset_1) + ws);
  };
  auto set_z_roll = [&](mbs::BodyIndex body, double zz, double roll) {
    mbs::Vector6d q = vehicle_.body(body).q;
    q[2] = zz;
    q[3] = roll;
    vehicle_.set_state(body, q, mbs::Vector6d::Zero());
  };
  // The height of wheelset ws at roll `roll` carrying 2·W. Within ±1 mm on plain track; ±4 mm
  // on a turnout (on rails off their plain place), widened by the wheels' 0.75 m·roll.
  auto height = [&](int ws, double roll) {
    const auto body = wheelset_body(ws);
    auto excess = [&](double zz) {
      set_z_roll(body, zz, roll);
      return evaluate(ws).force_on_wheelset_N.z() - target;
    };
    const double b = (turnout_ ? 4e-3 : 1e-3) + 0.75 * std::fabs(roll);
    const double lo = z_contact_m_ + dz[ws] - b, hi = z_contact_m_ + dz[ws] + b;
    const double f_lo = excess(lo), f_hi = excess(hi);
    if (!(f_lo > 0 && f_hi < 0))
      throw std::runtime_error(
          fmt::format("static equilibrium on the FE track: no height of wheelset {} within "
                      "±{:.0f} mm carries the static load (is the track far softer than a "
                      "ballasted track?)", ws + 1, b * 1e3));
    const double zz = root_between(excess, lo, hi, f_lo, f_hi, 1e-12, 1e-9 * target);
    set_z_roll(body, zz, roll);
    return zz;
  };
  if (!turnout_) {
    double mean = 0;
    for (int ws = 0; ws < mbs::kWheelsetCount; ++ws) mean += height(ws, 0.0) / mbs::kWheelsetCount;
    for (int ws = 0; ws < mbs::kWheelsetCount; ++ws) z[ws] = vehicle_.body(wheelset_body(ws)).q[2];
    // Bogies and car body on the mean height; each wheelset on its own (the differences, well
    // below 0.1 mm on uniform track, pre-stress the primary springs by a few hundred newtons).
    vehicle_.place_in_static_equilibrium(mean);
    for (int ws = 0; ws < mbs::kWheelsetCount; ++ws) set_z_roll(wheelset_body(ws), z[ws], 0.0);
    return;
  }
  // On a turnout a wheel may stand on rails that are not where plain track has them (a stock
  // rail bent away, the wing rail's corner 60 mm out on the tread): the wheelset rolls, by up
  // to ≈ 5 mrad, and so must the bogie above it, or its primary springs shift several kN from
  // one wheel to the other within the first 10 ms (the start transient). The static state:
  // every wheelset at the height carrying 2·W and the roll where the contact's roll moment
  // balances its primary springs'; every bogie frame and the car body at the roll where their
  // springs' moments cancel. Gauss–Seidel over the bodies (the wheelsets' contact roll
  // stiffness is ~1000× the springs', so a few sweeps), each roll a bracketed root.
  vehicle_.place_in_static_equilibrium(0.0);
  for (int ws = 0; ws < mbs::kWheelsetCount; ++ws) z[ws] = z_contact_m_ + dz[ws];
  double mean = 0;
  for (int ws = 0; ws < mbs::kWheelsetCount; ++ws) mean += z[ws] / mbs::kWheelsetCount;
  vehicle_.place_in_static_equilibrium(mean);
  for (int ws = 0; ws < mbs::kWheelsetCount; ++ws) set_z_roll(wheelset_body(ws), z[ws], 0.0);
  auto roll_moment = [&](mbs::BodyIndex body) {
    return vehicle_.suspension_wrenches()[static_cast<int>(body)].moment.x();
  };
  for (int sweep = 0; sweep < 4; ++sweep) {
    for (int ws = 0; ws < mbs::kWheelsetCount; ++ws) {
      const auto body = wheelset_body(ws);
      // Net roll moment on the wheelset (contact + springs): falls as it rolls to the left
      // (roll > 0 lifts the left wheel and twists the springs against it).
      auto net = [&](double r) {
        rolls[ws] = r;
        z[ws] = height(ws, r);
        return evaluate(ws).moment_on_wheelset_Nm.x() + roll_moment(body);
      };
      // ±3 mrad about the last roll, doubled up to ±12 mrad.
      const double centre = rolls[ws];
      double w = 3e-3, lo = centre - w, hi = centre + w;
      double f_lo = net(lo), f_hi = net(hi);
      while (!(f_lo > 0 && f_hi < 0) && w < 12e-3) {
        w *= 2;
        lo = centre - w;
        hi = centre + w;
        f_lo = net(lo);
        f_hi = net(hi);
      }
      if (!(f_lo > 0 && f_hi < 0))
        throw std::runtime_error(fmt::format(
            "static equilibrium on the turnout: no roll of wheelset {} within {:.1f} .. {:.1f} "
            "mrad balances its roll moment (at route position {:.3f} m)",
            ws + 1, lo * 1e3, hi * 1e3, vehicle_.wheelset_position_m(ws)));
      net(root_between(net, lo, hi, f_lo, f_hi, 1e-9, 1e-3));
    }
    // Bogie frames, then the car body: their springs are linear in the roll, one secant step.
    for (auto body : {mbs::BodyIndex::bogie_front, mbs::BodyIndex::bogie_rear, mbs::BodyIndex::car_body}) {
      const mbs::Vector6d q0 = vehicle_.body(body).q;
      const double m0 = roll_moment(body);
      mbs::Vector6d q1 = q0;
      q1[3] += 1e-4;
      vehicle_.set_state(body, q1, mbs::Vector6d::Zero());
      const double m1 = roll_moment(body);
      q1[3] = q0[3] - m0 * 1e-4 / (m1 - m0);
      vehicle_.set_state(body, q1, mbs::Vector6d::Zero());
    }
  }
}

std::span<const ContactLoad> VehicleSide::contact() {
  loads_.clear();
  for (int ws = 0; ws < mbs::kWheelsetCount; ++ws) {
    forces_[ws] = evaluate(ws);
    if (turnout_) {
      turnout_loads(ws);
      continue;
    }
    // Rail indices are positions in the wheel side's rail list; the track side resolves them
    // to its own rails (ContactRailMap, contact_load_mapping.hpp).
    append_wheelset_loads(ws, vehicle_.wheelset_position_m(ws), forces_[ws],
                          settings_.rail_top_above_axis_m, loads_);
  }
  vehicle_.set_contact_forces(forces_);
  return loads_;
}

void VehicleSide::set_rail_states(std::span<const RailState> states, double dt_s) {
  const double toward = relaxation_weight(dt_s);
  if (turnout_) {
    // One state per load of the last contact(), in its order (TrackSide::step).
    if (states.size() != loads_.size())
      throw std::runtime_error(fmt::format("vehicle: {} rail states received for {} loads",
                                           states.size(), loads_.size()));
    for (std::size_t i = 0; i < states.size(); ++i) {
      const RailState& s = states[i];
      if (s.wheel != loads_[i].wheel || s.rail != loads_[i].rail)
        throw std::runtime_error(fmt::format(
            "vehicle: rail state {} is for wheel {} on rail {}, the load was wheel {} on rail {}",
            i, s.wheel, s.rail, loads_[i].wheel, loads_[i].rail));
    }
    for (const RailState& s : states) {
      // A rail under the wheel at the last step relaxes from what the wheel saw there; one that
      // has just come near it starts from the track's velocity.
      mbs::RailMotion& seen = motion_by_rail_[s.wheel][s.rail];
      const bool was_near = toward < 1 && std::any_of(states_.begin(), states_.end(), [&](const RailState& p) {
        return p.wheel == s.wheel && p.rail == s.rail;
      });
      seen = relaxed_rail_motion(s, seen, was_near ? toward : 1.0);
    }
    states_.assign(states.begin(), states.end());
    return;
  }
  if (states.size() != states_.size())
    throw std::runtime_error(fmt::format(
        "vehicle: {} rail states received for {} wheel/rail pairs", states.size(), states_.size()));
  for (const RailState& s : states) {
    if (s.wheel < 0 || s.wheel >= wheel_count() || s.rail < 0 ||
        s.rail >= first_[s.wheel + 1] - first_[s.wheel])
      throw std::runtime_error(fmt::format("vehicle: rail state for wheel {} on rail {}, which "
                                           "its contact setup does not have",
                                           s.wheel, s.rail));
    const int i = first_[s.wheel] + s.rail;
    states_[i] = s;
    motion_[i] = relaxed_rail_motion(s, motion_[i], toward);
  }
}

void VehicleSide::advance(double dt_s) {
  // The relaxation starts with the first step, from the velocities of the start state (before
  // it, the rest state is found on the vehicle's own).
  if (settings_.creep_relaxation_length_m > 0 && !relaxing_) {
    for (int ws = 0; ws < mbs::kWheelsetCount; ++ws)
      relaxed_velocity_[ws] = velocities(vehicle_.wheelset_kinematics(ws));
    relaxing_ = true;
  }
  vehicle_.advance(dt_s);
  // The wheelsets' relaxed velocities at the new time, with the rails' of set_rail_states().
  if (relaxing_) {
    const double toward = relaxation_weight(dt_s);
    for (int ws = 0; ws < mbs::kWheelsetCount; ++ws) {
      const auto now = velocities(vehicle_.wheelset_kinematics(ws));
      for (std::size_t i = 0; i < now.size(); ++i)
        relaxed_velocity_[ws][i] += toward * (now[i] - relaxed_velocity_[ws][i]);
    }
  }
}

namespace {
const std::string kRigidRail = "rigid";
}

WheelTotals VehicleSide::wheel_totals(int wheel) const {
  const int ws = wheel / 2, side = wheel % 2;
  const mbs::WheelContact& wc = forces_[ws].wheel[side];
  const double field = side == 0 ? 1.0 : -1.0;  // +y of the track is the left field side
  const std::size_t n = wc.force_on_each_rail_N.size();
  auto motion = [&](std::size_t k) -> mbs::RailMotion {
    if (turnout_) return k < near_motion_[wheel].size() ? near_motion_[wheel][k] : mbs::RailMotion{};
    return motion_[first_[wheel] + k];
  };
  WheelTotals t;
  t.position_m = vehicle_.wheelset_position_m(ws);
  for (std::size_t k = 0; k < n; ++k) {
    t.Q_N += -wc.force_on_each_rail_N[k].z();
    t.Y_N += field * wc.force_on_each_rail_N[k].y();
  }
  // Rail displacement: that of the rails weighted by the vertical load each carries, or the
  // first rail's when the wheel carries none.
  for (std::size_t k = 0; k < n; ++k) {
    const double w = t.Q_N > 0 ? -wc.force_on_each_rail_N[k].z() / t.Q_N : (k == 0 ? 1.0 : 0.0);
    const mbs::RailMotion m = motion(k);
    t.rail_dz_m += w * -m.uz_m;
    t.rail_dy_m += w * field * m.uy_m;
    t.rail_roll_rad += w * m.roll_rad;
  }
  return t;
}

void VehicleSide::wheels_on_rails(std::vector<WheelOnRail>& out) const {
  out.clear();
  for (int wheel = 0; wheel < wheel_count(); ++wheel) {
    const int ws = wheel / 2, side = wheel % 2;
    const mbs::WheelContact& wc = forces_[ws].wheel[side];
    const double field = side == 0 ? 1.0 : -1.0;
    for (std::size_t k = 0; k < wc.force_on_each_rail_N.size(); ++k) {
      const Eigen::Vector3d& f = wc.force_on_each_rail_N[k];
      if (!(-f.z() > 0)) continue;
      WheelOnRail r;
      r.wheel = wheel;
      if (turnout_) {
        const RailNearWheel& near = near_[wheel].rails[k];
        r.rail = near.rail >= 0 ? &rail_names_[side][near.rail] : &kRigidRail;
        r.s_rail_m = near.s_rail_m;
        r.rail_dz_m = -near_motion_[wheel][k].uz_m;
      } else {
        r.rail = &rail_names_[side][k];
        r.s_rail_m = vehicle_.wheelset_position_m(ws);
        r.rail_dz_m = -motion_[first_[wheel] + k].uz_m;
      }
      r.Q_N = -f.z();
      r.Y_N = field * f.y();
      double wy = 0, wsum = 0, biggest = -1;
      for (const mbs::ContactPatch& p : wc.patches) {
        if (p.rail != static_cast<int>(k)) continue;
        const double q = -p.force_on_rail_N.z();
        wy += q * p.y_track_m;
        wsum += q;
        if (q > biggest) {
          biggest = q;
          r.contact_angle_rad = p.contact_angle_rad;
        }
      }
      r.y_contact_m = wsum > 0 ? wy / wsum : 0;
      out.push_back(r);
    }
  }
}

}  // namespace vti::coupling
