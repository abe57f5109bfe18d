#include "fe_track/serial_vector_ops.hpp"

#include <cmath>

#include <nvector/nvector_serial.h>

namespace vti::fe {
namespace {

using Real = sunrealtype;
using Index = sunindextype;

Index length(N_Vector v) { return NV_LENGTH_S(v); }
Real* data(N_Vector v) { return NV_DATA_S(v); }

// y += a x (the serial vector's axpy: exact add or subtract for a = ±1).
void axpy(Real a, N_Vector x, N_Vector y) {
  const Index n = length(x);
  const Real* xd = data(x);
  Real* yd = data(y);
  if (a == 1) {
    for (Index i = 0; i < n; ++i) yd[i] += xd[i];
  } else if (a == -1) {
    for (Index i = 0; i < n; ++i) yd[i] -= xd[i];
  } else {
    for (Index i = 0; i < n; ++i) yd[i] += a * xd[i];
  }
}

// z = a x + b y, split into the serial vector's cases (each rounds differently).
void linear_sum(Real a, N_Vector x, Real b, N_Vector y, N_Vector z) {
  if (b == 1 && z == y) return axpy(a, x, y);
  if (a == 1 && z == x) return axpy(b, y, x);
  const Index n = length(x);
  const Real* xd = data(x);
  const Real* yd = data(y);
  Real* zd = data(z);
  if (a == 1 && b == 1) {
    for (Index i = 0; i < n; ++i) zd[i] = xd[i] + yd[i];
    return;
  }
  if ((a == 1 && b == -1) || (a == -1 && b == 1)) {  // the positive one minus the other
    const Real* p = a == 1 ? xd : yd;
    const Real* m = a == 1 ? yd : xd;
    for (Index i = 0; i < n; ++i) zd[i] = p[i] - m[i];
    return;
  }
  if (a == 1 || b == 1) {  // c·v + w, w the one with coefficient 1
    const Real c = a == 1 ? b : a;
    const Real* v = a == 1 ? yd : xd;
    const Real* w = a == 1 ? xd : yd;
    for (Index i = 0; i < n; ++i) zd[i] = c * v[i] + w[i];
    return;
  }
  if (a == -1 || b == -1) {  // c·v − w, w the one with coefficient −1
    const Real c = a == -1 ? b : a;
    const Real* v = a == -1 ? yd : xd;
    const Real* w = a == -1 ? xd : yd;
    for (Index i = 0; i < n; ++i) zd[i] = c * v[i] - w[i];
    return;
  }
  if (a == b) {
    for (Index i = 0; i < n; ++i) zd[i] = a * (xd[i] + yd[i]);
    return;
  }
  if (a == -b) {
    for (Index i = 0; i < n; ++i) zd[i] = a * (xd[i] - yd[i]);
    return;
  }
  for (Index i = 0; i < n; ++i) zd[i] = (a * xd[i]) + (b * yd[i]);
}

void constant(Real c, N_Vector z) {
  const Index n = length(z);
  Real* zd = data(z);
  for (Index i = 0; i < n; ++i) zd[i] = c;
}

void scale(Real c, N_Vector x, N_Vector z) {
  const Index n = length(x);
  const Real* xd = data(x);
  Real* zd = data(z);
  if (z == x) {
    for (Index i = 0; i < n; ++i) zd[i] *= c;
  } else if (c == 1) {
    for (Index i = 0; i < n; ++i) zd[i] = xd[i];
  } else if (c == -1) {
    for (Index i = 0; i < n; ++i) zd[i] = -xd[i];
  } else {
    for (Index i = 0; i < n; ++i) zd[i] = c * xd[i];
  }
}

void absolute(N_Vector x, N_Vector z) {
  const Index n = length(x);
  const Real* xd = data(x);
  Real* zd = data(z);
  for (Index i = 0; i < n; ++i) zd[i] = std::fabs(xd[i]);
}

void inverse(N_Vector x, N_Vector z) {
  const Index n = length(x);
  const Real* xd = data(x);
  Real* zd = data(z);
  for (Index i = 0; i < n; ++i) zd[i] = 1 / xd[i];
}

void product(N_Vector x, N_Vector y, N_Vector z) {
  const Index n = length(x);
  const Real* xd = data(x);
  const Real* yd = data(y);
  Real* zd = data(z);
  for (Index i = 0; i < n; ++i) zd[i] = xd[i] * yd[i];
}

void add_constant(N_Vector x, Real b, N_Vector z) {
  const Index n = length(x);
  const Real* xd = data(x);
  Real* zd = data(z);
  for (Index i = 0; i < n; ++i) zd[i] = xd[i] + b;
}

// Σ (x_i w_i)² in four interleaved partial sums (i mod 4), added at the end. In index order, as
// the library sums, each addition waits for the last (about 4 cycles): IDA's 4–5 norms per
// step on 2n values were a tenth of an IDA step. The reordered sum differs from the library's
// within the bound of recursive summation, n·u·Σ (Higham 2002, 4.2), which the test checks.
Real weighted_square_sum(N_Vector x, N_Vector w) {
  const Index n = length(x);
  const Real* xd = data(x);
  const Real* wd = data(w);
  Real s0 = 0, s1 = 0, s2 = 0, s3 = 0;
  Index i = 0;
  for (; i + 4 <= n; i += 4) {
    const Real p0 = xd[i] * wd[i], p1 = xd[i + 1] * wd[i + 1];
    const Real p2 = xd[i + 2] * wd[i + 2], p3 = xd[i + 3] * wd[i + 3];
    s0 += p0 * p0;
    s1 += p1 * p1;
    s2 += p2 * p2;
    s3 += p3 * p3;
  }
  for (; i < n; ++i) {
    const Real p = xd[i] * wd[i];
    s0 += p * p;
  }
  return (s0 + s1) + (s2 + s3);
}

Real weighted_square_sum_masked(N_Vector x, N_Vector w, N_Vector id) {
  const Index n = length(x);
  const Real* xd = data(x);
  const Real* wd = data(w);
  const Real* idd = data(id);
  Real s[4] = {0, 0, 0, 0};
  for (Index i = 0; i < n; ++i) {
    const Real p = idd[i] > 0 ? xd[i] * wd[i] : 0.0;  // a masked-out term adds an exact 0
    s[i & 3] += p * p;
  }
  return (s[0] + s[1]) + (s[2] + s[3]);
}

Real wrms_norm(N_Vector x, N_Vector w) {
  return std::sqrt(weighted_square_sum(x, w) / static_cast<Real>(length(x)));
}

Real wrms_norm_masked(N_Vector x, N_Vector w, N_Vector id) {
  return std::sqrt(weighted_square_sum_masked(x, w, id) / static_cast<Real>(length(x)));
}

// z = Σ c_k X_k: the first term scales (or is z itself), the others are added in order.
int linear_combination(int count, Real* c, N_Vector* X, N_Vector z) {
  if (count < 1) return -1;
  if (count == 1) {
    scale(c[0], X[0], z);
    return 0;
  }
  if (count == 2) {
    linear_sum(c[0], X[0], c[1], X[1], z);
    return 0;
  }
  const Index n = length(z);
  Real* zd = data(z);
  if (X[0] == z) {
    if (c[0] != 1)
      for (Index i = 0; i < n; ++i) zd[i] *= c[0];
  } else {
    const Real* xd = data(X[0]);
    for (Index i = 0; i < n; ++i) zd[i] = c[0] * xd[i];
  }
  for (int k = 1; k < count; ++k) {
    const Real* xd = data(X[k]);
    const Real ck = c[k];
    for (Index i = 0; i < n; ++i) zd[i] += ck * xd[i];
  }
  return 0;
}

// Each pair as N_VLinearSum: the library's array cases round as its single-vector ones.
int linear_sum_array(int count, Real a, N_Vector* X, Real b, N_Vector* Y, N_Vector* Z) {
  if (count < 1) return -1;
  for (int k = 0; k < count; ++k) linear_sum(a, X[k], b, Y[k], Z[k]);
  return 0;
}

int scale_array(int count, Real* c, N_Vector* X, N_Vector* Z) {
  if (count < 1) return -1;
  for (int k = 0; k < count; ++k) scale(c[k], X[k], Z[k]);
  return 0;
}

}  // namespace

int error_weights(N_Vector y, N_Vector ewt, double rtol, N_Vector atol) {
  const Index n = length(y);
  const Real* yd = data(y);
  const Real* ad = data(atol);
  Real* wd = data(ewt);
  bool positive = true;  // no early exit: the loop stays vectorisable
  for (Index i = 0; i < n; ++i) {
    const Real t = rtol * std::fabs(yd[i]) + ad[i];
    positive = positive & (t > 0);
    wd[i] = 1 / t;
  }
  return positive ? 0 : -1;
}

void use_compiled_serial_ops(N_Vector v) {
  N_Vector_Ops ops = v->ops;
  ops->nvlinearsum = &linear_sum;
  ops->nvconst = &constant;
  ops->nvscale = &scale;
  ops->nvabs = &absolute;
  ops->nvinv = &inverse;
  ops->nvprod = &product;
  ops->nvaddconst = &add_constant;
  ops->nvwrmsnorm = &wrms_norm;
  ops->nvwrmsnormmask = &wrms_norm_masked;
  ops->nvwsqrsumlocal = &weighted_square_sum;
  ops->nvwsqrsummasklocal = &weighted_square_sum_masked;
  ops->nvlinearcombination = &linear_combination;
  ops->nvlinearsumvectorarray = &linear_sum_array;
  ops->nvscalevectorarray = &scale_array;
}

}  // namespace vti::fe
