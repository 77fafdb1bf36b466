#include "dustflow/engine/grain_integrator.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "dustflow/engine/residence_clock.h"
#include "dustflow/physics/equations_of_motion.h"

namespace dustflow {

GrainIntegrator::GrainIntegrator(const IntegratorConfig& integrator, const EventsConfig& events,
                                 DenseLinearSolver linear_solver)
    : config_(integrator),
      events_(events),
      adams_(MultistepMethod::Adams, 6, rootCountFor(events)),
      bdf_(MultistepMethod::Bdf, 6, rootCountFor(events), linear_solver) {
  if (config_.stability_limit_detection) setCvodeOptions(CvodeOptions{});
  if (config_.method == MethodChoice::ArkImex || config_.method == MethodChoice::Dirk) {
    const RungeKuttaMethod m = config_.method == MethodChoice::ArkImex
                                   ? RungeKuttaMethod::ImexAdditive
                                   : RungeKuttaMethod::Dirk;
    ark_ = std::make_unique<ArkodeIntegrator>(m, 6, rootCountFor(events), config_.ark_order);
  }
}

OneStepIntegrator& GrainIntegrator::solverFor(Method m) {
  if (m == Method::ArkImex || m == Method::Dirk) return *ark_;
  return m == Method::Adams ? static_cast<OneStepIntegrator&>(adams_) : bdf_;
}

namespace {
/// The fixed method of a MethodChoice other than Auto.
Method fixedMethod(MethodChoice c) {
  switch (c) {
    case MethodChoice::Adams:
      return Method::Adams;
    case MethodChoice::Bdf:
      return Method::Bdf;
    case MethodChoice::ArkImex:
      return Method::ArkImex;
    case MethodChoice::Dirk:
      return Method::Dirk;
    case MethodChoice::Auto:
      break;
  }
  return Method::Adams;
}
}  // namespace

// integrator.stability_limit_detection is added to any options set here.
void GrainIntegrator::setCvodeOptions(const CvodeOptions& options) {
  CvodeOptions o = options;
  o.stability_limit_detection = o.stability_limit_detection || config_.stability_limit_detection;
  adams_.setOptions(o);
  bdf_.setOptions(o);
}

Method GrainIntegrator::chooseMethod(Method current, double inverse_stokes) const {
  if (config_.method != MethodChoice::Auto) return fixedMethod(config_.method);
  if (current == Method::Adams && inverse_stokes > config_.stiffness_threshold) return Method::Bdf;
  if (current == Method::Bdf && inverse_stokes < config_.stiffness_threshold / config_.hysteresis)
    return Method::Adams;
  return current;
}

// h_max bounds the step so that no surface can be skipped: a fraction of the local orbital
// period, and a maximum meridional displacement per step (docs/ensembles.md).
double maxStepFor(const IntegratorConfig& config, const double* y) {
  const double rho = std::max(y[kRho], 1e-6);
  const double period = 2.0 * M_PI * rho * std::sqrt(rho);
  double h = config.max_step_orbits * period;
  const double v = std::hypot(y[kVRho], y[kVZ]);
  if (v > 0.0) h = std::min(h, config.max_step_length_rstar / v);
  return h;
}

std::vector<double> absoluteTolerances(const State6& y0, double atol) {
  const double rho = std::max(y0[kRho], 1e-6);
  const double v = 1.0 / std::sqrt(rho), om = v / rho;
  return {atol * rho, atol, atol * rho, atol * v, atol * om, atol * v};
}

void addCounters(SolverCounters& total, const IntegratorCounters& c, Method method) {
  total.steps += c.steps;
  if (method == Method::Bdf) total.bdf_steps += c.steps;
  total.rhs_evals += c.rhs_evals;
  total.jac_evals += c.jac_evals;
  total.error_test_failures += c.error_test_failures;
  total.nonlinear_failures += c.nonlinear_failures;
}

Sample sampleAt(const GrainForces& forces, double t, const double* y, Method method) {
  Sample s;
  s.t = t;
  for (int i = 0; i < 6; ++i) s.y[i] = y[i];
  const LocalForces f = forces.evaluate(y[kRho], y[kZ], t);
  s.tau = f.tau;
  s.temperature_k = forces.grainTemperature_k(y[kRho], y[kZ], t);
  s.stokes =
      f.mu > 0.0 ? 1.0 / inverseStokes(y[kRho], f.mu) : std::numeric_limits<double>::infinity();
  s.method = method;
  return s;
}

double BreakpointCursor::nextStop() const {
  return next < plan->breakpoints.size() ? std::min(plan->breakpoints[next], plan->t_end)
                                         : plan->t_end;
}

void BreakpointCursor::passTo(double t) {
  while (next < plan->breakpoints.size() && plan->breakpoints[next] <= t) ++next;
}

namespace {
bool isSublimationEvent(int kind, const EventsConfig& events) {
  return events.sublimation_temperature_k > 0.0 &&
         kind == sublimationEventKind(events.tau_levels.size());
}
}  // namespace

bool isExitEvent(int kind, int direction, const EventsConfig& events) {
  return (kind == kEventRMin && direction < 0) || (kind == kEventRMax && direction > 0) ||
         (kind == kEventZLimit && direction > 0) ||
         (isSublimationEvent(kind, events) && direction > 0);
}

bool isTauEvent(int kind, const EventsConfig& events) {
  return kind >= kEventTauBase && kind < sublimationEventKind(events.tau_levels.size());
}

GrainStatus exitStatus(int kind, const EventsConfig& events) {
  if (isSublimationEvent(kind, events)) return GrainStatus::Sublimated;
  return kind == kEventRMin   ? GrainStatus::AccretedInward
         : kind == kEventRMax ? GrainStatus::EscapedOutward
                              : GrainStatus::LeftVertically;
}

bool startsSublimated(const GrainForces& forces, const State6& y0, const EventsConfig& events) {
  return events.sublimation_temperature_k > 0.0 &&
         forces.grainTemperature_k(y0[kRho], y0[kZ], 0.0) >= events.sublimation_temperature_k;
}

Event makeEvent(double t, const double* y, int kind, int direction, const EventsConfig& events) {
  Event ev;
  ev.t = t;
  for (int i = 0; i < 6; ++i) ev.y[i] = y[i];
  ev.kind = kind;
  ev.direction = direction;
  ev.tau_level = isTauEvent(kind, events) ? events.tau_levels[kind - kEventTauBase]
                                          : std::numeric_limits<double>::quiet_NaN();
  return ev;
}

bool StagnationCheck::stalled(double h_last, double t, double rho_max) {
  const double rho = std::max(rho_max, 1e-6);
  const double t_scale = std::max(t, rho * std::sqrt(rho));  // max(t, ϱ^1.5 ≈ 1/Ω_K)
  tiny_steps = h_last < GrainIntegrator::kStagnationStep * t_scale ? tiny_steps + 1 : 0;
  return tiny_steps >= GrainIntegrator::kStagnationCount;
}

std::string stagnationMessage(double h_last, double t, const char* where,
                              const std::string& callback_error) {
  std::string msg = "step size collapsed to " + std::to_string(h_last) +
                    " at t = " + std::to_string(t) + " (scaled units" + where + ")";
  if (!callback_error.empty()) msg += " [cause: " + callback_error + "]";
  return msg;
}

// The first method: forced, or by the stiffness at the start (no hysteresis yet).
Method GrainIntegrator::initialMethod(GrainProblem& problem, const State6& y0) const {
  if (config_.method != MethodChoice::Auto) return fixedMethod(config_.method);
  const LocalForces f0 = problem.forces().evaluate(y0[kRho], y0[kZ], 0.0);
  return inverseStokes(y0[kRho], f0.mu) > config_.stiffness_threshold ? Method::Bdf : Method::Adams;
}

/// One grain's integration in progress: each named step of GrainIntegrator::integrate.
struct GrainIntegrator::Run {
  Run(GrainIntegrator& o, GrainProblem& p, const IntegrationPlan& pl, Trajectory& tr,
      std::vector<double> abs_tol)
      : owner(o), problem(p), plan(pl), traj(tr), atol(std::move(abs_tol)) {}
  GrainIntegrator& owner;
  GrainProblem& problem;
  const IntegrationPlan& plan;
  Trajectory& traj;
  std::vector<double> atol;
  const IntegratorConfig& config = owner.config_;
  Method method = Method::Adams;
  OneStepIntegrator* solver = nullptr;
  BreakpointCursor breaks{&plan};
  StagnationCheck stagnation;
  double t = 0.0;
  long next_sample = 0;  // index k of the next output time k * cadence
  long steps_since_switch = 0, total_steps = 0;
  double last_close_restart = -1.0;
  bool done = false;
  State6 y{};
  ResidenceClock clock{plan.temperature_levels_k};

  void addSample(double ts, const double* ys) {
    traj.samples.push_back(sampleAt(problem.forces(), ts, ys, method));
  }
  void end(GrainStatus status, std::string message = {}) {
    traj.status = status;
    if (!message.empty()) traj.message = std::move(message);
    done = true;
  }
  /// The residence clock at t = 0; a grain starting at or above the sublimation temperature
  /// ends there.
  void startClock() {
    clock.start(0.0, conditionsAt(problem.forces(), 0.0, y.data()));
    if (!startsSublimated(problem.forces(), y, owner.events_)) return;
    traj.events.push_back(makeEvent(0.0, y.data(), sublimationEventKind(owner.events_.tau_levels.size()),
                                    1, owner.events_));
    end(GrainStatus::Sublimated,
        "the grain temperature at the start is at or above events.sublimation_temperature_k");
  }
  /// (Re)starts the current solver at (t, y); the previous segment's counters are kept.
  void restart() {
    addCounters(traj.counters, solver->counters(), method);
    solver->start(problem, t, y.data(), config.rtol, atol, config.max_steps);
  }

  /// The accepted step: output samples inside it (from the step's interpolant), the residence
  /// clock over it, then t and y.
  void accept(const StepResult& r) {
    ++total_steps;
    ++steps_since_switch;
    double y_tmp[6];
    forEachSampleTime(plan, next_sample, r.t, [&](double ts) {
      solver->interpolate(ts, y_tmp);
      addSample(ts, y_tmp);
    });
    const GrainForces& forces = problem.forces();
    const double t_mid = 0.5 * (t + r.t);
    solver->interpolate(t_mid, y_tmp);
    const GrainConditions mid = conditionsAt(forces, t_mid, y_tmp);
    t = r.t;
    const double* ys = solver->state();
    for (int i = 0; i < 6; ++i) y[i] = ys[i];
    clock.advance(t_mid, mid, t, conditionsAt(forces, t, y.data()), [&](double tc) {
      solver->interpolate(tc, y_tmp);
      return conditionsAt(forces, tc, y_tmp);
    });
  }

  /// Root events: τ crossings are recorded (and end the grain with tau_terminal), exits end it.
  void recordEvents(const std::vector<int>& roots) {
    for (int k = 0; k < problem.rootCount(); ++k) {
      const int dir = roots[k];
      const bool exit_event = isExitEvent(k, dir, owner.events_);
      if (dir == 0 || (!isTauEvent(k, owner.events_) && !exit_event)) continue;  // re-entry
      traj.events.push_back(makeEvent(t, y.data(), k, dir, owner.events_));
      if (exit_event)
        end(exitStatus(k, owner.events_));
      else if (owner.events_.tau_terminal)
        end(GrainStatus::StoppedAtTau);
    }
  }

  /// The end time, a breakpoint of the environment (restart there: P3 eqs. 11-12 kinks, with
  /// CVODE's own initial step) or the step budget.
  void checkEndAndBreakpoints(const StepResult& r) {
    if (t >= plan.t_end) {
      end(GrainStatus::ReachedEnd);
    } else if (r.status == StepStatus::StopTime && !done && t >= breaks.nextStop()) {
      breaks.passTo(t);
      restart();
      solver->setStopTime(breaks.nextStop());
    }
    if (!done && total_steps >= config.max_steps)
      end(GrainStatus::MaxSteps,
          "reached integrator.max_steps = " + std::to_string(config.max_steps));
  }

  void checkStagnation() {
    const double h_last = std::abs(solver->lastStepSize());
    if (stagnation.stalled(h_last, t, y[kRho]))
      end(GrainStatus::SolverFailure,
          stagnationMessage(h_last, t, "", solver->lastCallbackError()));
  }

  /// Method switching by the local stiffness 1/St = μ/Ω_K of the latest RHS, with hysteresis.
  void switchMethod() {
    const double inv_st = problem.latestInverseStokes();
    const Method want = std::isnan(inv_st) ? method : owner.chooseMethod(method, inv_st);
    if (want == method || steps_since_switch < kMinStepsBetweenSwitches) return;
    const double h = std::abs(solver->lastStepSize());
    addCounters(traj.counters, solver->counters(), method);
    method = want;
    solver = &owner.solverFor(want);
    solver->start(problem, t, y.data(), config.rtol, atol, config.max_steps);
    solver->setStopTime(breaks.nextStop());
    solver->setInitialStep(h);
    ++traj.counters.switches;
    steps_since_switch = 0;
  }

  /// h_max for the next step. CVODE applies a lowered h_max only when it changes the step size
  /// anyway, so the bound is also enforced through the stop time (CVODE shortens a step that
  /// would pass it); a stop short of the next breakpoint just continues.
  void boundNextStep() {
    const double hmax = maxStepFor(config, y.data());
    solver->setMaxStep(hmax);
    const bool clip = std::abs(solver->nextStepSize()) > hmax;
    solver->setStopTime(clip ? std::min(breaks.nextStop(), t + hmax) : breaks.nextStop());
  }

  /// A τ surface crossed so slowly that the root function is still zero just after the root:
  /// restart here once, which deactivates it until it moves away from zero.
  bool restartAfterCloseRoot(const StepResult& r) {
    if (r.status != StepStatus::RootTooClose || last_close_restart == t) return false;
    last_close_restart = t;
    restart();
    const double hmax = maxStepFor(config, y.data());
    solver->setMaxStep(hmax);
    solver->setStopTime(std::min(breaks.nextStop(), t + hmax));
    return true;
  }

  /// One step and everything after it; false when the grain has ended.
  bool advance() {
    const StepResult r = solver->step(plan.t_end);
    if (restartAfterCloseRoot(r)) return true;
    if (r.status == StepStatus::Failure || r.status == StepStatus::TooMuchWork ||
        r.status == StepStatus::RootTooClose) {
      end(GrainStatus::SolverFailure, solver->lastError());
      return false;
    }
    accept(r);
    if (r.status == StepStatus::Root) recordEvents(r.roots_found);
    checkEndAndBreakpoints(r);
    if (!done) checkStagnation();
    if (done) return false;
    switchMethod();
    boundNextStep();
    return true;
  }
};

bool GrainIntegrator::integrate(GrainProblem& problem, const IntegrationPlan& plan,
                                Trajectory& traj, const std::atomic<bool>* cancel) {
  Run run{*this, problem, plan, traj, absoluteTolerances(traj.y0, config_.atol)};
  run.y = traj.y0;
  traj.samples.clear();
  traj.events.clear();
  traj.counters = SolverCounters{};
  run.method = initialMethod(problem, run.y);
  run.solver = &solverFor(run.method);
  try {
    run.solver->start(problem, 0.0, run.y.data(), config_.rtol, run.atol, config_.max_steps);
    run.solver->setStopTime(std::min(run.breaks.nextStop(), maxStepFor(config_, run.y.data())));
    run.solver->setMaxStep(maxStepFor(config_, run.y.data()));
  } catch (const std::exception& e) {
    traj.status = GrainStatus::SolverFailure;
    traj.message = e.what();
    traj.t_end = 0.0;
    traj.residence = run.clock.residence();
    return true;
  }
  run.addSample(0.0, run.y.data());
  run.next_sample = 1;
  run.startClock();
  try {
    while (!run.done) {
      if (cancel && cancel->load(std::memory_order_relaxed)) return false;
      if (!run.advance()) break;
    }
  } catch (const std::exception& e) {
    traj.status = GrainStatus::SolverFailure;
    traj.message = e.what();
  }
  addCounters(traj.counters, run.solver->counters(), run.method);
  traj.t_end = run.t;
  traj.residence = run.clock.residence();
  // The final state closes the trajectory unless it coincides with the last sample.
  if (traj.samples.empty() || traj.samples.back().t < run.t) run.addSample(run.t, run.y.data());
  return true;
}

}  // namespace dustflow
