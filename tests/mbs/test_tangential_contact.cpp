// FastSim strip by strip and the Shen–Hedrick–Elkins law against Kalker's linear theory at
// small creepage and against Coulomb saturation |F| = μN at large creepage.
#include <gtest/gtest.h>

#include <cmath>

#include "mbs/contact/hertz.hpp"
#include "mbs/contact/kalker_coefficients.hpp"
#include "mbs/contact/tangential_contact.hpp"

using namespace vti::mbs;

namespace {
const WheelRailMaterial kSteel{82e9, 0.28, 0.3};
PatchStrips hertz_patch(double A, double B, double N) {
  return hertz_patch_strips(hertz_from_load(A, B, N, kSteel.shear_modulus_Pa / (1 - kSteel.poisson)), 200);
}
}  // namespace

TEST(KalkerCoefficients, TableNodesAndSlenderLimits) {
  // Published values of Kalker's table (Kalker 1990, Table E.3; reproduced in Iwnicki (ed.),
  // Handbook of Railway Vehicle Dynamics, Table "Kalker's creepage and spin coefficients"),
  // read off here at nodes across the table: {a/b, ν, C11, C22, C23}. The table prints 3
  // significant digits; at a node the code must return the printed value (1e-9).
  struct Node { double a_over_b, nu, c11, c22, c23; };
  const Node nodes[] = {
      {1.0, 0.25, 4.12, 3.67, 1.47},   {1.0, 0.0, 3.40, 3.40, 1.33},   {1.0, 0.5, 5.20, 3.98, 1.63},
      {0.1, 0.0, 2.51, 2.51, 0.334},   {0.1, 0.5, 4.85, 2.53, 0.731},  {0.5, 0.25, 3.62, 3.01, 0.929},
      {0.3, 0.5, 4.80, 2.81, 0.889},   {0.8, 0.25, 3.91, 3.41, 1.25},
      {2.0, 0.25, 5.10, 4.90, 2.62},   {10.0, 0.0, 10.7, 10.7, 12.2}, {10.0, 0.5, 12.9, 16.0, 18.0},
      {5.0, 0.25, 7.78, 8.14, 6.63},   {1.0 / 0.7, 0.5, 5.58, 4.67, 2.18}};
  for (const auto& n : nodes) {
    const auto c = kalker_coefficients(n.a_over_b, n.nu);
    EXPECT_NEAR(c.c11, n.c11, 1e-9) << "a/b " << n.a_over_b << " ν " << n.nu;
    EXPECT_NEAR(c.c22, n.c22, 1e-9) << "a/b " << n.a_over_b << " ν " << n.nu;
    EXPECT_NEAR(c.c23, n.c23, 1e-9) << "a/b " << n.a_over_b << " ν " << n.nu;
  }
  // Between nodes the values lie between the neighbouring printed ones (the table is monotone
  // in a/b along each row): a/b = 0.55 at ν = 0.25 between the 0.5 and 0.6 rows.
  const auto mid = kalker_coefficients(0.55, 0.25);
  EXPECT_GT(mid.c11, 3.62);
  EXPECT_LT(mid.c11, 3.72);
  EXPECT_GT(mid.c23, 0.929);
  EXPECT_LT(mid.c23, 1.03);
  // ν = 0.28 (steel, docs/PHYSICS.md 4) between the ν = 0.25 and 0.5 columns at a/b = 1.
  const auto steel = kalker_coefficients(1.0, 0.28);
  EXPECT_GT(steel.c11, 4.12);
  EXPECT_LT(steel.c11, 5.20);

  // Slender ellipses (Kalker 1967, the asymptotes printed under the table), written out here
  // from the publication, g the small axis ratio, Λ = ln(16/g²):
  //   a/b = g -> 0: C11 = π²/(4(1-ν)), C22 = π²/4, C23 = π√g/(3(1-ν)) (1 + ν(Λ/2 + ln4 - 5));
  //   b/a = g -> 0: C11 = 2π/((Λ-2ν)g) (1 + (3-ln4)/(Λ-2ν)),
  //                 C22 = 2π/g (1 + (1-ν)(3-ln4)/((1-ν)Λ+2ν)) / ((1-ν)Λ+2ν),
  //                 C23 = 2π/(3 g^1.5 ((1-ν)Λ - 2 + 4ν)).
  const double pi = M_PI, ln4 = std::log(4.0);
  for (double nu : {0.0, 0.25, 0.28, 0.5}) {
    for (double g : {0.05, 0.02}) {
      const double L = std::log(16 / (g * g));
      const auto narrow = kalker_coefficients(g, nu);
      EXPECT_NEAR(narrow.c11, pi * pi / (4 * (1 - nu)), 1e-12);
      EXPECT_NEAR(narrow.c22, pi * pi / 4, 1e-12);
      EXPECT_NEAR(narrow.c23, pi * std::sqrt(g) / (3 * (1 - nu)) * (1 + nu * (L / 2 + ln4 - 5)), 1e-12);
      const auto lng = kalker_coefficients(1 / g, nu);
      const double d = (1 - nu) * L + 2 * nu;
      EXPECT_NEAR(lng.c11 / (2 * pi / ((L - 2 * nu) * g) * (1 + (3 - ln4) / (L - 2 * nu))), 1, 1e-12);
      EXPECT_NEAR(lng.c22 / (2 * pi / g * (1 + (1 - nu) * (3 - ln4) / d) / d), 1, 1e-12);
      EXPECT_NEAR(lng.c23 / (2 * pi / (3 * std::pow(g, 1.5) * ((1 - nu) * L - 2 + 4 * nu))), 1, 1e-12);
    }
  }
  // The asymptotes meet the table's g = 0.1 rows (ν = 0.25) within what an asymptote does at
  // g = 0.1: measured C11 3.29 vs 3.31 (0.6 %), C22 2.47 vs 2.52 (2.1 %), C23 0.450 vs 0.473
  // (4.9 %); b/a: C11 11.3 vs 11.7 (3.6 %). Bounds: 1 %, 3 %, 6 %, 5 %: a wrong asymptote
  // (a factor (1-ν), a lost term) is off by 25 % or more.
  const auto at = kalker_coefficients(0.1, 0.25), below = kalker_coefficients(0.0999, 0.25);
  EXPECT_NEAR(below.c11 / at.c11, 1, 1e-2);
  EXPECT_NEAR(below.c22 / at.c22, 1, 3e-2);
  EXPECT_NEAR(below.c23 / at.c23, 1, 6e-2);
  EXPECT_NEAR(kalker_coefficients(1 / 0.0999, 0.25).c11 / kalker_coefficients(10.0, 0.25).c11, 1, 5e-2);
}

TEST(FastSimStrip, LinearCreepLimitIsKalkerLinearTheory) {
  const auto patch = hertz_patch(1 / (2 * 0.46), 1 / (2 * 0.3), 50e3);
  const double a = patch.a_m, b = patch.b_m, G = kSteel.shear_modulus_Pa;
  const auto k = kalker_coefficients(a / b, kSteel.poisson);
  // Creepages small enough that nowhere in the patch does the traction reach μp.
  const double xi = 1e-6, phi = 1e-5;
  const auto fx = fastsim_strip(patch, {xi, 0, 0}, kSteel);
  const auto fy = fastsim_strip(patch, {0, xi, 0}, kSteel);
  const auto fs = fastsim_strip(patch, {0, 0, phi}, kSteel);
  // 0.5 %: 200 strips and 20 cells per strip integrate the linear traction exactly along x;
  // what remains is the midpoint rule across the strips' half-lengths a(y).
  EXPECT_NEAR(fx.Fx_N / (-G * a * b * k.c11 * xi), 1, 5e-3);
  EXPECT_NEAR(fx.Fy_N, 0, 1e-9 * std::abs(fx.Fx_N));
  EXPECT_NEAR(fy.Fy_N / (-G * a * b * k.c22 * xi), 1, 5e-3);
  EXPECT_NEAR(fs.Fy_N / (-G * std::pow(a * b, 1.5) * k.c23 * phi), 1, 5e-3);
  // Pure spin gives no net longitudinal force on a symmetric patch.
  EXPECT_NEAR(fs.Fx_N, 0, 1e-6 * std::abs(fs.Fy_N));
}

TEST(FastSimStrip, SaturatesToCoulombAtLargeCreepage) {
  const double N = 50e3;
  const auto patch = hertz_patch(1 / (2 * 0.46), 1 / (2 * 0.3), N);
  for (const Creepages c : {Creepages{0.05, 0, 0}, Creepages{0, -0.05, 0}, Creepages{0.03, 0.03, 0}}) {
    const auto f = fastsim_strip(patch, c, kSteel);
    const double F = std::hypot(f.Fx_N, f.Fy_N);
    // Full slip but for a sliver at the leading edge: within 1 % of μN, never above it.
    EXPECT_GT(F / (kSteel.friction * N), 0.99);
    EXPECT_LE(F / (kSteel.friction * N), 1 + 1e-9);
    // The force opposes the slip.
    EXPECT_LT(f.Fx_N * c.xi_x + f.Fy_N * c.xi_y, 0);
  }
}

TEST(ShenHedrickElkins, LinearLimitAndSaturation) {
  const double N = 50e3;
  const auto patch = hertz_patch(1 / (2 * 0.46), 1 / (2 * 0.3), N);
  const double a = patch.a_m, b = patch.b_m, G = kSteel.shear_modulus_Pa;
  const auto k = kalker_coefficients(a / b, kSteel.poisson);
  const double xi = 1e-6;
  const auto f = shen_hedrick_elkins(patch, {xi, 0, 0}, kSteel);
  // β = |F_lin|/μN ≈ 3e-4 here, so the cubic law is linear to β/3 = 1e-4: tolerance 1e-3.
  EXPECT_NEAR(f.Fx_N / (-G * a * b * k.c11 * xi), 1, 1e-3);
  const auto s = shen_hedrick_elkins(patch, {0, 0, 1e-5}, kSteel);
  EXPECT_NEAR(s.Fy_N / (-G * std::pow(a * b, 1.5) * k.c23 * 1e-5), 1, 1e-3);
  // β >= 3: exactly μN.
  const auto big = shen_hedrick_elkins(patch, {0.02, -0.02, 0}, kSteel);
  EXPECT_NEAR(std::hypot(big.Fx_N, big.Fy_N) / (kSteel.friction * N), 1, 1e-12);
  // FastSim and SHE agree in the direction of the force for combined creepage and spin.
  const Creepages c{2e-5, -1e-5, 2e-3};  // near-linear: SHE overstates large-spin forces
  const auto a1 = fastsim_strip(patch, c, kSteel), a2 = shen_hedrick_elkins(patch, c, kSteel);
  EXPECT_GT(a1.Fx_N * a2.Fx_N, 0);
  EXPECT_GT(a1.Fy_N * a2.Fy_N, 0);
}

TEST(ThreeFlexibilitiesAndStripTheory, LinearLimitIsKalkerForAnyMixOfCreepages) {
  // Kalker's linear theory for a combined ξx, ξy, φ on slender and wide patches (a/b 0.13 and
  // 7.9, where L1, L2, L3 differ most): FastSim with three flexibilities and the strip theory are
  // built to reproduce it for every mix; the single weighted flexibility is not (measured for
  // fastsim_strip on this mix: Fx 43 % / Fy 21 % low at a/b 0.13, 23 % / 29 % at 7.9), so the
  // check can tell them apart.
  for (const double B_over_A : {0.04, 25.0}) {
    const double A = 1 / (2 * 0.46);
    const auto patch = hertz_patch(A, A * B_over_A, 50e3);
    const Creepages c{1e-6, -2e-6, 4e-5};
    const auto lin = kalker_linear(patch.a_m, patch.b_m, c, kSteel);
    for (const auto& f : {fastsim_three_flexibilities(patch, c, kSteel), strip_theory(patch, c, kSteel)}) {
      // 0.5 %: the midpoint rule over the strips' half-lengths (200 strips merged to 40).
      EXPECT_NEAR(f.Fx_N / lin.Fx_N, 1, 5e-3) << "a/b " << patch.a_m / patch.b_m;
      EXPECT_NEAR(f.Fy_N / lin.Fy_N, 1, 5e-3) << "a/b " << patch.a_m / patch.b_m;
    }
  }
}

TEST(ThreeFlexibilitiesAndStripTheory, SaturateToCoulomb) {
  const double N = 50e3;
  const auto patch = hertz_patch(1 / (2 * 0.46), 1 / (2 * 0.3), N);
  for (const Creepages c : {Creepages{0.05, 0, 0}, Creepages{0, -0.05, 0}, Creepages{0.03, 0.03, 0}}) {
    for (const auto& f : {fastsim_three_flexibilities(patch, c, kSteel), strip_theory(patch, c, kSteel)}) {
      const double F = std::hypot(f.Fx_N, f.Fy_N);
      // Full slip but for a sliver at the leading edge: within 1 % of μN, never above it.
      EXPECT_GT(F / (kSteel.friction * N), 0.99);
      EXPECT_LE(F / (kSteel.friction * N), 1 + 1e-9);
      EXPECT_LT(f.Fx_N * c.xi_x + f.Fy_N * c.xi_y, 0);
    }
  }
}

TEST(ThreeFlexibilities, FullSlipTractionOpposesTheRigidSlip) {
  // Coulomb's law in full slip without spin: the rigid slip (ξx, ξy) is the same at every point,
  // so the force is -μN (ξx, ξy)/|(ξx, ξy)| (Kalker 1990, §1.3). On slender and wide patches
  // (a/b 0.13 and 7.9) C11 and C22 differ: a traction built up along (ξx/L1, ξy/L2) and clamped
  // to μp tends to the direction of (C11 ξx, C22 ξy), 0.15 / 0.12 rad off at a/b 0.13 and
  // 0.047 / 0.031 rad at 7.9 for these two mixes (what the slip law removes). Measured now: below
  // 1e-6 rad, |F| = μN to 1e-5. Bounds: 1e-4 rad and 1e-3.
  for (const double B_over_A : {0.04, 25.0}) {
    const double A = 1 / (2 * 0.46);
    const double N = 50e3;
    const auto patch = hertz_patch(A, A * B_over_A, N);
    for (const Creepages c : {Creepages{0.03, 0.03, 0}, Creepages{-0.02, 0.05, 0}}) {
      const auto f = fastsim_three_flexibilities(patch, c, kSteel);
      const double angle = std::atan2(f.Fy_N, f.Fx_N), expected = std::atan2(-c.xi_y, -c.xi_x);
      EXPECT_NEAR(std::remainder(angle - expected, 2 * M_PI), 0, 1e-4) << "a/b " << patch.a_m / patch.b_m;
      EXPECT_NEAR(std::hypot(f.Fx_N, f.Fy_N) / (kSteel.friction * N), 1, 1e-3);
    }
  }
}

TEST(StripTheory, PureCreepageOnHertzIsCartersLawOnEveryStrip) {
  // On a Hertz ellipse p0_s / a_s is the same on every strip, so all strips share the adhesion
  // ratio k = 1 - τ and the patch carries |Fx| = μN (1 - k²), with the linear slope 2μNτ equal to
  // G a b C11 |ξ|: τ = G a b C11 |ξ| / (2 μN). Closed form, checked at ξ = μN / (G a b C11)
  // (k = 1/2, |Fx| = 0.75 μN; the cubic of SHE would give 0.70 μN).
  const double N = 50e3;
  const auto patch = hertz_patch(1 / (2 * 0.46), 1 / (2 * 0.3), N);
  const auto kc = kalker_coefficients(patch.a_m / patch.b_m, kSteel.poisson);
  const double muN = kSteel.friction * N, xi = muN / (kSteel.shear_modulus_Pa * patch.a_m * patch.b_m * kc.c11);
  const auto f = strip_theory(patch, {xi, 0, 0}, kSteel);
  // 0.5 %: 200 sampled strips (the closed form integrates the exact ellipse).
  EXPECT_NEAR(-f.Fx_N / (0.75 * muN), 1, 5e-3);
  EXPECT_NEAR(f.Fy_N, 0, 1e-9 * muN);
}
