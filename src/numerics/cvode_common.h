#pragma once
// Internal to src/numerics/ (the only SUNDIALS users): RAII deleters and the CVODE calls shared
// by CvodeIntegrator (dense, per grain) and KluBatchIntegrator (sparse, batch).
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <cvode/cvode_ls.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>
#include <sundials/sundials_nonlinearsolver.h>

#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "dustflow/numerics/cvode_integrator.h"

namespace dustflow::cvode_detail {

struct ContextDeleter {
  void operator()(SUNContext ctx) const { SUNContext_Free(&ctx); }
};
struct VectorDeleter {
  void operator()(N_Vector v) const { N_VDestroy(v); }
};
struct MatrixDeleter {
  void operator()(SUNMatrix m) const { SUNMatDestroy(m); }
};
struct LinSolDeleter {
  void operator()(SUNLinearSolver s) const { SUNLinSolFree(s); }
};
struct NonlinSolDeleter {
  void operator()(SUNNonlinearSolver s) const { SUNNonlinSolFree(s); }
};
struct CvodeDeleter {
  void operator()(void* mem) const { CVodeFree(&mem); }
};
using ContextPtr = std::unique_ptr<std::remove_pointer_t<SUNContext>, ContextDeleter>;
using VectorPtr = std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorDeleter>;
using MatrixPtr = std::unique_ptr<std::remove_pointer_t<SUNMatrix>, MatrixDeleter>;
using LinSolPtr = std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, LinSolDeleter>;
using NonlinSolPtr = std::unique_ptr<std::remove_pointer_t<SUNNonlinearSolver>, NonlinSolDeleter>;
using CvodePtr = std::unique_ptr<void, CvodeDeleter>;

/// CVodeGetReturnFlagName's string, freed (SUNDIALS mallocs it: LeakSanitizer found 24 bytes
/// lost per failing grain).
inline std::string returnFlagName(int flag) {
  char* name = CVodeGetReturnFlagName(flag);
  std::string s = name ? name : "unknown CVODE flag " + std::to_string(flag);
  std::free(name);
  return s;
}

/// Throws for a negative SUNDIALS return, naming the call, CVodeGetReturnFlagName and the
/// solver's last message.
inline void checkFlag(int flag, const char* call, const std::string& error) {
  if (flag < 0) {
    std::string msg = std::string(call) + " failed: " + returnFlagName(flag);
    if (!error.empty()) msg += ": " + error;
    throw std::runtime_error(msg);
  }
}

/// One CV_ONE_STEP step toward t_out, with the return flag mapped to a StepStatus. `error`
/// (CVODE's message, set by the error handler) becomes the full failure message.
inline StepResult takeStep(void* mem, N_Vector y, double t_out, int n_roots, std::string& error,
                           const std::string& callback_error, const char* label) {
  StepResult r;
  double t_ret = 0.0;
  const int flag = CVode(mem, t_out, y, &t_ret, CV_ONE_STEP);
  r.t = t_ret;
  if (flag == CV_SUCCESS) {
    r.status = StepStatus::Step;
  } else if (flag == CV_TSTOP_RETURN) {
    r.status = StepStatus::StopTime;
  } else if (flag == CV_ROOT_RETURN) {
    r.status = StepStatus::Root;
    r.roots_found.assign(n_roots, 0);
    checkFlag(CVodeGetRootInfo(mem, r.roots_found.data()), "CVodeGetRootInfo", error);
  } else if (flag == CV_TOO_MUCH_WORK) {
    r.status = StepStatus::TooMuchWork;
    if (error.empty()) error = "CV_TOO_MUCH_WORK";
  } else if (flag == CV_ILL_INPUT && error.find("cvRcheck2") != std::string::npos) {
    r.status = StepStatus::RootTooClose;
  } else {
    r.status = StepStatus::Failure;
    std::string msg = std::string(label) + ": " + returnFlagName(flag);
    if (!error.empty()) msg += ": " + error;
    if (!callback_error.empty()) msg += " [cause: " + callback_error + "]";
    error = msg;
  }
  return r;
}

/// y(t) from the last step's interpolating polynomial (CVodeGetDky, k = 0).
inline void interpolateState(void* mem, SUNContext ctx, int n, double t, double* y,
                             const std::string& error) {
  VectorPtr out(N_VMake_Serial(n, y, ctx));
  checkFlag(CVodeGetDky(mem, t, 0, out.get()), "CVodeGetDky", error);
}

inline double lastStep(void* mem, const std::string& error) {
  double h = 0.0;
  checkFlag(CVodeGetLastStep(mem, &h), "CVodeGetLastStep", error);
  return h;
}

inline double currentStep(void* mem, const std::string& error) {
  double h = 0.0;
  checkFlag(CVodeGetCurrentStep(mem, &h), "CVodeGetCurrentStep", error);
  return h;
}

/// Counters since the last (re)initialisation; Jacobian evaluations only with a linear solver.
inline IntegratorCounters solverCounters(void* mem, bool has_linear_solver,
                                         const std::string& error) {
  IntegratorCounters c;
  checkFlag(CVodeGetNumSteps(mem, &c.steps), "CVodeGetNumSteps", error);
  checkFlag(CVodeGetNumRhsEvals(mem, &c.rhs_evals), "CVodeGetNumRhsEvals", error);
  checkFlag(CVodeGetNumErrTestFails(mem, &c.error_test_failures), "CVodeGetNumErrTestFails", error);
  checkFlag(CVodeGetNumNonlinSolvConvFails(mem, &c.nonlinear_failures),
            "CVodeGetNumNonlinSolvConvFails", error);
  if (has_linear_solver) checkFlag(CVodeGetNumJacEvals(mem, &c.jac_evals), "CVodeGetNumJacEvals", error);
  return c;
}

}  // namespace dustflow::cvode_detail
