#include "dustflow/engine/grain_integrator.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "dustflow/physics/equations_of_motion.h"

namespace dustflow {

GrainIntegrator::GrainIntegrator(const IntegratorConfig& integrator, const EventsConfig& events,
                                 DenseLinearSolver linear_solver)
    : config_(integrator),
      events_(events),
      adams_(MultistepMethod::Adams, 6, 3 + static_cast<int>(events.tau_levels.size())),
      bdf_(MultistepMethod::Bdf, 6, 3 + static_cast<int>(events.tau_levels.size()),
           linear_solver) {}

Method GrainIntegrator::chooseMethod(Method current, double inverse_stokes) const {
  if (config_.method == MethodChoice::Adams) return Method::Adams;
  if (config_.method == MethodChoice::Bdf) return Method::Bdf;
  if (current == Method::Adams && inverse_stokes > config_.stiffness_threshold) return Method::Bdf;
  if (current == Method::Bdf && inverse_stokes < config_.stiffness_threshold / config_.hysteresis)
    return Method::Adams;
  return current;
}

// h_max bounds the step so that no surface can be skipped: a fraction of the local orbital
// period, and a maximum meridional displacement per step (README "Integrator").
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

void addCounters(SolverCounters& total, const IntegratorCounters& c) {
  total.steps += c.steps;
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
  s.stokes = f.mu > 0.0 ? 1.0 / inverseStokes(y[kRho], f.mu) : std::numeric_limits<double>::infinity();
  s.method = method;
  return s;
}

/// State of one grain's integration in progress.
struct GrainIntegrator::Run {
  GrainProblem& problem;
  const IntegrationPlan& plan;
  Trajectory& traj;
  Method method = Method::Adams;
  double t = 0.0;
  long next_sample = 0;  // index k of the next output time k * cadence
  long steps_since_switch = 0;
  size_t next_break = 0;  // index of the next breakpoint after t
  State6 y{};

  double nextStop() const {
    return next_break < plan.breakpoints.size() ? std::min(plan.breakpoints[next_break], plan.t_end)
                                                : plan.t_end;
  }

  void addSample(double ts, const double* ys) {
    traj.samples.push_back(sampleAt(problem.forces(), ts, ys, method));
  }
};


bool GrainIntegrator::integrate(GrainProblem& problem, const IntegrationPlan& plan,
                                Trajectory& traj, const std::atomic<bool>* cancel) {
  Run run{problem, plan, traj};
  run.y = traj.y0;
  traj.samples.clear();
  traj.events.clear();
  traj.counters = SolverCounters{};
  const std::vector<double> atol = absoluteTolerances(traj.y0, config_.atol);
  const LocalForces f0 = problem.forces().evaluate(run.y[kRho], run.y[kZ], 0.0);
  // The first method: forced, or by the stiffness at the start (no hysteresis yet).
  const bool stiff0 = inverseStokes(run.y[kRho], f0.mu) > config_.stiffness_threshold;
  run.method = config_.method == MethodChoice::Bdf     ? Method::Bdf
               : config_.method == MethodChoice::Adams ? Method::Adams
               : stiff0                                ? Method::Bdf
                                                       : Method::Adams;
  CvodeIntegrator* solver = &solverFor(run.method);
  try {
    solver->start(problem, 0.0, run.y.data(), config_.rtol, atol, config_.max_steps);
    solver->setStopTime(std::min(run.nextStop(), maxStepFor(config_, run.y.data())));
    solver->setMaxStep(maxStepFor(config_, run.y.data()));
  } catch (const std::exception& e) {
    traj.status = GrainStatus::SolverFailure;
    traj.message = e.what();
    traj.t_end = 0.0;
    return true;
  }
  run.addSample(0.0, run.y.data());
  run.next_sample = 1;
  bool done = false;
  long total_steps = 0;
  long tiny_steps = 0;
  double last_close_restart = -1.0;
  double y_tmp[6];
  try {
    while (!done) {
      if (cancel && cancel->load(std::memory_order_relaxed)) return false;
      const StepResult r = solver->step(plan.t_end);
      if (r.status == StepStatus::RootTooClose && last_close_restart != run.t) {
        // A τ surface crossed so slowly that the root function is still zero just after the
        // root: restart here, which deactivates it until it moves away from zero.
        last_close_restart = run.t;
        addCounters(traj.counters, solver->counters());
        solver->start(problem, run.t, run.y.data(), config_.rtol, atol, config_.max_steps);
        solver->setMaxStep(maxStepFor(config_, run.y.data()));
        solver->setStopTime(std::min(run.nextStop(), run.t + maxStepFor(config_, run.y.data())));
        continue;
      }
      if (r.status == StepStatus::Failure || r.status == StepStatus::TooMuchWork ||
          r.status == StepStatus::RootTooClose) {
        traj.status = GrainStatus::SolverFailure;
        traj.message = solver->lastError();
        break;
      }
      ++total_steps;
      ++run.steps_since_switch;
      // Output samples inside this step, at full accuracy from the step's interpolant.
      for (double ts = run.next_sample * plan.cadence; ts <= r.t && ts <= plan.t_end;
           ts = run.next_sample * plan.cadence) {
        solver->interpolate(ts, y_tmp);
        run.addSample(ts, y_tmp);
        ++run.next_sample;
      }
      run.t = r.t;
      const double* y = solver->state();
      for (int i = 0; i < 6; ++i) run.y[i] = y[i];
      if (r.status == StepStatus::Root) {
        for (int k = 0; k < problem.rootCount(); ++k) {
          const int dir = r.roots_found[k];
          if (dir == 0) continue;
          Event ev;
          ev.t = r.t;
          ev.y = run.y;
          ev.kind = k;
          ev.direction = dir;
          ev.tau_level = k >= kEventTauBase ? events_.tau_levels[k - kEventTauBase]
                                            : std::numeric_limits<double>::quiet_NaN();
          const bool exit_event = (k == kEventRMin && dir < 0) || (k == kEventRMax && dir > 0) ||
                                  (k == kEventZLimit && dir > 0);
          if (k < kEventTauBase && !exit_event) continue;  // re-entry of a boundary: ignore
          traj.events.push_back(ev);
          if (exit_event) {
            traj.status = k == kEventRMin   ? GrainStatus::AccretedInward
                          : k == kEventRMax ? GrainStatus::EscapedOutward
                                            : GrainStatus::LeftVertically;
            done = true;
          } else if (events_.tau_terminal) {
            traj.status = GrainStatus::StoppedAtTau;
            done = true;
          }
        }
      }
      if (run.t >= plan.t_end) {
        traj.status = GrainStatus::ReachedEnd;
        done = true;
      } else if (r.status == StepStatus::StopTime && !done && run.t >= run.nextStop()) {
        // A breakpoint of the environment: restart the solver there (P3 eqs. 11-12 kinks),
        // with CVODE's own initial step estimate.
        addCounters(traj.counters, solver->counters());
        while (run.next_break < plan.breakpoints.size() &&
               plan.breakpoints[run.next_break] <= run.t)
          ++run.next_break;
        solver->start(problem, run.t, run.y.data(), config_.rtol, atol, config_.max_steps);
        solver->setStopTime(run.nextStop());
      }
      if (!done && total_steps >= config_.max_steps) {
        traj.status = GrainStatus::MaxSteps;
        traj.message = "reached integrator.max_steps = " + std::to_string(config_.max_steps);
        done = true;
      }
      if (done) break;
      const double h_last = std::abs(solver->lastStepSize());
      const double rho_s = std::max(run.y[kRho], 1e-6);
      const double t_scale = std::max(run.t, rho_s * std::sqrt(rho_s));  // max(t, 1/Ω_K), no pow
      tiny_steps = h_last < kStagnationStep * t_scale ? tiny_steps + 1 : 0;
      if (tiny_steps >= kStagnationCount) {
        traj.status = GrainStatus::SolverFailure;
        traj.message = "step size collapsed to " + std::to_string(h_last) + " at t = " +
                       std::to_string(run.t) + " (scaled units)";
        if (!solver->lastCallbackError().empty())
          traj.message += " [cause: " + solver->lastCallbackError() + "]";
        break;
      }
      // Method switching by the local stiffness 1/St = μ/Ω_K, with hysteresis.
      const double inv_st = problem.latestInverseStokes();
      const Method want = std::isnan(inv_st) ? run.method : chooseMethod(run.method, inv_st);
      if (want != run.method && run.steps_since_switch >= kMinStepsBetweenSwitches) {
        const double h = std::abs(solver->lastStepSize());
        addCounters(traj.counters, solver->counters());
        run.method = want;
        solver = &solverFor(want);
        solver->start(problem, run.t, run.y.data(), config_.rtol, atol, config_.max_steps);
        solver->setStopTime(run.nextStop());
        solver->setInitialStep(h);
        ++traj.counters.switches;
        run.steps_since_switch = 0;
      }
      // h_max for the next step. CVODE applies a lowered h_max only when it changes the step
      // size anyway, so the bound is also enforced through the stop time (CVODE shortens a
      // step that would pass it); a stop short of the next breakpoint just continues.
      const double hmax = maxStepFor(config_, run.y.data());
      solver->setMaxStep(hmax);
      const bool clip = std::abs(solver->nextStepSize()) > hmax;
      solver->setStopTime(clip ? std::min(run.nextStop(), run.t + hmax) : run.nextStop());
    }
  } catch (const std::exception& e) {
    traj.status = GrainStatus::SolverFailure;
    traj.message = e.what();
  }
  addCounters(traj.counters, solver->counters());
  traj.t_end = run.t;
  // The final state closes the trajectory unless it coincides with the last sample.
  if (traj.samples.empty() || traj.samples.back().t < run.t) run.addSample(run.t, run.y.data());
  return true;
}

}  // namespace dustflow
