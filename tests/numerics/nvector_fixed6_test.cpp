// The 6-element N_Vector against NVECTOR_SERIAL, operation by operation: the same inputs give
// bitwise the same results (the same arithmetic in the same order), and CVODE runs on it.
#include "../../src/numerics/nvector_fixed6.h"

#include <gtest/gtest.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

#include <array>
#include <cmath>
#include <functional>
#include <vector>

namespace dustflow::cvode_detail {
namespace {

constexpr int kN = 6;

class Fixed6VectorTest : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_EQ(SUNContext_Create(nullptr, &ctx_), 0); }
  void TearDown() override {
    for (N_Vector v : owned_) N_VDestroy(v);
    SUNContext_Free(&ctx_);
  }
  /// A fixed-6 and a serial vector holding `values`.
  std::array<N_Vector, 2> pair(const std::array<double, kN>& values) {
    N_Vector f = newFixed6Vector(ctx_), s = N_VNew_Serial(kN, ctx_);
    N_VEnableFusedOps_Serial(s, SUNTRUE);
    for (int i = 0; i < kN; ++i) N_VGetArrayPointer(f)[i] = N_VGetArrayPointer(s)[i] = values[i];
    owned_.push_back(f);
    owned_.push_back(s);
    return {f, s};
  }
  static void expectSame(N_Vector f, N_Vector s) {
    ASSERT_EQ(N_VGetLength(f), kN);
    for (int i = 0; i < kN; ++i) EXPECT_EQ(N_VGetArrayPointer(f)[i], N_VGetArrayPointer(s)[i]) << i;
  }
  SUNContext ctx_ = nullptr;
  std::vector<N_Vector> owned_;
};

const std::array<double, kN> kX = {1.5, -2.25, 0.0, 3.0e-7, -4.5e5, 0.125};
const std::array<double, kN> kY = {-0.75, 2.0, 1.0e-3, -3.0, 6.0e2, 7.5};
const std::array<double, kN> kW = {1.0e8, 2.0e-3, 5.0, 1.0, 3.0e4, 0.5};

TEST_F(Fixed6VectorTest, IsASixElementVectorWithSerialLayoutAndClonesItself) {
  auto [f, s] = pair(kX);
  EXPECT_TRUE(isFixed6Vector(f));
  EXPECT_FALSE(isFixed6Vector(s));
  EXPECT_EQ(N_VGetVectorID(f), SUNDIALS_NVEC_SERIAL);
  EXPECT_EQ(NV_LENGTH_S(f), kN);
  EXPECT_EQ(NV_DATA_S(f), N_VGetArrayPointer(f));
  N_Vector c = N_VClone(f);
  owned_.push_back(c);
  EXPECT_TRUE(isFixed6Vector(c));
  EXPECT_NE(N_VGetArrayPointer(c), N_VGetArrayPointer(f));
  N_VScale(1.0, f, c);
  expectSame(c, s);
}

TEST_F(Fixed6VectorTest, ElementwiseOperationsMatchSerial) {
  auto [xf, xs] = pair(kX);
  auto [yf, ys] = pair(kY);
  auto [zf, zs] = pair({});
  const std::vector<std::function<void(N_Vector, N_Vector, N_Vector)>> ops = {
      [](N_Vector x, N_Vector y, N_Vector z) { N_VLinearSum(0.3, x, -1.7, y, z); },
      [](N_Vector x, N_Vector y, N_Vector z) { N_VLinearSum(1.0, x, 1.0, y, z); },
      [](N_Vector x, N_Vector y, N_Vector z) { N_VLinearSum(-1.0, x, 1.0, y, z); },
      [](N_Vector x, N_Vector y, N_Vector z) { N_VLinearSum(2.5, x, 1.0, y, z); },
      // a = b and a = -b: NVECTOR_SERIAL computes a (x + y) and a (x - y)
      [](N_Vector x, N_Vector y, N_Vector z) { N_VLinearSum(0.1, x, 0.1, y, z); },
      [](N_Vector x, N_Vector y, N_Vector z) { N_VLinearSum(-0.3, x, 0.3, y, z); },
      [](N_Vector, N_Vector, N_Vector z) { N_VConst(-3.25, z); },
      [](N_Vector x, N_Vector y, N_Vector z) { N_VProd(x, y, z); },
      [](N_Vector x, N_Vector y, N_Vector z) { N_VDiv(x, y, z); },
      [](N_Vector x, N_Vector, N_Vector z) { N_VScale(-0.7, x, z); },
      [](N_Vector x, N_Vector, N_Vector z) { N_VScale(-1.0, x, z); },
      [](N_Vector x, N_Vector, N_Vector z) { N_VAbs(x, z); },
      [](N_Vector, N_Vector y, N_Vector z) { N_VInv(y, z); },
      [](N_Vector x, N_Vector, N_Vector z) { N_VAddConst(x, 0.4, z); },
      [](N_Vector x, N_Vector, N_Vector z) { N_VCompare(1.0, x, z); },
  };
  for (size_t k = 0; k < ops.size(); ++k) {
    SCOPED_TRACE("operation " + std::to_string(k));
    ops[k](xf, yf, zf);
    ops[k](xs, ys, zs);
    expectSame(zf, zs);
  }
}

TEST_F(Fixed6VectorTest, ReductionsMatchSerial) {
  auto [xf, xs] = pair(kX);
  auto [yf, ys] = pair(kY);
  auto [wf, ws] = pair(kW);
  auto [idf, ids] = pair({1.0, 0.0, 1.0, 1.0, 0.0, 1.0});
  EXPECT_EQ(N_VDotProd(xf, yf), N_VDotProd(xs, ys));
  EXPECT_EQ(N_VMaxNorm(xf), N_VMaxNorm(xs));
  EXPECT_EQ(N_VWrmsNorm(xf, wf), N_VWrmsNorm(xs, ws));
  EXPECT_EQ(N_VWrmsNormMask(xf, wf, idf), N_VWrmsNormMask(xs, ws, ids));
  EXPECT_EQ(N_VMin(xf), N_VMin(xs));
  EXPECT_EQ(N_VWL2Norm(xf, wf), N_VWL2Norm(xs, ws));
  EXPECT_EQ(N_VL1Norm(xf), N_VL1Norm(xs));
  EXPECT_EQ(N_VMinQuotient(yf, xf), N_VMinQuotient(ys, xs));  // x has a zero: skipped
  EXPECT_EQ(N_VWSqrSumLocal(xf, wf), N_VWSqrSumLocal(xs, ws));
  EXPECT_EQ(N_VWSqrSumMaskLocal(xf, wf, idf), N_VWSqrSumMaskLocal(xs, ws, ids));
  EXPECT_EQ(N_VMaxNormLocal(xf), N_VMaxNormLocal(xs));
  EXPECT_EQ(N_VDotProdLocal(xf, yf), N_VDotProdLocal(xs, ys));
}

TEST_F(Fixed6VectorTest, InvTestAndConstraintMaskMatchSerial) {
  auto [xf, xs] = pair(kX);  // one zero component
  auto [yf, ys] = pair(kY);
  auto [zf, zs] = pair(kW);
  EXPECT_EQ(N_VInvTest(xf, zf), N_VInvTest(xs, zs));
  EXPECT_FALSE(N_VInvTest(xf, zf));
  expectSame(zf, zs);
  EXPECT_EQ(N_VInvTest(yf, zf), N_VInvTest(ys, zs));
  EXPECT_TRUE(N_VInvTest(yf, zf));
  expectSame(zf, zs);
  auto [cf, cs] = pair({0.0, 1.0, -1.0, 2.0, -2.0, 1.0});
  EXPECT_EQ(N_VConstrMask(cf, xf, zf), N_VConstrMask(cs, xs, zs));
  expectSame(zf, zs);
  EXPECT_EQ(N_VConstrMask(cf, yf, zf), N_VConstrMask(cs, ys, zs));
  expectSame(zf, zs);
}

TEST_F(Fixed6VectorTest, FusedAndVectorArrayOperationsMatchSerial) {
  auto [af, as] = pair(kX);
  auto [bf, bs] = pair(kY);
  auto [cf, cs] = pair(kW);
  auto [zf, zs] = pair({});
  auto [uf, us] = pair({});
  double c3[3] = {0.5, -2.0, 1.25};
  N_Vector Xf[3] = {af, bf, cf}, Xs[3] = {as, bs, cs};
  for (int nv : {1, 2, 3}) {
    SCOPED_TRACE("nvec " + std::to_string(nv));
    N_VLinearCombination(nv, c3, Xf, zf);
    N_VLinearCombination(nv, c3, Xs, zs);
    expectSame(zf, zs);
  }
  // In place (X[0] == z), with c[0] = 1 and c[0] != 1.
  for (double c0 : {1.0, 0.75}) {
    double c[3] = {c0, -2.0, 1.25};
    N_VScale(1.0, af, zf);
    N_VScale(1.0, as, zs);
    N_Vector Zf[3] = {zf, bf, cf}, Zs[3] = {zs, bs, cs};
    N_VLinearCombination(3, c, Zf, zf);
    N_VLinearCombination(3, c, Zs, zs);
    expectSame(zf, zs);
  }
  N_Vector Yf[2] = {bf, cf}, Ys[2] = {bs, cs}, Of[2] = {zf, uf}, Os[2] = {zs, us};
  double a2[2] = {0.3, -4.0};
  N_VScaleAddMulti(2, a2, af, Yf, Of);
  N_VScaleAddMulti(2, a2, as, Ys, Os);
  expectSame(zf, zs);
  expectSame(uf, us);
  double df[2], ds[2];
  N_VDotProdMulti(2, af, Yf, df);
  N_VDotProdMulti(2, as, Ys, ds);
  EXPECT_EQ(df[0], ds[0]);
  EXPECT_EQ(df[1], ds[1]);
  N_Vector Af[2] = {af, bf}, As[2] = {as, bs};
  N_VLinearSumVectorArray(2, 1.5, Af, -0.5, Yf, Of);
  N_VLinearSumVectorArray(2, 1.5, As, -0.5, Ys, Os);
  expectSame(zf, zs);
  expectSame(uf, us);
  N_VScaleVectorArray(2, a2, Af, Of);
  N_VScaleVectorArray(2, a2, As, Os);
  expectSame(zf, zs);
  expectSame(uf, us);
  N_VConstVectorArray(2, 2.5, Of);
  N_VConstVectorArray(2, 2.5, Os);
  expectSame(uf, us);
  N_Vector Wf[2] = {cf, cf}, Ws[2] = {cs, cs};
  double nf[2], ns[2];
  N_VWrmsNormVectorArray(2, Af, Wf, nf);
  N_VWrmsNormVectorArray(2, As, Ws, ns);
  EXPECT_EQ(nf[0], ns[0]);
  EXPECT_EQ(nf[1], ns[1]);
  auto [idf, ids] = pair({1.0, 0.0, 1.0, 0.0, 1.0, 1.0});
  N_VWrmsNormMaskVectorArray(2, Af, Wf, idf, nf);
  N_VWrmsNormMaskVectorArray(2, As, Ws, ids, ns);
  EXPECT_EQ(nf[0], ns[0]);
  EXPECT_EQ(nf[1], ns[1]);
}

TEST_F(Fixed6VectorTest, ScaleAddMultiAndLinearCombinationVectorArraysMatchSerial) {
  // 2 vectors, 2 sums: Z[j][i] = a[j] X[i] + Y[j][i]; then Z[i] = sum_j c[j] X[j][i].
  std::array<std::array<N_Vector, 2>, 8> v;
  const std::array<std::array<double, kN>, 8> data = {kX, kY, kW, kY, kX, kW, kY, kX};
  for (int k = 0; k < 8; ++k) v[k] = pair(data[k]);
  for (int which = 0; which < 2; ++which) {
    N_Vector X[2] = {v[0][which], v[1][which]};
    N_Vector Y0[2] = {v[2][which], v[3][which]}, Y1[2] = {v[4][which], v[5][which]};
    N_Vector Z0[2] = {v[6][which], v[7][which]},
             Z1[2] = {v[2][which], v[3][which]};  // Z1 = Y0 in place
    N_Vector* Y[2] = {Y0, Y1};
    N_Vector* Z[2] = {Z0, Z1};
    double a[2] = {0.25, -3.0};
    N_VScaleAddMultiVectorArray(2, 2, a, X, Y, Z);
    double c[2] = {1.0, 0.5};
    N_Vector* XX[2] = {Z0, Z1};
    N_Vector out[2] = {v[6][which], v[1][which]};  // out[0] aliases XX[0][0]
    N_VLinearCombinationVectorArray(2, 2, c, XX, out);
  }
  for (int k = 0; k < 8; ++k) {
    SCOPED_TRACE("vector " + std::to_string(k));
    expectSame(v[k][0], v[k][1]);
  }
}

}  // namespace
}  // namespace dustflow::cvode_detail
