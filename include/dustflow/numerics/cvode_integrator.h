#pragma once
// RAII wrapper around one CVODE solver object (SUNDIALS 6.4) for a small dense system: Adams
// with fixed-point iteration, or BDF with Newton and a dense n x n linear solver. Together with
// KluBatchIntegrator the only SUNDIALS users: nothing outside src/numerics/ includes
// <cvode/...>. Movable, not copyable (CvodeStepper).
#include "dustflow/numerics/cvode_stepper.h"
#include "dustflow/numerics/one_step_integrator.h"
#include "dustflow/numerics/ode_system.h"

namespace dustflow {

enum class MultistepMethod { Adams, Bdf };

/// BDF's linear solver for the 6x6 Newton systems: the Eigen fixed-size LU pair
/// (src/numerics/eigen_dense6.cpp; the default, measured faster: docs/performance.md), or
/// SUNDIALS' SUNDenseMatrix + SUNLinSol_Dense (any n).
enum class DenseLinearSolver { Eigen6, Sundials };

class CvodeIntegrator final : public CvodeStepper, public OneStepIntegrator {
 public:
  /// Adams uses fixed-point iteration (non-stiff); BDF uses Newton with a dense 6x6 (n x n)
  /// linear solver and the system's analytic Jacobian.
  /// Six components use dustflow's 6-element N_Vector (src/numerics/nvector_fixed6.cpp) and,
  /// with `solver` = Eigen6, the Eigen 6x6 linear solver; other sizes NVECTOR_SERIAL and the
  /// SUNDIALS dense pair.
  CvodeIntegrator(MultistepMethod method, int n, int n_roots,
                  DenseLinearSolver solver = DenseLinearSolver::Eigen6);

  MultistepMethod method() const { return method_; }
  /// Starts (or restarts, via CVodeReInit) an integration of `system` at (t, y).
  void start(OdeSystem& system, double t, const double* y, double rtol,
             const std::vector<double>& atol, long max_steps) override;

  // OneStepIntegrator: CvodeStepper's calls.
  void setMaxStep(double hmax) override { CvodeStepper::setMaxStep(hmax); }
  void setStopTime(double t_stop) override { CvodeStepper::setStopTime(t_stop); }
  void setInitialStep(double h) override { CvodeStepper::setInitialStep(h); }
  StepResult step(double t_out) override { return CvodeStepper::step(t_out); }
  void interpolate(double t, double* y) const override { CvodeStepper::interpolate(t, y); }
  const double* state() const override { return CvodeStepper::state(); }
  double lastStepSize() const override { return CvodeStepper::lastStepSize(); }
  double nextStepSize() const override { return CvodeStepper::nextStepSize(); }
  IntegratorCounters counters() const override { return CvodeStepper::counters(); }
  const std::string& lastError() const override { return CvodeStepper::lastError(); }
  const std::string& lastCallbackError() const override {
    return CvodeStepper::lastCallbackError();
  }

  struct Impl;  // the state with the system (public only so the C callbacks can reach it)

 private:
  MultistepMethod method_;
  DenseLinearSolver solver_;
};

}  // namespace dustflow
