#pragma once
// RAII wrapper around one ARKODE ARKStep solver (SUNDIALS 6.4, ARKODE 5.4) for a small system,
// as CvodeIntegrator is for CVODE (with it and KluBatchIntegrator the only SUNDIALS users:
// nothing outside src/numerics/ includes <arkode/...>). Two additive Runge-Kutta methods:
//   ImexAdditive  the relaxation of OdeSystem::relaxation (the drag) implicit, the rest explicit
//                 (ARKStep with fe = explicitRhs, fi = the relaxation). The implicit stage system
//                 is z = a + γ f_I(z): positions z_x = a_x, velocities
//                 z_v = (a_v + γ μ(z_x) w(z_x)) / (1 + γ μ(z_x)), solved directly by a
//                 SUNNonlinearSolver of its own (one evaluation of μ, w; no Jacobian, no LU).
//   Dirk          diagonally implicit on the whole right-hand side (ARKStep with fe = NULL),
//                 Newton with the analytic Jacobian and the Eigen 6x6 LU of eigen_dense6.cpp.
// Callbacks never throw (the message is kept, lastCallbackError()). A RecoverableOdeError inside
// a stage solve (ImexAdditive's direct solve, DIRK's Newton residual) makes ARKODE retry with a
// smaller step; outside it (the explicit part, the RHS at the end of a stage) ARKStep treats it
// as unrecoverable and the integration fails with its message, unlike CVODE.
// Movable, not copyable.
#include <memory>
#include <string>
#include <vector>

#include "dustflow/numerics/one_step_integrator.h"

namespace dustflow {

enum class RungeKuttaMethod { ImexAdditive, Dirk };

namespace arkode_detail {
struct ArkState;  // the SUNDIALS objects (src/numerics/arkode_integrator.cpp)
}

class ArkodeIntegrator final : public OneStepIntegrator {
 public:
  /// `order`: ARKStepSetOrder (ImexAdditive: 3, 4 or 5; Dirk: 2 to 5); 0 keeps ARKODE's default
  /// (4).
  ArkodeIntegrator(RungeKuttaMethod method, int n, int n_roots, int order = 0);
  ~ArkodeIntegrator() override;
  ArkodeIntegrator(ArkodeIntegrator&&) noexcept;
  ArkodeIntegrator& operator=(ArkodeIntegrator&&) noexcept;
  ArkodeIntegrator(const ArkodeIntegrator&) = delete;
  ArkodeIntegrator& operator=(const ArkodeIntegrator&) = delete;

  RungeKuttaMethod method() const { return method_; }
  /// Starts (or restarts, via ARKStepReInit) an integration of `system` at (t, y). With
  /// ImexAdditive the system must have a relaxation split (std::invalid_argument otherwise).
  void start(OdeSystem& system, double t, const double* y, double rtol,
             const std::vector<double>& atol, long max_steps) override;

  void setMaxStep(double hmax) override;
  void setStopTime(double t_stop) override;
  void setInitialStep(double h) override;
  /// One internal step (ARK_ONE_STEP) toward t_out.
  StepResult step(double t_out) override;
  /// y(t) from ARKODE's Hermite interpolant of the last step (ARKStepGetDky, k = 0).
  void interpolate(double t, double* y) const override;
  const double* state() const override;
  double lastStepSize() const override;
  double nextStepSize() const override;
  /// rhs_evals counts explicit and implicit evaluations; the direct stage solves of
  /// ImexAdditive count as one nonlinear iteration each, not as RHS evaluations.
  IntegratorCounters counters() const override;
  const std::string& lastError() const override;
  const std::string& lastCallbackError() const override;

 private:
  std::unique_ptr<arkode_detail::ArkState> state_;
  RungeKuttaMethod method_;
  int order_;
};

}  // namespace dustflow
