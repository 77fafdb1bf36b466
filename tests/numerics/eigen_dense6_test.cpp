// The Eigen 6x6 SUNMatrix/SUNLinearSolver pair against SUNDIALS' dense pair (SUNDenseMatrix +
// SUNLinSol_Dense): the same matrix operations and Newton-system solutions, the same singular-
// matrix report; and the per-grain CVODE wrapper with either solver on a stiff linear system
// with a closed-form solution.
#include "../../src/numerics/eigen_dense6.h"

#include <gtest/gtest.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cmath>
#include <vector>

#include "../../src/numerics/nvector_fixed6.h"
#include "dustflow/numerics/cvode_integrator.h"

namespace dustflow::cvode_detail {
namespace {

constexpr int kN = 6;

/// A fixed, well-conditioned but non-symmetric 6x6 Jacobian-like matrix, column-major.
std::vector<double> testMatrix() {
  std::vector<double> a(36);
  for (int j = 0; j < kN; ++j)
    for (int i = 0; i < kN; ++i)
      a[j * kN + i] =
          (i == j ? -40.0 * (i + 1) : 0.0) + std::sin(1.3 * i + 0.7 * j + 0.1) * (1 + i);
  return a;
}

class Eigen6Test : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_EQ(SUNContext_Create(nullptr, &ctx), 0);
    ea = newEigen6Matrix(ctx);
    da = SUNDenseMatrix(kN, kN, ctx);
    x = newFixed6Vector(ctx);
    b = newFixed6Vector(ctx);
    xd = N_VNew_Serial(kN, ctx);
    es = newEigen6LinearSolver(ctx);
    ds = SUNLinSol_Dense(xd, da, ctx);
    ASSERT_TRUE(ea && da && x && b && xd && es && ds);
  }
  void TearDown() override {
    SUNLinSolFree(es);
    SUNLinSolFree(ds);
    SUNMatDestroy(ea);
    SUNMatDestroy(da);
    N_VDestroy(x);
    N_VDestroy(b);
    N_VDestroy(xd);
    SUNContext_Free(&ctx);
  }
  void load(const std::vector<double>& a) {
    for (int k = 0; k < 36; ++k) eigen6MatrixData(ea)[k] = SUNDenseMatrix_Data(da)[k] = a[k];
  }
  void expectSameMatrix(double tol = 0.0) {
    for (int k = 0; k < 36; ++k)
      EXPECT_NEAR(eigen6MatrixData(ea)[k], SUNDenseMatrix_Data(da)[k], tol) << k;
  }
  SUNContext ctx = nullptr;
  SUNMatrix ea = nullptr, da = nullptr;
  N_Vector x = nullptr, b = nullptr, xd = nullptr;
  SUNLinearSolver es = nullptr, ds = nullptr;
};

TEST_F(Eigen6Test, MatrixOperationsMatchTheDenseMatrix) {
  EXPECT_TRUE(isEigen6Matrix(ea));
  EXPECT_FALSE(isEigen6Matrix(da));
  load(testMatrix());
  ASSERT_EQ(SUNMatScaleAddI(-0.37, ea), 0);
  ASSERT_EQ(SUNMatScaleAddI(-0.37, da), 0);
  expectSameMatrix();
  SUNMatrix ec = SUNMatClone(ea), dc = SUNMatClone(da);
  ASSERT_EQ(SUNMatCopy(ea, ec), 0);
  ASSERT_EQ(SUNMatCopy(da, dc), 0);
  ASSERT_EQ(SUNMatScaleAdd(2.0, ea, ec), 0);
  ASSERT_EQ(SUNMatScaleAdd(2.0, da, dc), 0);
  expectSameMatrix();
  for (int i = 0; i < kN; ++i) N_VGetArrayPointer(b)[i] = N_VGetArrayPointer(xd)[i] = 0.5 - i;
  N_Vector yd = N_VClone(xd);
  ASSERT_EQ(SUNMatMatvec(ea, b, x), 0);
  ASSERT_EQ(SUNMatMatvec(da, xd, yd), 0);
  for (int i = 0; i < kN; ++i)
    EXPECT_NEAR(N_VGetArrayPointer(x)[i], N_VGetArrayPointer(yd)[i], 1e-13 * 400) << i;
  ASSERT_EQ(SUNMatZero(ea), 0);
  for (int k = 0; k < 36; ++k) EXPECT_EQ(eigen6MatrixData(ea)[k], 0.0);
  N_VDestroy(yd);
  SUNMatDestroy(ec);
  SUNMatDestroy(dc);
}

TEST_F(Eigen6Test, NewtonSystemSolutionsMatchTheDenseSolver) {
  ASSERT_EQ(SUNLinSolGetType(es), SUNLINEARSOLVER_DIRECT);
  for (double gamma : {1e-6, 1e-3, 0.1, 10.0}) {  // M = I - γ J, as CVODE forms it
    SCOPED_TRACE("gamma " + std::to_string(gamma));
    load(testMatrix());
    SUNMatScaleAddI(-gamma, ea);
    SUNMatScaleAddI(-gamma, da);
    ASSERT_EQ(SUNLinSolInitialize(es), 0);
    ASSERT_EQ(SUNLinSolInitialize(ds), 0);
    ASSERT_EQ(SUNLinSolSetup(es, ea), 0);
    ASSERT_EQ(SUNLinSolSetup(ds, da), 0);
    N_Vector bd = N_VClone(xd);
    for (int i = 0; i < kN; ++i)
      N_VGetArrayPointer(b)[i] = N_VGetArrayPointer(bd)[i] = std::cos(2.0 * i) * 1e3;
    ASSERT_EQ(SUNLinSolSolve(es, ea, x, b, 0.0), 0);
    ASSERT_EQ(SUNLinSolSolve(ds, da, xd, bd, 0.0), 0);
    double scale = 0.0;
    for (int i = 0; i < kN; ++i) scale = std::max(scale, std::abs(N_VGetArrayPointer(xd)[i]));
    for (int i = 0; i < kN; ++i)
      EXPECT_NEAR(N_VGetArrayPointer(x)[i], N_VGetArrayPointer(xd)[i], 1e-13 * scale) << i;
    N_VDestroy(bd);
  }
}

TEST_F(Eigen6Test, ASingularMatrixIsARecoverableSetupFailureLikeTheDenseSolver) {
  std::vector<double> a = testMatrix();
  for (int i = 0; i < kN; ++i) a[3 * kN + i] = 0.0;  // column 3 zero
  load(a);
  const int e = SUNLinSolSetup(es, ea), d = SUNLinSolSetup(ds, da);
  EXPECT_EQ(e, SUNLS_LUFACT_FAIL);
  EXPECT_EQ(d, SUNLS_LUFACT_FAIL);
  EXPECT_GT(e, 0);  // recoverable for CVODE
  EXPECT_GT(SUNLinSolLastFlag(es), 0);
}

/// Three damped rotations y'' pairs (x' = -a x + w y, y' = -w x - a y) with a = 1, 1e2, 1e4:
/// stiff, with the closed form e^{-a t} (x0 cos wt + y0 sin wt, y0 cos wt - x0 sin wt).
class DampedRotations final : public OdeSystem {
 public:
  static constexpr double kA[3] = {1.0, 1e2, 1e4}, kW[3] = {3.0, 5.0, 7.0};
  int size() const override { return 6; }
  void rhs(double, const double* y, double* d) override {
    for (int k = 0; k < 3; ++k) {
      d[2 * k] = -kA[k] * y[2 * k] + kW[k] * y[2 * k + 1];
      d[2 * k + 1] = -kW[k] * y[2 * k] - kA[k] * y[2 * k + 1];
    }
  }
  void jacobian(double, const double*, double* j) override {  // row-major
    for (int i = 0; i < 36; ++i) j[i] = 0.0;
    for (int k = 0; k < 3; ++k) {
      const int r = 2 * k;
      j[r * 6 + r] = -kA[k];
      j[r * 6 + r + 1] = kW[k];
      j[(r + 1) * 6 + r] = -kW[k];
      j[(r + 1) * 6 + r + 1] = -kA[k];
    }
  }
  int rootCount() const override { return 0; }
  void roots(double, const double*, double*) override {}
  static double exact(int i, double t) {  // from y0 = (1, 0, 1, 0, 1, 0)
    const int k = i / 2;
    const double e = std::exp(-kA[k] * t), c = std::cos(kW[k] * t), s = std::sin(kW[k] * t);
    return i % 2 == 0 ? e * c : -e * s;
  }
};

TEST(CvodeIntegratorLinearSolvers, EigenAndSundialsDenseBdfBothMeetTheClosedForm) {
  for (DenseLinearSolver which : {DenseLinearSolver::Eigen6, DenseLinearSolver::Sundials}) {
    SCOPED_TRACE(which == DenseLinearSolver::Eigen6 ? "eigen6" : "sundials dense");
    DampedRotations sys;
    CvodeIntegrator cv(MultistepMethod::Bdf, 6, 0, which);
    const double y0[6] = {1, 0, 1, 0, 1, 0};
    const double rtol = 1e-8, atol = 1e-10;
    cv.start(sys, 0.0, y0, rtol, std::vector<double>(6, atol), 100000);
    cv.setStopTime(1.0);
    double t = 0.0;
    while (t < 1.0) {
      const StepResult r = cv.step(1.0);
      ASSERT_TRUE(r.status == StepStatus::Step || r.status == StepStatus::StopTime);
      t = r.t;
    }
    EXPECT_GT(cv.counters().jac_evals, 0);
    for (int i = 0; i < 6; ++i)  // global error: a few hundred times the local tolerance
      EXPECT_NEAR(cv.state()[i], DampedRotations::exact(i, 1.0),
                  300.0 * (rtol * std::abs(DampedRotations::exact(i, 1.0)) + atol))
          << i;
  }
}

}  // namespace
}  // namespace dustflow::cvode_detail
