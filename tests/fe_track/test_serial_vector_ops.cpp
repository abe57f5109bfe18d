// fe_track/serial_vector_ops.hpp against the library it replaces: every operation, with the
// coefficients that pick each of the serial vector's cases (1, −1, equal, opposite, other) and
// with the output aliasing an input, must give the same bits as libsundials' own N_V*_Serial
// (an a(x + y) computed as ax + ay would differ in the last bit here); the norms, summed in four
// partial sums, within the error bound of the library's recursive sum.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

#include "fe_track/serial_vector_ops.hpp"

namespace {

constexpr sunindextype kLength = 1001;

struct Vectors {
  SUNContext ctx = nullptr;
  std::vector<N_Vector> lib, own;  // same values; lib keeps the library's ops
  explicit Vectors(int count) {
    SUNContext_Create(nullptr, &ctx);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-3.0, 3.0);
    for (int k = 0; k < count; ++k) {
      N_Vector a = N_VNew_Serial(kLength, ctx), b = N_VNew_Serial(kLength, ctx);
      N_VEnableFusedOps_Serial(a, SUNTRUE);
      N_VEnableFusedOps_Serial(b, SUNTRUE);
      vti::fe::use_compiled_serial_ops(b);
      for (sunindextype i = 0; i < kLength; ++i)
        NV_Ith_S(a, i) = NV_Ith_S(b, i) = u(rng) * (i % 17 == 0 ? 1e-9 : 1.0);
      lib.push_back(a);
      own.push_back(b);
    }
  }
  ~Vectors() {
    for (auto v : lib) N_VDestroy(v);
    for (auto v : own) N_VDestroy(v);
    SUNContext_Free(&ctx);
  }
  void expect_same(const char* what) const {
    for (std::size_t k = 0; k < lib.size(); ++k)
      EXPECT_EQ(0, std::memcmp(NV_DATA_S(lib[k]), NV_DATA_S(own[k]), kLength * sizeof(double)))
          << what << ", vector " << k;
  }
};

const double kCoefficients[] = {1.0, -1.0, 0.37, -0.37, 2.5, 0.0};

}  // namespace

TEST(SerialVectorOps, LinearSumEveryCaseAndAliasing) {
  for (double a : kCoefficients)
    for (double b : kCoefficients)
      for (int alias = 0; alias < 3; ++alias) {  // z separate, z = x, z = y
        Vectors v(3);
        auto run = [&](std::vector<N_Vector>& s) {
          N_Vector z = alias == 0 ? s[2] : alias == 1 ? s[0] : s[1];
          N_VLinearSum(a, s[0], b, s[1], z);
        };
        run(v.lib);
        run(v.own);
        v.expect_same("N_VLinearSum");
      }
}

TEST(SerialVectorOps, ScaleConstAbsInvProdAddConst) {
  for (double c : kCoefficients)
    for (int alias = 0; alias < 2; ++alias) {
      Vectors v(3);
      for (auto* s : {&v.lib, &v.own}) {
        N_VScale(c, (*s)[0], alias ? (*s)[0] : (*s)[1]);
        N_VAbs((*s)[1], (*s)[2]);
        N_VInv((*s)[2], (*s)[2]);
        N_VProd((*s)[0], (*s)[2], (*s)[1]);
        N_VAddConst((*s)[1], c, (*s)[0]);
      }
      v.expect_same("scale/abs/inv/prod/addconst");
      Vectors w(1);
      N_VConst(c, w.lib[0]);
      N_VConst(c, w.own[0]);
      w.expect_same("N_VConst");
    }
}

// The norms sum in four partial sums: against the library's index-order sum within the bound
// of recursive summation, |error| ≤ (n − 1)·u·Σ|terms| (Higham 2002, eq. 4.4), u = 2^-53 — a
// rounding-level difference; a dropped, doubled or mis-weighted term (≥ 1e-6 of the sum)
// is far outside it.
TEST(SerialVectorOps, NormsWithinTheSummationBound) {
  Vectors v(3);
  for (sunindextype i = 0; i < kLength; ++i)  // a mask as IDA's id: 0 or 1
    NV_Ith_S(v.lib[2], i) = NV_Ith_S(v.own[2], i) = i % 3 == 0 ? 0.0 : 1.0;
  const double bound = static_cast<double>(kLength - 1) * 0x1p-53;
  auto expect_close = [&](double lib, double own, const char* what) {
    EXPECT_LE(std::abs(own - lib), bound * lib) << what;
    EXPECT_GT(lib, 0) << what;
  };
  expect_close(N_VWSqrSumLocal(v.lib[0], v.lib[1]), N_VWSqrSumLocal(v.own[0], v.own[1]),
               "N_VWSqrSumLocal");
  expect_close(N_VWSqrSumMaskLocal(v.lib[0], v.lib[1], v.lib[2]),
               N_VWSqrSumMaskLocal(v.own[0], v.own[1], v.own[2]), "N_VWSqrSumMaskLocal");
  // sqrt halves the relative difference.
  expect_close(N_VWrmsNorm(v.lib[0], v.lib[1]), N_VWrmsNorm(v.own[0], v.own[1]), "N_VWrmsNorm");
  expect_close(N_VWrmsNormMask(v.lib[0], v.lib[1], v.lib[2]),
               N_VWrmsNormMask(v.own[0], v.own[1], v.own[2]), "N_VWrmsNormMask");
  // Lengths that are not a multiple of four take the tail loop.
  for (sunindextype len : {1, 2, 3, 5, 7}) {
    N_Vector a = N_VMake_Serial(len, NV_DATA_S(v.lib[0]), v.ctx);
    N_Vector w = N_VMake_Serial(len, NV_DATA_S(v.lib[1]), v.ctx);
    N_Vector b = N_VMake_Serial(len, NV_DATA_S(v.lib[0]), v.ctx);
    N_Vector x = N_VMake_Serial(len, NV_DATA_S(v.lib[1]), v.ctx);
    vti::fe::use_compiled_serial_ops(b);
    const double lib = N_VWSqrSumLocal(a, w), own = N_VWSqrSumLocal(b, x);
    EXPECT_LE(std::abs(own - lib), static_cast<double>(len) * 0x1p-53 * lib) << len;
    for (N_Vector u : {a, w, b, x}) N_VDestroy(u);
  }
}

// IDA's own weights for IDASVtolerances are |y| (N_VAbs), rtol·|y| + atol (N_VLinearSum),
// their minimum > 0 (N_VMin), 1/· (N_VInv): the one-pass function gives the same bits.
TEST(SerialVectorOps, ErrorWeightsAreIdasBits) {
  Vectors v(3);
  const double rtol = 1e-4;
  for (sunindextype i = 0; i < kLength; ++i) NV_Ith_S(v.lib[1], i) = 1e-8 * (1 + i % 5);
  N_VAbs(v.lib[0], v.lib[2]);
  N_VLinearSum(rtol, v.lib[2], 1.0, v.lib[1], v.lib[2]);
  ASSERT_GT(N_VMin(v.lib[2]), 0);
  N_VInv(v.lib[2], v.lib[2]);
  ASSERT_EQ(0, vti::fe::error_weights(v.lib[0], v.own[2], rtol, v.lib[1]));
  EXPECT_EQ(0, std::memcmp(NV_DATA_S(v.lib[2]), NV_DATA_S(v.own[2]), kLength * sizeof(double)));
  NV_Ith_S(v.lib[1], 7) = 0;  // atol 0 where y is 0: no weight
  NV_Ith_S(v.lib[0], 7) = 0;
  EXPECT_EQ(-1, vti::fe::error_weights(v.lib[0], v.own[2], rtol, v.lib[1]));
}

TEST(SerialVectorOps, FusedAndArrayOperations) {
  // IDA's predictor and interpolation: linear combinations of 1..4 vectors into a separate
  // vector or into the first; its history update: arrays of linear sums and scalings.
  const double c[] = {1.0, 0.5, -1.0, 0.25};
  const double c_first_not_one[] = {0.75, 0.5, -1.0, 0.25};
  for (int count = 1; count <= 4; ++count)
    for (int into_first = 0; into_first < 2; ++into_first)
      for (const double* coeff : {c, c_first_not_one}) {
        Vectors v(5);
        for (auto* s : {&v.lib, &v.own}) {
          std::vector<double> cc(coeff, coeff + count);
          N_VLinearCombination(count, cc.data(), s->data(), into_first ? (*s)[0] : (*s)[4]);
        }
        v.expect_same("N_VLinearCombination");
      }
  for (double a : kCoefficients)
    for (double b : {1.0, -1.0, 0.5})
      for (int into_y = 0; into_y < 2; ++into_y) {
        Vectors v(6);
        for (auto* s : {&v.lib, &v.own}) {
          N_Vector X[] = {(*s)[0], (*s)[1]}, Y[] = {(*s)[2], (*s)[3]}, Z[] = {(*s)[4], (*s)[5]};
          N_VLinearSumVectorArray(2, a, X, b, Y, into_y ? Y : Z);
          double scales[] = {a, b};
          N_VScaleVectorArray(2, scales, X, X);
          N_VScaleVectorArray(2, scales, Y, Z);
        }
        v.expect_same("N_VLinearSumVectorArray / N_VScaleVectorArray");
      }
}
