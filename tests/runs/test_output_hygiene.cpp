// Issue 12, item 8: what a run leaves in its output folder when it does not finish. SIGINT or
// SIGTERM to a single-process run leaves no NAME.partial; a run that fails in its set-up
// removes the previous run's report.json and every other output of it first (wheels.csv,
// ...); a run into a standard run's folder removes its stale track_report.json and the peers'
// logs, and leaves files no run writes; a second run into a folder in use is refused (flock on
// DIR/.vtisim.lock, released by the kernel however the first run ends).
#include <gtest/gtest.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "support/run_vtisim.hpp"

extern char** environ;

using vti::test::run_vtisim;
using vti::test::TempDir;

// The moving-load tangent track (no longer the embedded default, which is the turnout).
const std::string kRunTangent = "run " VTI_SOURCE_DIR "/scenarios/tangent_track.yaml";

namespace {

// vtisim with `args`, in the background, its output to /dev/null.
pid_t start_vtisim(const std::vector<std::string>& args) {
  std::vector<std::string> argv{VTISIM_EXE};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> c;
  for (auto& a : argv) c.push_back(a.data());
  c.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  EXPECT_EQ(posix_spawn(&pid, VTISIM_EXE, &fa, nullptr, c.data(), environ), 0);
  posix_spawn_file_actions_destroy(&fa);
  return pid;
}

// Waits (at most 60 s: the tangent track's model builds in about a second) for `file` to appear.
bool wait_for(const std::filesystem::path& file) {
  for (int i = 0; i < 600; ++i) {
    if (std::filesystem::exists(file)) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return false;
}

std::vector<std::string> partial_files(const std::filesystem::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".partial") out.push_back(e.path().filename().string());
  return out;
}

// A moving-load run of 100 s of simulated time: minutes of work, interrupted long before.
std::vector<std::string> long_run(const std::filesystem::path& out) {
  return {"run", VTI_SOURCE_DIR "/scenarios/tangent_track.yaml", "--set", "end_time_s=100",
          "--set", "speed_kmh=0.1", "--quiet", "--out", out.string()};
}

}  // namespace

TEST(OutputHygiene, InterruptedRunLeavesNoPartialFiles) {
  for (int sig : {SIGINT, SIGTERM}) {
    TempDir dir("interrupt");
    const auto out = dir.path / "out";
    const pid_t pid = start_vtisim(long_run(out));
    ASSERT_TRUE(wait_for(out / "wheels.csv.partial"));
    kill(pid, sig);
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFSIGNALED(status));  // ended by the signal, as before: exit code 128 + sig
    EXPECT_EQ(WTERMSIG(status), sig);
    EXPECT_TRUE(partial_files(out).empty()) << partial_files(out).front();
    EXPECT_FALSE(std::filesystem::exists(out / "report.json"));
    EXPECT_FALSE(std::filesystem::exists(out / "wheels.csv"));
  }
}

TEST(OutputHygiene, SecondRunIntoAFolderInUseIsRefused) {
  TempDir dir("lock");
  const auto out = dir.path / "out";
  const pid_t pid = start_vtisim(long_run(out));
  ASSERT_TRUE(wait_for(out / "wheels.csv.partial"));  // the first run holds the lock by now
  auto second = run_vtisim(kRunTangent + " --set end_time_s=0.001 --quiet --out " + out.string());
  EXPECT_EQ(second.exit_code, 1);
  EXPECT_NE(second.err.find("output folder '" + out.string() + "' is in use by another run (pid " +
                            std::to_string(pid) + ")"), std::string::npos) << second.err;
  EXPECT_TRUE(std::filesystem::exists(out / "wheels.csv.partial"));  // the first run's, intact
  kill(pid, SIGKILL);  // even a killed run releases the lock
  int status = 0;
  waitpid(pid, &status, 0);
  auto third = run_vtisim(kRunTangent + " --set end_time_s=0.001 --quiet --out " + out.string());
  EXPECT_EQ(third.exit_code, 0) << third.err;
}

TEST(OutputHygiene, SetUpFailureRemovesThePreviousReport) {
  TempDir dir("setup_fail");
  const auto out = dir.path / "out";
  auto ok = run_vtisim(kRunTangent + " --set end_time_s=0.001 --quiet --out " + out.string());
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  ASSERT_TRUE(std::filesystem::exists(out / "report.json"));
  // An unknown key (found at the end of the set-up) and a malformed scenario file (found
  // before anything is read): either way the old report is gone.
  ASSERT_TRUE(std::filesystem::exists(out / "wheels.csv"));
  auto bad_key = run_vtisim(kRunTangent + " --set end_time_s=0.001 --set solver.dtt_s=1 --quiet --out " +
                            out.string());
  EXPECT_EQ(bad_key.exit_code, 1);
  EXPECT_FALSE(std::filesystem::exists(out / "report.json"));
  // The earlier run's results go with its report: a wheels.csv left beside a failed run
  // would pass for this run's.
  EXPECT_FALSE(std::filesystem::exists(out / "wheels.csv"));
  ASSERT_EQ(run_vtisim(kRunTangent + " --set end_time_s=0.001 --quiet --out " + out.string()).exit_code, 0);
  const auto broken = dir.file("broken.yaml", "end_time_s: [0.1\n");
  auto bad_file = run_vtisim("run " + broken.string() + " --quiet --out " + out.string());
  EXPECT_EQ(bad_file.exit_code, 1);
  EXPECT_FALSE(std::filesystem::exists(out / "report.json"));
}

TEST(OutputHygiene, RunIntoAStandardRunsFolderRemovesItsTrackReport) {
  TempDir dir("stale_track");
  const auto out = dir.path / "out";
  std::filesystem::create_directories(out);
  std::ofstream(out / "track_report.json") << "{\"kind\": \"track_process\"}\n";
  std::ofstream(out / "mbs.log") << "the standard run's vehicle process\n";
  std::ofstream(out / "track.log") << "the standard run's track process\n";
  std::ofstream(out / "notes.txt") << "the user's own file\n";
  auto r = run_vtisim("run " + std::string(VTI_SOURCE_DIR) +
                      "/scenarios/vehicle_tangent_fe.yaml --mode new --set end_time_s=0.0005 "
                      "--set track.length_m=42 --set track.mesh.element_length_m=0.3 --quiet "
                      "--out " + out.string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(out / "report.json"));
  EXPECT_FALSE(std::filesystem::exists(out / "track_report.json"));
  EXPECT_FALSE(std::filesystem::exists(out / "mbs.log"));  // a new-mode run has no peers
  EXPECT_FALSE(std::filesystem::exists(out / "track.log"));
  EXPECT_TRUE(std::filesystem::exists(out / "notes.txt"));  // not a run's output: kept
}
