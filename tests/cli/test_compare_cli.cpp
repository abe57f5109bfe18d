// `vtisim compare` as a user runs it: a very short study on the tangent FE track (both
// references and the new approach at two m_c) writes the tables, non-empty figures and an
// index.html whose every referenced file exists and which a real browser (headless Chromium)
// shows with every image loaded; `--from` builds a study from runs already made and refuses
// runs of another case; a window the scenario lacks is refused.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "support/run_vtisim.hpp"

using vti::test::run_vtisim;
using vti::test::TempDir;

namespace {

const std::string kVehicleScenario = VTI_SOURCE_DIR "/scenarios/vehicle_tangent_fe.yaml";
const std::string kLoadsScenario = VTI_SOURCE_DIR "/scenarios/tangent_track.yaml";

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool have(const std::string& command) {
  return std::system(("command -v " + command + " >/dev/null 2>&1").c_str()) == 0;
}

// Opens `page` in headless Chromium with a script added that, once the page has loaded,
// writes what the browser saw: {"images", "loaded" (complete with naturalWidth > 0),
// "tables", "rows"}.
nlohmann::json what_the_browser_shows(const std::filesystem::path& page,
                                      const std::filesystem::path& work) {
  std::string html = slurp(page);
  const std::string script =
      "<script>window.addEventListener('load', () => {"
      "const imgs = Array.from(document.images);"
      "const r = {images: imgs.length,"
      " loaded: imgs.filter(i => i.complete && i.naturalWidth > 0).length,"
      " tables: document.querySelectorAll('table').length,"
      " rows: document.querySelectorAll('tbody tr').length};"
      "const p = document.createElement('pre'); p.id = 'vti-check';"
      "p.textContent = JSON.stringify(r); document.body.appendChild(p);});</script>";
  const auto at = html.rfind("</body>");
  html.insert(at == std::string::npos ? html.size() : at, script);
  const auto checked = page.parent_path() / "index_checked.html";  // beside it: same links
  std::ofstream(checked) << html;
  const auto dom = work / "dom.html";
  const std::string cmd = "chromium --headless --no-sandbox --disable-gpu --user-data-dir=" +
                          (work / "profile").string() +
                          " --virtual-time-budget=10000 --dump-dom 'file://" + checked.string() +
                          "' >" + dom.string() + " 2>" + (work / "chromium.err").string();
  EXPECT_EQ(std::system(cmd.c_str()), 0) << slurp(work / "chromium.err");
  std::smatch m;
  const std::string text = slurp(dom);
  if (!std::regex_search(text, m, std::regex("<pre id=\"vti-check\">([^<]*)</pre>")))
    return nullptr;
  return nlohmann::json::parse(m[1].str());
}

}  // namespace

TEST(CliCompare, ShortTangentStudyWritesTablesFiguresAndAPageABrowserShows) {
  TempDir dir("compare_study");
  const auto out = dir.path / "study";
  // 0.5 ms (50 coupling steps) with the leading wheelset in the zone of interest (32..60 m);
  // two runs at a time, so the test stays well under a minute on a loaded machine.
  auto r = run_vtisim("compare " + kVehicleScenario +
                      " --set end_time_s=0.0005 --set vehicle.start_position_m=33"
                      " --mass-scaling 0,100 --subcycled --rotary --lumped --jobs 2 --quiet --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;

  const auto table = nlohmann::json::parse(slurp(out / "table.json"));
  ASSERT_EQ(table["rows"].size(), 7u);
  std::set<std::string> names;
  for (const auto& row : table["rows"]) names.insert(row["name"].get<std::string>());
  EXPECT_EQ(names, (std::set<std::string>{"standard", "implicit-inprocess", "implicit-inprocess-lumped",
                                          "new-mc0", "new-mc100", "new-subcycled", "new-subcycled-rotary"}));
  // --rotary: subcycled with the bending rotations' inertia raised; flagged with the inertia
  // it added. On the tangent track's 0.1 m elements it changes the rail displacement little:
  // measured 0.0011 % (new-subcycled 0.0010 %); 0.005 % catches a mass-scaled run (0.013 %).
  EXPECT_EQ(table["rows"][6]["name"], "new-subcycled-rotary");
  EXPECT_EQ(table["rows"][6]["subcycling"], true);
  EXPECT_EQ(table["rows"][6]["rotary_inertia_scaling"], true);
  EXPECT_GT(table["rows"][6]["added_rotary_inertia_kgm2"].get<double>(), 0.0);
  EXPECT_EQ(table["rows"][5]["rotary_inertia_scaling"], false);
  std::printf("new-subcycled-rotary: %.5f %% in rail displacement against the standard run\n",
              table["rows"][6]["max_rel_displacement_diff_pct"].get<double>());
  EXPECT_LT(table["rows"][6]["max_rel_displacement_diff_pct"].get<double>(), 0.005);
  // --subcycled: the unscaled multi-rate run, flagged; it integrates the same unscaled physics
  // as new-mc0 and agrees with the standard run as closely: measured 0.0010 % (new-mc0
  // 0.0008 %, new-mc100 0.013 %), so 0.005 % catches a run that was mass-scaled.
  EXPECT_EQ(table["rows"][5]["name"], "new-subcycled");
  EXPECT_EQ(table["rows"][5]["subcycling"], true);
  EXPECT_EQ(table["rows"][3]["subcycling"], false);
  EXPECT_LT(table["rows"][5]["max_rel_displacement_diff_pct"].get<double>(), 0.005);
  EXPECT_EQ(table["rows"][0]["track_solver"], "ida");
  EXPECT_EQ(table["rows"][1]["track_solver"], "newmark");
  EXPECT_EQ(table["rows"][3]["track_solver"], "explicit");
  // The two implicit references integrate the same linear track at the same 10 µs step:
  // measured 1.7e-4 % apart in rail displacement on 1 ms; 0.01 % would catch a track
  // solved differently (another step, load timing or rail).
  EXPECT_LT(table["rows"][1]["max_rel_displacement_diff_pct"].get<double>(), 0.01);
  // --lumped: Newmark with the explicit track's lumped mass, marked; the CPU ratios stay
  // against the consistent-mass run.
  EXPECT_EQ(table["rows"][2]["name"], "implicit-inprocess-lumped");
  EXPECT_EQ(table["rows"][2]["track_solver"], "newmark");
  EXPECT_EQ(table["rows"][2]["mass"], "lumped");
  EXPECT_EQ(table["rows"][1]["mass"], "consistent");
  EXPECT_DOUBLE_EQ(table["rows"][1]["speedup_vs_implicit_inprocess"].get<double>(), 1.0);
  EXPECT_NE(slurp(out / "table.md").find("Newmark + CHOLMOD, lumped mass (the explicit track's)"), std::string::npos);
  // Every run's CPU counts: the standard run's track process alone does IDA's work.
  EXPECT_GT(table["rows"][0]["cpu_s"].get<double>(), 0.0);
  EXPECT_EQ(table["rows"][0]["speedup_vs_standard"].get<double>(), 1.0);
  const std::string md = slurp(out / "table.md");
  EXPECT_NE(md.find("Table 2"), std::string::npos);
  EXPECT_NE(md.find("Table 3"), std::string::npos);
  EXPECT_NE(md.find("max rel. Δz: 100 · max over all wheels"), std::string::npos);
  EXPECT_NE(md.find("Runs were made 2 at a time (--jobs 2)"), std::string::npos);

  // index.html: every file it refers to exists next to it, and nothing remote.
  const std::string html = slurp(out / "index.html");
  std::regex link("(?:src|href)=\"([^\"]+)\"");
  int images = 0;
  for (auto it = std::sregex_iterator(html.begin(), html.end(), link); it != std::sregex_iterator();
       ++it) {
    const std::string target = (*it)[1].str();
    EXPECT_EQ(target.find("://"), std::string::npos) << "remote reference " << target;
    EXPECT_TRUE(std::filesystem::exists(out / target)) << target;
    if (target.size() > 4 && target.substr(target.size() - 4) == ".png") {
      ++images;
      EXPECT_GT(std::filesystem::file_size(out / target), 1000u) << target;
    }
  }
  EXPECT_EQ(images, 3);  // force, displacement, speed-up and error
  for (const char* f : {"fig_zone_force.svg", "fig_zone_displacement.svg", "fig_speedup_error.svg"})
    EXPECT_GT(std::filesystem::file_size(out / f), 1000u) << f;

  if (!have("chromium")) GTEST_SKIP() << "chromium not installed (tools/setup.sh installs it): "
                                         "the page was not opened in a browser";
  const nlohmann::json seen = what_the_browser_shows(out / "index.html", dir.path);
  ASSERT_FALSE(seen.is_null()) << "the page's check script did not run";
  EXPECT_EQ(seen["images"], 3);
  EXPECT_EQ(seen["loaded"], 3);
  EXPECT_EQ(seen["tables"], 2);
  EXPECT_EQ(seen["rows"], 7);  // 3 references (IDA, Newmark, lumped Newmark) + 4 new-approach rows (m_c 0, 100, subcycled, rotary)
}

TEST(CliCompare, FromBuildsAStudyOfOneCaseAndRefusesMixedScenarios) {
  TempDir dir("compare_from");
  const std::string base = "run " + kLoadsScenario + " --set end_time_s=0.0005 --quiet ";
  auto r = run_vtisim(base + "--set solver.method=implicit --out " + (dir.path / "ida").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_vtisim(base + "--set solver.mass_scaling.max_added_mass_kg=50 --out " +
                 (dir.path / "mc50").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Another case: stiffer rail pads.
  r = run_vtisim(base + "--set track.rail_pad.k_z_N_per_m=200e6 --out " +
                 (dir.path / "stiff").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;

  // The solver keys differ, the case is the same: one study.
  r = run_vtisim("compare --no-figures --quiet --from " + (dir.path / "ida").string() + " " +
                 (dir.path / "mc50").string() + " --out " + (dir.path / "ok").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto table = nlohmann::json::parse(slurp(dir.path / "ok" / "table.json"));
  ASSERT_EQ(table["rows"].size(), 2u);
  EXPECT_EQ(table["rows"][1]["max_added_mass_kg"], 50.0);
  EXPECT_TRUE(table["rows"][1]["speedup_vs_implicit_inprocess"].is_null());  // no Newmark run

  r = run_vtisim("compare --no-figures --quiet --from " + (dir.path / "ida").string() + " " +
                 (dir.path / "stiff").string() + " --out " + (dir.path / "mixed").string());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("stiff"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("study_hash"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.path / "mixed" / "table.json"));

  r = run_vtisim("compare --no-figures --quiet --from " + (dir.path / "ida").string() + " " +
                 (dir.path / "missing").string() + " --out " + (dir.path / "m").string());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("missing"), std::string::npos) << r.err;
}

TEST(CliCompare, RefusesAWindowTheScenarioDoesNotName) {
  TempDir dir("compare_window");
  auto r = run_vtisim("compare " + kVehicleScenario + " --window crossing --out " +
                      (dir.path / "w").string());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("--window crossing"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("names no windows"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.path / "w" / "runs"));
}

TEST(CliRunFigure, OutputFigureDrawsFigWheelsAndIsOffByDefault) {
  if (std::system("/usr/bin/python3 -c 'import matplotlib' >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "python3-matplotlib not installed (tools/setup.sh installs it)";
  TempDir dir("run_figure");
  const std::string base = "run " + kLoadsScenario + " --set end_time_s=0.0005 --quiet ";
  auto r = run_vtisim(base + "--out " + (dir.path / "plain").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.path / "plain" / "fig_wheels.png"));
  r = run_vtisim(base + "--set output.figure=true --out " + (dir.path / "fig").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto png = dir.path / "fig" / "fig_wheels.png";
  ASSERT_TRUE(std::filesystem::exists(png));
  std::ifstream in(png, std::ios::binary);
  char magic[8] = {};
  in.read(magic, 8);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");  // a PNG file, as matplotlib writes it
  EXPECT_GT(std::filesystem::file_size(png), 10000u);
}
