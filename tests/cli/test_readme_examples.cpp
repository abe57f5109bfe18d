// Issue 12, item 7: the README's examples run as written (shortened with --set end_time_s):
// `vtisim run scenarios/tangent_track_fine.yaml ... max_added_mass_kg=50` failed because the
// scenario had no loads.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "support/run_vtisim.hpp"

using vti::test::run_vtisim;
using vti::test::TempDir;

TEST(ReadmeExamples, FineTangentTrackWithMassScalingRuns) {
  TempDir dir("readme_fine");
  auto r = run_vtisim("run " + std::string(VTI_SOURCE_DIR) +
                      "/scenarios/tangent_track_fine.yaml --set end_time_s=0.0005 --quiet --out " +
                      (dir.path / "ms").string() +
                      " --set solver.mass_scaling.max_added_mass_kg=50");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir.path / "ms" / "report.json"));
  EXPECT_TRUE(std::filesystem::exists(dir.path / "ms" / "wheels.csv"));
}

// The README's main job: `vtisim run` with no scenario runs the embedded default, the crossing
// window of the turnout's through route in the new approach, unscaled and subcycled; it is the
// very case of the command the README spells out (same scenario hash: same values after the
// overrides), both shortened here to 0.5 ms.
TEST(ReadmeExamples, MainJobIsTheSpelledOutCrossingWindowOfTheTurnout) {
  TempDir dir("readme_main_job");
  const std::string shorten = " --set end_time_s=0.0005 --set output.figure=false --quiet --out ";
  auto a = run_vtisim("run" + shorten + (dir.path / "default").string());
  ASSERT_EQ(a.exit_code, 0) << a.err;
  auto b = run_vtisim("run " + std::string(VTI_SOURCE_DIR) +
                      "/scenarios/turnout_through.yaml --window crossing"
                      " --set vehicle.start_position_m=40.5 --set end_time_s=0.06"
                      " --set solver.mass_scaling.max_added_mass_kg=0"
                      " --set solver.explicit.subcycling=true --set output.figure=true" +
                      shorten + (dir.path / "spelled").string());
  ASSERT_EQ(b.exit_code, 0) << b.err;
  std::ifstream ia(dir.path / "default" / "report.json"), ib(dir.path / "spelled" / "report.json");
  const auto ra = nlohmann::json::parse(ia), rb = nlohmann::json::parse(ib);
  EXPECT_EQ(ra["scenario_hash"], rb["scenario_hash"]);
  EXPECT_EQ(ra["mode"], "new");
  EXPECT_EQ(ra["window"]["name"], "crossing");
  // The README's start, 1.24 m into the crossing panel (x = 39.26 m, scenarios/turnout_through.yaml).
  EXPECT_DOUBLE_EQ(ra["window"]["leading_wheelset_start_m"].get<double>(), 40.5);
  EXPECT_EQ(ra["track"]["max_added_mass_kg"], 0.0);
  EXPECT_EQ(ra["track"]["solver"], "explicit");
  EXPECT_TRUE(ra["track"]["subcycling"].is_object());
  for (const char* f : {"wheels.csv", "contacts.csv"})
    EXPECT_TRUE(std::filesystem::exists(dir.path / "default" / f)) << f;
}
