// The exact-theory reference solver (exact_contact.hpp) against closed forms: Hertz for the
// normal problem, Kalker's linear-theory coefficients at small creepage, Coulomb saturation in
// full slip, and Carter's 2D solution strip by strip on a long narrow patch.
#include <gtest/gtest.h>

#include <cmath>

#include "mbs/contact/exact_contact.hpp"
#include "mbs/contact/hertz.hpp"
#include "mbs/contact/kalker_coefficients.hpp"

using namespace vti::mbs;

namespace {
const WheelRailMaterial kSteel{82e9, 0.28, 0.3};
const double kEstar = 82e9 / (1 - 0.28);

// A grid of nx by ny elements over [-f a, f a] x [-f b, f b].
ContactGrid grid_over(double a, double b, int nx, int ny, double f) {
  ContactGrid g;
  g.nx = nx, g.ny = ny;
  g.x0_m = -f * a, g.y0_m = -f * b;
  g.dx_m = 2 * f * a / nx, g.dy_m = 2 * f * b / ny;
  return g;
}
std::vector<double> quadratic_gap(const ContactGrid& g, double A, double B) {
  std::vector<double> h(g.size());
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) h[i + g.nx * j] = A * g.x(i) * g.x(i) + B * g.y(j) * g.y(j);
  return h;
}
std::vector<double> hertz_pressure(const ContactGrid& g, const HertzSolution& h) {
  std::vector<double> p(g.size());
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const double r = 1 - std::pow(g.x(i) / h.a_m, 2) - std::pow(g.y(j) / h.b_m, 2);
      p[i + g.nx * j] = r > 0 ? h.p_max_Pa * std::sqrt(r) : 0.0;
    }
  return p;
}
// Semi-axis from the pressure along a centre line: p² = p0² (1 - x²/a²) is linear in x².
double semi_axis_from_line(const std::vector<double>& x, const std::vector<double>& p) {
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!(p[i] > 0)) continue;
    const double X = x[i] * x[i], Y = p[i] * p[i];
    n += 1, sx += X, sy += Y, sxx += X * X, sxy += X * Y;
  }
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx), icpt = (sy - slope * sx) / n;
  return std::sqrt(-icpt / slope);
}
}  // namespace

TEST(ExactNormal, HertzEllipseLoadApproachPressureAndSemiAxes) {
  // Wheel radius 0.46 m on an R300 crown, 50 kN: a/b = 1.33. 25 x 25 elements over 1.1 times
  // the Hertz semi-axes (odd: a row and a column of elements on the axes).
  const double A = 1 / (2 * 0.46), B = 1 / (2 * 0.3), N = 50e3;
  const auto hz = hertz_from_load(A, B, N, kEstar);
  const ContactGrid g = grid_over(hz.a_m, hz.b_m, 25, 25, 1.1);
  const HalfSpaceInfluence inf(g, kSteel);
  const auto h = quadratic_gap(g, A, B);
  const auto s = exact_normal_for_load(inf, h, N);
  EXPECT_NEAR(s.load_N / N, 1, 1e-12);  // prescribed
  double pmax = 0;
  for (double v : s.p_Pa) pmax = std::max(pmax, v);
  // Measured: approach -0.03 %, peak pressure -0.14 %, semi-axes below 0.5 %.
  EXPECT_NEAR(s.approach_m / hz.approach_m, 1, 2e-3);
  EXPECT_NEAR(pmax / hz.p_max_Pa, 1, 3e-3);
  std::vector<double> xs, px, ys, py;
  for (int i = 0; i < g.nx; ++i) xs.push_back(g.x(i)), px.push_back(s.p_Pa[i + g.nx * 12]);
  for (int j = 0; j < g.ny; ++j) ys.push_back(g.y(j)), py.push_back(s.p_Pa[12 + g.nx * j]);
  EXPECT_NEAR(semi_axis_from_line(xs, px) / hz.a_m, 1, 1e-2);
  EXPECT_NEAR(semi_axis_from_line(ys, py) / hz.b_m, 1, 1e-2);
  // Approach-driven with Hertz's approach: Hertz's load (measured +0.05 %).
  const auto d = exact_normal_for_approach(inf, h, hz.approach_m);
  EXPECT_NEAR(d.load_N / N, 1, 3e-3);
  // Every contact element presses, every other one is open (complementarity).
  int open_inside = 0;
  for (int I = 0; I < g.size(); ++I)
    if (s.p_Pa[I] < 0) ++open_inside;
  EXPECT_EQ(open_inside, 0);
}

TEST(ExactTangential, LinearTheoryCoefficientsAtSmallCreepage) {
  // Small creepages keep the whole patch in adhesion: Kalker's C11, C22, C23 (Table E.3).
  const WheelRailMaterial m = kSteel;
  for (const double ratio : {0.3, 1.0, 3.0}) {  // a/b
    const double A = 1 / (2 * 0.46), B = A / (ratio * ratio) * 1.0;
    // For a/b = ratio the curvature ratio follows from the Hertz shape; search it instead.
    double Bs = B;
    for (int it = 0; it < 60; ++it) {
      const auto sh = hertz_shape(A, Bs);
      Bs *= std::pow(sh.b_over_a * ratio, 1.5);
    }
    const auto hz = hertz_from_load(A, Bs, 20e3, kEstar);
    ASSERT_NEAR(hz.a_m / hz.b_m, ratio, 1e-3 * ratio);
    const int nx = 24, ny = 24;
    const ContactGrid g = grid_over(hz.a_m, hz.b_m, nx, ny, 1.02);
    const HalfSpaceInfluence inf(g, m);
    const auto p = hertz_pressure(g, hz);
    const auto k = kalker_coefficients(ratio, m.poisson);
    const double G = m.shear_modulus_Pa, ab = hz.a_m * hz.b_m;
    const auto fx = exact_tangential(inf, p, {1e-6, 0, 0}, m.friction);
    const auto fy = exact_tangential(inf, p, {0, 1e-6, 0}, m.friction);
    const auto fs = exact_tangential(inf, p, {0, 0, 1e-5 / std::sqrt(ab)}, m.friction);
    EXPECT_EQ(fx.slip_elements, 0);
    const double c11 = -fx.force.Fx_N / (G * ab * 1e-6), c22 = -fy.force.Fy_N / (G * ab * 1e-6);
    const double c23 = -fs.force.Fy_N / (G * std::pow(ab, 1.5) * 1e-5 / std::sqrt(ab));
    std::printf("a/b %.1f: C11 %.3f (Kalker %.3f)  C22 %.3f (%.3f)  C23 %.3f (%.3f)\n", ratio, c11, k.c11, c22,
                k.c22, c23, k.c23);
    // 24 x 24 elements over 1.02 times the ellipse. Measured: C11 +0.1 ... +0.6 %, C22 +0.4 ...
    // +1.5 %, C23 -3.6 ... -4.0 % (a/b = 0.3, 1, 3; -1.7 ... -2.6 % at 40 x 40 elements,
    // docs/PHYSICS.md 4: a discretisation error); the bounds catch a wrong kernel term
    // (ν x²/r³ alone moves C11 by 10 %) or a one-element shift in the rolling difference.
    EXPECT_NEAR(c11 / k.c11, 1, 0.015) << ratio;
    EXPECT_NEAR(c22 / k.c22, 1, 0.025) << ratio;
    EXPECT_NEAR(c23 / k.c23, 1, 0.05) << ratio;
  }
}

TEST(ExactTangential, FullSlipSaturatesToCoulomb) {
  const double A = 1 / (2 * 0.46), B = 1 / (2 * 0.3), N = 50e3;
  const auto hz = hertz_from_load(A, B, N, kEstar);
  const ContactGrid g = grid_over(hz.a_m, hz.b_m, 16, 16, 1.02);
  const HalfSpaceInfluence inf(g, kSteel);
  const auto p = hertz_pressure(g, hz);
  double load = 0;
  for (double v : p) load += v * g.dx_m * g.dy_m;
  for (const Creepages c : {Creepages{0.02, 0, 0}, Creepages{0, -0.02, 0}, Creepages{0.01, 0.01, 1.0}}) {
    const auto t = exact_tangential(inf, p, c, kSteel.friction);
    // Every element slides: |τ| = μp everywhere, so |F| <= μN with equality up to the
    // spread of slip directions (measured 0.9999 for the pure creepages).
    EXPECT_EQ(t.adhesion_elements, 0);
    const double F = std::hypot(t.force.Fx_N, t.force.Fy_N);
    EXPECT_LE(F, kSteel.friction * load * (1 + 1e-9));
    EXPECT_GT(F, 0.98 * kSteel.friction * load);
    EXPECT_LT(t.force.Fx_N * c.xi_x + t.force.Fy_N * c.xi_y, 0);  // opposes the slip
  }
}

TEST(ExactTangential, CarterOnALongNarrowPatch) {
  // b/a = 12: each lateral strip rolls as Carter's 2D cylinder with its own half-width a(y)
  // and peak pressure p0(y) (Johnson, Contact Mechanics §8.4): ξc = 2 μ p0(y) / E*,
  // Q/(μP) = 1 - (1 - ξ/ξc)² below ξc, adhesion at the leading edge of width 2 a (1 - ξ/ξc).
  const double A = 1 / (2 * 0.46);
  double B = A;
  for (int it = 0; it < 60; ++it) B *= std::pow(hertz_shape(A, B).b_over_a / 12.0, 1.5);
  const auto hz = hertz_from_load(A, B, 20e3, kEstar);
  ASSERT_NEAR(hz.b_m / hz.a_m, 12, 0.05);
  const ContactGrid g = grid_over(hz.a_m, hz.b_m, 40, 9, 1.02);
  const HalfSpaceInfluence inf(g, kSteel);
  const auto p = hertz_pressure(g, hz);
  const double mu = kSteel.friction, xi_c0 = 2 * mu * hz.p_max_Pa / kEstar;
  for (const double ratio : {0.25, 0.5, 0.75}) {
    const double xi = ratio * xi_c0;
    const auto t = exact_tangential(inf, p, {xi, 0, 0}, mu);
    // Strip-integrated Carter on the same grid of pressures (so that only the tangential
    // solution is compared).
    double F = 0, N = 0;
    for (int j = 0; j < g.ny; ++j) {
      double P = 0;
      for (int i = 0; i < g.nx; ++i) P += p[i + g.nx * j] * g.dx_m * g.dy_m;
      const double f = std::sqrt(std::max(0.0, 1 - std::pow(g.y(j) / hz.b_m, 2)));
      const double xc = xi_c0 * f;
      const double q = xi < xc ? 1 - std::pow(1 - xi / xc, 2) : 1.0;
      F += q * mu * P;
      N += P;
    }
    std::printf("ξ/ξc %.2f: F/μN exact %.4f  Carter %.4f  adhesion %d slip %d\n", ratio,
                -t.force.Fx_N / (mu * N), F / (mu * N), t.adhesion_elements, t.slip_elements);
    // Measured +0.3 ... +0.6 % of μN: the remaining 3D effect at b/a = 12 and 40 elements along x.
    EXPECT_NEAR(-t.force.Fx_N / (mu * N), F / (mu * N), 0.015) << ratio;
    // Centre strip: adhesion at the leading edge over 2 a (1 - ξ/ξc), slip behind it.
    const int jc = g.ny / 2;
    double adhesion_length = 0;
    for (int i = 0; i < g.nx; ++i)
      if (t.state[i + g.nx * jc] == ElementState::adhesion) adhesion_length += g.dx_m;
    EXPECT_NEAR(adhesion_length / (2 * hz.a_m), 1 - ratio, 0.08) << ratio;  // 3 elements of 40
    // Carter's traction on the centre strip: the largest deviation, in units of μ p0.
    const double c = hz.a_m * (1 - ratio), d = hz.a_m - c;
    double worst = 0;
    for (int i = 0; i < g.nx; ++i) {
      const double x = g.x(i);
      if (std::abs(x) >= hz.a_m) continue;
      double q = mu * hz.p_max_Pa * std::sqrt(1 - x * x / (hz.a_m * hz.a_m));
      if (std::abs(x - d) < c) q -= mu * hz.p_max_Pa * (c / hz.a_m) * std::sqrt(1 - std::pow((x - d) / c, 2));
      worst = std::max(worst, std::abs(-t.tx_Pa[i + g.nx * jc] - q) / (mu * hz.p_max_Pa));
    }
    std::printf("  centre strip: largest traction deviation from Carter %.3f μ p0\n", worst);
    // Measured 0.06 ... 0.09 μ p0, at the leading edge and where adhesion meets slip (the
    // 2D solution has a kink there, the 3D strip of finite width does not).
    EXPECT_LT(worst, 0.12) << ratio;
  }
}
