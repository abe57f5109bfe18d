// FastSim strip by strip (tangential_contact.hpp).
#include <algorithm>
#include <cmath>
#include <vector>

#include "mbs/contact/kalker_coefficients.hpp"
#include "mbs/contact/tangential_contact.hpp"

namespace vti::mbs {

void merge_strips(const std::vector<ContactStrip>& in, int max_strips, std::vector<ContactStrip>& out) {
  out.clear();
  const int n = static_cast<int>(in.size());
  const int k = std::max(1, (n + max_strips - 1) / max_strips);
  for (int i = 0; i < n; i += k) {
    double w = 0, wy = 0, wa = 0, load = 0;
    for (int j = i; j < std::min(n, i + k); ++j) {
      w += in[j].width_m;
      wy += in[j].width_m * in[j].y_m;
      wa += in[j].width_m * in[j].a_m;
      load += in[j].width_m * in[j].a_m * in[j].p0_Pa;
    }
    if (!(w > 0) || !(wa > 0)) continue;
    const double a = wa / w;
    out.push_back({wy / w, w, a, load / (a * w), -1});
  }
}

namespace {

// FastSim on the strips with the flexibility Lx of the longitudinal creepage, Ly of the lateral
// one and Ls of the spin (all equal: Kalker's single-L FastSim). L_slip > 0: where the traction
// reaches μ p, it is built up instead along the rigid slip w with the one flexibility L_slip, as
// in the single-L FastSim: the slipping traction then turns towards -w (Coulomb's law for a slip
// dominated by the rigid slip). With three different flexibilities the adhesion increment
// (ξ/L1 - φy/L3, η/L2 + φx/L3) is not parallel to w, and a traction clamped along it points the
// wrong way in full slip: on the benchmark's yawed flange (full slip, ξ/η = 0.56) Fx came out
// 13-15 % low, on the right tread (η near saturation, Fx 8 % of μN) 10-13 %.
TangentialForce fastsim_integrate(const PatchStrips& patch, const Creepages& c, const WheelRailMaterial& m,
                                  double Lx, double Ly, double Ls, double L_slip, int cells, int max_strips) {
  TangentialForce f;
  // Cells sit at the same fractions x/a on every strip: the shape of the semi-elliptic
  // pressure per cell is computed once. The pressure is sampled at cell centres, and the
  // midpoint rule misses a little of the semi-ellipse's load at its ends; scaling the friction
  // bound (not the traction) by exact/sampled keeps adhesion exact and full slip at μN.
  constexpr int kMaxCells = 64;
  cells = std::clamp(cells, 2, kMaxCells);
  double shape[kMaxCells];
  double sampled = 0;
  for (int j = 0; j < cells; ++j) {
    const double u = 1 - (j + 0.5) * 2.0 / cells;
    shape[j] = std::sqrt(std::max(0.0, 1 - u * u));
    sampled += shape[j] * 2.0 / cells;
  }
  const double mu = m.friction * (0.5 * M_PI) / sampled;
  const double gx = c.xi_x / Lx, gy = c.xi_y / Ly, gs = c.spin_1pm / Ls;
  const bool slip_law = L_slip > 0;
  const double sx_rate = slip_law ? c.xi_x / L_slip : 0, sy_rate = slip_law ? c.xi_y / L_slip : 0,
               ss_rate = slip_law ? c.spin_1pm / L_slip : 0;

  thread_local std::vector<ContactStrip> strips;
  merge_strips(patch.strips, max_strips, strips);
  for (const auto& st : strips) {
    const double dx = 2 * st.a_m / cells;
    const double rate_x = gx - gs * st.y_m;  // w_x/L is constant along the strip
    // Traction on the wheel, built up from the leading edge x = a (where it is zero):
    // dq/dx = w/L in adhesion, bounded by μ p.
    double qx = 0, qy = 0, sx = 0, sy = 0;
    double x_prev = st.a_m;
    for (int j = 0; j < cells; ++j) {
      const double x = st.a_m - (j + 0.5) * dx;
      const double step = x_prev - x, xm = 0.5 * (x_prev + x);
      const double bound = mu * st.p0_Pa * shape[j];
      const double ax = qx - rate_x * step, ay = qy - (gy + gs * xm) * step;
      double q2 = ax * ax + ay * ay;
      if (slip_law && q2 > bound * bound) {  // slipping: along the rigid slip
        qx -= (sx_rate - ss_rate * st.y_m) * step;
        qy -= (sy_rate + ss_rate * xm) * step;
        q2 = qx * qx + qy * qy;
      } else {
        qx = ax, qy = ay;
      }
      if (q2 > bound * bound) {
        const double scale = bound / std::sqrt(q2);
        qx *= scale;
        qy *= scale;
      }
      sx += qx;
      sy += qy;
      x_prev = x;
    }
    f.Fx_N += sx * dx * st.width_m;
    f.Fy_N += sy * dx * st.width_m;
  }
  return f;
}

struct Flexibilities {
  double L1, L2, L3;
};
// L1 = 8a/(3 G C11), L2 = 8a/(3 G C22), L3 = π a sqrt(a/b) / (4 G C23) (Kalker 1982).
Flexibilities kalker_flexibilities(const PatchStrips& patch, const WheelRailMaterial& m) {
  const double a = patch.a_m, b = patch.b_m, G = m.shear_modulus_Pa;
  const auto k = kalker_coefficients(a / b, m.poisson);
  return {8 * a / (3 * G * k.c11), 8 * a / (3 * G * k.c22), M_PI * a * std::sqrt(a / b) / (4 * G * k.c23)};
}
// Kalker's creepage-weighted flexibility (Kalker 1982), 0 without creepage.
double weighted_flexibility(const PatchStrips& patch, const Creepages& c, double L1, double L2, double L3) {
  const double wx = std::abs(c.xi_x), wy = std::abs(c.xi_y), wz = std::sqrt(patch.a_m * patch.b_m) * std::abs(c.spin_1pm);
  const double norm = std::sqrt(wx * wx + wy * wy + wz * wz);
  return norm > 0 ? (wx * L1 + wy * L2 + wz * L3) / norm : 0.0;
}
}  // namespace

TangentialForce fastsim_strip(const PatchStrips& patch, const Creepages& c,
                              const WheelRailMaterial& m, int cells, int max_strips) {
  if (patch.strips.empty() || !(patch.a_m > 0) || !(patch.b_m > 0)) return {};
  const auto [L1, L2, L3] = kalker_flexibilities(patch, m);
  const double L = weighted_flexibility(patch, c, L1, L2, L3);
  if (!(L > 0)) return {};
  return fastsim_integrate(patch, c, m, L, L, L, 0.0, cells, max_strips);
}

TangentialForce fastsim_three_flexibilities(const PatchStrips& patch, const Creepages& c,
                                            const WheelRailMaterial& m, int cells, int max_strips) {
  if (patch.strips.empty() || !(patch.a_m > 0) || !(patch.b_m > 0)) return {};
  const auto [L1, L2, L3] = kalker_flexibilities(patch, m);
  const double L_slip = weighted_flexibility(patch, c, L1, L2, L3);
  if (!(L_slip > 0)) return {};
  return fastsim_integrate(patch, c, m, L1, L2, L3, L_slip, cells, max_strips);
}

TangentialForce kalker_linear(double a, double b, const Creepages& c, const WheelRailMaterial& m) {
  const auto k = kalker_coefficients(a / b, m.poisson);
  const double G = m.shear_modulus_Pa, ab = a * b;
  return {-G * ab * k.c11 * c.xi_x, -G * ab * k.c22 * c.xi_y - G * std::pow(ab, 1.5) * k.c23 * c.spin_1pm};
}

}  // namespace vti::mbs
