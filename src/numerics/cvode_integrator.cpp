// The only translation unit that talks to SUNDIALS CVODE (6.4 API).
#include "dustflow/numerics/cvode_integrator.h"

#include "cvode_common.h"

#include <cvode/cvode.h>
#include <cvode/cvode_ls.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <cmath>
#include <stdexcept>

namespace dustflow {
struct CvodeIntegrator::Impl {
  // Declaration order matters: the context is declared first so that it is destroyed last.
  cvode_detail::ContextPtr ctx;
  cvode_detail::VectorPtr y, atol;
  cvode_detail::MatrixPtr matrix;
  cvode_detail::LinSolPtr linsol;
  cvode_detail::NonlinSolPtr nonlinsol;
  cvode_detail::CvodePtr mem;
  MultistepMethod method;
  int n;
  int n_roots;
  bool initialised = false;
  OdeSystem* system = nullptr;
  std::string error;           // CVODE's own message (error handler)
  std::string callback_error;  // exception message from our callbacks
  std::vector<double> jac_buffer;

  void check(int flag, const char* call) const { cvode_detail::checkFlag(flag, call, error); }
  static Impl& self(void* user_data) { return *static_cast<Impl*>(user_data); }
};

namespace {

// SUNDIALS callbacks never throw: exceptions are stored and mapped to +1 (recoverable) or -1.
template <typename F>
int guarded(CvodeIntegrator::Impl& impl, F&& body) {
  try {
    return body();
  } catch (const RecoverableOdeError& e) {
    impl.callback_error = e.what();
    return 1;
  } catch (const std::exception& e) {
    impl.callback_error = e.what();
    return -1;
  } catch (...) {
    impl.callback_error = "unknown exception in a CVODE callback";
    return -1;
  }
}

int rhsCallback(realtype t, N_Vector y, N_Vector ydot, void* user_data) {
  auto& impl = CvodeIntegrator::Impl::self(user_data);
  return guarded(impl, [&] {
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
  auto& impl = CvodeIntegrator::Impl::self(user_data);
  return guarded(impl, [&] {
    impl.system->jacobian(t, N_VGetArrayPointer(y), impl.jac_buffer.data());
    double* data = SUNDenseMatrix_Data(jac);  // column-major
    for (int i = 0; i < impl.n; ++i)
      for (int j = 0; j < impl.n; ++j) data[j * impl.n + i] = impl.jac_buffer[i * impl.n + j];
    return 0;
  });
}

int rootCallback(realtype t, N_Vector y, realtype* gout, void* user_data) {
  auto& impl = CvodeIntegrator::Impl::self(user_data);
  return guarded(impl, [&] {
    impl.system->roots(t, N_VGetArrayPointer(y), gout);
    return 0;
  });
}

void errorCallback(int /*code*/, const char* module, const char* function, char* msg,
                   void* eh_data) {
  auto* impl = static_cast<CvodeIntegrator::Impl*>(eh_data);
  impl->error = std::string(module) + "::" + function + ": " + msg;
}

}  // namespace

CvodeIntegrator::CvodeIntegrator(MultistepMethod method, int n, int n_roots)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.method = method;
  m.n = n;
  m.n_roots = n_roots;
  m.jac_buffer.assign(static_cast<size_t>(n) * n, 0.0);
  SUNContext ctx = nullptr;
  if (SUNContext_Create(nullptr, &ctx) != 0) throw std::runtime_error("SUNContext_Create failed");
  m.ctx.reset(ctx);
  m.y.reset(N_VNew_Serial(n, ctx));
  m.atol.reset(N_VNew_Serial(n, ctx));
  if (!m.y || !m.atol) throw std::runtime_error("N_VNew_Serial failed");
  // Fused vector operations: CVODE's Nordsieck predictor, corrector and error test then make
  // one pass per operation instead of a chain of N_VLinearSum calls (the clones CVODE makes of
  // y inherit the setting). For 6 components the call overhead is most of the cost.
  m.check(N_VEnableFusedOps_Serial(m.y.get(), SUNTRUE), "N_VEnableFusedOps_Serial");
  N_VConst(0.0, m.y.get());
  m.mem.reset(CVodeCreate(method == MultistepMethod::Adams ? CV_ADAMS : CV_BDF, ctx));
  if (!m.mem) throw std::runtime_error("CVodeCreate failed");
  m.check(CVodeSetErrHandlerFn(m.mem.get(), errorCallback, &m), "CVodeSetErrHandlerFn");
}

CvodeIntegrator::~CvodeIntegrator() = default;
CvodeIntegrator::CvodeIntegrator(CvodeIntegrator&&) noexcept = default;
CvodeIntegrator& CvodeIntegrator::operator=(CvodeIntegrator&&) noexcept = default;

MultistepMethod CvodeIntegrator::method() const { return impl_->method; }

void CvodeIntegrator::start(OdeSystem& system, double t, const double* y, double rtol,
                            const std::vector<double>& atol, long max_steps) {
  Impl& m = *impl_;
  if (system.size() != m.n || system.rootCount() != m.n_roots) {
    throw std::invalid_argument("CvodeIntegrator::start: system size or root count mismatch");
  }
  m.system = &system;
  m.error.clear();
  m.callback_error.clear();
  double* yd = N_VGetArrayPointer(m.y.get());
  double* ad = N_VGetArrayPointer(m.atol.get());
  for (int i = 0; i < m.n; ++i) {
    yd[i] = y[i];
    ad[i] = atol.at(i);
  }
  void* mem = m.mem.get();
  if (!m.initialised) {
    m.check(CVodeInit(mem, rhsCallback, t, m.y.get()), "CVodeInit");
    m.check(CVodeSetUserData(mem, &m), "CVodeSetUserData");
    if (m.method == MultistepMethod::Bdf) {
      m.matrix.reset(SUNDenseMatrix(m.n, m.n, m.ctx.get()));
      m.linsol.reset(SUNLinSol_Dense(m.y.get(), m.matrix.get(), m.ctx.get()));
      if (!m.matrix || !m.linsol) throw std::runtime_error("SUNDenseMatrix/SUNLinSol_Dense failed");
      m.check(CVodeSetLinearSolver(mem, m.linsol.get(), m.matrix.get()), "CVodeSetLinearSolver");
      m.check(CVodeSetJacFn(mem, jacCallback), "CVodeSetJacFn");
    } else {
      m.nonlinsol.reset(SUNNonlinSol_FixedPoint(m.y.get(), 0, m.ctx.get()));
      if (!m.nonlinsol) throw std::runtime_error("SUNNonlinSol_FixedPoint failed");
      m.check(CVodeSetNonlinearSolver(mem, m.nonlinsol.get()), "CVodeSetNonlinearSolver");
    }
    if (m.n_roots > 0) m.check(CVodeRootInit(mem, m.n_roots, rootCallback), "CVodeRootInit");
    m.check(CVodeSetNoInactiveRootWarn(mem), "CVodeSetNoInactiveRootWarn");
    m.check(CVodeSetMaxHnilWarns(mem, -1), "CVodeSetMaxHnilWarns");
    m.initialised = true;
  } else {
    m.check(CVodeReInit(mem, t, m.y.get()), "CVodeReInit");
  }
  m.check(CVodeSVtolerances(mem, rtol, m.atol.get()), "CVodeSVtolerances");
  m.check(CVodeSetMaxNumSteps(mem, max_steps), "CVodeSetMaxNumSteps");
  m.check(CVodeSetInitStep(mem, 0.0), "CVodeSetInitStep");
}

void CvodeIntegrator::setMaxStep(double hmax) {
  impl_->check(CVodeSetMaxStep(impl_->mem.get(), hmax), "CVodeSetMaxStep");
}
void CvodeIntegrator::setStopTime(double t_stop) {
  impl_->check(CVodeSetStopTime(impl_->mem.get(), t_stop), "CVodeSetStopTime");
}
void CvodeIntegrator::setInitialStep(double h) {
  impl_->check(CVodeSetInitStep(impl_->mem.get(), h), "CVodeSetInitStep");
}

StepResult CvodeIntegrator::step(double t_out) {
  Impl& m = *impl_;
  return cvode_detail::takeStep(m.mem.get(), m.y.get(), t_out, m.n_roots, m.error, m.callback_error,
                                "CVode");
}

void CvodeIntegrator::interpolate(double t, double* y) const {
  cvode_detail::interpolateState(impl_->mem.get(), impl_->ctx.get(), impl_->n, t, y, impl_->error);
}

const double* CvodeIntegrator::state() const { return N_VGetArrayPointer(impl_->y.get()); }

double CvodeIntegrator::lastStepSize() const { return cvode_detail::lastStep(impl_->mem.get(), impl_->error); }
double CvodeIntegrator::nextStepSize() const { return cvode_detail::currentStep(impl_->mem.get(), impl_->error); }

IntegratorCounters CvodeIntegrator::counters() const {
  const Impl& m = *impl_;
  if (!m.initialised) return {};
  return cvode_detail::solverCounters(m.mem.get(), m.method == MultistepMethod::Bdf, m.error);
}

const std::string& CvodeIntegrator::lastError() const { return impl_->error; }
const std::string& CvodeIntegrator::lastCallbackError() const { return impl_->callback_error; }

}  // namespace dustflow
