#include "coupling/coupler.hpp"

#include <optional>
#include <vector>

namespace vti::coupling {

const char* transport_name(Transport t) { return t == Transport::dds ? "dds" : "inprocess"; }
const char* approach_name(Approach a) { return a == Approach::new_explicit ? "new" : "standard"; }

std::span<const RailState> Coupler::exchange(std::int64_t step, double t_s,
                                             std::span<const ContactLoad> loads) {
  if (endpoint_.transport() == Transport::dds) {
    auto scope = times_.measure(Phase::exchange);
    endpoint_.send_loads(step, t_s, loads);
    return endpoint_.receive_states(step);
  }
  endpoint_.send_loads(step, t_s, loads);
  return endpoint_.receive_states(step);  // the track's work inside counts as `track`
}

std::int64_t Coupler::run() {
  // Exchange step 0: static pre-load.
  std::vector<ContactLoad> loads0;
  {
    auto scope = times_.measure(Phase::contact);
    auto l = vehicle_.static_loads();
    loads0.assign(l.begin(), l.end());
  }
  if (!settings_.static_preload)
    for (auto& l : loads0) l.fx_N = l.fy_N = l.fz_N = l.mx_Nm = 0;
  const double dt0 = schedule_.dt_at(0.0);
  auto states = exchange(0, -dt0, loads0);
  {
    auto scope = times_.measure(Phase::vehicle);
    if (settings_.static_preload)
      vehicle_.place_on_rails(states);
    else
      vehicle_.set_rail_states(states);
  }

  t_ = 0;
  return loop(1);
}

std::int64_t Coupler::resume(std::int64_t steps_done, double t_s) {
  t_ = t_s;
  return loop(steps_done + 1);
}

std::int64_t Coupler::loop(std::int64_t first_step) {
  std::int64_t n = first_step;
  for (;; ++n) {
    std::span<const ContactLoad> loads;
    {
      auto scope = times_.measure(Phase::contact);
      loads = vehicle_.contact();
    }
    observer_.on_contact(t_, vehicle_);
    const double dt = schedule_.dt_at(t_);
    if (t_ + 0.5 * dt > settings_.end_time_s) break;  // last row written at the end time
    const double t_next = t_ + dt;
    const auto states = exchange(n, t_, loads);
    {
      auto scope = times_.measure(Phase::vehicle);
      vehicle_.set_rail_states(states, dt);
      vehicle_.advance(dt);
    }
    t_ = t_next;
    observer_.on_step(t_, vehicle_.leading_position_m(), n);
  }
  observer_.on_finish();
  endpoint_.finish(n);
  return n - 1;
}

bool TrackServer::serve_one() {
  std::optional<LoadsOfStep> in;
  {
    auto scope = times_.measure(Phase::exchange);
    in = endpoint_.receive_loads(next_);
  }
  if (!in) {
    endpoint_.finish(next_);
    return false;
  }
  std::span<const RailState> states;
  double t_states = 0;
  {
    auto scope = times_.measure(Phase::track);
    if (next_ == 0) {
      states = track_.preload(in->loads);
    } else {
      const double dt = schedule_.dt_at(in->t_s);
      t_states = in->t_s + dt;
      states = track_.step(in->loads, t_states, dt);
    }
  }
  if (after_step_ && next_ > 0) after_step_(next_, t_states);
  {
    auto scope = times_.measure(Phase::exchange);
    endpoint_.send_states(next_, t_states, states);
  }
  ++next_;
  return true;
}

std::int64_t TrackServer::serve_all() {
  while (serve_one()) {
  }
  return next_;
}

}  // namespace vti::coupling
