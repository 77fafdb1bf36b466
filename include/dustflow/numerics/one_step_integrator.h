#pragma once
// The one-step interface of a per-grain solver: what the grain integration loop
// (engine/grain_integrator.cpp) calls, whichever SUNDIALS package integrates. CvodeIntegrator
// (CVODE: Adams, BDF) and ArkodeIntegrator (ARKODE ARKStep: additive IMEX, DIRK) implement it.
#include <string>
#include <vector>

#include "dustflow/numerics/ode_system.h"

namespace dustflow {

struct IntegratorCounters {
  long steps = 0, rhs_evals = 0, jac_evals = 0, error_test_failures = 0, nonlinear_failures = 0;
};

/// RootTooClose: the solver found a root function zero both at the last root and just after it
/// (CVODE's cvRcheck2, ARKODE's arkRootCheck2: "root found at and very near t"): the caller restarts at the current state,
/// which deactivates that root function until it moves away from zero.
enum class StepStatus { Step, Root, StopTime, TooMuchWork, RootTooClose, Failure };

struct StepResult {
  StepStatus status = StepStatus::Step;
  double t = 0.0;                // time reached (root time on Root)
  std::vector<int> roots_found;  // per root function: 0, +1 (g increasing) or -1
};

class OneStepIntegrator {
 public:
  virtual ~OneStepIntegrator() = default;
  /// Starts (or restarts) an integration of `system` at (t [t0], y).
  virtual void start(OdeSystem& system, double t, const double* y, double rtol,
                     const std::vector<double>& atol, long max_steps) = 0;
  virtual void setMaxStep(double hmax) = 0;    // [t0]
  virtual void setStopTime(double t_stop) = 0; // [t0]
  virtual void setInitialStep(double h) = 0;   // [t0]
  /// One internal step toward t_out [t0].
  virtual StepResult step(double t_out) = 0;
  /// y(t) from the interpolant of the last step.
  virtual void interpolate(double t, double* y) const = 0;
  /// The solution at the time last returned by step().
  virtual const double* state() const = 0;
  virtual double lastStepSize() const = 0;  // [t0]
  virtual double nextStepSize() const = 0;  // [t0]
  virtual IntegratorCounters counters() const = 0;  // since the last start()
  /// The solver's message of the last failure, or of the exception raised in a callback.
  virtual const std::string& lastError() const = 0;
  /// The message of the last exception raised inside a callback (empty if none).
  virtual const std::string& lastCallbackError() const = 0;
};

}  // namespace dustflow
