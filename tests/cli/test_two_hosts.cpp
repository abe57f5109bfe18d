// Issue 12, "Two hosts, tested": the standard approach's two processes in two network
// namespaces joined by a veth pair, each with its own address, finding each other with
// --peer (unicast discovery, multicast off: coupling/dds_settings.hpp). The run's wheels.csv
// must equal the single-host run's bit for bit: the exchange carries the doubles unchanged and
// both processes compute the same sequence, so any difference is a defect (tolerance 0).
// A variant adds delay on the link and times the exchange against the link's round trip
// (`vtisim bench exchange --peer`): netem where the kernel has it, else a user-space TUN
// link with the same fixed delay (tests/support/delay_link.cpp). Needs root and `ip netns`;
// skipped with a message otherwise.
#include <gtest/gtest.h>

#include <unistd.h>

#include <csignal>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "support/run_vtisim.hpp"

using vti::test::run_vtisim;
using vti::test::TempDir;

namespace {

const std::string kScenario = VTI_SOURCE_DIR "/scenarios/vehicle_tangent_fe.yaml";
// Short and coarse as in test_coupled_runs.cpp: a few seconds of IDA per run.
const std::string kShort =
    " --quiet --set end_time_s=0.01 --set track.length_m=42 --set track.mesh.element_length_m=0.3"
    " --set solver.implicit.rtol=1e-3 --set solver.implicit.atol_m=1e-8";

int sh(const std::string& cmd) {
  const int status = std::system((cmd + " >/dev/null 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Two namespaces A (10.231.N.1) and B (10.231.N.2) joined by a veth pair.
class TwoHosts : public ::testing::Test {
 public:
  std::string a, b, va, vb, ip_a, ip_b;  // namespaces, veth ends, their addresses

 protected:
  bool made = false;

  void SetUp() override {
    if (geteuid() != 0) GTEST_SKIP() << "two-host test: needs root for ip netns (skipped)";
    const std::string n = std::to_string(getpid() % 200 + 20);
    a = "vti_a" + n, b = "vti_b" + n, va = "vtia" + n, vb = "vtib" + n;
    ip_a = "10.231." + n + ".1", ip_b = "10.231." + n + ".2";
    sh("ip netns del " + a);
    sh("ip netns del " + b);
    if (sh("ip netns add " + a) != 0 || sh("ip netns add " + b) != 0)
      GTEST_SKIP() << "two-host test: `ip netns add` does not work here (skipped)";
    made = true;
    const std::string steps[] = {
        "ip link add " + va + " type veth peer name " + vb,
        "ip link set " + va + " netns " + a, "ip link set " + vb + " netns " + b,
        "ip -n " + a + " addr add " + ip_a + "/24 dev " + va,
        "ip -n " + b + " addr add " + ip_b + "/24 dev " + vb,
        "ip -n " + a + " link set " + va + " up", "ip -n " + b + " link set " + vb + " up",
        "ip -n " + a + " link set lo up", "ip -n " + b + " link set lo up"};
    for (const auto& s : steps)
      if (sh(s) != 0) GTEST_SKIP() << "two-host test: '" << s << "' failed (skipped)";
  }
  void TearDown() override {
    if (!made) return;
    sh("ip netns del " + a);  // takes the veth pair with it
    sh("ip netns del " + b);
  }

  // `vtisim track` in A and `vtisim mbs` in B, by hand as on two machines; B's wheels.csv.
  std::string two_host_run(const TempDir& dir, const std::string& tag) {
    const auto out_a = dir.path / (tag + "_track"), out_b = dir.path / (tag + "_mbs");
    const std::string run_id = "two_hosts_" + tag + "_" + std::to_string(getpid());
    const std::string exe = VTISIM_EXE;
    const std::string track = "ip netns exec " + a + " " + exe + " track " + kScenario + kShort +
                              " --run-id " + run_id + " --peer " + ip_b + " --out " +
                              out_a.string() + " 2>" + (dir.path / (tag + "_track.err")).string();
    const std::string mbs = "ip netns exec " + b + " " + exe + " mbs " + kScenario + kShort +
                            " --run-id " + run_id + " --peer " + ip_a + " --out " +
                            out_b.string() + " 2>" + (dir.path / (tag + "_mbs.err")).string();
    const int status = std::system(("(" + track + ") & (" + mbs + "); m=$?; wait $!; t=$?; "
                                    "exit $((m * 16 + t))").c_str());
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0)
        << "track: " << slurp(dir.path / (tag + "_track.err"))
        << "\nmbs: " << slurp(dir.path / (tag + "_mbs.err"));
    EXPECT_EQ(read_peer(out_b / "report.json"), "track");
    return slurp(out_b / "wheels.csv");
  }

  static std::string read_peer(const std::filesystem::path& report) {
    if (!std::filesystem::exists(report)) return "(no report)";
    const std::string peer = nlohmann::json::parse(slurp(report)).value("peer", "");
    return peer.find("track") != std::string::npos ? "track" : peer;
  }
};

std::string single_host_wheels(const TempDir& dir) {
  auto r = run_vtisim("run " + kScenario + " --mode standard" + kShort + " --out " +
                      (dir.path / "one_host").string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return slurp(dir.path / "one_host" / "wheels.csv");
}

}  // namespace

TEST_F(TwoHosts, StandardRunOverAVethLinkEqualsTheSingleHostRun) {
  TempDir dir("two_hosts");
  const std::string one = single_host_wheels(dir);
  ASSERT_GT(one.size(), 1000u);
  const std::string two = two_host_run(dir, "veth");
  EXPECT_EQ(two, one);  // bit for bit (tolerance 0, see the file comment)
}

// The delay without netem: the veth pair goes down (so that DDS finds only the delayed
// link) and vti_delay_link joins the namespaces by a point-to-point TUN link with the same
// fixed one-way delay (tests/support/delay_link.cpp), on addresses 10.232.N.1/2.
class UserSpaceDelayLink {
 public:
  UserSpaceDelayLink(TwoHosts& h, const std::string& n, double delay_us) : h_(h) {
    sh("ip -n " + h.a + " link set " + h.va + " down");
    sh("ip -n " + h.b + " link set " + h.vb + " down");
    old_a_ = h.ip_a, old_b_ = h.ip_b;
    h.ip_a = "10.232." + n + ".1", h.ip_b = "10.232." + n + ".2";
    const std::string da = "vtda" + n, db = "vtdb" + n;
    const std::string cmd = std::string(VTI_DELAY_LINK_EXE) + " " + h.a + " " + da + " " + h.b +
                            " " + db + " " + std::to_string(delay_us);
    pipe_ = popen(cmd.c_str(), "r");
    char line[64] = {0};
    ready_ = pipe_ && std::fgets(line, sizeof line, pipe_) &&
             std::sscanf(line, "ready %d", &pid_) == 1 && pid_ > 0;
    ready_ = ready_ &&
             sh("ip -n " + h.a + " addr add " + h.ip_a + " peer " + h.ip_b + " dev " + da) == 0 &&
             sh("ip -n " + h.b + " addr add " + h.ip_b + " peer " + h.ip_a + " dev " + db) == 0 &&
             sh("ip -n " + h.a + " link set " + da + " up") == 0 &&
             sh("ip -n " + h.b + " link set " + db + " up") == 0;
  }
  ~UserSpaceDelayLink() {
    if (pid_ > 0) kill(pid_, SIGTERM);
    if (pipe_) pclose(pipe_);  // the devices go with the process
    h_.ip_a = old_a_, h_.ip_b = old_b_;
    sh("ip -n " + h_.a + " link set " + h_.va + " up");
    sh("ip -n " + h_.b + " link set " + h_.vb + " up");
  }
  bool ready() const { return ready_; }

 private:
  TwoHosts& h_;
  std::string old_a_, old_b_;
  FILE* pipe_ = nullptr;
  int pid_ = 0;
  bool ready_ = false;
};

TEST_F(TwoHosts, DelayedLinkGivesTheSameRunAndTheExchangeCostFollowsTheRoundTrip) {
  TempDir dir("two_hosts_delay");
  const std::string one = single_host_wheels(dir);
  const std::string n = std::to_string(getpid() % 200 + 20);
  for (const std::string delay : {"none", "0.2ms", "1ms"}) {
    // Delay on both ends' egress: the round trip grows by twice the delay. With netem where
    // the kernel has it, else with the user-space delay link.
    std::optional<UserSpaceDelayLink> user_link;
    std::string how = "netem";
    if (delay != "none" &&
        (sh("ip netns exec " + a + " tc qdisc replace dev " + va + " root netem delay " + delay) != 0 ||
         sh("ip netns exec " + b + " tc qdisc replace dev " + vb + " root netem delay " + delay) != 0)) {
      how = "vti_delay_link";
      user_link.emplace(*this, n, delay == "1ms" ? 1000.0 : 200.0);
      if (!user_link->ready())
        GTEST_SKIP() << "two-host test: no netem qdisc and the TUN delay link could not be "
                        "set up (the undelayed link was measured, the delays skipped)";
    }
    if (delay != "none") {
      // The run id takes letters, digits and '_' only: "0.2ms" -> "0p2ms".
      std::string tag = "delay_" + delay;
      std::replace(tag.begin(), tag.end(), '.', 'p');
      EXPECT_EQ(two_host_run(dir, tag), one) << delay;
    }
    const auto json = dir.path / ("bench_" + delay + ".json");
    const int rc = sh("ip netns exec " + b + " " + VTISIM_EXE + " bench exchange --steps 200 "
                      "--warmup 20 --ddsperf-s 2 --peer " + ip_a + " --peer-back " + ip_b +
                      " --peer-exec 'ip netns exec " + a + "' --json " + json.string());
    ASSERT_EQ(rc, 0) << delay;
    const auto j = nlohmann::json::parse(slurp(json));
    const double exchange_us = j["exchange_round_trip_us"]["median"];
    const double link_us = j["ddsperf_waitset_round_trip_us"]["median"];
    const double added_us = delay == "none" ? 0.0 : 2 * (delay == "1ms" ? 1000.0 : 200.0);
    // One exchange is one round trip over the link: at least the added delay, and within
    // the link's own DDS round trip (ddsperf) plus the exchange's local cost (tens of µs).
    EXPECT_GT(exchange_us, added_us) << delay;
    EXPECT_GT(link_us, added_us) << delay;
    EXPECT_LT(exchange_us, 1.5 * link_us + 200.0) << delay;
    std::printf("two hosts, delay %s (%s): exchange median %.1f us, ddsperf waitset round trip "
                "%.1f us\n",
                delay.c_str(), delay == "none" ? "veth" : how.c_str(), exchange_us, link_us);
  }
}
