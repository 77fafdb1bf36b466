// The per-grain ARKODE ARKStep wrapper (SUNDIALS 6.4, ARKODE 5.4): additive IMEX with a direct
// stage solve, and DIRK with Newton and the Eigen 6x6 LU (arkode_integrator.h).
#include "dustflow/numerics/arkode_integrator.h"

#include <arkode/arkode_arkstep.h>
#include <sundials/sundials_nonlinearsolver.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>

#include "cvode_common.h"  // the RAII deleters and guarded()
#include "eigen_dense6.h"

namespace dustflow {
namespace arkode_detail {

using cvode_detail::ContextPtr;
using cvode_detail::LinSolPtr;
using cvode_detail::MatrixPtr;
using cvode_detail::NonlinSolPtr;
using cvode_detail::VectorPtr;

struct ArkodeDeleter {
  void operator()(void* mem) const { ARKStepFree(&mem); }
};
using ArkodePtr = std::unique_ptr<void, ArkodeDeleter>;

/// ARKStepGetReturnFlagName's string, freed (SUNDIALS mallocs it).
std::string returnFlagName(int flag) {
  char* name = ARKStepGetReturnFlagName(flag);
  std::string s = name ? name : "unknown ARKODE flag " + std::to_string(flag);
  std::free(name);
  return s;
}

/// One ARKStep solver with everything it uses. The context is declared first so that it is
/// destroyed last, the ARKODE memory last so that it goes first.
struct ArkState {
  ContextPtr ctx;
  VectorPtr y, atol;
  std::vector<double> dky_data;  // dense output: a serial vector over this buffer, made once
  VectorPtr dky;
  MatrixPtr matrix;
  LinSolPtr linsol;
  NonlinSolPtr nonlinsol;
  ArkodePtr mem;
  OdeSystem* system = nullptr;
  std::vector<double> jac_buffer;  // row-major n x n (DIRK)
  int n = 0, n_roots = 0;
  bool initialised = false;
  long direct_solves = 0;       // ImexAdditive stage solves (one evaluation of μ, w each)
  long direct_solve_fails = 0;  // of which a callback failed
  std::string error;            // ARKODE's own message (error handler)
  std::string callback_error;   // exception message from our callbacks
  bool fatal_callback = false;
  double max_step_set = std::numeric_limits<double>::quiet_NaN();   // [t0], NaN: none cached
  double stop_time_set = std::numeric_limits<double>::quiet_NaN();  // [t0]

  /// Throws for a negative ARKODE return, naming the call, the flag and ARKODE's message.
  void check(int flag, const char* call) const {
    if (flag >= 0) return;
    std::string msg = std::string(call) + " failed: " + returnFlagName(flag);
    if (!error.empty()) msg += ": " + error;
    throw std::runtime_error(msg);
  }
  static void errorHandler(int /*code*/, const char* module, const char* function, char* msg,
                           void* eh_data) {
    static_cast<ArkState*>(eh_data)->error = std::string(module) + "::" + function + ": " + msg;
  }
};

ArkState& stateOf(void* user_data) { return *static_cast<ArkState*>(user_data); }

void checkFinite(const ArkState& s, const double* d, double t) {
  for (int i = 0; i < s.n; ++i) {
    if (!std::isfinite(d[i])) {
      // Fatal: NaN/Inf comes from the environment, not from a too-long trial step.
      throw std::runtime_error("non-finite RHS component " + std::to_string(i) +
                               " at t = " + std::to_string(t) + " (scaled units)");
    }
  }
}

/// The whole right-hand side (DIRK's implicit part).
int fullRhs(realtype t, N_Vector y, N_Vector ydot, void* user_data) {
  ArkState& s = stateOf(user_data);
  return cvode_detail::guarded(s, [&] {
    s.system->rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
    checkFinite(s, N_VGetArrayPointer(ydot), t);
    return 0;
  });
}

/// f_E: everything but the relaxation (ImexAdditive's explicit part).
int explicitRhs(realtype t, N_Vector y, N_Vector ydot, void* user_data) {
  ArkState& s = stateOf(user_data);
  return cvode_detail::guarded(s, [&] {
    s.system->explicitRhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
    checkFinite(s, N_VGetArrayPointer(ydot), t);
    return 0;
  });
}

/// f_I = (0, −μ (v − w)) (ImexAdditive's implicit part).
int relaxationRhs(realtype t, N_Vector y, N_Vector ydot, void* user_data) {
  ArkState& s = stateOf(user_data);
  return cvode_detail::guarded(s, [&] {
    const double* yd = N_VGetArrayPointer(y);
    double* d = N_VGetArrayPointer(ydot);
    const int half = s.n / 2;
    double mu = 0.0, w[16];
    s.system->relaxation(t, yd, mu, w);
    for (int i = 0; i < half; ++i) {
      d[i] = 0.0;
      d[half + i] = -mu * (yd[half + i] - w[i]);
    }
    checkFinite(s, d, t);
    return 0;
  });
}

int jacobian(realtype t, N_Vector y, N_Vector /*fy*/, SUNMatrix jac, void* user_data, N_Vector,
             N_Vector, N_Vector) {
  ArkState& s = stateOf(user_data);
  return cvode_detail::guarded(s, [&] {
    s.system->jacobian(t, N_VGetArrayPointer(y), s.jac_buffer.data());
    double* data = cvode_detail::eigen6MatrixData(jac);  // column-major
    for (int i = 0; i < s.n; ++i)
      for (int j = 0; j < s.n; ++j) data[j * s.n + i] = s.jac_buffer[i * s.n + j];
    return 0;
  });
}

int rootFunctions(realtype t, N_Vector y, realtype* gout, void* user_data) {
  ArkState& s = stateOf(user_data);
  return cvode_detail::guarded(s, [&] {
    s.system->roots(t, N_VGetArrayPointer(y), gout);
    return 0;
  });
}

// ---- the direct stage solver of ImexAdditive (a SUNNonlinearSolver of type ROOTFIND) ----
// ARKStep's stage system is zcor − γ f_I(zpred + zcor) − sdata = 0 (ARKODE guide, "Nonlinear
// solver methods"). With a = zpred + sdata and f_I = (0, −μ(x)(v − w(x))) it is solved exactly:
// zcor_x = sdata_x (so z_x = a_x bitwise as ARKODE forms it), z_v = (a_v + γ μ w)/(1 + γ μ) with
// μ, w at (t, z_x). ARKStepSetDeduceImplicitRhs then takes f_I(z) = (zcor − sdata)/γ: 0 in the
// positions, −μ (z_v − w) in the velocities, without another evaluation.

ArkState& solverOwner(SUNNonlinearSolver nls) { return *static_cast<ArkState*>(nls->content); }

SUNNonlinearSolver_Type directType(SUNNonlinearSolver) { return SUNNONLINEARSOLVER_ROOTFIND; }

/// z from a = zpred + sdata (n <= 32 components).
void solveStage(ArkState& s, realtype t, realtype gamma, const double* zpred,
                const double* sdata, double* zcor) {
  const int n = s.n, half = n / 2;
  double z[32], w[16], mu = 0.0;
  for (int i = 0; i < n; ++i) z[i] = zpred[i] + sdata[i];
  s.system->relaxation(t, z, mu, w);
  if (!(mu >= 0.0) || !std::isfinite(mu))
    throw std::runtime_error("non-finite or negative relaxation rate at t = " + std::to_string(t));
  const double g = gamma * mu;
  for (int i = 0; i < half; ++i) {
    zcor[i] = sdata[i];
    const int k = half + i;
    zcor[k] = (z[k] + g * w[i]) / (1.0 + g) - zpred[k];
  }
}

int directSolve(SUNNonlinearSolver nls, N_Vector /*y0*/, N_Vector ycor, N_Vector /*w*/,
                realtype /*tol*/, booleantype /*callLSetup*/, void* mem) {
  ArkState& s = solverOwner(nls);
  realtype t = 0.0, gamma = 0.0;
  N_Vector zpred = nullptr, z = nullptr, fi = nullptr, sdata = nullptr;
  void* user_data = nullptr;
  if (ARKStepGetNonlinearSystemData(mem, &t, &zpred, &z, &fi, &gamma, &sdata, &user_data) !=
      ARK_SUCCESS)
    return -1;
  ++s.direct_solves;
  const int rc = cvode_detail::guarded(s, [&] {
    solveStage(s, t, gamma, N_VGetArrayPointer(zpred), N_VGetArrayPointer(sdata),
               N_VGetArrayPointer(ycor));
    return 0;
  });
  if (rc == 0) return SUN_NLS_SUCCESS;
  ++s.direct_solve_fails;
  return rc > 0 ? SUN_NLS_CONV_RECVR : -1;  // recoverable: ARKODE retries with a smaller step
}

int directFree(SUNNonlinearSolver nls) {
  nls->content = nullptr;  // the ArkState owns the solver, not the other way round
  SUNNonlinSolFreeEmpty(nls);
  return SUN_NLS_SUCCESS;
}
int directSetSysFn(SUNNonlinearSolver, SUNNonlinSolSysFn) { return SUN_NLS_SUCCESS; }
int directSetConvTest(SUNNonlinearSolver, SUNNonlinSolConvTestFn, void*) {
  return SUN_NLS_SUCCESS;
}
int directSetMaxIters(SUNNonlinearSolver, int) { return SUN_NLS_SUCCESS; }
int directNumIters(SUNNonlinearSolver, long* n) {  // counted in ArkState (counters())
  *n = 0;
  return SUN_NLS_SUCCESS;
}
int directCurIter(SUNNonlinearSolver, int* iter) {
  *iter = 0;
  return SUN_NLS_SUCCESS;
}

SUNNonlinearSolver newDirectStageSolver(ArkState& s) {
  SUNNonlinearSolver nls = SUNNonlinSolNewEmpty(s.ctx.get());
  if (!nls) throw std::runtime_error("SUNNonlinSolNewEmpty failed");
  nls->content = &s;
  nls->ops->gettype = directType;
  nls->ops->solve = directSolve;
  nls->ops->free = directFree;
  nls->ops->setsysfn = directSetSysFn;
  nls->ops->setctestfn = directSetConvTest;
  nls->ops->setmaxiters = directSetMaxIters;
  nls->ops->getnumiters = directNumIters;
  nls->ops->getcuriter = directCurIter;
  nls->ops->getnumconvfails = directNumIters;
  return nls;
}

}  // namespace arkode_detail

namespace {

using arkode_detail::ArkState;

/// The context, the vectors and the ARKStep memory for `method`: six components use the
/// 6-element vector of nvector_fixed6.h, others NVECTOR_SERIAL. The callbacks are given at
/// ARKStepCreate with placeholder initial values; start() loads the real ones (ARKStepReInit).
std::unique_ptr<ArkState> newArkState(RungeKuttaMethod method, int n, int n_roots) {
  if (n < 2 || n % 2 != 0 || n > 32)
    throw std::invalid_argument("ArkodeIntegrator: expected an even size from 2 to 32");
  auto s = std::make_unique<ArkState>();
  s->n = n;
  s->n_roots = n_roots;
  SUNContext c = nullptr;
  if (SUNContext_Create(nullptr, &c) != 0) throw std::runtime_error("SUNContext_Create failed");
  s->ctx.reset(c);
  if (n == cvode_detail::kFixedLength) {
    s->y.reset(cvode_detail::newFixed6Vector(c));
    s->atol.reset(cvode_detail::newFixed6Vector(c));
  } else {
    s->y.reset(N_VNew_Serial(n, c));
    s->atol.reset(N_VNew_Serial(n, c));
  }
  if (!s->y || !s->atol) throw std::runtime_error("creating the ARKODE vectors failed");
  N_VConst(0.0, s->y.get());
  const bool imex = method == RungeKuttaMethod::ImexAdditive;
  s->mem.reset(imex ? ARKStepCreate(arkode_detail::explicitRhs, arkode_detail::relaxationRhs,
                                    0.0, s->y.get(), c)
                    : ARKStepCreate(nullptr, arkode_detail::fullRhs, 0.0, s->y.get(), c));
  if (!s->mem) throw std::runtime_error("ARKStepCreate failed");
  s->check(ARKStepSetErrHandlerFn(s->mem.get(), ArkState::errorHandler, s.get()),
           "ARKStepSetErrHandlerFn");
  s->check(ARKStepSetUserData(s->mem.get(), s.get()), "ARKStepSetUserData");
  return s;
}

/// The solvers and the options that ARKStepReInit keeps, on first use.
void attachSolvers(ArkState& s, RungeKuttaMethod method, int order) {
  void* mem = s.mem.get();
  if (method == RungeKuttaMethod::ImexAdditive) {
    s.nonlinsol.reset(arkode_detail::newDirectStageSolver(s));
    s.check(ARKStepSetNonlinearSolver(mem, s.nonlinsol.get()), "ARKStepSetNonlinearSolver");
    s.check(ARKStepSetDeduceImplicitRhs(mem, SUNTRUE), "ARKStepSetDeduceImplicitRhs");
  } else {
    if (s.n != cvode_detail::kFixedLength)
      throw std::invalid_argument("ArkodeIntegrator: DIRK is implemented for 6 components");
    s.jac_buffer.assign(static_cast<size_t>(s.n) * s.n, 0.0);
    s.matrix.reset(cvode_detail::newEigen6Matrix(s.ctx.get()));
    s.linsol.reset(cvode_detail::newEigen6LinearSolver(s.ctx.get()));
    if (!s.matrix || !s.linsol) throw std::runtime_error("creating the DIRK linear solver failed");
    s.check(ARKStepSetLinearSolver(mem, s.linsol.get(), s.matrix.get()), "ARKStepSetLinearSolver");
    s.check(ARKStepSetJacFn(mem, arkode_detail::jacobian), "ARKStepSetJacFn");
    // The maximum-order predictor (the last step's interpolant): with ARKODE's default
    // (the last solution) the damped-oscillator test's error at rtol 1e-9 was 5.6e-7, with it
    // 1.3e-11 (tests/numerics/arkode_integrator_test.cpp); on problem A at matched accuracy
    // 17 300 RHS evaluations instead of 29 000 (docs/performance.md "Integrator study").
    s.check(ARKStepSetPredictorMethod(mem, 1), "ARKStepSetPredictorMethod");
    // Up to 20 error-test failures per step (ARKODE's default 7): with this predictor the
    // grains at St = 1e-6 and 1e-8 of the stiffness sweep (problem C) failed after 7 at h ~ 1 t0
    // and reach t_end with 20.
    s.check(ARKStepSetMaxErrTestFails(mem, 20), "ARKStepSetMaxErrTestFails");
  }
  if (order > 0) s.check(ARKStepSetOrder(mem, order), "ARKStepSetOrder");
  if (s.n_roots > 0) {
    s.check(ARKStepRootInit(mem, s.n_roots, arkode_detail::rootFunctions), "ARKStepRootInit");
    s.check(ARKStepSetNoInactiveRootWarn(mem), "ARKStepSetNoInactiveRootWarn");
  }
  s.check(ARKStepSetMaxHnilWarns(mem, -1), "ARKStepSetMaxHnilWarns");
  s.initialised = true;
}

}  // namespace

ArkodeIntegrator::ArkodeIntegrator(RungeKuttaMethod method, int n, int n_roots, int order)
    : state_(newArkState(method, n, n_roots)), method_(method), order_(order) {}
ArkodeIntegrator::~ArkodeIntegrator() = default;
ArkodeIntegrator::ArkodeIntegrator(ArkodeIntegrator&&) noexcept = default;
ArkodeIntegrator& ArkodeIntegrator::operator=(ArkodeIntegrator&&) noexcept = default;

void ArkodeIntegrator::start(OdeSystem& system, double t, const double* y, double rtol,
                             const std::vector<double>& atol, long max_steps) {
  ArkState& s = *state_;
  if (system.size() != s.n || system.rootCount() != s.n_roots)
    throw std::invalid_argument("ArkodeIntegrator::start: system size or root count mismatch");
  if (atol.size() != static_cast<size_t>(s.n))
    throw std::invalid_argument("ArkodeIntegrator::start: atol has the wrong size");
  double mu = 0.0, w[16];
  if (method_ == RungeKuttaMethod::ImexAdditive && !system.relaxation(t, y, mu, w))
    throw std::invalid_argument("ark-imex needs a system with a relaxation split (the drag)");
  s.system = &system;
  s.error.clear();
  s.callback_error.clear();
  s.fatal_callback = false;
  s.direct_solves = s.direct_solve_fails = 0;
  double* yd = N_VGetArrayPointer(s.y.get());
  double* ad = N_VGetArrayPointer(s.atol.get());
  std::copy(y, y + s.n, yd);
  std::copy(atol.begin(), atol.end(), ad);
  const bool imex = method_ == RungeKuttaMethod::ImexAdditive;
  s.check(imex ? ARKStepReInit(s.mem.get(), arkode_detail::explicitRhs,
                               arkode_detail::relaxationRhs, t, s.y.get())
               : ARKStepReInit(s.mem.get(), nullptr, arkode_detail::fullRhs, t, s.y.get()),
          "ARKStepReInit");
  if (!s.initialised) attachSolvers(s, method_, order_);
  s.check(ARKStepSVtolerances(s.mem.get(), rtol, s.atol.get()), "ARKStepSVtolerances");
  s.check(ARKStepSetMaxNumSteps(s.mem.get(), max_steps), "ARKStepSetMaxNumSteps");
  s.check(ARKStepSetInitStep(s.mem.get(), 0.0), "ARKStepSetInitStep");
  s.max_step_set = s.stop_time_set = std::numeric_limits<double>::quiet_NaN();
}

// The setters reach ARKODE only when the value changes (they are called after every step);
// ARKStepReInit and a stop-time return clear ARKODE's stop time.
void ArkodeIntegrator::setMaxStep(double hmax) {
  if (hmax == state_->max_step_set) return;
  state_->check(ARKStepSetMaxStep(state_->mem.get(), hmax), "ARKStepSetMaxStep");
  state_->max_step_set = hmax;
}
void ArkodeIntegrator::setStopTime(double t_stop) {
  if (t_stop == state_->stop_time_set) return;
  state_->check(ARKStepSetStopTime(state_->mem.get(), t_stop), "ARKStepSetStopTime");
  state_->stop_time_set = t_stop;
}
void ArkodeIntegrator::setInitialStep(double h) {
  state_->check(ARKStepSetInitStep(state_->mem.get(), h), "ARKStepSetInitStep");
}

namespace {
/// ARKStepEvolve's return flag as a StepStatus (the failure message into s.error).
StepStatus statusOf(ArkState& s, int flag, StepResult& r) {
  if (s.fatal_callback && flag >= 0) {
    s.error = "ARKStep: fatal error in a callback [cause: " + s.callback_error + "]";
    return StepStatus::Failure;
  }
  switch (flag) {
    case ARK_SUCCESS:
      return StepStatus::Step;
    case ARK_TSTOP_RETURN:
      s.stop_time_set = std::numeric_limits<double>::quiet_NaN();  // ARKODE has cleared it
      return StepStatus::StopTime;
    case ARK_ROOT_RETURN:
      r.roots_found.assign(s.n_roots, 0);
      s.check(ARKStepGetRootInfo(s.mem.get(), r.roots_found.data()), "ARKStepGetRootInfo");
      return StepStatus::Root;
    case ARK_TOO_MUCH_WORK:
      if (s.error.empty()) s.error = "ARK_TOO_MUCH_WORK";
      return StepStatus::TooMuchWork;
    default:
      break;
  }
  if (flag == ARK_ILL_INPUT && s.error.find("very near") != std::string::npos)
    return StepStatus::RootTooClose;  // arkRootCheck2
  std::string msg = "ARKStep: " + arkode_detail::returnFlagName(flag);
  if (!s.error.empty()) msg += ": " + s.error;
  if (!s.callback_error.empty()) msg += " [cause: " + s.callback_error + "]";
  s.error = msg;
  return StepStatus::Failure;
}
}  // namespace

StepResult ArkodeIntegrator::step(double t_out) {
  ArkState& s = *state_;
  StepResult r;
  double t_ret = 0.0;
  const int flag = ARKStepEvolve(s.mem.get(), t_out, s.y.get(), &t_ret, ARK_ONE_STEP);
  r.t = t_ret;
  r.status = statusOf(s, flag, r);
  return r;
}

void ArkodeIntegrator::interpolate(double t, double* y) const {
  ArkState& s = *state_;
  cvode_detail::ensureDenseOutput(s);
  s.check(ARKStepGetDky(s.mem.get(), t, 0, s.dky.get()), "ARKStepGetDky");
  std::copy(s.dky_data.begin(), s.dky_data.end(), y);
}

const double* ArkodeIntegrator::state() const { return N_VGetArrayPointer(state_->y.get()); }

double ArkodeIntegrator::lastStepSize() const {
  double h = 0.0;
  state_->check(ARKStepGetLastStep(state_->mem.get(), &h), "ARKStepGetLastStep");
  return h;
}

double ArkodeIntegrator::nextStepSize() const {
  double h = 0.0;
  state_->check(ARKStepGetCurrentStep(state_->mem.get(), &h), "ARKStepGetCurrentStep");
  return h;
}

IntegratorCounters ArkodeIntegrator::counters() const {
  const ArkState& s = *state_;
  IntegratorCounters c;
  if (!s.initialised) return c;
  void* mem = s.mem.get();
  long nfe = 0, nfi = 0;
  s.check(ARKStepGetNumSteps(mem, &c.steps), "ARKStepGetNumSteps");
  s.check(ARKStepGetNumRhsEvals(mem, &nfe, &nfi), "ARKStepGetNumRhsEvals");
  c.rhs_evals = nfe + nfi + s.direct_solves;
  s.check(ARKStepGetNumErrTestFails(mem, &c.error_test_failures), "ARKStepGetNumErrTestFails");
  if (method_ == RungeKuttaMethod::Dirk) {
    s.check(ARKStepGetNumNonlinSolvConvFails(mem, &c.nonlinear_failures),
            "ARKStepGetNumNonlinSolvConvFails");
    s.check(ARKStepGetNumJacEvals(mem, &c.jac_evals), "ARKStepGetNumJacEvals");
  } else {
    c.nonlinear_failures = s.direct_solve_fails;
  }
  return c;
}

const std::string& ArkodeIntegrator::lastError() const { return state_->error; }
const std::string& ArkodeIntegrator::lastCallbackError() const { return state_->callback_error; }

}  // namespace dustflow
