// Issue 12, "Long runs survive interruption" (docs/CHECKPOINT.md): a coupled run interrupted
// by SIGTERM right after a checkpoint (--test-interrupt-after-checkpoints: the process sends
// it to itself, so the interruption is the real one) and resumed with `vtisim run --resume`
// writes the same wheels.csv and contacts.csv as the uninterrupted run: byte for byte for the
// explicit track (new approach) and Newmark; within a stated tolerance for IDA, whose BDF
// history a checkpoint does not keep. A checkpoint of another scenario, format version or
// mode is refused with both values named.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/run_vtisim.hpp"

using vti::test::run_vtisim;
using vti::test::TempDir;

namespace {

const std::string kScenario = std::string(VTI_SOURCE_DIR) + "/scenarios/vehicle_tangent_fe.yaml";
// 4 ms of simulated time, a checkpoint every 1 ms: the interruption after the first one
// leaves three quarters of the run to the resumed process.
const std::string kShort = " --set end_time_s=0.004 --quiet";
const std::string kInterval = " --checkpoint-interval-s 0.001";

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Numeric columns of a long-format CSV (id columns skipped), one vector per row.
std::vector<std::vector<double>> numbers(const std::string& csv, int id_columns) {
  std::vector<std::vector<double>> rows;
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::istringstream cells(line);
    std::string cell;
    for (int i = 0; std::getline(cells, cell, ','); ++i)
      if (i == 0 || i > id_columns) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

struct Interrupted {
  TempDir dir{"ckpt"};
  vti::test::CommandResult first, resumed;
};

// Runs `args` with checkpoints, interrupted after the first, then resumes it.
void interrupt_and_resume(Interrupted& r, const std::string& args) {
  const std::string out = r.dir.path.string();
  r.first = run_vtisim("run " + kScenario + kShort + kInterval + args + " --out " + out +
                       " --test-interrupt-after-checkpoints 1");
  // Killed by its SIGTERM (128 + 15) with the checkpoint in place and nothing that looks
  // like a result.
  EXPECT_EQ(r.first.exit_code, 143) << r.first.err;
  EXPECT_TRUE(std::filesystem::exists(r.dir.path / "checkpoint/manifest.json"));
  EXPECT_FALSE(std::filesystem::exists(r.dir.path / "report.json"));
  EXPECT_FALSE(std::filesystem::exists(r.dir.path / "wheels.csv"));
  r.resumed = run_vtisim("run --resume " + out + " --quiet");
  ASSERT_EQ(r.resumed.exit_code, 0) << r.resumed.err;
}

void expect_resumed_from_first_checkpoint(const std::filesystem::path& dir) {
  const auto report = nlohmann::json::parse(slurp(dir / "report.json"));
  ASSERT_TRUE(report.contains("checkpoints")) << report.dump(2);
  EXPECT_NEAR(report["checkpoints"]["resumed_from_time_s"].get<double>(), 0.001, 1e-5);
  EXPECT_GT(report["checkpoints"]["resumed_from_step"].get<long>(), 0);
}

TEST(CheckpointResume, NewApproachResumedRunIsBitIdentical) {
  TempDir whole("ckpt_whole");
  const auto a = run_vtisim("run " + kScenario + kShort + kInterval + " --mode new --out " +
                            whole.path.string());
  ASSERT_EQ(a.exit_code, 0) << a.err;
  Interrupted r;
  interrupt_and_resume(r, " --mode new");
  const std::string wheels = slurp(whole.path / "wheels.csv");
  ASSERT_GT(wheels.size(), 1000u);
  EXPECT_EQ(slurp(r.dir.path / "wheels.csv"), wheels);
  EXPECT_EQ(slurp(r.dir.path / "contacts.csv"), slurp(whole.path / "contacts.csv"));
  expect_resumed_from_first_checkpoint(r.dir.path);
  // The zone-of-interest peaks continue too.
  const auto ra = nlohmann::json::parse(slurp(whole.path / "report.json"));
  const auto rb = nlohmann::json::parse(slurp(r.dir.path / "report.json"));
  EXPECT_EQ(ra["zone_of_interest"], rb["zone_of_interest"]);
}

// Runs `mode` whole and interrupted-then-resumed; both write the same files byte for byte.
void expect_bit_identical_resume(const std::string& mode, const std::string& tag) {
  TempDir whole(tag);
  const auto a = run_vtisim("run " + kScenario + kShort + kInterval + mode + " --out " +
                            whole.path.string());
  ASSERT_EQ(a.exit_code, 0) << a.err;
  Interrupted r;
  interrupt_and_resume(r, mode);
  EXPECT_EQ(slurp(r.dir.path / "wheels.csv"), slurp(whole.path / "wheels.csv"));
  EXPECT_EQ(slurp(r.dir.path / "contacts.csv"), slurp(whole.path / "contacts.csv"));
  expect_resumed_from_first_checkpoint(r.dir.path);
}

TEST(CheckpointResume, NewmarkInProcessResumedRunIsBitIdentical) {
  const std::string mode =
      " --mode standard --transport inprocess --set solver.implicit.method=newmark";
  expect_bit_identical_resume(mode, "ckpt_whole_nm");
}

// Subcycled explicit track (classes of steps h_0·2^k) with the vehicle at the coupling step.
TEST(CheckpointResume, SubcycledExplicitResumedRunIsBitIdentical) {
  const std::string mode =
      " --mode new --set solver.explicit.subcycling=true --set coupling.vehicle_step=coupling";
  expect_bit_identical_resume(mode, "ckpt_whole_sub");
}

// Explicit track with the active set (docs/PHYSICS.md 1.1): frozen blocks keep the x, v they
// were frozen with, so the blocks in the loop and the check phase are part of the state. At τ =
// 1e-3 16 % of the blocks are out of the loop on average on this case (report.json
// track.active_set, measured), so a resume that lost the set would differ.
TEST(CheckpointResume, ExplicitWithActiveSetResumedRunIsBitIdentical) {
  const std::string mode =
      " --mode new --set solver.explicit.active_set.enabled=true"
      " --set solver.explicit.active_set.threshold=1e-3";
  expect_bit_identical_resume(mode, "ckpt_whole_active");
}

// Largest difference of a column between two runs' wheels.csv, relative to the column's
// largest magnitude in the uninterrupted run.
double max_relative_difference(const std::string& a, const std::string& b, int column) {
  const auto ra = numbers(a, 1), rb = numbers(b, 1);
  EXPECT_EQ(ra.size(), rb.size());
  double diff = 0, scale = 0;
  for (std::size_t i = 0; i < std::min(ra.size(), rb.size()); ++i) {
    EXPECT_EQ(ra[i][0], rb[i][0]);  // the same output times
    diff = std::max(diff, std::abs(ra[i][column] - rb[i][column]));
    scale = std::max(scale, std::abs(ra[i][column]));
  }
  return diff / scale;
}

// IDA: the uninterrupted run, the same case by Newmark (the other integrator: the size of
// IDA's own error at rtol 1e-4) and an interrupted and resumed run, all in one process.
class IdaResume : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const std::string mode = " --mode standard --transport inprocess";
    whole_ = new TempDir("ckpt_ida_whole");
    newmark_ = new TempDir("ckpt_ida_newmark");
    resumed_ = new Interrupted;
    const auto a = run_vtisim("run " + kScenario + kShort + mode + " --out " +
                              whole_->path.string());
    ASSERT_EQ(a.exit_code, 0) << a.err;
    const auto n = run_vtisim("run " + kScenario + kShort + mode +
                              " --set solver.implicit.method=newmark --out " +
                              newmark_->path.string());
    ASSERT_EQ(n.exit_code, 0) << n.err;
    interrupt_and_resume(*resumed_, mode);
  }
  static void TearDownTestSuite() {
    delete whole_;
    delete newmark_;
    delete resumed_;
  }
  static TempDir *whole_, *newmark_;
  static Interrupted* resumed_;
};
TempDir* IdaResume::whole_ = nullptr;
TempDir* IdaResume::newmark_ = nullptr;
Interrupted* IdaResume::resumed_ = nullptr;

// Columns of wheels.csv after the time: position_m (1), Q_N (2), Y_N (3), rail_dz_m (4).
constexpr int kQ = 2, kRailDz = 4;

void expect_ida_within_tolerance(const std::filesystem::path& whole,
                                 const std::filesystem::path& resumed,
                                 const std::filesystem::path& newmark) {
  const std::string a = slurp(whole / "wheels.csv"), b = slurp(resumed / "wheels.csv");
  const std::string n = slurp(newmark / "wheels.csv");
  ASSERT_GT(a.size(), 1000u);
  const double dQ = max_relative_difference(a, b, kQ);
  const double dz = max_relative_difference(a, b, kRailDz);
  const double dQ_newmark = max_relative_difference(a, n, kQ);
  const double dz_newmark = max_relative_difference(a, n, kRailDz);
  std::printf("IDA resumed against uninterrupted: max|dQ|/max|Q| = %.3g, "
              "max|d rail_dz|/max|rail_dz| = %.3g; IDA against Newmark: %.3g, %.3g\n",
              dQ, dz, dQ_newmark, dz_newmark);
  // IDA restarts at order 1 from (y, y') after the resume (docs/CHECKPOINT.md). Measured
  // 2026-12-16 (vehicle_tangent_fe, 4 ms, resumed at 1 ms, rtol 1e-4): dQ 1.7e-4 (9.3 N of
  // 55 kN), d rail_dz 1.4e-5 (5.8 nm of 0.42 mm), against 6.3e-4 and 4.2e-5 between IDA and
  // Newmark: the restart costs less than IDA's own error. Bounds: below that error, and
  // at about twice the measured values (a resume that lost or repeated a step, or ramped the
  // loads from zero again, moves Q by per cents).
  EXPECT_LT(dQ, dQ_newmark);
  EXPECT_LT(dz, dz_newmark);
  EXPECT_LT(dQ, 4e-4);
  EXPECT_LT(dz, 3e-5);
  EXPECT_GT(dQ + dz, 0.0) << "IDA's restart changed nothing: is the resume path IDA's?";
}

TEST_F(IdaResume, InProcessResumedRunWithinTolerance) {
  expect_ida_within_tolerance(whole_->path, resumed_->dir.path, newmark_->path);
  expect_resumed_from_first_checkpoint(resumed_->dir.path);
}

// Over DDS the two processes write their parts after the same step and the vehicle's the
// manifest; the resumed run equals the in-process resumed run byte for byte (the same
// exchange sequence and the same restart of IDA), so it is within IDA's tolerance too.
TEST_F(IdaResume, StandardOverDdsResumedRunEqualsInProcessResumed) {
  TempDir dir("ckpt_dds");
  const std::string out = dir.path.string();
  const auto first = run_vtisim("run " + kScenario + kShort + kInterval +
                                " --mode standard --transport dds --out " + out +
                                " --test-interrupt-after-checkpoints 1");
  // The vehicle process is killed by its SIGTERM; the launcher reports the failed run.
  EXPECT_NE(first.exit_code, 0);
  EXPECT_NE(first.err.find("killed by SIGTERM"), std::string::npos) << first.err;
  EXPECT_FALSE(std::filesystem::exists(dir.path / "report.json"));
  const auto manifest = nlohmann::json::parse(slurp(dir.path / "checkpoint/manifest.json"));
  EXPECT_EQ(manifest["parts"], nlohmann::json({"vehicle", "track"}));
  EXPECT_EQ(manifest["mode"], "standard/dds/ida");
  const auto resumed = run_vtisim("run --resume " + out + " --quiet");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(slurp(dir.path / "wheels.csv"), slurp(resumed_->dir.path / "wheels.csv"));
  EXPECT_EQ(slurp(dir.path / "contacts.csv"), slurp(resumed_->dir.path / "contacts.csv"));
  expect_ida_within_tolerance(whole_->path, dir.path, newmark_->path);
  expect_resumed_from_first_checkpoint(dir.path);
}

// The ParaView series (output.vtk_interval_s) of a resumed run: the files up to the
// checkpoint stay, those the interrupted run wrote after it are written again, and track.pvd
// lists every step once. The interruption here comes right after the checkpoint, so files
// written after it (a later interruption) are put there by hand: a copy of the first file
// under the next two names, and a stale track.pvd.
std::vector<std::string> vtk_files(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir / "track"))
    names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

void expect_vtk_series_continues(const std::string& mode, const std::string& tag) {
  const std::string vtk = " --set output.vtk_interval_s=0.0005";
  TempDir whole(tag);
  const auto a = run_vtisim("run " + kScenario + kShort + vtk + mode + " --out " +
                            whole.path.string());
  ASSERT_EQ(a.exit_code, 0) << a.err;
  TempDir dir(tag + "_resumed");
  const std::string out = dir.path.string();
  const auto first = run_vtisim("run " + kScenario + kShort + kInterval + vtk + mode + " --out " +
                                out + " --test-interrupt-after-checkpoints 1");
  ASSERT_NE(first.exit_code, 0) << first.err;
  // Files at the start (t = 0 or the first step), 0.5 and 1 ms, the last one at the
  // checkpoint's own step.
  EXPECT_EQ(vtk_files(dir.path),
            (std::vector<std::string>{"step_000000.vtu", "step_000001.vtu", "step_000002.vtu"}));
  EXPECT_FALSE(std::filesystem::exists(dir.path / "track.pvd"));
  for (const char* later : {"step_000003.vtu", "step_000004.vtu"})
    std::filesystem::copy_file(dir.path / "track/step_000000.vtu", dir.path / "track" / later);
  std::ofstream(dir.path / "track.pvd") << "stale\n";
  const auto resumed = run_vtisim("run --resume " + out + " --quiet");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;

  // 0 to 4 ms every 0.5 ms: nine files, each equal to the uninterrupted run's byte for byte
  // (the solvers resume bit for bit), and the same collection.
  const auto names = vtk_files(whole.path);
  ASSERT_EQ(names.size(), 9u);
  EXPECT_EQ(vtk_files(dir.path), names);
  for (const auto& n : names)
    EXPECT_TRUE(slurp(dir.path / "track" / n) == slurp(whole.path / "track" / n)) << n;
  const std::string pvd = slurp(dir.path / "track.pvd");
  EXPECT_EQ(pvd, slurp(whole.path / "track.pvd"));
  // Every file once, in time order.
  std::vector<double> times;
  for (const auto& n : names) {
    const std::string key = "file=\"track/" + n + "\"";
    const auto at = pvd.find(key);
    ASSERT_NE(at, std::string::npos) << n << "\n" << pvd;
    EXPECT_EQ(pvd.find(key, at + 1), std::string::npos) << n << " listed twice";
    const auto ts = pvd.rfind("timestep=\"", at);
    times.push_back(std::stod(pvd.substr(ts + 10)));
  }
  for (std::size_t i = 1; i < times.size(); ++i) EXPECT_GT(times[i], times[i - 1]);
  EXPECT_NEAR(times.back(), 0.004, 1e-5);  // the end, within a coupling step (10 µs)
}

TEST(CheckpointResume, NewApproachResumedRunContinuesTheParaViewSeries) {
  expect_vtk_series_continues(" --mode new", "ckpt_vtk_new");
}

// Over DDS the track process writes the series; Newmark, so that the files match bit for bit.
TEST(CheckpointResume, StandardOverDdsResumedRunContinuesTheParaViewSeries) {
  expect_vtk_series_continues(
      " --mode standard --transport dds --set solver.implicit.method=newmark", "ckpt_vtk_dds");
}

// Two hosts: `vtisim track` and `vtisim mbs` started by hand, each writing into its own
// folder, as on two machines (the network does not matter here: loopback). Each folder gets
// only its process's parts, the last two, and no manifest. --resume on either host alone
// names the missing part; with each host's parts copied to the other, both resume and the
// vehicle's wheels.csv equals the uninterrupted run's (Newmark: bit for bit).
TEST(CheckpointResume, TwoFolderStandardRunResumesOnceThePartsAreCopied) {
  TempDir dir("ckpt_two_folders");
  const std::string nm = " --set solver.implicit.method=newmark";
  const auto whole = run_vtisim("run " + kScenario + kShort + nm +
                                " --mode standard --transport inprocess --out " +
                                (dir.path / "whole").string());
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  const auto track_dir = dir.path / "host_a", mbs_dir = dir.path / "host_b";
  const std::string id = "ckpt_two_" + std::to_string(getpid());
  auto both = [&](const std::string& extra, const std::string& mbs_extra) {
    const std::string common = " " + kScenario + kShort + nm + kInterval + " --run-id " + id + extra;
    const std::string cmd = std::string(VTISIM_EXE) + " track" + common + " --out " +
                            track_dir.string() + " 2>" + (dir.path / "track.err").string() +
                            " & " + VTISIM_EXE + " mbs" + common + mbs_extra + " --out " +
                            mbs_dir.string() + " 2>" + (dir.path / "mbs.err").string() +
                            "; m=$?; wait $!; t=$?; exit $(((m != 0) * 2 + (t != 0)))";
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;  // 2: mbs failed, 1: track failed
  };
  // Interrupted after its third checkpoint (3 ms): the track process then loses its peer.
  const int first = both("", " --test-interrupt-after-checkpoints 3");
  EXPECT_NE(first, 0) << slurp(dir.path / "mbs.err");
  EXPECT_NE(slurp(dir.path / "mbs.err").find("no manifest"), std::string::npos)
      << slurp(dir.path / "mbs.err");
  auto parts = [](const std::filesystem::path& d) {
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(d / "checkpoint"))
      if (e.path().extension() == ".bin") names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  };
  // The last two checkpoints (2 and 3 ms at 10 µs coupling steps: steps 200 and 300).
  EXPECT_EQ(parts(track_dir), (std::vector<std::string>{"step_000000000200.track.bin",
                                                        "step_000000000300.track.bin"}));
  EXPECT_EQ(parts(mbs_dir), (std::vector<std::string>{"step_000000000200.vehicle.bin",
                                                      "step_000000000300.vehicle.bin"}));
  EXPECT_FALSE(std::filesystem::exists(mbs_dir / "checkpoint/manifest.json"));

  // Either process resumed on its own host alone: the other's part is named as missing.
  const std::string resume = " " + kScenario + kShort + nm + kInterval + " --run-id " + id +
                             " --resume --out ";
  const auto a = run_vtisim("track" + resume + track_dir.string());
  EXPECT_NE(a.exit_code, 0);
  EXPECT_NE(a.err.find("the track part of step 300 (step_000000000300.track.bin), but no "
                       "vehicle part (step_*.vehicle.bin)"),
            std::string::npos)
      << a.err;
  EXPECT_NE(a.err.find("copy the other host's OUT/checkpoint/step_*.bin files"), std::string::npos)
      << a.err;
  const auto b = run_vtisim("mbs" + resume + mbs_dir.string());
  EXPECT_NE(b.exit_code, 0);
  EXPECT_NE(b.err.find("no track part (step_*.track.bin)"), std::string::npos) << b.err;

  // Only the track's parts copied: the vehicle process could resume, the track process
  // refuses. The vehicle process stops at once with the track's reason, read from its
  // handshake (before, it waited out the default startup timeout of 60 s and then said no track
  // process answered).
  for (const auto& name : parts(track_dir))
    std::filesystem::copy_file(track_dir / "checkpoint" / name, mbs_dir / "checkpoint" / name);
  EXPECT_EQ(both(" --resume", ""), 3);  // both failed (startup_timeout_s: its default, 60 s)
  const std::string mbs_err = slurp(dir.path / "mbs.err");
  EXPECT_NE(mbs_err.find("refuses to run: "), std::string::npos) << mbs_err;
  EXPECT_NE(mbs_err.find("but no vehicle part (step_*.vehicle.bin)"), std::string::npos) << mbs_err;
  EXPECT_EQ(mbs_err.find("answered the handshake"), std::string::npos) << mbs_err;
  EXPECT_NE(slurp(dir.path / "track.err").find("no vehicle part"), std::string::npos)
      << slurp(dir.path / "track.err");

  // Each host's parts copied to the other (README, "The standard approach on two machines").
  for (const auto& name : parts(mbs_dir))
    if (name.find(".vehicle.") != std::string::npos)
      std::filesystem::copy_file(mbs_dir / "checkpoint" / name, track_dir / "checkpoint" / name);
  ASSERT_EQ(both(" --resume", ""), 0) << slurp(dir.path / "track.err") << slurp(dir.path / "mbs.err");
  const auto report = nlohmann::json::parse(slurp(mbs_dir / "report.json"));
  EXPECT_NEAR(report["checkpoints"]["resumed_from_time_s"].get<double>(), 0.003, 1e-9);
  const std::string wheels = slurp(dir.path / "whole" / "wheels.csv");
  ASSERT_GT(wheels.size(), 1000u);
  EXPECT_EQ(slurp(mbs_dir / "wheels.csv"), wheels);
  EXPECT_EQ(slurp(mbs_dir / "contacts.csv"), slurp(dir.path / "whole" / "contacts.csv"));
}

// One interrupted new-approach run to be resumed wrongly.
class CheckpointRefusal : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir("ckpt_refuse");
    const auto r = run_vtisim("run " + kScenario + kShort + kInterval + " --mode new --out " +
                              dir_->path.string() + " --test-interrupt-after-checkpoints 1");
    ASSERT_EQ(r.exit_code, 143) << r.err;
  }
  static void TearDownTestSuite() { delete dir_; }
  static TempDir* dir_;
};
TempDir* CheckpointRefusal::dir_ = nullptr;

TEST_F(CheckpointRefusal, AnotherScenarioIsRefusedWithBothHashes) {
  const auto manifest = nlohmann::json::parse(slurp(dir_->path / "checkpoint/manifest.json"));
  const std::string recorded = manifest["scenario_hash"];
  const auto r = run_vtisim("run " + kScenario + " --set end_time_s=0.005 --quiet --resume " +
                            dir_->path.string());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("another scenario"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(recorded), std::string::npos) << r.err;
  // The other hash: the one this scenario's report would carry.
  EXPECT_NE(r.err.find("this run's scenario (file and --set) has hash "), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir_->path / "report.json"));
}

TEST_F(CheckpointRefusal, AnotherModeIsRefusedWithBoth) {
  const auto r = run_vtisim("run --resume " + dir_->path.string() +
                            " --mode standard --transport inprocess --quiet");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("is of mode new, this run is mode standard/inprocess/ida"),
            std::string::npos)
      << r.err;
}

TEST_F(CheckpointRefusal, AnotherFormatVersionIsRefusedWithBoth) {
  TempDir copy("ckpt_version");
  std::filesystem::copy(dir_->path, copy.path, std::filesystem::copy_options::recursive);
  std::filesystem::remove(copy.path / ".vtisim.lock");
  auto manifest = nlohmann::json::parse(slurp(copy.path / "checkpoint/manifest.json"));
  manifest["format_version"] = 99;
  std::ofstream(copy.path / "checkpoint/manifest.json") << manifest.dump();
  const auto r = run_vtisim("run --resume " + copy.path.string() + " --quiet");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("format version 99, this vtisim reads version 1"), std::string::npos)
      << r.err;
}

TEST_F(CheckpointRefusal, ATruncatedPartIsRefused) {
  TempDir copy("ckpt_trunc");
  std::filesystem::copy(dir_->path, copy.path, std::filesystem::copy_options::recursive);
  std::filesystem::remove(copy.path / ".vtisim.lock");
  for (const auto& e : std::filesystem::directory_iterator(copy.path / "checkpoint"))
    if (e.path().extension() == ".bin")
      std::filesystem::resize_file(e.path(), std::filesystem::file_size(e.path()) / 2);
  const auto r = run_vtisim("run --resume " + copy.path.string() + " --quiet");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("the file ends"), std::string::npos) << r.err;
}

TEST(CheckpointOptions, MovingLoadRunRefusesCheckpoints) {
  TempDir out("ckpt_ml");
  // The moving-load tangent track (not the embedded default, which is a coupled turnout run).
  const auto r = run_vtisim("run " VTI_SOURCE_DIR "/scenarios/tangent_track.yaml --set "
                            "end_time_s=0.001 --checkpoint-interval-s 0.001 --out " +
                            out.path.string());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("for a vehicle on the FE track"), std::string::npos) << r.err;
}

TEST(CheckpointOptions, ResumeOfAFolderWithoutCheckpointIsRefused) {
  TempDir out("ckpt_none");
  const auto r = run_vtisim("run --resume " + out.path.string());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("not the folder of a checkpointed run"), std::string::npos) << r.err;
}

}  // namespace
