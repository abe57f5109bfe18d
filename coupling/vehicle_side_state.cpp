// VehicleSide's checkpoint state (vehicle_side.hpp, docs/CHECKPOINT.md): the vehicle and the
// rail motion the next contact() starts from, in one list. The loads, forces and the rails
// near each wheel are recomputed by contact() and so are not state.
#include <stdexcept>
#include <string>

#include "coupling/vehicle_side.hpp"

namespace vti::coupling {

namespace {
std::vector<double> flat(const std::vector<mbs::RailMotion>& m) {
  std::vector<double> out;
  out.reserve(6 * m.size());
  for (const auto& r : m)
    out.insert(out.end(), {r.uy_m, r.uz_m, r.roll_rad, r.vy_mps, r.vz_mps, r.roll_rate_rad_s});
  return out;
}
void unflat(state_io::StateReader& in, const std::string& name, std::vector<mbs::RailMotion>& m,
            bool fixed) {
  std::vector<double> d;
  in.get(name, d);
  if (d.size() % 6 != 0 || (fixed && d.size() != 6 * m.size()))
    in.fail(name, std::to_string(d.size()) + " values for " + std::to_string(m.size()) +
                      " rail motions of 6");
  m.resize(d.size() / 6);
  for (std::size_t i = 0; i < m.size(); ++i) {
    const double* p = d.data() + 6 * i;
    m[i] = {p[0], p[1], p[2], p[3], p[4], p[5]};
  }
}
}  // namespace

void VehicleSide::write_state(state_io::StateWriter& out) const {
  vehicle_.write_state(out);
  out.put("side.z_contact_m", z_contact_m_);
  std::vector<int> ids;
  std::vector<double> values;
  for (const RailState& s : states_) {
    ids.insert(ids.end(), {s.wheel, s.rail});
    values.insert(values.end(), {s.uy_m, s.uz_m, s.roll_rad, s.vy_mps, s.vz_mps, s.roll_rate_rad_s});
  }
  out.put("side.rail_state_ids", ids);
  out.put("side.rail_states", values);
  out.put("side.motion", flat(motion_));
  for (std::size_t w = 0; w < motion_by_rail_.size(); ++w)
    out.put("side.motion_by_rail." + std::to_string(w), flat(motion_by_rail_[w]));
  // The creep relaxation's state: whether it runs, then each wheelset's relaxed velocities.
  std::vector<double> relaxed{relaxing_ ? 1.0 : 0.0};
  for (const auto& v : relaxed_velocity_) relaxed.insert(relaxed.end(), v.begin(), v.end());
  out.put("side.relaxed_wheelset_velocities", relaxed);
}

void VehicleSide::read_state(state_io::StateReader& in) {
  vehicle_.read_state(in);
  in.get("side.z_contact_m", z_contact_m_);
  std::vector<int> ids;
  std::vector<double> values;
  in.get("side.rail_state_ids", ids);
  in.get("side.rail_states", values);
  if (ids.size() % 2 != 0 || values.size() != 3 * ids.size() ||
      (!turnout_ && ids.size() != 2 * states_.size()))
    in.fail("side.rail_states", std::to_string(values.size()) + " values for " +
                                    std::to_string(ids.size() / 2) + " rail states (this "
                                    "vehicle has " + std::to_string(states_.size()) + ")");
  states_.resize(ids.size() / 2);
  for (std::size_t i = 0; i < states_.size(); ++i) {
    const double* p = values.data() + 6 * i;
    states_[i] = {ids[2 * i], ids[2 * i + 1], p[0], p[1], p[2], p[3], p[4], p[5]};
  }
  unflat(in, "side.motion", motion_, !turnout_);
  for (std::size_t w = 0; w < motion_by_rail_.size(); ++w)
    unflat(in, "side.motion_by_rail." + std::to_string(w), motion_by_rail_[w], true);
  std::vector<double> relaxed;
  in.get("side.relaxed_wheelset_velocities", relaxed);
  const std::size_t per = relaxed_velocity_[0].size();
  if (relaxed.size() != 1 + per * relaxed_velocity_.size() || (relaxed[0] != 0 && relaxed[0] != 1))
    in.fail("side.relaxed_wheelset_velocities",
            std::to_string(relaxed.size()) + " values (expected a flag 0 or 1 and " +
                std::to_string(per) + " velocities per wheelset)");
  relaxing_ = relaxed[0] == 1;
  for (std::size_t ws = 0; ws < relaxed_velocity_.size(); ++ws)
    for (std::size_t i = 0; i < per; ++i) relaxed_velocity_[ws][i] = relaxed[1 + per * ws + i];
}

}  // namespace vti::coupling
