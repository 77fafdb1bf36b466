#pragma once
// What every CVODE solver wrapper of dustflow shares (SUNDIALS 6.4 behind an opaque solver state):
// one-step integration, dense output, step-size control, counters and error messages.
// CvodeIntegrator (dense, per grain) and KluBatchIntegrator (sparse KLU, a batch of grains)
// derive from it and add their own start(). Movable, not copyable.
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "dustflow/numerics/one_step_integrator.h"

namespace dustflow {

/// CVODE's own solver options (SUNDIALS 6.4 CVODE guide, "Optional input functions"). A value
/// of 0 keeps CVODE's default; dustflow runs with the defaults (their measurement: docs/performance.md, `dustflow_bench run --cvode-option`).
struct CvodeOptions {
  int max_order_bdf = 0;                // CVodeSetMaxOrd of a BDF solver (default 5)
  int max_order_adams = 0;              // CVodeSetMaxOrd of an Adams solver (default 12)
  double nonlin_conv_coef = 0.0;        // CVodeSetNonlinConvCoef (default 0.1)
  int max_nonlin_iters = 0;             // CVodeSetMaxNonlinIters (default 3)
  long lsetup_frequency = 0;            // CVodeSetLSetupFrequency [steps] (default 20)
  long jac_eval_frequency = 0;          // CVodeSetJacEvalFrequency [steps] (default 51), BDF
  double delta_gamma_max_lsetup = 0.0;  // CVodeSetDeltaGammaMaxLSetup (default 0.3)
  double eta_max_fixed_step = 0.0;      // CVodeSetEtaFixedStepBounds upper bound (default 1.5)
  bool stability_limit_detection = false;  // CVodeSetStabLimDet of a BDF solver (default off)
  bool isDefault() const;
};

namespace cvode_detail {
struct SolverState;  // the SUNDIALS objects (src/numerics/cvode_common.h)
}

class CvodeStepper {
 public:
  virtual ~CvodeStepper();
  CvodeStepper(CvodeStepper&&) noexcept;
  CvodeStepper& operator=(CvodeStepper&&) noexcept;
  CvodeStepper(const CvodeStepper&) = delete;
  CvodeStepper& operator=(const CvodeStepper&) = delete;

  void setMaxStep(double hmax);
  void setStopTime(double t_stop);
  void setInitialStep(double h);
  /// CVODE's own options, applied at the next start() (CVODE keeps them across restarts).
  void setOptions(const CvodeOptions& options);
  /// One internal step (CV_ONE_STEP) toward t_out.
  StepResult step(double t_out);
  /// y(t) from the interpolating polynomial of the last step (CVodeGetDky, k = 0).
  void interpolate(double t, double* y) const;
  /// The solution at the time last returned by step().
  const double* state() const;
  double lastStepSize() const;
  /// The step size CVODE will attempt next.
  double nextStepSize() const;
  IntegratorCounters counters() const;  // since the last start()
  /// CVODE's message of the last failure, or of the exception raised in a callback.
  const std::string& lastError() const;
  /// The message of the last exception raised inside a callback (empty if none).
  const std::string& lastCallbackError() const;

 protected:
  /// `label` names the solver in failure messages ("CVode", "CVode (klu-batch)").
  CvodeStepper(std::unique_ptr<cvode_detail::SolverState> state, const char* label);
  cvode_detail::SolverState& solverState() { return *solver_state_; }
  /// Forgets the h_max and stop time last set (every start() calls it): the next setter call
  /// reaches CVODE.
  void invalidateSetters();
  /// Passes options set with setOptions() to CVODE (each start() calls it, after the solvers
  /// are attached); does nothing when none are pending.
  void applyPendingOptions();
  const cvode_detail::SolverState& solverState() const { return *solver_state_; }

 private:
  std::unique_ptr<cvode_detail::SolverState> solver_state_;
  const char* label_;
  CvodeOptions options_;
  bool options_pending_ = false;
  double max_step_set_ = std::numeric_limits<double>::quiet_NaN();   // [t0], NaN: none cached
  double stop_time_set_ = std::numeric_limits<double>::quiet_NaN();  // [t0]
};

}  // namespace dustflow
