#include "dustflow/engine/grain_batch_integrator.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <mutex>
#include <thread>

#include "dustflow/engine/worker_pool.h"
#include "dustflow/physics/equations_of_motion.h"

namespace dustflow {

GrainBatchIntegrator::GrainBatchIntegrator(const IntegratorConfig& integrator,
                                           const EventsConfig& events)
    : config_(integrator), events_(events) {}
GrainBatchIntegrator::~GrainBatchIntegrator() = default;

namespace {
SolverCounters plus(SolverCounters a, const IntegratorCounters& c) {
  addCounters(a, c);
  return a;
}
}  // namespace

bool GrainBatchIntegrator::integrate(GrainBatchProblem& problem, const IntegrationPlan& plan,
                                     const std::vector<Trajectory*>& trajs,
                                     const std::atomic<bool>* cancel) {
  const int n = problem.blockCount();
  const int m = problem.rootsPerGrain();
  if (static_cast<int>(trajs.size()) != n)
    throw std::invalid_argument("GrainBatchIntegrator: one trajectory per block expected");
  if (!solver_ || solver_->blocks() != n)
    solver_ = std::make_unique<KluBatchIntegrator>(n, 6, problem.rootCount());
  KluBatchIntegrator& solver = *solver_;
  std::vector<double> y(static_cast<size_t>(n) * 6), atol(y.size()), y_tmp(y.size());
  for (int k = 0; k < n; ++k) {
    Trajectory& tr = *trajs[k];
    tr.samples.clear();
    tr.events.clear();
    tr.counters = SolverCounters{};
    const std::vector<double> tol = absoluteTolerances(tr.y0, config_.atol);  // as per grain
    for (int i = 0; i < 6; ++i) {
      y[6 * k + i] = tr.y0[i];
      atol[6 * k + i] = tol[i];
    }
  }
  auto addSample = [&](int k, double ts, const double* yk) {
    trajs[k]->samples.push_back(sampleAt(problem.grain(k).forces(), ts, yk, Method::Bdf));
  };
  double t = 0.0;
  size_t next_break = 0;
  auto nextStop = [&] {
    return next_break < plan.breakpoints.size() ? std::min(plan.breakpoints[next_break], plan.t_end)
                                                : plan.t_end;
  };
  auto batchMaxStep = [&] {
    double h = std::numeric_limits<double>::infinity();
    for (int k = 0; k < n; ++k)
      if (problem.active(k)) h = std::min(h, maxStepFor(config_, &y[6 * k]));
    return h;
  };
  SolverCounters done_segments;  // counters of the solver segments before the current start()
  auto finish = [&](int k, GrainStatus status, const std::string& message) {
    Trajectory& tr = *trajs[k];
    tr.status = status;
    tr.message = message;
    tr.t_end = t;
    tr.counters = plus(done_segments, solver.counters());
    if (tr.samples.empty() || tr.samples.back().t < t) addSample(k, t, &y[6 * k]);
    problem.freeze(k);
  };
  auto finishAll = [&](GrainStatus status, const std::string& message) {
    for (int k = 0; k < n; ++k)
      if (problem.active(k)) finish(k, status, message);
  };
  auto restart = [&](double h0) {
    addCounters(done_segments, solver.counters());
    solver.start(problem, t, y.data(), config_.rtol, atol, config_.max_steps);
    const double hmax = batchMaxStep();
    solver.setMaxStep(hmax);
    solver.setStopTime(std::min(nextStop(), t + hmax));
    if (h0 > 0.0) solver.setInitialStep(std::min(h0, hmax));
  };
  try {
    solver.start(problem, 0.0, y.data(), config_.rtol, atol, config_.max_steps);
    const double hmax = batchMaxStep();
    solver.setMaxStep(hmax);
    solver.setStopTime(std::min(nextStop(), hmax));
  } catch (const std::exception& e) {
    for (int k = 0; k < n; ++k) finish(k, GrainStatus::SolverFailure, e.what());
    return true;
  }
  for (int k = 0; k < n; ++k) addSample(k, 0.0, &y[6 * k]);
  long next_sample = 1, total_steps = 0, tiny_steps = 0;
  double last_close_restart = -1.0;
  try {
    while (problem.activeCount() > 0) {
      if (cancel && cancel->load(std::memory_order_relaxed)) return false;
      const StepResult r = solver.step(plan.t_end);
      if (r.status == StepStatus::RootTooClose && last_close_restart != t) {
        last_close_restart = t;
        restart(0.0);
        continue;
      }
      if (r.status == StepStatus::Failure || r.status == StepStatus::TooMuchWork ||
          r.status == StepStatus::RootTooClose) {
        finishAll(GrainStatus::SolverFailure, solver.lastError());
        break;
      }
      ++total_steps;
      for (double ts = next_sample * plan.cadence; ts <= r.t && ts <= plan.t_end;
           ts = next_sample * plan.cadence) {
        solver.interpolate(ts, y_tmp.data());
        for (int k = 0; k < n; ++k)
          if (problem.active(k)) addSample(k, ts, &y_tmp[6 * k]);
        ++next_sample;
      }
      t = r.t;
      std::copy(solver.state(), solver.state() + y.size(), y.begin());
      bool frozen = false;
      if (r.status == StepStatus::Root) {
        for (int k = 0; k < n; ++k) {
          if (!problem.active(k)) continue;
          for (int j = 0; j < m; ++j) {
            const int dir = r.roots_found[static_cast<size_t>(k) * m + j];
            if (dir == 0 || !problem.active(k)) continue;
            const bool exit_event = (j == kEventRMin && dir < 0) || (j == kEventRMax && dir > 0) ||
                                    (j == kEventZLimit && dir > 0);
            if (j < kEventTauBase && !exit_event) continue;  // re-entry of a boundary: ignore
            Event ev;
            ev.t = t;
            for (int i = 0; i < 6; ++i) ev.y[i] = y[6 * k + i];
            ev.kind = j;
            ev.direction = dir;
            ev.tau_level = j >= kEventTauBase ? events_.tau_levels[j - kEventTauBase]
                                              : std::numeric_limits<double>::quiet_NaN();
            trajs[k]->events.push_back(ev);
            if (exit_event) {
              finish(k, j == kEventRMin   ? GrainStatus::AccretedInward
                        : j == kEventRMax ? GrainStatus::EscapedOutward
                                          : GrainStatus::LeftVertically, "");
              frozen = true;
            } else if (events_.tau_terminal) {
              finish(k, GrainStatus::StoppedAtTau, "");
              frozen = true;
            }
          }
        }
      }
      if (t >= plan.t_end) {
        finishAll(GrainStatus::ReachedEnd, "");
        break;
      }
      if (problem.activeCount() == 0) break;
      if (!(total_steps < config_.max_steps)) {
        finishAll(GrainStatus::MaxSteps,
                  "reached integrator.max_steps = " + std::to_string(config_.max_steps));
        break;
      }
      const double h_last = std::abs(solver.lastStepSize());
      double t_scale = t;
      for (int k = 0; k < n; ++k)
        if (problem.active(k)) {
          const double rho_s = std::max(y[6 * k], 1e-6);
          t_scale = std::max(t_scale, rho_s * std::sqrt(rho_s));  // no pow
        }
      tiny_steps = h_last < GrainIntegrator::kStagnationStep * t_scale ? tiny_steps + 1 : 0;
      if (tiny_steps >= GrainIntegrator::kStagnationCount) {
        std::string msg = "step size collapsed to " + std::to_string(h_last) + " at t = " +
                          std::to_string(t) + " (scaled units, klu-batch)";
        if (!solver.lastCallbackError().empty())
          msg += " [cause: " + solver.lastCallbackError() + "]";
        finishAll(GrainStatus::SolverFailure, msg);
        break;
      }
      const bool at_break = r.status == StepStatus::StopTime && t >= nextStop();
      if (at_break) {
        while (next_break < plan.breakpoints.size() && plan.breakpoints[next_break] <= t)
          ++next_break;
      }
      if (frozen || at_break) {
        // An ended grain changes the RHS of its block (now zero); a breakpoint changes the
        // environment's slope: restart the multistep history there.
        restart(frozen && !at_break ? h_last : 0.0);
        continue;
      }
      const double hmax = batchMaxStep();
      solver.setMaxStep(hmax);
      solver.setStopTime(std::min(nextStop(), t + hmax));
    }
  } catch (const std::exception& e) {
    finishAll(GrainStatus::SolverFailure, e.what());
  }
  return true;
}

size_t integrateGrainBatches(const Config& config, const Environment& env,
                             const IntegrationPlan& plan, std::vector<PreparedGrain>& grains,
                             int threads, const TrajectorySink& sink,
                             const std::atomic<bool>* cancel) {
  const size_t batch = static_cast<size_t>(std::max(1, config.integrator.batch_size));
  const size_t n_batches = (grains.size() + batch - 1) / batch;
  size_t done = 0;
  std::mutex sink_mutex;
  runTasks(n_batches, threads, [&] {
    return [&, integrator = std::make_shared<GrainBatchIntegrator>(config.integrator, config.events)](size_t b) {
      if (cancel && cancel->load()) return false;
      const size_t lo = b * batch, hi = std::min(grains.size(), lo + batch);
      std::vector<GrainForces> forces;
      forces.reserve(hi - lo);
      std::vector<const GrainForces*> fp;
      std::vector<Trajectory*> trajs;
      for (size_t i = lo; i < hi; ++i) {
        forces.push_back(env.forcesFor(config, grains[i].drag_coefficient, grains[i].beta0));
        trajs.push_back(&grains[i].trajectory);
      }
      for (const GrainForces& f : forces) fp.push_back(&f);
      GrainBatchProblem problem(fp, config.events);
      if (!integrator->integrate(problem, plan, trajs, cancel)) return false;
      for (size_t i = lo; i < hi; ++i) {
        Trajectory finished = std::move(grains[i].trajectory);
        std::lock_guard<std::mutex> lock(sink_mutex);
        ++done;
        sink(std::move(finished));
      }
      return true;
    };
  });
  return done;
}

}  // namespace dustflow
