#include "dustflow/engine/grain_batch_integrator.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <mutex>

#include "dustflow/core/thread_pool.h"
#include "dustflow/engine/residence_clock.h"
#include "dustflow/physics/equations_of_motion.h"

namespace dustflow {

GrainBatchIntegrator::GrainBatchIntegrator(const IntegratorConfig& integrator,
                                           const EventsConfig& events)
    : config_(integrator), events_(events) {}
GrainBatchIntegrator::~GrainBatchIntegrator() = default;

namespace {

SolverCounters plus(SolverCounters a, const IntegratorCounters& c) {
  addCounters(a, c, Method::Bdf);  // the batch integrates with BDF only
  return a;
}

/// One batch's integration in progress: each named step of GrainBatchIntegrator::integrate.
struct BatchRun {
  BatchRun(GrainBatchProblem& p, const IntegrationPlan& pl, const std::vector<Trajectory*>& tr,
           const IntegratorConfig& c, const EventsConfig& e, KluBatchIntegrator& s)
      : problem(p), plan(pl), trajs(tr), config(c), events(e), solver(s) {}
  GrainBatchProblem& problem;
  const IntegrationPlan& plan;
  const std::vector<Trajectory*>& trajs;
  const IntegratorConfig& config;
  const EventsConfig& events;
  KluBatchIntegrator& solver;
  int n = problem.blockCount(), m = problem.rootsPerGrain();
  std::vector<double> y = std::vector<double>(static_cast<size_t>(n) * 6);
  std::vector<double> atol = std::vector<double>(y.size()), y_tmp = std::vector<double>(y.size());
  std::vector<double> y_mid = std::vector<double>(y.size()), y_root = std::vector<double>(y.size());
  std::vector<ResidenceClock> clocks;
  double t = 0.0;
  BreakpointCursor breaks{&plan};
  StagnationCheck stagnation;
  SolverCounters done_segments;  // counters of the solver segments before the current start()
  long next_sample = 1, total_steps = 0;
  double last_close_restart = -1.0;

  /// Each grain's start state and per-grain absolute tolerances.
  void load() {
    clocks.assign(static_cast<size_t>(n), ResidenceClock(plan.temperature_levels_k));
    for (int k = 0; k < n; ++k) {
      Trajectory& tr = *trajs[k];
      tr.samples.clear();
      tr.events.clear();
      tr.counters = SolverCounters{};
      const std::vector<double> tol = absoluteTolerances(tr.y0, config.atol);  // as per grain
      for (int i = 0; i < 6; ++i) {
        y[6 * k + i] = tr.y0[i];
        atol[6 * k + i] = tol[i];
      }
    }
  }
  void addSample(int k, double ts, const double* yk) {
    trajs[k]->samples.push_back(sampleAt(problem.grain(k).forces(), ts, yk, Method::Bdf));
  }
  double batchMaxStep() const {
    double h = std::numeric_limits<double>::infinity();
    for (int k = 0; k < n; ++k)
      if (problem.active(k)) h = std::min(h, maxStepFor(config, &y[6 * k]));
    return h;
  }
  void finish(int k, GrainStatus status, const std::string& message) {
    Trajectory& tr = *trajs[k];
    tr.status = status;
    tr.message = message;
    tr.t_end = t;
    tr.counters = plus(done_segments, solver.counters());
    tr.residence = clocks[k].residence();
    if (tr.samples.empty() || tr.samples.back().t < t) addSample(k, t, &y[6 * k]);
    problem.freeze(k);
  }
  void finishAll(GrainStatus status, const std::string& message) {
    for (int k = 0; k < n; ++k)
      if (problem.active(k)) finish(k, status, message);
  }
  /// h_max of the batch, also enforced through the stop time (as per grain).
  void boundNextStep() {
    const double hmax = batchMaxStep();
    solver.setMaxStep(hmax);
    solver.setStopTime(std::min(breaks.nextStop(), t + hmax));
  }
  void start() {
    solver.start(problem, t, y.data(), config.rtol, atol, config.max_steps);
    boundNextStep();
  }
  /// Restarts the multistep history at t (h0 > 0: the initial step, bounded by h_max).
  void restart(double h0) {
    addCounters(done_segments, solver.counters(), Method::Bdf);
    start();
    if (h0 > 0.0) solver.setInitialStep(std::min(h0, batchMaxStep()));
  }

  /// The clocks at t = 0; a grain starting at or above the sublimation temperature ends there.
  void startClocks() {
    for (int k = 0; k < n; ++k) {
      const GrainForces& f = problem.grain(k).forces();
      clocks[k].start(0.0, conditionsAt(f, 0.0, &y[6 * k]));
      if (!startsSublimated(f, trajs[k]->y0, events)) continue;
      trajs[k]->events.push_back(
          makeEvent(0.0, &y[6 * k], sublimationEventKind(events.tau_levels.size()), 1, events));
      finish(k, GrainStatus::Sublimated,
             "the grain temperature at the start is at or above events.sublimation_temperature_k");
    }
  }

  /// Each active grain's residence clock over the step to t_end (the step's interpolant).
  void advanceClocks(double t_end) {
    const double t_mid = 0.5 * (t + t_end);
    solver.interpolate(t_mid, y_mid.data());
    for (int k = 0; k < n; ++k) {
      if (!problem.active(k)) continue;
      const GrainForces& f = problem.grain(k).forces();
      clocks[k].advance(t_mid, conditionsAt(f, t_mid, &y_mid[6 * k]), t_end,
                        conditionsAt(f, t_end, &y[6 * k]), [&](double tc) {
                          solver.interpolate(tc, y_root.data());
                          return conditionsAt(f, tc, &y_root[6 * k]);
                        });
    }
  }

  /// The accepted step: output samples of the active grains inside it, then t, y and the
  /// residence clocks.
  void accept(const StepResult& r) {
    ++total_steps;
    forEachSampleTime(plan, next_sample, r.t, [&](double ts) {
      solver.interpolate(ts, y_tmp.data());
      for (int k = 0; k < n; ++k)
        if (problem.active(k)) addSample(k, ts, &y_tmp[6 * k]);
    });
    std::copy(solver.state(), solver.state() + y.size(), y.begin());
    advanceClocks(r.t);
    t = r.t;
  }

  /// Root events per grain; an exit (or a terminal τ crossing) ends and freezes that grain.
  /// Returns true if a grain was frozen.
  bool recordEvents(const std::vector<int>& roots) {
    bool frozen = false;
    for (int k = 0; k < n; ++k) {
      for (int j = 0; j < m && problem.active(k); ++j) {
        const int dir = roots[static_cast<size_t>(k) * m + j];
        const bool exit_event = isExitEvent(j, dir, events);
        if (dir == 0 || (!isTauEvent(j, events) && !exit_event)) continue;  // re-entry: ignore
        trajs[k]->events.push_back(makeEvent(t, &y[6 * k], j, dir, events));
        if (exit_event || events.tau_terminal) {
          finish(k, exit_event ? exitStatus(j, events) : GrainStatus::StoppedAtTau, "");
          frozen = true;
        }
      }
    }
    return frozen;
  }

  /// End time, step budget or a stalled step: ends the batch (true).
  bool checkEnd() {
    if (t >= plan.t_end) {
      finishAll(GrainStatus::ReachedEnd, "");
      return true;
    }
    if (problem.activeCount() == 0) return true;
    if (!(total_steps < config.max_steps)) {
      finishAll(GrainStatus::MaxSteps,
                "reached integrator.max_steps = " + std::to_string(config.max_steps));
      return true;
    }
    const double h_last = std::abs(solver.lastStepSize());
    double rho_max = 0.0;
    for (int k = 0; k < n; ++k)
      if (problem.active(k)) rho_max = std::max(rho_max, y[6 * k]);
    if (stagnation.stalled(h_last, t, rho_max)) {
      finishAll(GrainStatus::SolverFailure,
                stagnationMessage(h_last, t, ", klu-batch", solver.lastCallbackError()));
      return true;
    }
    return false;
  }

  /// One step and everything after it; false when the batch has ended.
  bool advance() {
    const StepResult r = solver.step(plan.t_end);
    if (r.status == StepStatus::RootTooClose && last_close_restart != t) {
      last_close_restart = t;  // as per grain: restart once there
      restart(0.0);
      return true;
    }
    if (r.status == StepStatus::Failure || r.status == StepStatus::TooMuchWork ||
        r.status == StepStatus::RootTooClose) {
      finishAll(GrainStatus::SolverFailure, solver.lastError());
      return false;
    }
    accept(r);
    const bool frozen = r.status == StepStatus::Root && recordEvents(r.roots_found);
    if (checkEnd()) return false;
    const bool at_break = r.status == StepStatus::StopTime && t >= breaks.nextStop();
    if (at_break) breaks.passTo(t);
    if (frozen || at_break) {
      // An ended grain changes the RHS of its block (now zero); a breakpoint changes the
      // environment's slope: restart the multistep history there.
      restart(frozen && !at_break ? std::abs(solver.lastStepSize()) : 0.0);
    } else {
      boundNextStep();
    }
    return true;
  }
};

}  // namespace

bool GrainBatchIntegrator::integrate(GrainBatchProblem& problem, const IntegrationPlan& plan,
                                     const std::vector<Trajectory*>& trajs,
                                     const std::atomic<bool>* cancel) {
  const int n = problem.blockCount();
  if (static_cast<int>(trajs.size()) != n)
    throw std::invalid_argument("GrainBatchIntegrator: one trajectory per block expected");
  if (!solver_ || solver_->blocks() != n)
    solver_ = std::make_unique<KluBatchIntegrator>(n, 6, problem.rootCount());
  BatchRun run{problem, plan, trajs, config_, events_, *solver_};
  run.load();
  try {
    run.start();
  } catch (const std::exception& e) {
    for (int k = 0; k < n; ++k) run.finish(k, GrainStatus::SolverFailure, e.what());
    return true;
  }
  for (int k = 0; k < n; ++k) run.addSample(k, 0.0, &run.y[6 * k]);
  run.startClocks();
  try {
    while (problem.activeCount() > 0) {
      if (cancel && cancel->load(std::memory_order_relaxed)) return false;
      if (!run.advance()) break;
    }
  } catch (const std::exception& e) {
    run.finishAll(GrainStatus::SolverFailure, e.what());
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
  runTasks(n_batches, threads, [&](int) -> TaskFn {
    return [&, integrator = std::make_shared<GrainBatchIntegrator>(config.integrator,
                                                                   config.events)](size_t b) {
      if (cancel && cancel->load()) return false;
      const size_t lo = b * batch, hi = std::min(grains.size(), lo + batch);
      std::vector<GrainForces> forces;
      forces.reserve(hi - lo);
      std::vector<const GrainForces*> fp;
      std::vector<Trajectory*> trajs;
      for (size_t i = lo; i < hi; ++i) {
        forces.push_back(env.forcesFor(config, grains[i]));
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
