#pragma once
// integrator.linear_solver = "klu-batch" (docs/performance.md): integrates batches of
// integrator.batch_size grains, each batch as one block-diagonal CVODE BDF system with a sparse
// KLU solver (KluBatchIntegrator). Supported: every disc model and radiation mode, output
// samples, all events (exits end and freeze that grain, τ crossings are recorded, tau_terminal),
// breakpoints, threads (one batch per worker at a time) and MPI. Differences from the per-grain
// default: BDF throughout (no Adams/BDF switching: method "auto" means BDF, "adams" is an
// InputError); one step size per batch (h_max is the smallest of the batch's grains); each
// grain's counters are those of its batch while it was active; a trajectory depends on its
// batch companions at the level of the tolerances (so on batch_size, on the number of MPI
// ranks, and on --resume), not bitwise.
#include <atomic>
#include <vector>

#include "dustflow/config/config.h"
#include "dustflow/core/trajectory.h"
#include "dustflow/engine/grain_batch_problem.h"
#include "dustflow/engine/grain_integrator.h"
#include "dustflow/engine/simulation.h"

namespace dustflow {

class GrainBatchIntegrator {
 public:
  GrainBatchIntegrator(const IntegratorConfig& integrator, const EventsConfig& events);
  ~GrainBatchIntegrator();

  /// Integrates the batch from each trajectory's y0 at t = 0 (trajs[k] belongs to block k).
  /// Returns false if `cancel` was raised (the trajectories are then incomplete).
  bool integrate(GrainBatchProblem& problem, const IntegrationPlan& plan,
                 const std::vector<Trajectory*>& trajs, const std::atomic<bool>* cancel = nullptr);

 private:
  IntegratorConfig config_;
  EventsConfig events_;
  std::unique_ptr<KluBatchIntegrator> solver_;  // reused while the batch size stays the same
};

/// The "klu-batch" branch of integrateGrains: consecutive grains in batches of batch_size, each
/// worker thread taking the next batch. Same contract as integrateGrains.
size_t integrateGrainBatches(const Config& config, const Environment& env,
                             const IntegrationPlan& plan, std::vector<PreparedGrain>& grains,
                             int threads, const TrajectorySink& sink,
                             const std::atomic<bool>* cancel);

}  // namespace dustflow
