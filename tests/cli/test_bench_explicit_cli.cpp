// `vtisim bench explicit` on a turnout: its rails have names (`vtisim model` lists them), so the
// bogie's loads are put on the rails --rails names, from --at-m; a name the track does not have,
// or a start that puts the bogie off the rail, is refused with the name, the rails there are or
// the rail's extent, and a non-zero exit.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "support/run_vtisim.hpp"

using vti::test::run_vtisim;
using vti::test::TempDir;

namespace {
const std::string kTurnout = std::string(VTI_SOURCE_DIR) + "/scenarios/turnout_through.yaml";
}

TEST(CliBenchExplicit, TurnoutRailsByName) {
  TempDir dir("bench_explicit");
  const std::string json = (dir.path / "explicit.json").string();
  const auto r = run_vtisim("bench explicit " + kTurnout +
                            " --rails closure_left closure_right --at-m 15 --cases newmark --seconds 0.05 --json " + json);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const auto j = nlohmann::json::parse(std::ifstream(json));
  EXPECT_EQ(j["load_rails"], nlohmann::json::array({"closure_left", "closure_right"}));
  EXPECT_DOUBLE_EQ(j["leading_load_start_m"].get<double>(), 15.0);
  // What this checks is that the loads landed on the named rails (a load on no rail leaves the
  // rail at rest: 0), not the deflection's value, which the solver tests check against closed
  // forms. Measured 0.41 mm under 54.5 kN per wheel on the closure rails' bearers.
  const double dz = j["cases"]["newmark"]["rail_dz_under_leading_wheel_m"].get<double>();
  EXPECT_GT(dz, 0.2e-3);
  EXPECT_LT(dz, 2e-3);
}

TEST(CliBenchExplicit, RefusesARailTheTrackDoesNotHave) {
  const auto r = run_vtisim("bench explicit " + kTurnout + " --rails closure_left left --seconds 0.05");
  EXPECT_NE(r.exit_code, 0);
  const std::string msg = r.out + r.err;
  EXPECT_NE(msg.find("no rail 'left'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("closure_right"), std::string::npos) << msg;  // the rails it has
}

TEST(CliBenchExplicit, RefusesABogieOffTheRail) {
  const auto r = run_vtisim("bench explicit " + kTurnout + " --rails closure_left closure_right --at-m 40 --seconds 0.05");
  EXPECT_NE(r.exit_code, 0);
  const std::string msg = r.out + r.err;
  EXPECT_NE(msg.find("--at-m 40"), std::string::npos) << msg;
  EXPECT_NE(msg.find("closure_left"), std::string::npos) << msg;
}
