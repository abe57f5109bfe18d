// The tables of a method comparison study from small hand-made run folders with known numbers:
// speed-ups (CPU of all processes of a run), the relative differences to the standard run and
// their definitions (zone, interpolation in time, normalisation), and the refusal of runs
// that belong to another case or window.
#include <gtest/gtest.h>

#include <fstream>

#include "runs/study_run.hpp"
#include "runs/study_tables.hpp"
#include "support/run_vtisim.hpp"

namespace {

using namespace vti::runs;

struct Row {
  double t, s, Q, dz;
};

// A run folder as a coupled run writes it (only the fields a study reads, plus an unknown one).
std::filesystem::path make_run(const std::filesystem::path& root, const std::string& name,
                               const std::string& solver, double cpu_s, double track_cpu_s,
                               double mc_kg, const std::vector<std::pair<std::string, Row>>& rows,
                               const std::string& study_hash = "00000000000000aa",
                               const nlohmann::json& window = nullptr) {
  const auto dir = root / name;
  std::filesystem::create_directories(dir);
  nlohmann::json r{{"kind", "vehicle_on_fe_track"},
                   {"mode", solver == "explicit" ? "new" : "standard"},
                   {"transport", solver == "implicit" ? "dds" : "inprocess"},
                   {"scenario", "synthetic"},
                   {"scenario_hash", "1234"},
                   {"study_hash", study_hash},
                   {"window", window},
                   {"end_time_s", 0.002},
                   {"wall_s", cpu_s * 1.1},
                   {"cpu_s", cpu_s},
                   {"some_field_added_later", {{"x", 1}}},
                   {"zone_of_interest", {{"from_m", 30.0}, {"to_m", 30.05}, {"samples", 4}}},
                   {"track",
                    {{"solver", solver},
                     {"dt_s", solver == "explicit" ? 2e-6 : 1e-5},
                     {"max_added_mass_kg", mc_kg},
                     {"added_mass_kg", mc_kg * 3},
                     {"scaled_nodes", mc_kg > 0 ? 3 : 0},
                     {"gapped_supports", 0}}}};
  if (track_cpu_s > 0) {
    r["processes"] = 2;
    r["track_process"] = {{"cpu_s", track_cpu_s}, {"wall_s", 1.0}};
  }
  std::ofstream(dir / "report.json") << r.dump(2);
  std::ofstream csv(dir / "wheels.csv");
  csv << "time_s,wheel,position_m,Q_N,Y_N,rail_dz_m,rail_dy_m,rail_roll_rad\n";
  for (const auto& [wheel, row] : rows)
    csv << row.t << "," << wheel << "," << row.s << "," << row.Q << ",0," << row.dz << ",0,0\n";
  return dir;
}

// Rows at t = 0, 1, 2 ms; positions 30.00, 30.03, 30.06 m: the zone [30, 30.05] m holds the
// first two rows only.
std::vector<std::pair<std::string, Row>> reference_rows() {
  return {{"1L", {0.000, 30.00, 50e3, 1.0e-3}}, {"1L", {0.001, 30.03, 60e3, 2.0e-3}},
          {"1L", {0.002, 30.06, 50e3, 1.0e-3}}, {"1R", {0.000, 30.00, 40e3, 0.5e-3}},
          {"1R", {0.001, 30.03, 40e3, 0.5e-3}}, {"1R", {0.002, 30.06, 40e3, 0.5e-3}}};
}

TEST(StudyTables, SpeedUpsAndDifferencesFromKnownRuns) {
  vti::test::TempDir root("study_tables");
  const auto ref = reference_rows();
  std::vector<StudyRun> runs;
  // standard: 60 s vehicle + 40 s track process = 100 s of CPU.
  runs.push_back(read_study_run(make_run(root.path, "standard", "implicit", 60, 40, 0, ref)));
  runs.push_back(read_study_run(make_run(root.path, "implicit-inprocess", "newmark", 20, 0, 0, ref)));
  // new-mc0: 1L's dz 2.1 mm where the reference has 2.0 (0.1 mm: 5 % of the reference's
  // peak 2.0 mm); 1R's Q peak 44 kN against 40 (10 %) at t = 1 ms; and at t = 2 ms, outside
  // the zone, differences of 100 % that must not count. Rows at other times than the
  // reference's (0.5 and 1.5 ms) around t = 1 ms, interpolated: 1R's dz is 0.5 mm at 0.5 ms
  // and 0.56 mm at 1.5 ms, so 0.53 mm at 1 ms (0.03 mm: 1.5 %).
  runs.push_back(read_study_run(make_run(
      root.path, "new-mc0", "explicit", 10, 0, 0,
      {{"1L", {0.000, 30.00, 50e3, 1.0e-3}}, {"1L", {0.001, 30.03, 57e3, 2.1e-3}},
       {"1L", {0.002, 30.06, 99e3, 2.0e-3}}, {"1R", {0.000, 30.00, 40e3, 0.5e-3}},
       {"1R", {0.0005, 30.015, 40e3, 0.5e-3}}, {"1R", {0.0015, 30.045, 44e3, 0.56e-3}},
       {"1R", {0.002, 30.06, 80e3, 1.0e-3}}})));
  runs.push_back(read_study_run(make_run(root.path, "new-mc50", "explicit", 4, 0, 50, ref)));
  const Study study = make_study(std::move(runs));
  EXPECT_EQ(study.standard, 0u);
  ASSERT_TRUE(study.implicit_inprocess.has_value());
  EXPECT_DOUBLE_EQ(study.zone.from_m, 30.0);
  EXPECT_DOUBLE_EQ(study.zone.to_m, 30.05);

  const auto rows = study_rows(study);
  ASSERT_EQ(rows.size(), 4u);
  // Speed-ups: the CPU of all processes, 100 s for the standard run. Exact ratios of the
  // numbers above (1e-12: rounding only).
  EXPECT_NEAR(rows[0].cpu_s, 100.0, 1e-12);
  EXPECT_NEAR(rows[0].speedup_vs_standard, 1.0, 1e-12);
  EXPECT_NEAR(rows[1].speedup_vs_standard, 5.0, 1e-12);
  EXPECT_NEAR(rows[2].speedup_vs_standard, 10.0, 1e-12);
  EXPECT_NEAR(*rows[2].speedup_vs_implicit_inprocess, 2.0, 1e-12);
  EXPECT_NEAR(rows[3].speedup_vs_standard, 25.0, 1e-12);
  EXPECT_NEAR(*rows[3].speedup_vs_implicit_inprocess, 5.0, 1e-12);
  // Differences: the reference to itself and an identical run are 0; new-mc0 as built above
  // (5 % displacement from 1L, not 1R's 1.5 %; 10 % peak force from 1R, not 1L's lower peak,
  // 57 kN against 60 kN = 5 %). 1e-9: decimal text of the CSV only.
  EXPECT_NEAR(rows[0].difference.max_rel_displacement_pct, 0.0, 1e-12);
  EXPECT_NEAR(rows[3].difference.max_rel_force_pct, 0.0, 1e-12);
  EXPECT_NEAR(rows[2].difference.max_rel_displacement_pct, 5.0, 1e-9);
  EXPECT_NEAR(rows[2].difference.max_rel_force_pct, 10.0, 1e-9);
  EXPECT_EQ(rows[2].difference.rows_compared, 4);  // 2 wheels × 2 rows in the zone

  const nlohmann::json table = study_table_json(study, {"a CPU", 2, "abc1234"});
  for (const char* key : {"scenario", "window", "machine", "commit", "rows"})
    EXPECT_TRUE(table.contains(key)) << key;
  EXPECT_EQ(table["machine"]["cores"], 2);
  ASSERT_EQ(table["rows"].size(), 4u);
  const auto& mc50 = table["rows"][3];
  EXPECT_EQ(mc50["name"], "new-mc50");
  EXPECT_EQ(mc50["mode"], "new");
  EXPECT_EQ(mc50["track_solver"], "explicit");
  EXPECT_EQ(mc50["max_added_mass_kg"], 50.0);
  EXPECT_EQ(mc50["dt_s"], 2e-6);
  EXPECT_EQ(mc50["subcycling"], false);
  EXPECT_EQ(mc50["rotary_inertia_scaling"], false);
  EXPECT_EQ(mc50["added_rotary_inertia_kgm2"], 0.0);
  EXPECT_EQ(mc50["mass"], "lumped");
  // The eleven keys, `subcycling`, the two of rotary-inertia scaling and the mass matrix.
  EXPECT_EQ(mc50.size(), 15u);

  const auto tables = study_text_tables(study);
  ASSERT_EQ(tables.size(), 2u);
  EXPECT_EQ(tables[0].rows.size(), 2u);  // the references
  EXPECT_EQ(tables[1].rows.size(), 2u);  // the new approach
  EXPECT_EQ(tables[1].rows[0][6], "10.00");  // CPU_standard / CPU of new-mc0
  const std::string md = to_markdown(tables);
  EXPECT_NE(md.find("Table 2"), std::string::npos);
  EXPECT_NE(md.find("Table 3"), std::string::npos);
  EXPECT_NE(md.find("wheel positions 30 .. 30.05 m"), std::string::npos);  // the zone, defined
  EXPECT_NE(md.find("divided by the largest |dz_standard|"), std::string::npos);
}

// A subcycled run (report track.subcycling with its classes) is its own row of Table 3, named
// as such, and flagged in table.json so the figure keeps it off the m_c axis.
TEST(StudyTables, SubcycledRunIsMarkedInTable3AndTableJson) {
  vti::test::TempDir root("study_subcycled");
  const auto ref = reference_rows();
  std::vector<StudyRun> runs;
  runs.push_back(read_study_run(make_run(root.path, "standard", "implicit", 60, 40, 0, ref)));
  const auto sub = make_run(root.path, "new-subcycled", "explicit", 8, 0, 0, ref);
  {
    nlohmann::json r = nlohmann::json::parse(std::ifstream(sub / "report.json"));
    r["track"]["subcycling"] = {{"classes", nlohmann::json::array({{{"class", 0}}, {{"class", 1}},
                                                                   {{"class", 2}}})}};
    std::ofstream(sub / "report.json") << r.dump(2);
  }
  runs.push_back(read_study_run(sub));
  runs.push_back(read_study_run(make_run(root.path, "new-mc0", "explicit", 10, 0, 0, ref)));
  EXPECT_EQ(runs[1].subcycling_classes, 3);
  EXPECT_EQ(runs[2].subcycling_classes, 0);
  const Study study = make_study(std::move(runs));
  const nlohmann::json table = study_table_json(study, {"a CPU", 2, "abc1234"});
  EXPECT_EQ(table["rows"][1]["subcycling"], true);
  EXPECT_EQ(table["rows"][2]["subcycling"], false);
  EXPECT_NEAR(table["rows"][1]["speedup_vs_standard"].get<double>(), 12.5, 1e-12);
  const auto tables = study_text_tables(study);
  ASSERT_EQ(tables[1].rows.size(), 2u);
  EXPECT_EQ(tables[1].rows[0][1], "0, subcycled (3 classes)");
  EXPECT_EQ(tables[1].rows[1][1], "0");
  EXPECT_NE(to_markdown(tables).find("largest class's step"), std::string::npos);
}

// A subcycled run with rotary-inertia scaling (report track.rotary_inertia_scaling) says so in
// Table 3 with the inertia it added, and table.json carries both.
TEST(StudyTables, RotaryScaledRunNamesItsAddedInertia) {
  vti::test::TempDir root("study_rotary");
  const auto ref = reference_rows();
  std::vector<StudyRun> runs;
  runs.push_back(read_study_run(make_run(root.path, "standard", "implicit", 60, 40, 0, ref)));
  const auto rot = make_run(root.path, "new-subcycled-rotary", "explicit", 6, 0, 0, ref);
  {
    nlohmann::json r = nlohmann::json::parse(std::ifstream(rot / "report.json"));
    r["track"]["subcycling"] = {{"classes", nlohmann::json::array({{{"class", 0}}, {{"class", 1}}})}};
    r["track"]["rotary_inertia_scaling"] = {{"added_rotary_inertia_kgm2", 36.37}, {"scaled_dofs", 5990}};
    std::ofstream(rot / "report.json") << r.dump(2);
  }
  runs.push_back(read_study_run(rot));
  runs.push_back(read_study_run(make_run(root.path, "new-mc0", "explicit", 10, 0, 0, ref)));
  EXPECT_TRUE(runs[1].rotary_scaled);
  EXPECT_DOUBLE_EQ(runs[1].added_rotary_inertia_kgm2, 36.37);
  EXPECT_FALSE(runs[2].rotary_scaled);
  const Study study = make_study(std::move(runs));
  const nlohmann::json table = study_table_json(study, {"a CPU", 2, "abc1234"});
  EXPECT_EQ(table["rows"][1]["rotary_inertia_scaling"], true);
  EXPECT_DOUBLE_EQ(table["rows"][1]["added_rotary_inertia_kgm2"].get<double>(), 36.37);
  EXPECT_EQ(table["rows"][2]["rotary_inertia_scaling"], false);
  const auto tables = study_text_tables(study);
  ASSERT_EQ(tables[1].rows.size(), 2u);
  EXPECT_EQ(tables[1].rows[0][1], "0, subcycled (2 classes), rotary inertia +36.4 kg·m²");
  EXPECT_EQ(tables[1].rows[1][1], "0");
  EXPECT_NE(to_markdown(tables).find("translational mass unchanged"), std::string::npos);
}

// Newmark with the lumped mass (compare --lumped; report track.mass) is a reference row of
// Table 2 that says so, and the CPU ratios stay against Newmark with the consistent mass, listed
// after it or before; a mass that is neither is refused.
TEST(StudyTables, LumpedNewmarkIsMarkedAndIsNotTheCpuReference) {
  vti::test::TempDir root("study_lumped");
  const auto ref = reference_rows();
  auto with_mass = [&](const std::string& name, double cpu_s, const std::string& mass) {
    const auto dir = make_run(root.path, name, "newmark", cpu_s, 0, 0, ref);
    nlohmann::json r = nlohmann::json::parse(std::ifstream(dir / "report.json"));
    r["track"]["mass"] = mass;
    std::ofstream(dir / "report.json") << r.dump(2);
    return dir;
  };
  std::vector<StudyRun> runs;
  runs.push_back(read_study_run(make_run(root.path, "standard", "implicit", 60, 40, 0, ref)));
  runs.push_back(read_study_run(with_mass("implicit-inprocess-lumped", 16, "lumped")));
  runs.push_back(read_study_run(with_mass("implicit-inprocess", 20, "consistent")));
  runs.push_back(read_study_run(make_run(root.path, "new-mc0", "explicit", 10, 0, 0, ref)));
  EXPECT_EQ(runs[1].mass, "lumped");
  EXPECT_EQ(runs[2].mass, "consistent");
  const Study study = make_study(std::move(runs));
  ASSERT_TRUE(study.implicit_inprocess);
  EXPECT_EQ(*study.implicit_inprocess, 2u);
  const nlohmann::json table = study_table_json(study, {"a CPU", 2, "abc1234"});
  EXPECT_EQ(table["rows"][1]["mass"], "lumped");
  EXPECT_EQ(table["rows"][3]["mass"], "lumped");  // the explicit track's is lumped
  EXPECT_NEAR(table["rows"][3]["speedup_vs_implicit_inprocess"].get<double>(), 2.0, 1e-12);  // 20 / 10 s
  const auto tables = study_text_tables(study);
  ASSERT_EQ(tables[0].rows.size(), 3u);
  EXPECT_EQ(tables[0].rows[1][1], "Newmark + CHOLMOD, lumped mass (the explicit track's), in the vehicle's loop");
  EXPECT_EQ(tables[0].rows[2][1], "Newmark + CHOLMOD, in the vehicle's loop");
  EXPECT_THROW(read_study_run(with_mass("implicit-inprocess-odd", 20, "diagonal")), std::runtime_error);
}

TEST(StudyTables, RefusesRunsOfAnotherCaseOrWindowAndAStudyWithoutStandard) {
  vti::test::TempDir root("study_refuse");
  const auto ref = reference_rows();
  {
    std::vector<StudyRun> runs;
    runs.push_back(read_study_run(make_run(root.path, "standard", "implicit", 6, 4, 0, ref)));
    runs.push_back(read_study_run(
        make_run(root.path, "other", "explicit", 1, 0, 0, ref, "00000000000000bb")));
    try {
      make_study(std::move(runs));
      FAIL() << "mixed cases accepted";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("other"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("study_hash"), std::string::npos) << e.what();
    }
  }
  {
    std::vector<StudyRun> runs;
    runs.push_back(read_study_run(make_run(root.path, "standard", "implicit", 6, 4, 0, ref)));
    runs.push_back(read_study_run(make_run(root.path, "crossing", "explicit", 1, 0, 0, ref,
                                           "00000000000000aa",
                                           {{"name", "crossing"}, {"from_m", 30.0}})));
    try {
      make_study(std::move(runs));
      FAIL() << "mixed windows accepted";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("window 'crossing'"), std::string::npos) << e.what();
    }
  }
  {
    std::vector<StudyRun> runs;
    runs.push_back(read_study_run(make_run(root.path, "new", "explicit", 1, 0, 0, ref)));
    EXPECT_THROW(make_study(std::move(runs)), std::runtime_error);
  }
  std::filesystem::create_directories(root.path / "failed");
  try {
    read_study_run(root.path / "failed");
    FAIL() << "a folder without report.json accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("report.json"), std::string::npos) << e.what();
  }
}

}  // namespace
