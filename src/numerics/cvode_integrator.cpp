// The dense per-grain CVODE wrapper (SUNDIALS 6.4); shared CVODE calls in cvode_stepper.cpp.
#include "dustflow/numerics/cvode_integrator.h"

#include "cvode_common.h"
#include "eigen_dense6.h"

#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <cmath>
#include <stdexcept>

namespace dustflow {

struct CvodeIntegrator::Impl final : cvode_detail::SolverState {
  OdeSystem* system = nullptr;
  std::vector<double> jac_buffer;
};

namespace {

using Impl = CvodeIntegrator::Impl;

int rhsCallback(realtype t, N_Vector y, N_Vector ydot, void* user_data) {
  Impl& impl = cvode_detail::stateOf<Impl>(user_data);
  return cvode_detail::guarded(impl, [&] {
    impl.system->rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
    const double* d = N_VGetArrayPointer(ydot);
    for (int i = 0; i < impl.n; ++i) {
      if (!std::isfinite(d[i])) {
        // Fatal: NaN/Inf comes from the environment, not from a too-long trial step.
        throw std::runtime_error("non-finite RHS component " + std::to_string(i) +
                                 " at t = " + std::to_string(t) + " (scaled units)");
      }
    }
    return 0;
  });
}

int jacCallback(realtype t, N_Vector y, N_Vector /*fy*/, SUNMatrix jac, void* user_data,
                N_Vector, N_Vector, N_Vector) {
  Impl& impl = cvode_detail::stateOf<Impl>(user_data);
  return cvode_detail::guarded(impl, [&] {
    impl.system->jacobian(t, N_VGetArrayPointer(y), impl.jac_buffer.data());
    double* data = cvode_detail::isEigen6Matrix(jac) ? cvode_detail::eigen6MatrixData(jac)
                                                     : SUNDenseMatrix_Data(jac);  // column-major
    for (int i = 0; i < impl.n; ++i)
      for (int j = 0; j < impl.n; ++j) data[j * impl.n + i] = impl.jac_buffer[i * impl.n + j];
    return 0;
  });
}

int rootCallback(realtype t, N_Vector y, realtype* gout, void* user_data) {
  Impl& impl = cvode_detail::stateOf<Impl>(user_data);
  return cvode_detail::guarded(impl, [&] {
    impl.system->roots(t, N_VGetArrayPointer(y), gout);
    return 0;
  });
}

std::unique_ptr<cvode_detail::SolverState> newSolverState(MultistepMethod method, int n,
                                                          int n_roots) {
  auto impl = std::make_unique<Impl>();
  impl->jac_buffer.assign(static_cast<size_t>(n) * n, 0.0);
  impl->create(n, n_roots, method == MultistepMethod::Adams ? CV_ADAMS : CV_BDF, /*fixed6=*/true);
  impl->has_linear_solver = method == MultistepMethod::Bdf;
  return impl;
}

}  // namespace

CvodeIntegrator::CvodeIntegrator(MultistepMethod method, int n, int n_roots,
                                 DenseLinearSolver solver)
    : CvodeStepper(newSolverState(method, n, n_roots), "CVode"),
      method_(method),
      solver_(n == cvode_detail::kFixedLength ? solver : DenseLinearSolver::Sundials) {}

void CvodeIntegrator::start(OdeSystem& system, double t, const double* y, double rtol,
                            const std::vector<double>& atol, long max_steps) {
  Impl& m = static_cast<Impl&>(solverState());
  if (system.size() != m.n || system.rootCount() != m.n_roots) {
    throw std::invalid_argument("CvodeIntegrator::start: system size or root count mismatch");
  }
  m.system = &system;
  if (m.load(rhsCallback, t, y, atol)) {
    void* mem = m.mem.get();
    if (method_ == MultistepMethod::Bdf) {
      if (solver_ == DenseLinearSolver::Eigen6) {
        m.matrix.reset(cvode_detail::newEigen6Matrix(m.ctx.get()));
        m.linsol.reset(cvode_detail::newEigen6LinearSolver(m.ctx.get()));
      } else {
        m.matrix.reset(SUNDenseMatrix(m.n, m.n, m.ctx.get()));
        m.linsol.reset(SUNLinSol_Dense(m.y.get(), m.matrix.get(), m.ctx.get()));
      }
      if (!m.matrix || !m.linsol) throw std::runtime_error("creating the BDF linear solver failed");
      m.check(CVodeSetLinearSolver(mem, m.linsol.get(), m.matrix.get()), "CVodeSetLinearSolver");
      m.check(CVodeSetJacFn(mem, jacCallback), "CVodeSetJacFn");
    } else {
      m.nonlinsol.reset(SUNNonlinSol_FixedPoint(m.y.get(), 0, m.ctx.get()));
      if (!m.nonlinsol) throw std::runtime_error("SUNNonlinSol_FixedPoint failed");
      m.check(CVodeSetNonlinearSolver(mem, m.nonlinsol.get()), "CVodeSetNonlinearSolver");
    }
    m.finishFirstStart(rootCallback);
  }
  m.setTolerances(rtol, max_steps);
  applyPendingOptions();
  invalidateSetters();
}

}  // namespace dustflow
