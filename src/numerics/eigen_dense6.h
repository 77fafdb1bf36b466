#pragma once
// A 6x6 SUNMatrix / SUNLinearSolver pair on Eigen fixed-size matrices (SUNDIALS 6.4 generic
// interfaces) for the per-grain BDF integrator: the matrix is an Eigen::Matrix<double, 6, 6>
// (column-major, the layout of SUNDenseMatrix_Data), the solver factorises it at setup
// (Eigen::PartialPivLU, row pivoting as SUNLinSol_Dense) and back-substitutes at solve time.
// The vectors must expose 6 contiguous doubles through N_VGetArrayPointer. Internal to
// src/numerics/.
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>

namespace dustflow::cvode_detail {

/// A new zero 6x6 matrix (SUNMatDestroy frees it).
SUNMatrix newEigen6Matrix(SUNContext ctx);
/// Its 36 entries, column-major: data[j * 6 + i] = A(i, j).
double* eigen6MatrixData(SUNMatrix a);
bool isEigen6Matrix(SUNMatrix a);

/// The direct solver for newEigen6Matrix matrices (SUNLinSolFree frees it).
SUNLinearSolver newEigen6LinearSolver(SUNContext ctx);

}  // namespace dustflow::cvode_detail
