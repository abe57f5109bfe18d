// `vtisim contact` as a user runs it: S1002 on 60E1 1:40, load-driven, JSON out.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "mbs/contact/hertz.hpp"
#include "mbs/profiles/s1002_wheel.hpp"
#include "support/first_contact.hpp"
#include "support/run_vtisim.hpp"

using vti::mbs::hertz_from_load;
using vti::test::run_vtisim;

namespace {
nlohmann::json contact_json(const std::string& args) {
  const auto r = run_vtisim("contact --json " + args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return nlohmann::json::parse(r.out);
}
const nlohmann::json& main_patch(const nlohmann::json& wheel) {
  // The patch carrying most of the normal force.
  const nlohmann::json* best = &wheel["patches"][0];
  for (const auto& p : wheel["patches"])
    if (p["Fn_N"].get<double>() > (*best)["Fn_N"].get<double>()) best = &p;
  return *best;
}
}  // namespace

TEST(ContactCommand, NominalS1002On60E1CarriesLoadSymmetrically) {
  // Reference, independent of the contact model: the first point of contact of the centred
  // wheelset found by brute force over the placed profiles (tests/support/first_contact.hpp):
  // y_wheel = 3.18 mm, 753.18 mm from the track centre, rail slope 0.0245 (the 1:40 cant less
  // the crown's), rolling radius 0.459908 m, relative lateral curvature of the gap 0.744 /m
  // (R300 crown against S1002's hollow tread, F'' = 2.59 /m there).
  const vti::test::PlacedRail60E1 rail;
  const auto ref = vti::test::s1002_on_60e1_first_contact(0.0, rail);
  EXPECT_NEAR(ref.y_wheel_m, 3.18e-3, 0.05e-3);
  // Hertz's closed form (hertz_from_load, checked against Johnson's equations in
  // test_hertz_contact.cpp) with those curvatures: A = 1/(2 r), B = g''/2; G = 82 GPa,
  // ν = 0.28, 50 kN: a = 4.40 mm (rolling), b = 8.95 mm, p0 = 606 MPa.
  const auto hz = hertz_from_load(1 / (2 * ref.rolling_radius_m), 0.5 * ref.gap_curvature_1pm, 50e3, 82e9 / (1 - 0.28));
  struct Band { const char* method; double position_mm, angle_rad, a, b, p; };
  // Measured against the reference, and the bounds (about twice that):
  //   hertz:      position 0.02 mm, a +0.5 %, b -1.3 %, p0 +0.75 %  -> 0.1 mm, 1 %, 2.5 %, 1.5 %
  //     (Hertz at the model's own contact point and curvature on its 0.1 mm grid);
  //   semi-hertz: position -3.0 mm, a -8 %, b +10 %, p0 -8.5 %      -> 4 mm, 12 %, 15 %, 12 %
  //     (the tread is hollow: the gap's curvature runs from 0 to 7 /m across the 18 mm wide
  //     patch, so the strips' pressure centre sits 3 mm inboard of the first contact and the
  //     patch is not Hertz's ellipse; docs/PHYSICS.md 4 asks for Hertz only on Hertzian geometry,
  //     test_hertz_contact.cpp checks that).
  // A wrong curvature (the rail's R300 alone, ignoring the hollow tread: a = 5.7 mm, p0 =
  // 0.97 GPa) or a contact on the wrong part of the profiles fails both.
  const Band bands[] = {{"--normal semi-hertz --tangential fastsim", 4.0, 1e-3, 0.12, 0.15, 0.12},
                        {"--normal hertz --tangential she", 0.1, 1e-4, 0.01, 0.025, 0.015}};
  for (const auto& band : bands) {
    const std::string method = band.method;
    const auto j = contact_json("--load-N 50000 " + method);
    const auto &L = j["left"], &R = j["right"];
    // The approach is solved per wheel; the load is met within 0.1 % (solver: 1e-7).
    EXPECT_NEAR(-L["Fz_N"].get<double>() / 50000, 1, 1e-3) << method;
    EXPECT_NEAR(-R["Fz_N"].get<double>() / 50000, 1, 1e-3) << method;
    // Mirror symmetry of a centred wheelset: same Fx and Fz, opposite Fy (1e-6 of the load).
    EXPECT_NEAR(L["Fx_N"].get<double>(), R["Fx_N"].get<double>(), 0.05) << method;
    EXPECT_NEAR(L["Fy_N"].get<double>(), -R["Fy_N"].get<double>(), 0.05) << method;
    ASSERT_EQ(L["patches"].size(), 1u) << method;  // one tread patch per wheel
    ASSERT_EQ(R["patches"].size(), 1u) << method;
    const auto &pl = main_patch(L), &pr = main_patch(R);
    EXPECT_NEAR(pl["contact_angle_rad"].get<double>(), pr["contact_angle_rad"].get<double>(), 1e-9);
    EXPECT_NEAR(pl["y_wheel_mm"].get<double>(), pr["y_wheel_mm"].get<double>(), 1e-9);
    // Where: the patch centre near the geometric first contact (bands above).
    EXPECT_NEAR(pl["y_wheel_mm"].get<double>(), ref.y_wheel_m * 1e3, band.position_mm) << method;
    EXPECT_NEAR(pl["y_track_mm"].get<double>(), ref.y_track_m * 1e3, band.position_mm) << method;
    // The contact angle is the slope of the placed rail where the patch is reported (at the
    // first contact 0.0245 rad): the patch's place and its normal agree. Measured: hertz
    // 2e-6 (bound 1e-4, what R300 turns in 0.03 mm); semi-hertz 6.2e-4 (bound 1e-3: its angle
    // is the strips' force-weighted normal, not the normal at the centre).
    const double y_patch = pl["y_track_mm"].get<double>() * 1e-3, h = 5e-5;
    const double slope = (rail.z(y_patch + h) - rail.z(y_patch - h)) / (2 * h);
    EXPECT_NEAR(pl["contact_angle_rad"].get<double>(), std::atan(slope), band.angle_rad) << method;
    // The rolling radius is the wheel's at the patch: 0.46 m + F(y_wheel) (1 µm).
    EXPECT_NEAR(pl["rolling_radius_mm"].get<double>(),
                460 + vti::mbs::s1002_depth_mm(pl["y_wheel_mm"].get<double>()), 1e-3) << method;
    // How large and how hard: Hertz's ellipse and peak pressure.
    EXPECT_NEAR(pl["semi_axis_a_mm"].get<double>() / (hz.a_m * 1e3), 1, band.a) << method;
    EXPECT_NEAR(pl["semi_axis_b_mm"].get<double>() / (hz.b_m * 1e3), 1, band.b) << method;
    EXPECT_NEAR(pl["p_max_Pa"].get<double>() / hz.p_max_Pa, 1, band.p) << method;
  }
}

TEST(ContactCommand, LateralShiftBringsFlangeContact) {
  const auto centred = contact_json("--load-N 50000");
  const auto shifted = contact_json("--load-N 50000 --lateral-mm 7");
  const double g0 = main_patch(centred["left"])["contact_angle_rad"].get<double>();
  const double g7 = main_patch(shifted["left"])["contact_angle_rad"].get<double>();
  // S1002's flange flank is at 70° (1.22 rad): the left wheel runs on its flange root/flank.
  EXPECT_GT(g7, 0.8);
  EXPECT_GT(g7, 10 * g0);
  // The flange pushes the left rail outwards (+y) and the load still balances.
  EXPECT_GT(shifted["left"]["Fy_N"].get<double>(), 0.5 * 50000 * std::tan(0.8));
  EXPECT_NEAR(-shifted["left"]["Fz_N"].get<double>() / 50000, 1, 1e-3);
  // The right wheel moves onto its flatter outer tread: smaller contact angle.
  EXPECT_LT(main_patch(shifted["right"])["contact_angle_rad"].get<double>(), g0);
}

TEST(ContactCommand, ReadsProfileFilesAndRefusesBadInput) {
  const std::string dir = std::string(VTI_TEST_DATA_DIR) + "/profiles/";
  // The benchmark files: the rail file is already canted, so --rail-cant 0.
  auto r = run_vtisim("contact --json --wheel-profile " + dir + "MBench_S1002_v3.prw --rail-profile " + dir +
                      "MBench_UIC60_v3.prr --rail-cant 0");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto files = nlohmann::json::parse(r.out);
  const auto gen = contact_json("");
  // Same geometry within the profiles' 0.06 mm: the contact angle agrees to 0.01 rad.
  EXPECT_NEAR(main_patch(files["left"])["contact_angle_rad"].get<double>(),
              main_patch(gen["left"])["contact_angle_rad"].get<double>(), 1e-2);

  r = run_vtisim("contact --wheel-profile s1003");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("--wheel-profile 's1003'"), std::string::npos) << r.err;
  r = run_vtisim("contact --rail-profile /nonexistent/rail.prr");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("/nonexistent/rail.prr"), std::string::npos) << r.err;
  r = run_vtisim("contact --normal elliptic");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("--normal"), std::string::npos) << r.err;
  r = run_vtisim("contact --load-N -5");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("--load-N"), std::string::npos) << r.err;
  vti::test::TempDir tmp("contact_cmd");
  const auto bad = tmp.file("bad.prw", "header.begin\nheader.end\npoint.begin\n0 0\n1 x\npoint.end\n");
  r = run_vtisim("contact --wheel-profile " + bad.string());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("bad.prw:5"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  r = run_vtisim("contact --help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("--flange-back-pos-mm"), std::string::npos);
}

TEST(ContactCommand, BenchWritesFiguresAsJson) {
  // Not a timing test: checks the benchmark runs the cases it names (2 method pairs × tread and
  // flange) and that its figures are consistent with each other and in plausible units.
  vti::test::TempDir tmp("bench_contact");
  const auto file = tmp.path / "contact.json";
  const double asked_s = 0.01;
  const auto r = run_vtisim("bench contact --seconds 0.01 --json " + file.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(file);
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["benchmark"], "contact");
  ASSERT_EQ(j["cases"].size(), 4u);
  const char* normal[] = {"semi-hertz", "semi-hertz", "hertz", "hertz"};
  const double lateral_mm[] = {0, 7, 0, 7};
  for (int i = 0; i < 4; ++i) {
    const auto& c = j["cases"][i];
    EXPECT_EQ(c["normal"], normal[i]) << c;
    EXPECT_EQ(c["lateral_mm"].get<double>(), lateral_mm[i]) << c;
    const double us = c["time_per_wheel_us"].get<double>(), cpu_us = c["cpu_time_per_wheel_us"].get<double>();
    const double elapsed = c["seconds"].get<double>();
    const long evaluations = c["wheel_evaluations"].get<long>();
    ASSERT_TRUE(std::isfinite(us) && std::isfinite(cpu_us)) << c;
    // Whole wheelsets (2 wheels) in batches of 100 until the asked time has passed.
    EXPECT_EQ(evaluations % 200, 0) << c;
    EXPECT_GE(elapsed, asked_s) << c;
    // Time per wheel is the elapsed time over the wheel evaluations, in µs (1e-9 relative).
    EXPECT_NEAR(us * 1e-6 * evaluations / elapsed, 1, 1e-9) << c;
    // One thread: its CPU time cannot exceed the wall time (1 % for the clocks' granularity).
    EXPECT_LE(cpu_us, 1.01 * us) << c;
    EXPECT_GT(cpu_us, 0) << c;
    // Plausible range of the CPU time (the wall time also counts waiting on a shared machine),
    // units µs: a search over 0.1 mm grids of ~1300 wheel samples and the normal and
    // tangential problem take more than 0.1 µs and far less than 1 ms per wheel; measured
    // 33-66 µs CPU (112-329 µs wall on 2 cores shared by several builds). A figure in seconds,
    // ns or per wheelset pair of batches falls outside.
    EXPECT_GT(cpu_us, 0.1) << c;
    EXPECT_LT(cpu_us, 1e3) << c;
    // The tread case has one patch; every case at least one.
    EXPECT_GE(c["patches_left"].get<int>(), 1) << c;
    if (lateral_mm[i] == 0) {
      EXPECT_EQ(c["patches_left"].get<int>(), 1) << c;
    }
    // The bench loads the left wheel by 50 kN through the penetration-driven path (bisection
    // on z, 60 halvings of 35 mm): the load is met to far better than 0.1 %.
    EXPECT_NEAR(c["Fz_left_N"].get<double>() / 50e3, 1, 1e-3);
  }
  // S&C: rails given per call. A constant profile is never sampled again (the model's cache);
  // a profile that changes every call (a switch rail at an s that advances) is sampled once per
  // call; the two-rail cases put one patch on each rail.
  ASSERT_EQ(j["sc_cases"].size(), 4u);
  for (int i = 0; i < 4; ++i) {
    const auto& c = j["sc_cases"][i];
    const long calls = c["wheel_evaluations"].get<long>() / 2;
    EXPECT_EQ(c["wheel_evaluations"].get<long>() % 200, 0) << c;
    EXPECT_EQ(c["rail_samplings"].get<long>(), i == 0 || i == 3 ? 0 : calls) << c;
    EXPECT_EQ(c["patches_left"].get<int>(), i == 0 ? 1 : 2) << c;
    EXPECT_GT(c["cpu_time_per_wheel_us"].get<double>(), 0.1) << c;
    EXPECT_LT(c["cpu_time_per_wheel_us"].get<double>(), 1e4) << c;
  }
  EXPECT_FALSE(std::filesystem::exists(tmp.path / "contact.json.partial"));
}

TEST(ContactCommand, SlicesCaseGivesTwoPatchesOnTwoRails) {
  // One left wheel over CONTACT's artificial crossing nose and wing rail side by side (the case
  // of test_sc_contact.cpp, WheelOnWingRailAndNoseCarriesItsLoadOnBoth): nose origin 725 mm,
  // wing rail 753 mm from the centre; the nose taken at s = -20.2 mm, where the brute-force
  // reference there finds it reaching as high as the wing rail (s = 0): both carry the wheel.
  const std::string dir = std::string(VTI_TEST_DATA_DIR) + "/profiles/";
  const std::string rails = "--wheel left --rail-cant 0 --rail-profile " + dir + "cross_nose.slcs --rail-y-mm 725 " +
                            "--rail-profile " + dir + "wing_rail.slcs --rail-y-mm 753 ";
  const auto j = contact_json(rails + "--s-mm -20.2 --s-mm 0 --load-N 50000");
  EXPECT_FALSE(j.contains("right"));  // one wheel
  const auto& L = j["left"];
  ASSERT_EQ(L["patches"].size(), 2u);
  EXPECT_EQ(L["patches"][0]["rail"], 0);
  EXPECT_EQ(L["patches"][1]["rail"], 1);
  ASSERT_EQ(L["rails"].size(), 2u);
  const double q0 = -L["rails"][0]["Fz_N"].get<double>(), q1 = -L["rails"][1]["Fz_N"].get<double>();
  // Each rail a real share (measured 26.4 / 23.6 kN), together the load (iteration: 1e-7).
  EXPECT_GT(q0, 10e3);
  EXPECT_GT(q1, 10e3);
  EXPECT_NEAR((q0 + q1) / 50e3, 1, 1e-6);
  // 10 mm further along, the nose (rising 1:10) stands 1 mm higher and carries the wheel alone.
  const auto later = contact_json(rails + "--s-mm -10.2 --s-mm 0");
  ASSERT_EQ(later["left"]["patches"].size(), 1u);
  EXPECT_EQ(later["left"]["patches"][0]["rail"], 0);
  // The right wheel, mirrored placement (y < 0): the same contact, mirrored.
  const std::string mirrored = "--wheel right --rail-cant 0 --rail-profile " + dir + "cross_nose.slcs --rail-y-mm -725 " +
                               "--rail-profile " + dir + "wing_rail.slcs --rail-y-mm -753 ";
  const auto r = contact_json(mirrored + "--s-mm -20.2 --s-mm 0 --load-N 50000");
  ASSERT_EQ(r["right"]["patches"].size(), 2u);
  EXPECT_NEAR(-r["right"]["rails"][0]["Fz_N"].get<double>() / q0, 1, 1e-6);
  EXPECT_NEAR(r["right"]["Fy_N"].get<double>(), -L["Fy_N"].get<double>(), 1e-6 * 50e3);
}

TEST(ContactCommand, ApproachGivesTheHertzLoad) {
  // Hertzian geometry: a cylindrical wheel (flat profile, radius 460 mm) on a rail crown of
  // radius 300 mm (plain "y z" files, mm, z down), one wheel pressed δ into the rail. Hertz
  // (hertz.hpp, checked against Johnson's equations in test_hertz_contact.cpp): relative
  // curvatures A = 1/(2·0.46), B = 1/(2·0.3), E* = G/(1-ν); and N ∝ δ^(3/2) whatever the
  // constants: doubling δ multiplies the load by 2^(3/2) = 2.828.
  vti::test::TempDir tmp("contact_approach");
  std::string flat, crown;
  char line[64];
  for (int i = 0; i <= 260; ++i) {
    std::snprintf(line, sizeof line, "%.4f 0\n", -70 + 0.5 * i);
    flat += line;
  }
  for (int i = 0; i <= 700; ++i) {
    const double y = -35 + 0.1 * i;
    std::snprintf(line, sizeof line, "%.4f %.9f\n", y, 300 - std::sqrt(300 * 300 - y * y));
    crown += line;
  }
  const auto wheel = tmp.file("flat.txt", flat), rail = tmp.file("crown.txt", crown);
  const std::string base = "--wheel left --wheel-profile " + wheel.string() + " --rail-profile " + rail.string() +
                           " --rail-cant 0 --rail-y-mm 750 ";
  const double Estar = 82e9 / (1 - 0.28);
  // Measured against Hertz (δ = 0.05 / 0.1 mm: 32847 / 92905 N): hertz -7e-6 / +3e-6, its
  // δ^(3/2) ratio +1.1e-5; semi-hertz, fine cut, +1.0e-5 / -1.2e-4, ratio -1.3e-4 (the strips on
  // the 0.1 mm samples, the region's ends interpolated between them); semi-hertz, standard cut
  // (32 strips, docs/PHYSICS.md 4), -7.3e-4 / -8.0e-4 (δ the largest of the strips' centres, up
  // to half a strip from the peak). Bounds 5e-5, 5e-4 and 1e-3; a wrong curvature (the rail's
  // alone, or the wheel's) is 20 % or more off, a load driven instead of the approach (N ∝ δ)
  // 30 % on the ratio.
  for (const auto& [method, tol] : {std::pair{"hertz", 5e-5}, std::pair{"semi-hertz --resolution fine", 5e-4},
                                    std::pair{"semi-hertz", 1e-3}}) {
    double load[2];
    for (int i = 0; i < 2; ++i) {
      const double delta_mm = 0.05 * (i + 1);
      const auto j = contact_json(base + "--approach-mm " + std::to_string(delta_mm) + " --normal " + method);
      ASSERT_EQ(j["left"]["patches"].size(), 1u);
      EXPECT_NEAR(j["left"]["patches"][0]["penetration_mm"].get<double>(), delta_mm, 1e-9);
      load[i] = -j["left"]["Fz_N"].get<double>();
      const auto hz = vti::mbs::hertz_from_approach(1 / (2 * 0.46), 1 / (2 * 0.3), delta_mm * 1e-3, Estar);
      EXPECT_NEAR(load[i] / hz.load_N, 1, tol) << method << " δ " << delta_mm << " mm: " << load[i] << " N";
    }
    EXPECT_NEAR(load[1] / load[0] / std::pow(2.0, 1.5), 1, tol) << method;
  }
}

TEST(ContactCommand, RefusesBadSCInput) {
  const std::string dir = std::string(VTI_TEST_DATA_DIR) + "/profiles/";
  const std::string nose = "--rail-cant 0 --rail-profile " + dir + "cross_nose.slcs ";
  auto r = run_vtisim("contact --wheel middle " + nose + "--rail-y-mm 725 --s-mm 0");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("--wheel 'middle'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("left or right"), std::string::npos) << r.err;
  // cross_nose.slcs has slices from -100 to 100 mm.
  r = run_vtisim("contact --wheel left " + nose + "--rail-y-mm 725 --s-mm 150");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("--s-mm 150"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("from -100 to 100 mm"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  r = run_vtisim("contact --wheel left " + nose + "--rail-y-mm 725");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("--s-mm"), std::string::npos) << r.err;
  r = run_vtisim("contact --load-N 50000 --approach-mm 0.1");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("--approach-mm"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--load-N"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  r = run_vtisim("contact --wheel left " + nose + "--s-mm 0");  // no --rail-y-mm
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("--rail-y-mm"), std::string::npos) << r.err;
  r = run_vtisim("contact --wheel right " + nose + "--rail-y-mm 725 --s-mm 0");  // right wheel, rail on the left
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("--rail-y-mm 725"), std::string::npos) << r.err;
  r = run_vtisim("contact --help");
  EXPECT_NE(r.out.find("Track frame: x forward, y to the left, z up"), std::string::npos);
  EXPECT_NE(r.out.find("--approach-mm"), std::string::npos);
}
