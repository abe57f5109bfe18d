// vtisim bench exchange: wall time of one coupling-step exchange of the standard approach
// (loads of 8 wheels to the track process, rail states back, over Cyclone DDS), and in the same
// run the round trip of Cyclone DDS's own `ddsperf ping` / `ddsperf pong` with the same
// configuration, so the transport's overhead over bare DDS is one ratio (docs/DESIGN.md, "Scale").
#include <algorithm>
#include <cstdlib>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <numeric>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unistd.h>
#include <vector>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "coupling/dds_settings.hpp"
#include "scenario/coupling_config.hpp"
#include "coupling/dds_transport.hpp"
#include "runs/process_launcher.hpp"
#include "runs/run_output.hpp"
#include "vtisim/command_registry.hpp"
#include "vtisim/exchange_self_test.hpp"
#include "vtisim/scenario_args.hpp"

namespace vtisim {
namespace {

using namespace vti::coupling;
using namespace vti::scenario;
using namespace vti::runs;
namespace fs = std::filesystem;

struct BenchArgs {
  long steps = 20000;
  long warmup = 500;
  int wheels = 8;
  double ddsperf_s = 3.0;
  std::string ddsperf = "/usr/bin/ddsperf";
  std::string json_file;
  // Two hosts (or network namespaces): the track peer and ddsperf pong run behind
  // `peer_exec` (e.g. "ip netns exec A", or "ssh host"), reached at `peer`, and reach this
  // process at `peer_back`. Empty: both on this host over loopback.
  std::string peer, peer_back, peer_exec;
};

std::vector<std::string> words(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

// argv behind the peer's prefix.
std::vector<std::string> on_peer(const BenchArgs& a, std::vector<std::string> argv) {
  std::vector<std::string> full = words(a.peer_exec);
  if (!full.empty() && full[0].find('/') == std::string::npos) {  // the launcher uses execve
    const char* path = std::getenv("PATH");
    for (const std::string& dir : words(std::regex_replace(path ? path : "", std::regex(":"), " ")))
      if (fs::exists(fs::path(dir) / full[0])) {
        full[0] = (fs::path(dir) / full[0]).string();
        break;
      }
  }
  full.insert(full.end(), argv.begin(), argv.end());
  return full;
}

std::vector<std::string> listed(const std::string& host) {
  return host.empty() ? std::vector<std::string>{} : std::vector<std::string>{host};
}

struct Stats {
  double min, median, mean, p90, p99, max;
};

// Statistics of `s` in microseconds.
Stats stats_us(std::vector<double> s) {
  std::sort(s.begin(), s.end());
  auto at = [&](double q) { return 1e6 * s[static_cast<std::size_t>(q * (s.size() - 1))]; };
  return {1e6 * s.front(), at(0.5), 1e6 * std::accumulate(s.begin(), s.end(), 0.0) / s.size(),
          at(0.9), at(0.99), 1e6 * s.back()};
}

nlohmann::json to_json(const Stats& s) {
  return {{"min", s.min}, {"median", s.median}, {"mean", s.mean},
          {"p90", s.p90}, {"p99", s.p99},       {"max", s.max}};
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A temporary folder for the children's output, removed on every exit path.
struct ScratchDir {
  fs::path path = fs::temp_directory_path() / fmt::format("vtisim_bench_exchange_{}", getpid());
  ScratchDir() { fs::create_directories(path); }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

// Per-step exchange with a `vtisim exchange-peer --role track` child; this process is the
// vehicle. The first `warmup` steps are left out of the statistics.
std::vector<double> time_exchange(const BenchArgs& a, const ScratchDir& dir) {
  const double dt_s = 1e-5;
  auto scenario = ScenarioArgs{}.load();  // the embedded default, as the child reads it
  DdsSettings settings;
  settings.run_id = make_run_id();
  settings.peers = listed(a.peer);
  read_dds_settings(scenario, settings);
  ProcessGroup group;
  std::vector<std::string> track{this_executable().string(), "exchange-peer", "--role", "track",
                                 "--run-id", settings.run_id, "--dt-s", fmt::format("{}", dt_s),
                                 "--wheels", std::to_string(a.wheels)};
  if (!a.peer_back.empty()) track.insert(track.end(), {"--peer", a.peer_back});
  group.start({"track (exchange-peer)", on_peer(a, track), {}, dir.path / "track.out"});
  VehicleSelfTestResult r;
  {
    DdsExchange exchange(PeerRole::vehicle, settings, HandshakeInfo{scenario.hash_hex(), dt_s});
    r = run_vehicle_self_test(exchange, a.warmup + a.steps, a.wheels, dt_s, true);
  }
  auto report = group.wait();
  if (!report.ok()) throw std::runtime_error("the track peer failed: " + report.summary());
  return {r.round_trip_s.begin() + a.warmup, r.round_trip_s.end()};
}

struct DdsperfResult {
  double median_us = 0, mean_us = 0;
  long roundtrips = 0;
  int intervals = 0;
  std::string config;
};

// ddsperf ping/pong for `seconds`, same configuration as the exchange, its own domain id so
// no other run's traffic mixes in. Its ping side prints one line per second:
//   "... size 12 mean 14.912us min 10.425us 50% 11.876us 90% ... cnt 33261".
// Those figures are half round trips: ddsperf records (t_pong_received - t_ping_sent) / 2
// (update_roundtrip in its process_pong), a one-way latency estimate. They are doubled here
// to give the round trip the exchange is compared with (shown on a link with a known delay:
// tests/cli/test_two_hosts.cpp). The first second (discovery, warm-up) is left out when there
// are more.
DdsperfResult time_ddsperf(const BenchArgs& a, const ScratchDir& dir, const std::string& mode) {
  if (!fs::exists(a.ddsperf))
    throw std::runtime_error(fmt::format(
        "--ddsperf {}: not found (Debian package cyclonedds-tools provides /usr/bin/ddsperf)",
        a.ddsperf));
  DdsperfResult res;
  auto config = choose_dds_config(listed(a.peer));
  std::vector<std::pair<std::string, std::string>> env, pong_env;
  if (!config.from_user) {
    env.push_back({"CYCLONEDDS_URI", config.xml});
    pong_env.push_back({"CYCLONEDDS_URI", a.peer.empty() ? config.xml
                                                         : cyclonedds_config_xml(listed(a.peer_back))});
  }
  res.config = config.from_user ? "user CYCLONEDDS_URI"
               : a.peer.empty() ? "generated loopback configuration"
                                : "generated configuration, unicast peer " + a.peer;
  const std::string domain = std::to_string(100 + getpid() % 100);
  const int seconds = std::max(2, static_cast<int>(std::lround(a.ddsperf_s)));
  ProcessGroup group;
  group.start({"ddsperf pong",
               on_peer(a, {a.ddsperf, "-i", domain, "-D", std::to_string(seconds + 2), "pong", mode}),
               pong_env,
               dir.path / "pong.out"});
  group.start({"ddsperf ping",
               {a.ddsperf, "-i", domain, "-D", std::to_string(seconds + 1), "ping", mode},
               env,
               dir.path / "ping.out"});
  auto report = group.wait();
  if (!report.ok()) throw std::runtime_error("ddsperf failed: " + report.summary());
  const std::string out = slurp(dir.path / "ping.out");
  std::error_code ec;
  fs::remove(dir.path / "ping.out", ec);
  fs::remove(dir.path / "pong.out", ec);
  const std::regex line(
      R"(size \d+ mean ([0-9.]+)us min [0-9.]+us 50% ([0-9.]+)us .* cnt (\d+))");
  struct Interval {
    double mean, median;
    long cnt;
  };
  std::vector<Interval> intervals;
  for (auto it = std::sregex_iterator(out.begin(), out.end(), line); it != std::sregex_iterator();
       ++it)
    intervals.push_back({2 * std::stod((*it)[1]), 2 * std::stod((*it)[2]), std::stol((*it)[3])});
  if (intervals.empty())
    throw std::runtime_error("ddsperf ping printed no round-trip line; its output:\n" + out);
  if (intervals.size() > 1) intervals.erase(intervals.begin());
  // Per-second medians combined weighted by their round-trip counts (ddsperf gives no
  // overall median).
  double wm = 0, wmean = 0;
  for (const auto& i : intervals) {
    wm += i.median * i.cnt;
    wmean += i.mean * i.cnt;
    res.roundtrips += i.cnt;
  }
  res.median_us = wm / res.roundtrips;
  res.mean_us = wmean / res.roundtrips;
  res.intervals = static_cast<int>(intervals.size());
  return res;
}

nlohmann::json to_json(const DdsperfResult& r) {
  return {{"median", r.median_us},
          {"mean", r.mean_us},
          {"roundtrips", r.roundtrips},
          {"intervals_s", r.intervals},
          {"note", "per-second medians weighted by count, first second left out"}};
}

int run_bench(const BenchArgs& a) {
  ScratchDir dir;
  auto exchange = stats_us(time_exchange(a, dir));
  std::printf(
      "exchange round trip (%d wheels: loads to the track process, rail states back; %ld "
      "steps):\n  median %.1f us, mean %.1f us, p90 %.1f us, p99 %.1f us, min %.1f us, max "
      "%.1f us\n",
      a.wheels, a.steps, exchange.median, exchange.mean, exchange.p90, exchange.p99, exchange.min,
      exchange.max);
  // ddsperf answers in a listener (on Cyclone's receive thread) by default; the exchange
  // waits in a waitset on the application thread, as ddsperf's waitset mode does, which costs
  // a thread wake-up per hop. Both are measured; the ratio is taken against the waitset mode.
  auto perf = time_ddsperf(a, dir, "listener");
  auto perf_ws = time_ddsperf(a, dir, "waitset");
  const double ratio = exchange.median / perf_ws.median_us;
  const double ratio_listener = exchange.median / perf.median_us;
  std::printf(
      "ddsperf ping/pong round trip (%s, 12-byte samples):\n"
      "  listener mode: median %.1f us, mean %.1f us (%ld round trips over %d s)\n"
      "  waitset mode:  median %.1f us, mean %.1f us (%ld round trips over %d s)\n"
      "ratio exchange / ddsperf (medians): %.2f against waitset mode, %.2f against listener "
      "mode\n",
      perf.config.c_str(), perf.median_us, perf.mean_us, perf.roundtrips, perf.intervals,
      perf_ws.median_us, perf_ws.mean_us, perf_ws.roundtrips, perf_ws.intervals, ratio,
      ratio_listener);
  if (!a.json_file.empty()) {
    nlohmann::json j = {
        {"benchmark", "exchange"},
        {"vtisim_version", VTISIM_VERSION},
        {"wheels", a.wheels},
        {"steps", a.steps},
        {"warmup_steps", a.warmup},
        {"exchange_round_trip_us", to_json(exchange)},
        {"ddsperf_listener_round_trip_us", to_json(perf)},
        {"ddsperf_waitset_round_trip_us", to_json(perf_ws)},
        {"dds_config", perf.config},
        {"ratio_median_vs_ddsperf_waitset", ratio},
        {"ratio_median_vs_ddsperf_listener", ratio_listener},
        {"peer", a.peer.empty() ? nlohmann::json(nullptr) : nlohmann::json(a.peer)},
        {"peer_exec", a.peer_exec}};
    vti::runs::write_json_file(a.json_file, j);
  }
  return 0;
}

const CommandRegistration reg{CommandSpec{
    "bench", "exchange",
    "Time one standard-approach coupling-step exchange over Cyclone DDS (loads to a track "
    "process, rail states back) against ddsperf ping/pong on the same configuration",
    30, [](CLI::App& cmd) -> std::function<int()> {
      auto a = std::make_shared<BenchArgs>();
      cmd.add_option("--steps", a->steps, "Timed coupling steps")
          ->capture_default_str()
          ->check(CLI::Range(10L, 100000000L));
      cmd.add_option("--warmup", a->warmup, "Steps before timing starts")
          ->capture_default_str()
          ->check(CLI::NonNegativeNumber);
      cmd.add_option("--wheels", a->wheels, "Wheels per sample (8: a four-axle vehicle)")
          ->capture_default_str()
          ->check(CLI::Range(1, 1000));
      cmd.add_option("--ddsperf-s", a->ddsperf_s, "Duration of the ddsperf ping/pong run, s")
          ->capture_default_str()
          ->check(CLI::Range(2.0, 60.0));
      cmd.add_option("--ddsperf", a->ddsperf, "The ddsperf program")->capture_default_str();
      cmd.add_option("--json", a->json_file, "Also write the figures to this JSON file");
      cmd.add_option("--peer", a->peer,
                     "Two hosts: address of the track peer's host (then --peer-back and "
                     "usually --peer-exec); default: both on this host over loopback");
      cmd.add_option("--peer-back", a->peer_back, "Two hosts: address of this host, for the peer");
      cmd.add_option("--peer-exec", a->peer_exec,
                     "Two hosts: words put before the peer's commands, e.g. 'ip netns exec B' or "
                     "'ssh HOST' (the same vtisim path and ddsperf must work there)");
      return [a] {
        if (a->peer.empty() != a->peer_back.empty())
          throw std::invalid_argument("--peer and --peer-back go together");
        return run_bench(*a);
      };
    }}};

}  // namespace
}  // namespace vtisim
