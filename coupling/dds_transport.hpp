#pragma once
// The exchange of the standard approach over Cyclone DDS: the vehicle process (`vtisim mbs`)
// and the track process (`vtisim track`) pass ContactLoads and RailStates once per coupling
// step (docs/DESIGN.md, "Data flow of one coupling step", steps 2 -> 3 and 4 -> 5).
//
// Lifecycle, one object per process:
//   1. construct   creates the DDS entities, publishes this side's handshake, waits for the
//                  peer's (startup_timeout_s) and refuses a different scenario hash, coupling
//                  step or vtisim version (both values in the message); then waits until the
//                  data topics are matched both ways, so no sample of step 0 can be lost.
//                  A side that refuses to run (HandshakeInfo::refusal) tells the peer in its
//                  handshake, so the peer stops at once with the reason.
//   2. every step  vehicle: send_loads(n, t, loads); states = receive_states(n)
//                  track:   loads = receive_loads(n) (nullopt: the vehicle finished);
//                           ... advance ...; send_states(n, t + dt, states)
//   3. end         vehicle: finish(steps) once the last states are in; the track sees it as
//                  receive_loads(steps) == nullopt and calls finish(steps) too.
//                  On an error, fail(message) tells the peer why before this side exits;
//                  destroying the object without finish() or fail() tells the peer the run
//                  was abandoned.
//
// Every sample carries its step number and simulated time. A receive accepts only the
// sample of the step it waits for: an older step (duplicate, out of order) or a newer one
// (lost samples in between), or a time that does not increase, throws ExchangeError. So do a
// peer that leaves, dies (its liveliness lease runs out) or says nothing for timeout_s, and a
// peer that reports its own failure. Nothing is ever silently used.
//
// The spans returned by the receives view buffers owned by this object, reused every step
// (no allocation per step once the wheel count is reached); they stay valid until the next
// receive.
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>

#include "coupling/dds_settings.hpp"
#include "coupling/endpoints.hpp"
#include "coupling/exchange.hpp"

namespace vti::coupling {

// The run cannot continue: the peer is gone, silent, failed, or disagrees.
class ExchangeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class PeerRole { vehicle, track };
const char* role_name(PeerRole role);  // "vehicle" | "track"

// What the two sides must agree on before the first step.
struct HandshakeInfo {
  std::string scenario_hash;  // Scenario::hash_hex()
  double coupling_dt_s = 0;
  std::string vtisim_version = VTISIM_VERSION;
  // Non-empty: this side will not run, and why. It publishes this in its handshake and
  // waits at most a few seconds for a peer to read it; the constructor then throws it as an
  // ExchangeError and the peer's throws "the <role> process ... refuses to run: <why>".
  std::string refusal = "";
};

// One side's handshake and the peer's, compared: throws ExchangeError naming every field
// that differs with both values (this side's and the peer's).
void check_handshake(PeerRole self_role, const HandshakeInfo& self, PeerRole peer_role,
                     const HandshakeInfo& peer, const std::string& peer_where);

class DdsExchange {
 public:
  DdsExchange(PeerRole role, const DdsSettings& settings, const HandshakeInfo& handshake);
  ~DdsExchange();
  DdsExchange(const DdsExchange&) = delete;
  DdsExchange& operator=(const DdsExchange&) = delete;

  PeerRole role() const;
  // "track process 1234 on host" (from its handshake), for messages.
  const std::string& peer_description() const;

  // Vehicle side.
  void send_loads(std::int64_t step, double t_s, std::span<const ContactLoad> loads);
  std::span<const RailState> receive_states(std::int64_t step);

  // Track side. nullopt: the vehicle finished the run after `step` steps.
  std::optional<std::span<const ContactLoad>> receive_loads(std::int64_t step);
  void send_states(std::int64_t step, double t_s, std::span<const RailState> states);

  // Simulated time carried by the sample the last receive returned.
  double received_time_s() const;

  // Ends this side's part: `steps` steps were exchanged.
  void finish(std::int64_t steps);
  // A resumed run (docs/CHECKPOINT.md): exchange steps 0..steps_done were made before; the
  // next send and receive are of step steps_done + 1. Call after the handshake, before them.
  void resume_at(std::int64_t steps_done);
  // Tells the peer this side stops because of `message` (then throw or exit).
  void fail(const std::string& message);

 private:
  friend struct DdsFaultInjection;  // dds_fault_injection.hpp: tests and self-tests only
  // Writes the loads of step `step` labelled `label` (equal to `step` except in fault tests).
  void write_loads(std::int64_t step, std::int64_t label, double t_s,
                   std::span<const ContactLoad> loads);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The vehicle's end of a two-process run: owns the DdsExchange (handshake at construction).
class DdsVehicleEndpoint final : public VehicleEndpoint {
 public:
  DdsVehicleEndpoint(const DdsSettings& settings, const HandshakeInfo& handshake)
      : exchange_(PeerRole::vehicle, settings, handshake) {}
  void send_loads(std::int64_t step, double t_s, std::span<const ContactLoad> loads) override {
    exchange_.send_loads(step, t_s, loads);
  }
  std::span<const RailState> receive_states(std::int64_t step) override {
    return exchange_.receive_states(step);
  }
  void finish(std::int64_t steps) override { exchange_.finish(steps); }
  Transport transport() const override { return Transport::dds; }
  DdsExchange& exchange() { return exchange_; }  // fail(), peer_description()

 private:
  DdsExchange exchange_;
};

// The track's end of a two-process run.
class DdsTrackEndpoint final : public TrackEndpoint {
 public:
  DdsTrackEndpoint(const DdsSettings& settings, const HandshakeInfo& handshake)
      : exchange_(PeerRole::track, settings, handshake) {}
  std::optional<LoadsOfStep> receive_loads(std::int64_t step) override {
    auto loads = exchange_.receive_loads(step);
    if (!loads) return std::nullopt;
    return LoadsOfStep{*loads, exchange_.received_time_s()};
  }
  void send_states(std::int64_t step, double t_s, std::span<const RailState> states) override {
    exchange_.send_states(step, t_s, states);
  }
  void finish(std::int64_t steps) override { exchange_.finish(steps); }
  Transport transport() const override { return Transport::dds; }
  DdsExchange& exchange() { return exchange_; }

 private:
  DdsExchange exchange_;
};

}  // namespace vti::coupling
