#pragma once
// RAII wrapper around one CVODE solver object (SUNDIALS 6.4). The only SUNDIALS user in the
// code base: nothing else includes <cvode/...>. Movable, not copyable.
#include <memory>
#include <string>
#include <vector>

#include "dustflow/numerics/ode_system.h"

namespace dustflow {

enum class MultistepMethod { Adams, Bdf };

struct IntegratorCounters {
  long steps = 0, rhs_evals = 0, jac_evals = 0, error_test_failures = 0, nonlinear_failures = 0;
};

/// RootTooClose: CVODE found a root function zero both at the last root and just after it
/// (cvRcheck2, "root found at and very near t"): the caller restarts at the current state,
/// which deactivates that root function until it moves away from zero.
enum class StepStatus { Step, Root, StopTime, TooMuchWork, RootTooClose, Failure };

struct StepResult {
  StepStatus status = StepStatus::Step;
  double t = 0.0;                // time reached (root time on Root)
  std::vector<int> roots_found;  // per root function: 0, +1 (g increasing) or -1
};

class CvodeIntegrator {
 public:
  /// Adams uses fixed-point iteration (non-stiff); BDF uses Newton with a dense 6x6 (n x n)
  /// linear solver and the system's analytic Jacobian.
  CvodeIntegrator(MultistepMethod method, int n, int n_roots);
  ~CvodeIntegrator();
  CvodeIntegrator(CvodeIntegrator&&) noexcept;
  CvodeIntegrator& operator=(CvodeIntegrator&&) noexcept;
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  MultistepMethod method() const;
  /// Starts (or restarts, via CVodeReInit) an integration of `system` at (t, y).
  void start(OdeSystem& system, double t, const double* y, double rtol,
             const std::vector<double>& atol, long max_steps);
  void setMaxStep(double hmax);
  void setStopTime(double t_stop);
  void setInitialStep(double h);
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

 struct Impl;  // opaque SUNDIALS state (public only so the C callbacks can reach it)

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace dustflow
