// The Eigen 6x6 SUNMatrix and SUNLinearSolver of eigen_dense6.h.
#include "eigen_dense6.h"

#include <sundials/sundials_nvector.h>

#include <Eigen/Dense>
#include <new>

namespace dustflow::cvode_detail {
namespace {

using Matrix6 = Eigen::Matrix<double, 6, 6>;  // column-major
using Vector6 = Eigen::Matrix<double, 6, 1>;

struct MatrixContent {
  Matrix6 a = Matrix6::Zero();
};

Matrix6& mat(SUNMatrix m) { return static_cast<MatrixContent*>(m->content)->a; }

SUNMatrix_ID matrixId(SUNMatrix) { return SUNMATRIX_CUSTOM; }

SUNMatrix cloneMatrix(SUNMatrix a);

void destroyMatrix(SUNMatrix a) {
  if (!a) return;
  delete static_cast<MatrixContent*>(a->content);
  a->content = nullptr;
  SUNMatFreeEmpty(a);
}
int zeroMatrix(SUNMatrix a) {
  mat(a).setZero();
  return SUNMAT_SUCCESS;
}
int copyMatrix(SUNMatrix a, SUNMatrix b) {  // B = A
  mat(b) = mat(a);
  return SUNMAT_SUCCESS;
}
int scaleAdd(realtype c, SUNMatrix a, SUNMatrix b) {  // A = c A + B
  mat(a) = c * mat(a) + mat(b);
  return SUNMAT_SUCCESS;
}
int scaleAddIdentity(realtype c, SUNMatrix a) {  // A = c A + I
  Matrix6& m = mat(a);
  m *= c;
  m.diagonal().array() += 1.0;
  return SUNMAT_SUCCESS;
}
int matvec(SUNMatrix a, N_Vector x, N_Vector y) {
  Eigen::Map<Vector6>(N_VGetArrayPointer(y)) =
      mat(a) * Eigen::Map<const Vector6>(N_VGetArrayPointer(x));
  return SUNMAT_SUCCESS;
}
int matrixSpace(SUNMatrix, long* lrw, long* liw) {
  *lrw = 36;
  *liw = 0;
  return SUNMAT_SUCCESS;
}

void installMatrixOps(SUNMatrix a) {
  a->ops->getid = matrixId;
  a->ops->clone = cloneMatrix;
  a->ops->destroy = destroyMatrix;
  a->ops->zero = zeroMatrix;
  a->ops->copy = copyMatrix;
  a->ops->scaleadd = scaleAdd;
  a->ops->scaleaddi = scaleAddIdentity;
  a->ops->matvec = matvec;
  a->ops->space = matrixSpace;
}

SUNMatrix newMatrixWithOps(SUNContext ctx) {
  SUNMatrix a = SUNMatNewEmpty(ctx);
  if (!a) return nullptr;
  installMatrixOps(a);
  a->content = new (std::nothrow) MatrixContent;
  if (!a->content) {
    SUNMatFreeEmpty(a);
    return nullptr;
  }
  return a;
}

SUNMatrix cloneMatrix(SUNMatrix a) { return newMatrixWithOps(a->sunctx); }

// --- the linear solver ---
struct SolverContent {
  Eigen::PartialPivLU<Matrix6> lu;
  sunindextype last_flag = 0;
};

SolverContent& sol(SUNLinearSolver s) { return *static_cast<SolverContent*>(s->content); }

SUNLinearSolver_Type solverType(SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; }
SUNLinearSolver_ID solverId(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }
int initialize(SUNLinearSolver s) {
  sol(s).last_flag = 0;
  return SUNLS_SUCCESS;
}
int setup(SUNLinearSolver s, SUNMatrix a) {
  SolverContent& c = sol(s);
  c.lu.compute(mat(a));
  // A zero pivot: singular at this γ; recoverable (CVODE retries with a smaller step), as
  // SUNLinSol_Dense reports it.
  const auto diag = c.lu.matrixLU().diagonal();
  for (int i = 0; i < 6; ++i) {
    if (diag[i] == 0.0) {
      c.last_flag = i + 1;
      return SUNLS_LUFACT_FAIL;
    }
  }
  c.last_flag = 0;
  return SUNLS_SUCCESS;
}
int solve(SUNLinearSolver s, SUNMatrix, N_Vector x, N_Vector b, realtype) {
  Eigen::Map<Vector6> xv(N_VGetArrayPointer(x));
  xv = sol(s).lu.solve(Eigen::Map<const Vector6>(N_VGetArrayPointer(b)));
  sol(s).last_flag = 0;
  return SUNLS_SUCCESS;
}
sunindextype lastFlag(SUNLinearSolver s) { return sol(s).last_flag; }
int solverSpace(SUNLinearSolver, long* lrw, long* liw) {
  *lrw = 36;
  *liw = 6;
  return SUNLS_SUCCESS;
}
int freeSolver(SUNLinearSolver s) {
  if (!s) return SUNLS_SUCCESS;
  delete static_cast<SolverContent*>(s->content);
  s->content = nullptr;
  SUNLinSolFreeEmpty(s);
  return SUNLS_SUCCESS;
}

}  // namespace

SUNMatrix newEigen6Matrix(SUNContext ctx) { return newMatrixWithOps(ctx); }
double* eigen6MatrixData(SUNMatrix a) { return mat(a).data(); }
bool isEigen6Matrix(SUNMatrix a) { return a && a->ops && a->ops->getid == matrixId; }

SUNLinearSolver newEigen6LinearSolver(SUNContext ctx) {
  SUNLinearSolver s = SUNLinSolNewEmpty(ctx);
  if (!s) return nullptr;
  s->ops->gettype = solverType;
  s->ops->getid = solverId;
  s->ops->initialize = initialize;
  s->ops->setup = setup;
  s->ops->solve = solve;
  s->ops->lastflag = lastFlag;
  s->ops->space = solverSpace;
  s->ops->free = freeSolver;
  s->content = new (std::nothrow) SolverContent;
  if (!s->content) {
    SUNLinSolFreeEmpty(s);
    return nullptr;
  }
  return s;
}

}  // namespace dustflow::cvode_detail
