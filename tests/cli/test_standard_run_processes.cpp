// The two processes of a standard-approach run as a user meets them: a killed process ends
// the run with a clear error naming it and leaves no orphan, a scenario mismatch between
// processes started by hand is refused with both hashes, and two runs at once on one host do
// not disturb each other.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <regex>
#include <sstream>
#include <thread>

#include "scenario/scenario.hpp"
#include "support/run_vtisim.hpp"

namespace {

using vti::test::run_vtisim;
using vti::test::TempDir;
using Clock = std::chrono::steady_clock;

const std::string kScenario = VTI_SOURCE_DIR "/scenarios/vehicle_tangent_fe.yaml";
// Coarse and short, as in tests/coupling/test_coupled_runs.cpp (IDA at rtol 1e-3 for speed).
const std::vector<std::string> kShort = {"end_time_s=0.005", "track.length_m=42",
                                         "track.mesh.element_length_m=0.3",
                                         "solver.implicit.rtol=1e-3", "solver.implicit.atol_m=1e-8"};

std::string sets(const std::vector<std::string>& s) {
  std::string out;
  for (const auto& v : s) out += " --set " + v;
  return out;
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Starts `vtisim ARGS...` with stderr into `err_file`; returns its pid.
pid_t spawn_vtisim(const std::vector<std::string>& args, const std::filesystem::path& err_file) {
  pid_t pid = fork();
  if (pid == 0) {
    int fd = open(err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, 2);
    int null = open("/dev/null", O_WRONLY);
    dup2(null, 1);
    std::vector<char*> argv;
    std::string exe = VTISIM_EXE;
    argv.push_back(exe.data());
    std::vector<std::string> copy = args;
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(exe.c_str(), argv.data());
    _exit(127);
  }
  return pid;
}

// Runs `vtisim run --mode standard`, SIGKILLs the child named `victim` once both are up, and
// checks the launcher's ending.
void kill_one_and_check(const std::string& victim) {
  TempDir dir("kill_" + victim);
  auto err = dir.path / "launcher.err";
  std::vector<std::string> args = {"run", kScenario, "--mode", "standard", "--quiet", "--out",
                                   (dir.path / "out").string()};
  // Long enough that the run is still going when the kill arrives.
  for (const auto& s : std::vector<std::string>{"end_time_s=5", "track.length_m=42",
                                                "track.mesh.element_length_m=0.3"})
    args.insert(args.end(), {"--set", s});
  pid_t launcher = spawn_vtisim(args, err);
  pid_t track = 0, mbs = 0;
  const std::regex pids("track pid ([0-9]+), vehicle \\(mbs\\) pid ([0-9]+)");
  for (auto t0 = Clock::now(); seconds_since(t0) < 20 && !track;) {
    std::smatch m;
    std::string text = slurp(err);
    if (std::regex_search(text, m, pids)) track = std::stoi(m[1]), mbs = std::stoi(m[2]);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_GT(track, 0) << slurp(err);
  // Let both build their models and start exchanging (the handshake is part of the run too,
  // but the case that matters is a process dying mid-run).
  std::this_thread::sleep_for(std::chrono::seconds(3));
  const pid_t target = victim == "track" ? track : mbs;
  ASSERT_EQ(kill(target, SIGKILL), 0);
  const auto t_kill = Clock::now();
  int status = 0;
  pid_t done = 0;
  while ((done = waitpid(launcher, &status, WNOHANG)) == 0 && seconds_since(t_kill) < 15)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  if (done == 0) {
    kill(launcher, SIGKILL);
    waitpid(launcher, &status, 0);
    FAIL() << "launcher still running 15 s after the kill: " << slurp(err);
  }
  // Bound, not a benchmark: the launcher sees its child die at once (waitpid) and stops the
  // other with SIGTERM; 5 s is a few times the DDS liveliness lease (1 s) with margin.
  EXPECT_LT(seconds_since(t_kill), 5.0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_NE(WEXITSTATUS(status), 0);
  const std::string text = slurp(err);
  const std::string name = victim == "track" ? "track" : "vehicle";
  EXPECT_NE(text.find("failed: " + name + " (pid " + std::to_string(target) + ") was killed by SIGKILL"),
            std::string::npos)
      << text;
  EXPECT_NE(kill(track, 0), 0) << "track process left behind";
  EXPECT_NE(kill(mbs, 0), 0) << "mbs process left behind";
  EXPECT_FALSE(std::filesystem::exists(dir.path / "out" / "report.json"));
}

// Issue 12, item 7: a hung peer under a liveliness lease longer than the answer timeout was
// reported as killed. SIGSTOP keeps the track process alive for DDS (its lease, 30 s, does not
// run out), so the vehicle's 2 s answer timeout ends the run: the message says the track does
// not answer, and the launcher that the track was stopped by it, not that it was killed.
TEST(StandardRunProcesses, StoppedTrackUnderALongLeaseIsReportedAsNotAnswering) {
  TempDir dir("stop_track");
  auto err = dir.path / "launcher.err";
  std::vector<std::string> args = {"run", kScenario, "--mode", "standard", "--quiet", "--out",
                                   (dir.path / "out").string()};
  for (const auto& s : std::vector<std::string>{
           "end_time_s=5", "track.length_m=42", "track.mesh.element_length_m=0.3",
           "coupling.dds.liveliness_lease_s=30", "coupling.dds.timeout_s=2"})
    args.insert(args.end(), {"--set", s});
  pid_t launcher = spawn_vtisim(args, err);
  pid_t track = 0;
  const std::regex pids("track pid ([0-9]+), vehicle \\(mbs\\) pid ([0-9]+)");
  for (auto t0 = Clock::now(); seconds_since(t0) < 20 && !track;) {
    std::smatch m;
    std::string text = slurp(err);
    if (std::regex_search(text, m, pids)) track = std::stoi(m[1]);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_GT(track, 0) << slurp(err);
  std::this_thread::sleep_for(std::chrono::seconds(3));  // mid-run, as in kill_one_and_check
  ASSERT_EQ(kill(track, SIGSTOP), 0);
  const auto t_stop = Clock::now();
  int status = 0;
  pid_t done = 0;
  while ((done = waitpid(launcher, &status, WNOHANG)) == 0 && seconds_since(t_stop) < 20)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  if (done == 0) {
    kill(track, SIGKILL);
    kill(launcher, SIGKILL);
    waitpid(launcher, &status, 0);
    FAIL() << "launcher still running 20 s after SIGSTOP: " << slurp(err);
  }
  // The 2 s timeout plus the launcher's stop; 20 s bound against waiting for the 30 s lease.
  EXPECT_LT(seconds_since(t_stop), 20.0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_NE(WEXITSTATUS(status), 0);
  const std::string text = slurp(err);
  EXPECT_NE(text.find("within 2 s (coupling.dds.timeout_s): it is alive for DDS but does not "
                      "answer (hung"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("track (pid " + std::to_string(track) + ") was stopped by the launcher"),
            std::string::npos)
      << text;
  EXPECT_EQ(text.find("killed"), std::string::npos) << text;
  EXPECT_NE(kill(track, 0), 0) << "track process left behind";
  EXPECT_FALSE(std::filesystem::exists(dir.path / "out" / "report.json"));
}

TEST(StandardRunProcesses, KilledTrackProcessEndsTheRunAndIsNamed) { kill_one_and_check("track"); }

TEST(StandardRunProcesses, KilledMbsProcessEndsTheRunAndIsNamed) { kill_one_and_check("mbs"); }

TEST(StandardRunProcesses, ScenarioMismatchIsRefusedWithBothHashes) {
  TempDir dir("mismatch");
  const std::string id = "mismatch_" + std::to_string(getpid());
  auto common = sets({"track.length_m=42", "track.mesh.element_length_m=0.3"});
  std::string cmd = std::string(VTISIM_EXE) + " track " + kScenario + common +
                    " --set end_time_s=0.01 --quiet --run-id " + id + " --out " +
                    (dir.path / "t").string() + " 2>" + (dir.path / "track.err").string() +
                    " & " + VTISIM_EXE + " mbs " + kScenario + common +
                    " --set end_time_s=0.02 --quiet --run-id " + id + " --out " +
                    (dir.path / "m").string() + " 2>" + (dir.path / "mbs.err").string() +
                    "; m=$?; wait $!; t=$?; exit $((m != 0 && t != 0 ? 0 : 1))";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << "both processes must exit non-zero";
  // The hashes as the Scenario class computes them for each side's overrides.
  const auto base = std::vector<std::string>{"track.length_m=42", "track.mesh.element_length_m=0.3"};
  auto with = [&](const std::string& end) {
    auto v = base;
    v.push_back(end);
    return vti::scenario::Scenario::from_file(kScenario, v).hash_hex();
  };
  const std::string h_track = with("end_time_s=0.01"), h_mbs = with("end_time_s=0.02");
  ASSERT_NE(h_track, h_mbs);
  for (const char* f : {"track.err", "mbs.err"}) {
    const std::string text = slurp(dir.path / f);
    EXPECT_NE(text.find(h_track), std::string::npos) << f << ": " << text;
    EXPECT_NE(text.find(h_mbs), std::string::npos) << f << ": " << text;
  }
  EXPECT_FALSE(std::filesystem::exists(dir.path / "m" / "report.json"));
}

TEST(StandardRunProcesses, TwoRunsAtOnceEqualARunAlone) {
  TempDir dir("concurrent");
  auto run_args = [&](const std::string& tag) {
    return kScenario + " --mode standard --quiet" + sets(kShort) + " --out " +
           (dir.path / tag).string();
  };
  auto alone = run_vtisim("run " + run_args("alone"));
  ASSERT_EQ(alone.exit_code, 0) << alone.err;
  std::string cmd = std::string(VTISIM_EXE) + " run " + run_args("a") + " 2>" +
                    (dir.path / "a.err").string() + " & " + VTISIM_EXE + " run " + run_args("b") +
                    " 2>" + (dir.path / "b.err").string() +
                    "; b=$?; wait $!; a=$?; exit $((a != 0 || b != 0))";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << slurp(dir.path / "a.err") << slurp(dir.path / "b.err");
  // Each run has its own run id, hence its own DDS partition and topics: no sample of one can
  // reach the other, so both must reproduce the run alone exactly.
  const std::string ref = slurp(dir.path / "alone" / "wheels.csv");
  ASSERT_GT(ref.size(), 1000u);
  EXPECT_EQ(slurp(dir.path / "a" / "wheels.csv"), ref);
  EXPECT_EQ(slurp(dir.path / "b" / "wheels.csv"), ref);
}

}  // namespace
