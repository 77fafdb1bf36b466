// CvodeStepper: the CVODE calls every solver wrapper shares (SUNDIALS 6.4; src/numerics/ is
// the only SUNDIALS user).
#include "dustflow/numerics/cvode_stepper.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "cvode_common.h"

namespace dustflow {

CvodeStepper::CvodeStepper(std::unique_ptr<cvode_detail::SolverState> state, const char* label)
    : solver_state_(std::move(state)), label_(label) {}
CvodeStepper::~CvodeStepper() = default;
CvodeStepper::CvodeStepper(CvodeStepper&&) noexcept = default;
CvodeStepper& CvodeStepper::operator=(CvodeStepper&&) noexcept = default;

// The setters reach CVODE only when the value changes (they are called after every step).
// CVODE keeps both across CVodeReInit; it clears the stop time when it returns there, and the
// wrappers' start() forgets both (invalidateSetters).
void CvodeStepper::setMaxStep(double hmax) {
  if (hmax == max_step_set_) return;
  solver_state_->check(CVodeSetMaxStep(solver_state_->mem.get(), hmax), "CVodeSetMaxStep");
  max_step_set_ = hmax;
}
void CvodeStepper::setStopTime(double t_stop) {
  if (t_stop == stop_time_set_) return;
  solver_state_->check(CVodeSetStopTime(solver_state_->mem.get(), t_stop), "CVodeSetStopTime");
  stop_time_set_ = t_stop;
}
void CvodeStepper::invalidateSetters() {
  max_step_set_ = std::numeric_limits<double>::quiet_NaN();
  stop_time_set_ = std::numeric_limits<double>::quiet_NaN();
}
bool CvodeOptions::isDefault() const {
  return max_order_bdf == 0 && max_order_adams == 0 && nonlin_conv_coef == 0.0 &&
         max_nonlin_iters == 0 && lsetup_frequency == 0 && jac_eval_frequency == 0 &&
         delta_gamma_max_lsetup == 0.0 && eta_max_fixed_step == 0.0 &&
         !stability_limit_detection;
}
void CvodeStepper::setOptions(const CvodeOptions& options) {
  options_ = options;
  options_pending_ = true;
}
void CvodeStepper::applyPendingOptions() {
  if (!options_pending_) return;
  cvode_detail::SolverState& s = *solver_state_;
  void* mem = s.mem.get();
  const CvodeOptions& o = options_;
  const int max_order = s.has_linear_solver ? o.max_order_bdf : o.max_order_adams;
  if (max_order > 0) s.check(CVodeSetMaxOrd(mem, max_order), "CVodeSetMaxOrd");
  if (o.nonlin_conv_coef > 0.0)
    s.check(CVodeSetNonlinConvCoef(mem, o.nonlin_conv_coef), "CVodeSetNonlinConvCoef");
  if (o.max_nonlin_iters > 0)
    s.check(CVodeSetMaxNonlinIters(mem, o.max_nonlin_iters), "CVodeSetMaxNonlinIters");
  if (s.has_linear_solver) {
    if (o.lsetup_frequency > 0)
      s.check(CVodeSetLSetupFrequency(mem, o.lsetup_frequency), "CVodeSetLSetupFrequency");
    if (o.jac_eval_frequency > 0)
      s.check(CVodeSetJacEvalFrequency(mem, o.jac_eval_frequency), "CVodeSetJacEvalFrequency");
    if (o.delta_gamma_max_lsetup > 0.0)
      s.check(CVodeSetDeltaGammaMaxLSetup(mem, o.delta_gamma_max_lsetup),
              "CVodeSetDeltaGammaMaxLSetup");
    if (o.stability_limit_detection)
      s.check(CVodeSetStabLimDet(mem, SUNTRUE), "CVodeSetStabLimDet");
  }
  if (o.eta_max_fixed_step > 0.0)
    s.check(CVodeSetEtaFixedStepBounds(mem, 0.0, o.eta_max_fixed_step),
            "CVodeSetEtaFixedStepBounds");
  options_pending_ = false;
}
void CvodeStepper::setInitialStep(double h) {
  solver_state_->check(CVodeSetInitStep(solver_state_->mem.get(), h), "CVodeSetInitStep");
}

StepResult CvodeStepper::step(double t_out) {
  cvode_detail::SolverState& s = *solver_state_;
  StepResult r;
  double t_ret = 0.0;
  const int flag = CVode(s.mem.get(), t_out, s.y.get(), &t_ret, CV_ONE_STEP);
  r.t = t_ret;
  if (s.fatal_callback && flag >= 0) {
    // A fatal callback error ends the integration even where CVODE recovered from it by
    // shrinking the step (Adams' fixed-point iteration does).
    r.status = StepStatus::Failure;
    s.error = std::string(label_) + ": fatal error in a callback [cause: " + s.callback_error + "]";
  } else if (flag == CV_SUCCESS) {
    r.status = StepStatus::Step;
  } else if (flag == CV_TSTOP_RETURN) {
    r.status = StepStatus::StopTime;
    stop_time_set_ = std::numeric_limits<double>::quiet_NaN();  // CVODE has cleared it
  } else if (flag == CV_ROOT_RETURN) {
    r.status = StepStatus::Root;
    r.roots_found.assign(s.n_roots, 0);
    s.check(CVodeGetRootInfo(s.mem.get(), r.roots_found.data()), "CVodeGetRootInfo");
  } else if (flag == CV_TOO_MUCH_WORK) {
    r.status = StepStatus::TooMuchWork;
    if (s.error.empty()) s.error = "CV_TOO_MUCH_WORK";
  } else if (flag == CV_ILL_INPUT && s.error.find("cvRcheck2") != std::string::npos) {
    r.status = StepStatus::RootTooClose;
  } else {
    r.status = StepStatus::Failure;
    std::string msg = std::string(label_) + ": " + cvode_detail::returnFlagName(flag);
    if (!s.error.empty()) msg += ": " + s.error;
    if (!s.callback_error.empty()) msg += " [cause: " + s.callback_error + "]";
    s.error = msg;
  }
  return r;
}

void CvodeStepper::interpolate(double t, double* y) const {
  cvode_detail::SolverState& s = *solver_state_;
  cvode_detail::ensureDenseOutput(s);
  s.check(CVodeGetDky(s.mem.get(), t, 0, s.dky.get()), "CVodeGetDky");
  std::copy(s.dky_data.begin(), s.dky_data.end(), y);
}

const double* CvodeStepper::state() const { return N_VGetArrayPointer(solver_state_->y.get()); }

double CvodeStepper::lastStepSize() const {
  double h = 0.0;
  solver_state_->check(CVodeGetLastStep(solver_state_->mem.get(), &h), "CVodeGetLastStep");
  return h;
}

double CvodeStepper::nextStepSize() const {
  double h = 0.0;
  solver_state_->check(CVodeGetCurrentStep(solver_state_->mem.get(), &h), "CVodeGetCurrentStep");
  return h;
}

IntegratorCounters CvodeStepper::counters() const {
  const cvode_detail::SolverState& s = *solver_state_;
  IntegratorCounters c;
  if (!s.initialised) return c;
  void* mem = s.mem.get();
  s.check(CVodeGetNumSteps(mem, &c.steps), "CVodeGetNumSteps");
  s.check(CVodeGetNumRhsEvals(mem, &c.rhs_evals), "CVodeGetNumRhsEvals");
  s.check(CVodeGetNumErrTestFails(mem, &c.error_test_failures), "CVodeGetNumErrTestFails");
  s.check(CVodeGetNumNonlinSolvConvFails(mem, &c.nonlinear_failures),
          "CVodeGetNumNonlinSolvConvFails");
  if (s.has_linear_solver) s.check(CVodeGetNumJacEvals(mem, &c.jac_evals), "CVodeGetNumJacEvals");
  return c;
}

const std::string& CvodeStepper::lastError() const { return solver_state_->error; }
const std::string& CvodeStepper::lastCallbackError() const { return solver_state_->callback_error; }

}  // namespace dustflow
