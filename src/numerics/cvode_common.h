#pragma once
// Internal to src/numerics/ (the only SUNDIALS users): RAII deleters, the SolverState that owns one
// CVODE solver with its vectors and solvers, and the CVODE calls shared by CvodeIntegrator
// (dense, per grain) and KluBatchIntegrator (sparse, batch) through CvodeStepper.
#include <cvode/cvode.h>
#include <cvode/cvode_ls.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>
#include <sundials/sundials_nonlinearsolver.h>

#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "dustflow/numerics/cvode_stepper.h"
#include "dustflow/numerics/ode_system.h"
#include "nvector_fixed6.h"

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

/// The dense-output vector of a solver state `s` (members n, ctx, dky_data, dky): a serial vector
/// over s.dky_data, made on first use (one per call cost more than the interpolation itself).
template <typename State>
void ensureDenseOutput(State& s) {
  if (s.dky) return;
  s.dky_data.assign(static_cast<size_t>(s.n), 0.0);
  s.dky.reset(N_VMake_Serial(s.n, s.dky_data.data(), s.ctx.get()));
  if (!s.dky) throw std::runtime_error("N_VMake_Serial failed");
}

/// One CVODE solver object with everything it uses. Declaration order matters: the context is
/// first so that it is destroyed last, and the CVODE memory last so that it goes first.
struct SolverState {
  ContextPtr ctx;
  VectorPtr y, atol;
  std::vector<double> dky_data;  // dense output: a serial vector over this buffer, made once
  VectorPtr dky;
  MatrixPtr matrix;
  LinSolPtr linsol;
  NonlinSolPtr nonlinsol;
  CvodePtr mem;
  int n = 0, n_roots = 0;
  bool initialised = false;
  bool has_linear_solver = false;  // Jacobian evaluations are counted
  std::string error;               // CVODE's own message (error handler)
  std::string callback_error;      // exception message from our callbacks
  bool fatal_callback = false;     // a callback returned -1 (CVODE's fixed-point iteration
                                   // treats that as a convergence failure and shrinks h)

  virtual ~SolverState() = default;
  void check(int flag, const char* call) const { checkFlag(flag, call, error); }

  /// The context, the state and tolerance vectors and the CVODE memory for `lmm` (CV_ADAMS or
  /// CV_BDF). Six components with `fixed6`: the 6-element vector of nvector_fixed6.h; else
  /// NVECTOR_SERIAL with fused operations on (CVODE's Nordsieck predictor, corrector and error
  /// test make one pass per operation). CVODE's internal vectors are clones of y.
  void create(int size, int roots, int lmm, bool fixed6 = false) {
    n = size;
    n_roots = roots;
    SUNContext c = nullptr;
    if (SUNContext_Create(nullptr, &c) != 0) throw std::runtime_error("SUNContext_Create failed");
    ctx.reset(c);
    if (fixed6 && n == kFixedLength) {
      y.reset(newFixed6Vector(c));
      atol.reset(newFixed6Vector(c));
      if (!y || !atol) throw std::runtime_error("newFixed6Vector failed");
    } else {
      y.reset(N_VNew_Serial(n, c));
      atol.reset(N_VNew_Serial(n, c));
      if (!y || !atol) throw std::runtime_error("N_VNew_Serial failed");
      check(N_VEnableFusedOps_Serial(y.get(), SUNTRUE), "N_VEnableFusedOps_Serial");
    }
    N_VConst(0.0, y.get());
    mem.reset(CVodeCreate(lmm, c));
    if (!mem) throw std::runtime_error("CVodeCreate failed");
    check(CVodeSetErrHandlerFn(mem.get(), errorHandler, this), "CVodeSetErrHandlerFn");
  }

  /// Loads (t, y0, atol) and initialises CVODE (first use: CVodeInit with `rhs`, user data =
  /// this SolverState object; returns true so that the caller attaches its solvers and then calls
  /// finishFirstStart) or re-initialises it (CVodeReInit; returns false).
  bool load(CVRhsFn rhs, double t, const double* y0, const std::vector<double>& abs_tol) {
    if (abs_tol.size() != static_cast<size_t>(n))
      throw std::invalid_argument("CVODE start: atol has the wrong size");
    error.clear();
    callback_error.clear();
    fatal_callback = false;
    double* yd = N_VGetArrayPointer(y.get());
    double* ad = N_VGetArrayPointer(atol.get());
    for (int i = 0; i < n; ++i) {
      yd[i] = y0[i];
      ad[i] = abs_tol[i];
    }
    if (initialised) {
      check(CVodeReInit(mem.get(), t, y.get()), "CVodeReInit");
      return false;
    }
    check(CVodeInit(mem.get(), rhs, t, y.get()), "CVodeInit");
    check(CVodeSetUserData(mem.get(), this), "CVodeSetUserData");
    return true;
  }

  /// After the solvers are attached on first use: the root functions and the warnings.
  void finishFirstStart(CVRootFn roots) {
    if (n_roots > 0) check(CVodeRootInit(mem.get(), n_roots, roots), "CVodeRootInit");
    check(CVodeSetNoInactiveRootWarn(mem.get()), "CVodeSetNoInactiveRootWarn");
    check(CVodeSetMaxHnilWarns(mem.get(), -1), "CVodeSetMaxHnilWarns");
    initialised = true;
  }

  /// Tolerances, the step budget and CVODE's own initial step, on every start.
  void setTolerances(double rtol, long max_steps) {
    check(CVodeSVtolerances(mem.get(), rtol, atol.get()), "CVodeSVtolerances");
    check(CVodeSetMaxNumSteps(mem.get(), max_steps), "CVodeSetMaxNumSteps");
    check(CVodeSetInitStep(mem.get(), 0.0), "CVodeSetInitStep");
  }

  static void errorHandler(int /*code*/, const char* module, const char* function, char* msg,
                           void* eh_data) {
    static_cast<SolverState*>(eh_data)->error = std::string(module) + "::" + function + ": " + msg;
  }
};

/// The state behind a callback's user data, as the wrapper's own Impl type.
template <typename Impl>
Impl& stateOf(void* user_data) {
  return static_cast<Impl&>(*static_cast<SolverState*>(user_data));
}

/// SUNDIALS callbacks never throw: exceptions are stored and mapped to +1 (recoverable) or -1.
/// (Any state with callback_error and fatal_callback: CVODE's SolverState, ARKODE's ArkState.)
template <typename State, typename F>
int guarded(State& state, F&& body) {
  try {
    return body();
  } catch (const RecoverableOdeError& e) {
    state.callback_error = e.what();
    return 1;
  } catch (const std::exception& e) {
    state.callback_error = e.what();
    state.fatal_callback = true;
    return -1;
  } catch (...) {
    state.callback_error = "unknown exception in a CVODE callback";
    state.fatal_callback = true;
    return -1;
  }
}

}  // namespace dustflow::cvode_detail
