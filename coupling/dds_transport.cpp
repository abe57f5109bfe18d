#include "coupling/dds_transport.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <unistd.h>
#include <vector>

#include <dds/dds.h>
#include <fmt/format.h>

#include "contact_loads.h"
#include "handshake.h"
#include "rail_states.h"
#include "run_stop.h"

namespace vti::coupling {

const char* role_name(PeerRole role) { return role == PeerRole::vehicle ? "vehicle" : "track"; }

void check_handshake(PeerRole self_role, const HandshakeInfo& self, PeerRole peer_role,
                     const HandshakeInfo& peer, const std::string& peer_where) {
  std::string diffs;
  auto add = [&](const char* what, const std::string& mine, const std::string& theirs) {
    diffs += fmt::format("\n  {}: {} {} (this process) vs {} {} ({})", what, role_name(self_role),
                         mine, role_name(peer_role), theirs, peer_where);
  };
  if (peer_role == self_role)
    throw ExchangeError(fmt::format(
        "a second {} process ({}) joined the run: a run couples one vehicle and one track",
        role_name(self_role), peer_where));
  if (self.scenario_hash != peer.scenario_hash)
    add("scenario hash", self.scenario_hash, peer.scenario_hash);
  // Exact comparison: both sides read the same number from the same scenario. fmt prints
  // the shortest text that reads back as the same double, so two different values never
  // print alike.
  if (self.coupling_dt_s != peer.coupling_dt_s)
    add("coupling step dt_s", fmt::format("{}", self.coupling_dt_s),
        fmt::format("{}", peer.coupling_dt_s));
  if (self.vtisim_version != peer.vtisim_version)
    add("vtisim version", self.vtisim_version, peer.vtisim_version);
  if (!diffs.empty())
    throw ExchangeError("handshake refused, the two processes do not run the same case:" + diffs);
}

namespace {

using Clock = std::chrono::steady_clock;

Clock::time_point after_seconds(double s) {
  return Clock::now() +
         std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

dds_duration_t nanoseconds(double seconds) {
  return static_cast<dds_duration_t>(std::llround(seconds * 1e9));
}

dds_return_t check(dds_return_t rc, const char* what) {
  if (rc < 0)
    throw ExchangeError(fmt::format("Cyclone DDS: {} failed: {}", what, dds_strretcode(rc)));
  return rc;
}

std::string host_name() {
  char buf[256] = {};
  if (gethostname(buf, sizeof buf - 1) != 0) return "?";
  return buf;
}

// dds_qos_t owned for the scope of the entity creation.
struct Qos {
  dds_qos_t* q = dds_create_qos();
  ~Qos() { dds_delete_qos(q); }
};

}  // namespace

struct DdsExchange::Impl {
  PeerRole role;
  PeerRole peer_role;
  DdsSettings settings;
  HandshakeInfo handshake;
  std::string peer_desc;

  dds_entity_t domain = 0;  // only when this process created it with the generated config
  dds_entity_t participant = 0;
  dds_entity_t hs_writer = 0, hs_reader = 0;
  dds_entity_t data_writer = 0, data_reader = 0;  // vehicle: loads out, states in; track: reverse
  dds_entity_t stop_writer = 0, stop_reader = 0;
  dds_entity_t waitset = 0, data_cond = 0, stop_cond = 0;

  // Receive targets, reused: Cyclone deserialises into them and grows the sequence buffers
  // only when a sample is longer than any before.
  vti_dds_LoadsSample loads_in{};
  vti_dds_StatesSample states_in{};
  std::vector<vti_dds_ContactLoad> loads_out;
  std::vector<vti_dds_RailState> states_out;
  std::vector<ContactLoad> loads_view;
  std::vector<RailState> states_view;

  std::int64_t next_send = 0;
  std::int64_t next_receive = 0;
  double last_sent_t = -std::numeric_limits<double>::infinity();
  double last_received_t = -std::numeric_limits<double>::infinity();
  bool stopped = false;            // finish() or fail() done
  bool peer_completed = false;
  std::int64_t peer_completed_steps = -1;

  Impl(PeerRole r, const DdsSettings& s, const HandshakeInfo& h)
      : role(r),
        peer_role(r == PeerRole::vehicle ? PeerRole::track : PeerRole::vehicle),
        settings(s),
        handshake(h) {}

  ~Impl() {
    if (participant > 0) {
      if (!stopped) {
        try {
          send_stop(vti_dds_STOP_FAILED, current_step(),
                    fmt::format("the {} process abandoned the run", role_name(role)));
        } catch (...) {
        }
      }
      dds_delete(participant);
    }
    if (domain > 0) dds_delete(domain);
    dds_sample_free(&loads_in, &vti_dds_LoadsSample_desc, DDS_FREE_CONTENTS);
    dds_sample_free(&states_in, &vti_dds_StatesSample_desc, DDS_FREE_CONTENTS);
  }

  // The step under way: sent but not answered (vehicle), or received but not answered (track).
  std::int64_t current_step() const {
    return next_send != next_receive ? std::max(next_send, next_receive) - 1 : next_send;
  }

  std::string peer() const { return peer_desc.empty() ? role_name(peer_role) : peer_desc; }

  void create_entities() {
    check_run_id(settings.run_id);
    auto config = choose_dds_config(settings.peers);
    if (!config.from_user) {
      dds_entity_t d = dds_create_domain(static_cast<dds_domainid_t>(settings.domain_id),
                                         config.xml.c_str());
      // Already created in this process (a second exchange): use it as it is.
      if (d != DDS_RETCODE_PRECONDITION_NOT_MET) domain = check(d, "creating the domain");
    }
    participant = check(
        dds_create_participant(static_cast<dds_domainid_t>(settings.domain_id), nullptr, nullptr),
        "creating the participant");

    const std::string partition = "vti_" + settings.run_id;
    Qos pqos;
    dds_qset_partition1(pqos.q, partition.c_str());
    dds_entity_t publisher = check(dds_create_publisher(participant, pqos.q, nullptr),
                                   "creating the publisher");
    dds_entity_t subscriber = check(dds_create_subscriber(participant, pqos.q, nullptr),
                                    "creating the subscriber");

    auto topic = [&](const dds_topic_descriptor_t* desc, const char* stem) {
      std::string name = fmt::format("vti_{}_{}", stem, settings.run_id);
      return check(dds_create_topic(participant, desc, name.c_str(), nullptr, nullptr),
                   "creating a topic");
    };
    dds_entity_t hs_topic = topic(&vti_dds_Handshake_desc, "handshake");
    dds_entity_t loads_topic = topic(&vti_dds_LoadsSample_desc, "loads");
    dds_entity_t states_topic = topic(&vti_dds_StatesSample_desc, "states");
    dds_entity_t stop_topic = topic(&vti_dds_RunStop_desc, "stop");

    // Every writer asserts its liveliness automatically; a reader notices a writer whose
    // lease ran out (process killed) and, after the participant lease, its disappearance.
    auto common = [&](dds_qos_t* q) {
      dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, nanoseconds(1.0));
      dds_qset_liveliness(q, DDS_LIVELINESS_AUTOMATIC, nanoseconds(settings.liveliness_lease_s));
    };
    // Per-step data: reliable, volatile. Lock-step (each side waits for the other's answer
    // before its next sample) keeps at most one sample in flight, so a depth of 8 never drops
    // one; keep-last spares the writer keep-all's flow control. Steps are checked anyway.
    Qos data;
    common(data.q);
    dds_qset_history(data.q, DDS_HISTORY_KEEP_LAST, 8);
    dds_qset_durability(data.q, DDS_DURABILITY_VOLATILE);
    // Handshake and stop: the last one kept for a peer that matches later.
    Qos once;
    common(once.q);
    dds_qset_history(once.q, DDS_HISTORY_KEEP_LAST, 1);
    dds_qset_durability(once.q, DDS_DURABILITY_TRANSIENT_LOCAL);
    // Readers ignore this participant's own handshake and stop (same topic both ways).
    Qos once_reader;
    dds_copy_qos(once_reader.q, once.q);
    dds_qset_ignorelocal(once_reader.q, DDS_IGNORELOCAL_PARTICIPANT);
    dds_qset_history(once_reader.q, DDS_HISTORY_KEEP_ALL, 0);  // a peer's unregister must not
                                                               // displace its last sample

    const bool vehicle = role == PeerRole::vehicle;
    hs_writer = check(dds_create_writer(publisher, hs_topic, once.q, nullptr), "handshake writer");
    hs_reader = check(dds_create_reader(subscriber, hs_topic, once_reader.q, nullptr),
                      "handshake reader");
    stop_writer = check(dds_create_writer(publisher, stop_topic, once.q, nullptr), "stop writer");
    stop_reader = check(dds_create_reader(subscriber, stop_topic, once_reader.q, nullptr),
                        "stop reader");
    data_writer = check(
        dds_create_writer(publisher, vehicle ? loads_topic : states_topic, data.q, nullptr),
        "data writer");
    data_reader = check(
        dds_create_reader(subscriber, vehicle ? states_topic : loads_topic, data.q, nullptr),
        "data reader");

    check(dds_set_status_mask(data_reader,
                              DDS_LIVELINESS_CHANGED_STATUS | DDS_SUBSCRIPTION_MATCHED_STATUS),
          "reader status mask");
    check(dds_set_status_mask(data_writer, DDS_PUBLICATION_MATCHED_STATUS), "writer status mask");
    waitset = check(dds_create_waitset(participant), "creating the waitset");
    data_cond = check(dds_create_readcondition(data_reader, DDS_ANY_STATE), "read condition");
    stop_cond = check(dds_create_readcondition(stop_reader, DDS_ANY_STATE), "read condition");
    check(dds_waitset_attach(waitset, data_cond, 0), "waitset attach");
    check(dds_waitset_attach(waitset, stop_cond, 0), "waitset attach");
    check(dds_waitset_attach(waitset, data_reader, 0), "waitset attach");
    check(dds_waitset_attach(waitset, data_writer, 0), "waitset attach");
  }

  void exchange_handshakes() {
    std::string version = handshake.vtisim_version;
    std::string hash = handshake.scenario_hash;
    std::string run_id = settings.run_id;
    std::string host = host_name();
    vti_dds_Handshake mine{};
    mine.role = role == PeerRole::vehicle ? vti_dds_ROLE_VEHICLE : vti_dds_ROLE_TRACK;
    mine.scenario_hash = hash.data();
    mine.coupling_dt_s = handshake.coupling_dt_s;
    mine.vtisim_version = version.data();
    mine.run_id = run_id.data();
    mine.pid = getpid();
    mine.host = host.data();
    mine.peer_seen = false;
    std::string my_refusal = handshake.refusal;
    mine.refusal = my_refusal.data();
    check(dds_write(hs_writer, &mine), "publishing the handshake");

    // Done when this side has the peer's handshake and the peer has confirmed (peer_seen)
    // that it has this side's. A refusal waits for that confirmation too (at most a few
    // seconds), so both sides refuse with both values instead of one timing out.
    // A side that refuses to run waits only a few seconds for a peer to tell: the peer may
    // not be started yet, and then waits out its own startup_timeout_s as before.
    auto deadline = after_seconds(handshake.refusal.empty()
                                      ? settings.startup_timeout_s
                                      : std::min(settings.startup_timeout_s, 3.0));
    dds_entity_t ws = check(dds_create_waitset(participant), "creating the waitset");
    dds_entity_t cond = check(dds_create_readcondition(hs_reader, DDS_ANY_STATE), "condition");
    check(dds_waitset_attach(ws, cond, 0), "waitset attach");
    bool have_peer = false, peer_has_mine = false;
    std::string refusal = handshake.refusal;
    while (!(have_peer && peer_has_mine)) {
      void* buf[1] = {nullptr};
      dds_sample_info_t info;
      dds_return_t n = check(dds_take(hs_reader, buf, &info, 1, 1), "taking the handshake");
      if (n > 0) {
        if (info.valid_data) {
          const auto* peer_hs = static_cast<const vti_dds_Handshake*>(buf[0]);
          if (peer_hs->peer_seen) peer_has_mine = true;
          if (!have_peer) {
            have_peer = true;
            PeerRole their_role =
                peer_hs->role == vti_dds_ROLE_VEHICLE ? PeerRole::vehicle : PeerRole::track;
            HandshakeInfo theirs{peer_hs->scenario_hash, peer_hs->coupling_dt_s,
                                 peer_hs->vtisim_version};
            peer_desc = fmt::format("{} process {} on {}", role_name(their_role),
                                    static_cast<long long>(peer_hs->pid), peer_hs->host);
            const std::string their_refusal = peer_hs->refusal ? peer_hs->refusal : "";
            if (!refusal.empty()) {
              // This side refuses: the peer has its reason once it confirms (peer_seen).
            } else if (!their_refusal.empty()) {
              refusal = fmt::format("the {} refuses to run: {}", peer_desc, their_refusal);
              deadline = std::min(deadline, after_seconds(3.0));
            } else {
              try {
                check_handshake(role, handshake, their_role, theirs, peer_desc);
              } catch (const ExchangeError& e) {
                refusal = e.what();
                deadline = std::min(deadline, after_seconds(3.0));
              }
            }
          }
        }
        dds_return_loan(hs_reader, buf, n);
        if (have_peer && !mine.peer_seen) {
          mine.peer_seen = true;
          check(dds_write(hs_writer, &mine), "confirming the handshake");
        }
        continue;  // look for more at once
      }
      auto left = std::chrono::duration<double>(deadline - Clock::now()).count();
      if (left <= 0) {
        if (!refusal.empty()) break;
        dds_delete(ws);
        if (have_peer)
          throw ExchangeError(fmt::format(
              "the {} sent its handshake but never confirmed this side's within {} s "
              "(coupling.dds.startup_timeout_s)",
              peer(), settings.startup_timeout_s));
        throw ExchangeError(fmt::format(
            "no {} process answered the handshake of run '{}' within {} s "
            "(coupling.dds.startup_timeout_s); is it running, with the same --run-id{}?",
            role_name(peer_role), settings.run_id, settings.startup_timeout_s,
            settings.peers.empty() ? " on this host" : " and reachable --peer hosts"));
      }
      check(dds_waitset_wait(ws, nullptr, 0, nanoseconds(left)), "waiting for the handshake");
    }
    dds_delete(ws);
    if (!refusal.empty()) {
      stopped = true;
      throw ExchangeError(refusal);
    }
    wait_for_data_match(deadline);
  }

  // Waits (bounded) until `writer` has matched a reader; false if it did not in time.
  bool wait_until_matched(dds_entity_t writer, Clock::time_point deadline) {
    dds_entity_t ws = check(dds_create_waitset(participant), "creating the waitset");
    uint32_t mask = 0;
    dds_get_status_mask(writer, &mask);
    dds_set_status_mask(writer, mask | DDS_PUBLICATION_MATCHED_STATUS);
    check(dds_waitset_attach(ws, writer, 0), "waitset attach");
    bool matched = false;
    for (;;) {
      dds_publication_matched_status_t pm;
      check(dds_get_publication_matched_status(writer, &pm), "matched status");
      if (pm.current_count >= 1) {
        matched = true;
        break;
      }
      auto left = std::chrono::duration<double>(deadline - Clock::now()).count();
      if (left <= 0) break;
      dds_waitset_wait(ws, nullptr, 0, nanoseconds(left));
    }
    dds_delete(ws);
    return matched;
  }

  // Data topics matched both ways, and the peer reads this side's stop messages: the first
  // loads cannot be sent into the void, nor a stop message lost.
  void wait_for_data_match(Clock::time_point deadline) {
    if (!wait_until_matched(stop_writer, deadline))
      throw ExchangeError(fmt::format(
          "the {} answered the handshake but does not read this side's stop messages within "
          "{} s (coupling.dds.startup_timeout_s)",
          peer(), settings.startup_timeout_s));
    for (;;) {
      dds_publication_matched_status_t pm;
      dds_subscription_matched_status_t sm;
      check(dds_get_publication_matched_status(data_writer, &pm), "matched status");
      check(dds_get_subscription_matched_status(data_reader, &sm), "matched status");
      if (pm.current_count >= 1 && sm.current_count >= 1) return;
      auto left = std::chrono::duration<double>(deadline - Clock::now()).count();
      if (left <= 0)
        throw ExchangeError(fmt::format(
            "the {} answered the handshake but its data topics did not match within {} s "
            "(coupling.dds.startup_timeout_s)",
            peer(), settings.startup_timeout_s));
      check(dds_waitset_wait(waitset, nullptr, 0, nanoseconds(std::min(left, 0.1))),
            "waiting for the peer's topics");
    }
  }

  void send_stop(vti_dds_StopReason reason, std::int64_t step, const std::string& message) {
    std::string text = message;
    vti_dds_RunStop stop{};
    stop.role = role == PeerRole::vehicle ? vti_dds_ROLE_VEHICLE : vti_dds_ROLE_TRACK;
    stop.reason = reason;
    stop.step = step;
    stop.message = text.data();
    stopped = true;
    check(dds_write(stop_writer, &stop), "publishing the stop message");
    // Delivered before this participant goes away, so the peer reads why.
    dds_wait_for_acks(stop_writer, nanoseconds(2.0));
  }

  // A stop message from the peer, if one arrived: failure -> throws; completion -> recorded.
  void take_stop() {
    void* buf[1] = {nullptr};
    dds_sample_info_t info;
    dds_return_t n = check(dds_take(stop_reader, buf, &info, 1, 1), "taking the stop message");
    if (n <= 0) return;
    if (!info.valid_data) {
      dds_return_loan(stop_reader, buf, n);
      return;
    }
    const auto* stop = static_cast<const vti_dds_RunStop*>(buf[0]);
    auto reason = stop->reason;
    auto step = static_cast<std::int64_t>(stop->step);
    std::string message = stop->message ? stop->message : "";
    dds_return_loan(stop_reader, buf, n);
    if (reason == vti_dds_STOP_FAILED) {
      stopped = true;  // the peer is gone; nothing to tell it
      throw ExchangeError(fmt::format("the {} stopped at step {}: {}", peer(), step, message));
    }
    peer_completed = true;
    peer_completed_steps = step;
  }

  // The peer left (participant gone) or its liveliness lease ran out: throws.
  void check_peer_alive(const char* waiting_for, std::int64_t step) {
    // Reading a status also resets its trigger, so the waitset does not wake again for it.
    dds_liveliness_changed_status_t lc;
    dds_subscription_matched_status_t sm;
    dds_publication_matched_status_t pm;
    check(dds_get_liveliness_changed_status(data_reader, &lc), "liveliness status");
    check(dds_get_subscription_matched_status(data_reader, &sm), "matched status");
    check(dds_get_publication_matched_status(data_writer, &pm), "matched status");
    if (pm.current_count == 0) sm.current_count = 0;  // its reader left: the peer is gone too
    if (lc.alive_count == 0 || sm.current_count == 0) {
      stopped = true;
      throw ExchangeError(fmt::format(
          "lost the {} while waiting for the {} of step {}: it {}",
          peer(), waiting_for, step,
          sm.current_count == 0
              ? "left the run without a stop message (killed or crashed)"
              : fmt::format("showed no sign of life for more than its {} s liveliness lease "
                            "(hung or stopped, killed, or its host or network went away: DDS "
                            "cannot tell these apart)",
                            settings.liveliness_lease_s)));
    }
  }

  // Waits for the sample of `step` on the data reader, taken into `*target`.
  // Returns false only when the peer completed the run at exactly `step` (track side).
  template <class Sample>
  bool receive(Sample* target, std::int64_t step, const char* what) {
    if (stopped) throw std::logic_error("DdsExchange: receive after finish() or fail()");
    if (step != next_receive)
      throw std::logic_error(fmt::format("DdsExchange: receive of step {} while step {} is due",
                                         step, next_receive));
    const auto deadline = after_seconds(settings.timeout_s);
    for (;;) {
      void* buf[1] = {target};
      dds_sample_info_t info;
      dds_return_t n = check(dds_take(data_reader, buf, &info, 1, 1), "taking a sample");
      if (n > 0 && info.valid_data) {
        validate(target->step, target->t_s, step, what);
        return true;
      }
      if (n > 0) continue;  // a dispose/unregister notice, no data: look again
      take_stop();
      if (peer_completed) {
        if (role == PeerRole::track && peer_completed_steps == step) return false;
        stopped = true;
        throw ExchangeError(fmt::format(
            "the {} finished the run after {} steps while this {} process waits for the {} "
            "of step {}",
            peer(), peer_completed_steps, role_name(role), what, step));
      }
      check_peer_alive(what, step);
      auto left = std::chrono::duration<double>(deadline - Clock::now()).count();
      if (left <= 0) {
        stopped = true;
        throw ExchangeError(fmt::format(
            "no {} for step {} from the {} within {} s (coupling.dds.timeout_s): it is alive "
            "for DDS but does not answer (hung, or far slower than the timeout allows)",
            what, step, peer(), settings.timeout_s));
      }
      check(dds_waitset_wait(waitset, nullptr, 0, nanoseconds(left)), "waiting for a sample");
    }
  }

  void validate(std::int64_t got_step, double got_t, std::int64_t step, const char* what) {
    auto refuse = [&](const std::string& why) {
      auto message = fmt::format("{} sample from the {} refused: {}", what, peer(), why);
      try {
        send_stop(vti_dds_STOP_FAILED, step, message);  // the peer stops with the same reason
      } catch (...) {
      }
      throw ExchangeError(message);
    };
    if (got_step < step)
      refuse(fmt::format("it is for step {} while step {} is due (duplicated or out of order)",
                         got_step, step));
    if (got_step > step)
      refuse(fmt::format("it is for step {} while step {} is due (steps {}..{} lost)", got_step,
                         step, step, got_step - 1));
    if (!std::isfinite(got_t) || !(got_t > last_received_t))
      refuse(fmt::format("step {} has time {} s, not after the previous sample's {} s",
                         got_step, got_t, last_received_t));
    // States answer the loads of the same step: their time is t + dt, after the loads' t.
    if (role == PeerRole::vehicle && !(got_t > last_sent_t))
      refuse(fmt::format("step {} has time {} s, not after its loads' time {} s",
                         got_step, got_t, last_sent_t));
    last_received_t = got_t;
    ++next_receive;
  }

  void before_send(std::int64_t step, double t_s) {
    if (stopped) throw std::logic_error("DdsExchange: send after finish() or fail()");
    if (step != next_send)
      throw std::logic_error(
          fmt::format("DdsExchange: send of step {} while step {} is due", step, next_send));
    if (!std::isfinite(t_s) || !(t_s > last_sent_t))
      throw std::logic_error(fmt::format(
          "DdsExchange: step {} sent with time {} s, not after {} s", step, t_s,
          last_sent_t));
  }

  void write(const void* sample, std::int64_t step, const char* what) {
    dds_return_t rc = dds_write(data_writer, sample);
    if (rc < 0) {
      stopped = true;
      throw ExchangeError(fmt::format("sending the {} of step {} to the {} failed: {}", what, step,
                                      peer(), dds_strretcode(rc)));
    }
  }
};

DdsExchange::DdsExchange(PeerRole role, const DdsSettings& settings,
                         const HandshakeInfo& handshake)
    : impl_(std::make_unique<Impl>(role, settings, handshake)) {
  impl_->create_entities();
  impl_->exchange_handshakes();
}

DdsExchange::~DdsExchange() = default;

PeerRole DdsExchange::role() const { return impl_->role; }
const std::string& DdsExchange::peer_description() const { return impl_->peer_desc; }
double DdsExchange::received_time_s() const { return impl_->last_received_t; }

void DdsExchange::resume_at(std::int64_t steps_done) {
  Impl& m = *impl_;
  if (m.next_send != 0 || m.next_receive != 0)
    throw std::logic_error("DdsExchange::resume_at after the exchange started");
  // The times of the steps before are not known here: the next samples' are checked against
  // each other from then on.
  m.next_send = m.next_receive = steps_done + 1;
}

// `label` differs from `step` only under fault injection (dds_fault_injection.hpp).
void DdsExchange::write_loads(std::int64_t step, std::int64_t label, double t_s,
                              std::span<const ContactLoad> loads) {
  Impl& m = *impl_;
  m.before_send(step, t_s);
  m.loads_out.resize(loads.size());  // no allocation once the wheel count is reached
  for (std::size_t i = 0; i < loads.size(); ++i) {
    const auto& l = loads[i];
    m.loads_out[i] = {l.wheel, l.rail, l.s_m, l.y_m, l.fx_N, l.fy_N, l.fz_N, l.mx_Nm};
  }
  vti_dds_LoadsSample sample{};
  sample.step = label;
  sample.t_s = t_s;
  sample.loads._maximum = sample.loads._length = static_cast<uint32_t>(loads.size());
  sample.loads._buffer = m.loads_out.data();
  sample.loads._release = false;
  m.write(&sample, step, "loads");
  m.last_sent_t = t_s;
  ++m.next_send;
}

void DdsExchange::send_loads(std::int64_t step, double t_s, std::span<const ContactLoad> loads) {
  if (impl_->role != PeerRole::vehicle) throw std::logic_error("send_loads on the track side");
  write_loads(step, step, t_s, loads);
}

std::span<const RailState> DdsExchange::receive_states(std::int64_t step) {
  Impl& m = *impl_;
  if (m.role != PeerRole::vehicle) throw std::logic_error("receive_states on the track side");
  if (step >= m.next_send)
    throw std::logic_error(fmt::format("receive_states({}) before send_loads({})", step, step));
  m.receive(&m.states_in, step, "rail states");
  const auto& seq = m.states_in.states;
  m.states_view.resize(seq._length);
  for (uint32_t i = 0; i < seq._length; ++i) {
    const auto& s = seq._buffer[i];
    m.states_view[i] = {s.wheel, s.rail, s.uy_m, s.uz_m, s.roll_rad, s.vy_mps, s.vz_mps,
                        s.roll_rate_rad_s};
  }
  return m.states_view;
}

std::optional<std::span<const ContactLoad>> DdsExchange::receive_loads(std::int64_t step) {
  Impl& m = *impl_;
  if (m.role != PeerRole::track) throw std::logic_error("receive_loads on the vehicle side");
  if (!m.receive(&m.loads_in, step, "loads")) return std::nullopt;
  const auto& seq = m.loads_in.loads;
  m.loads_view.resize(seq._length);
  for (uint32_t i = 0; i < seq._length; ++i) {
    const auto& l = seq._buffer[i];
    m.loads_view[i] = {l.wheel, l.rail, l.s_m, l.y_m, l.fx_N, l.fy_N, l.fz_N, l.mx_Nm};
  }
  return std::span<const ContactLoad>(m.loads_view);
}

void DdsExchange::send_states(std::int64_t step, double t_s, std::span<const RailState> states) {
  Impl& m = *impl_;
  if (m.role != PeerRole::track) throw std::logic_error("send_states on the vehicle side");
  if (step >= m.next_receive)
    throw std::logic_error(fmt::format("send_states({}) before receive_loads({})", step, step));
  m.before_send(step, t_s);
  m.states_out.resize(states.size());
  for (std::size_t i = 0; i < states.size(); ++i) {
    const auto& s = states[i];
    m.states_out[i] = {s.wheel, s.rail, s.uy_m, s.uz_m, s.roll_rad, s.vy_mps, s.vz_mps,
                       s.roll_rate_rad_s};
  }
  vti_dds_StatesSample sample{};
  sample.step = step;
  sample.t_s = t_s;
  sample.states._maximum = sample.states._length = static_cast<uint32_t>(states.size());
  sample.states._buffer = m.states_out.data();
  sample.states._release = false;
  m.write(&sample, step, "rail states");
  m.last_sent_t = t_s;
  ++m.next_send;
}

void DdsExchange::finish(std::int64_t steps) {
  if (impl_->stopped) return;
  impl_->send_stop(vti_dds_STOP_COMPLETED, steps, "run completed");
}

void DdsExchange::fail(const std::string& message) {
  if (impl_->stopped) return;
  impl_->send_stop(vti_dds_STOP_FAILED, impl_->current_step(), message);
}

}  // namespace vti::coupling
