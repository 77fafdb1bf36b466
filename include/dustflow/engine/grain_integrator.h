#pragma once
// Integrates one grain with CVODE: Adams or BDF chosen by the local stiffness 1/St = μ/Ω_K
// with hysteresis, output samples by dense output at a fixed cadence, root events, and a
// per-grain status. A worker keeps one Adams and one BDF solver and reuses them per grain;
// with integrator.method = "ark-imex" or "dirk" one ARKODE solver instead (no switching).
#include <atomic>
#include <memory>
#include <string>

#include "dustflow/config/config.h"
#include "dustflow/core/trajectory.h"
#include "dustflow/engine/grain_problem.h"
#include "dustflow/numerics/arkode_integrator.h"
#include "dustflow/numerics/cvode_integrator.h"

namespace dustflow {

struct IntegrationPlan {
  double t_end = 0.0;               // [t0]
  double cadence = 0.0;             // output interval [t0]
  std::vector<double> breakpoints;  // sorted times [t0] the solver must stop at and restart
  std::vector<double> temperature_levels_k;  // residence above these [K] (analysis.*)
};

/// h_max [t0] at state y (docs/ensembles.md): max_step_orbits × the local Keplerian period,
/// and max_step_length_rstar [R*] / the meridional speed. Shared by both integrators.
double maxStepFor(const IntegratorConfig& config, const double* y);

/// The absolute tolerance of each component: atol × its natural scale at the start, (ϱ0, 1 rad,
/// ϱ0, v_K(ϱ0), Ω_K(ϱ0), v_K(ϱ0)) in scaled units (docs/ensembles.md).
std::vector<double> absoluteTolerances(const State6& y0, double atol);

/// Adds one solver segment's counters, integrated with `method`, to a grain's totals.
void addCounters(SolverCounters& total, const IntegratorCounters& c, Method method);

/// The output sample at (t [t0], y): the state with τ and St from `forces` there.
Sample sampleAt(const GrainForces& forces, double t, const double* y, Method method);

// ---- steps shared by GrainIntegrator and GrainBatchIntegrator ----

/// The plan's breakpoints as the integration passes them: the next stop is the next
/// breakpoint after the current time, or t_end.
struct BreakpointCursor {
  const IntegrationPlan* plan = nullptr;
  size_t next = 0;  // index of the next breakpoint after t
  double nextStop() const;
  /// Moves past every breakpoint <= t [t0].
  void passTo(double t);
};

/// Calls sample(ts) for each output time ts = k · cadence (k from next_sample on) inside the
/// step that reached t_reached [t0], and advances next_sample.
template <typename F>
void forEachSampleTime(const IntegrationPlan& plan, long& next_sample, double t_reached,
                       F&& sample) {
  for (double ts = next_sample * plan.cadence; ts <= t_reached && ts <= plan.t_end;
       ts = next_sample * plan.cadence) {
    sample(ts);
    ++next_sample;
  }
}

/// True for a root that ends the grain: r < r_min inward, r > r_max outward, |z|/ϱ beyond its
/// limit, T rising to the sublimation temperature; the re-entries of those boundaries are not
/// events. τ crossings are events, not exits.
bool isExitEvent(int kind, int direction, const EventsConfig& events);
/// True for a τ-level crossing (in either direction).
bool isTauEvent(int kind, const EventsConfig& events);
/// The status of an exit event of `kind`.
GrainStatus exitStatus(int kind, const EventsConfig& events);
/// True when the grain starts at or above events.sublimation_temperature_k (> 0): it ends at
/// t = 0 with status sublimated.
bool startsSublimated(const GrainForces& forces, const State6& y0, const EventsConfig& events);

/// Conditions of a grain at (t [t0], y) for its residence clock.
inline GrainConditions conditionsAt(const GrainForces& forces, double t, const double* y) {
  return forces.conditions(y[kRho], y[kZ], t);
}
/// The Event record of root `kind` crossed in `direction` at (t [t0], y).
Event makeEvent(double t, const double* y, int kind, int direction, const EventsConfig& events);

/// The stalled-step test: steps below kStagnationStep · max(t, ϱ^1.5) (≈ 1/Ω_K [t0]) for
/// kStagnationCount consecutive steps.
struct StagnationCheck {
  long tiny_steps = 0;
  /// Counts the last step of size h_last [t0] at time t [t0] with scale radius rho [R*]
  /// (the largest over a batch); true once the grain has stalled.
  bool stalled(double h_last, double t, double rho_max);
};
/// "step size collapsed to …" with the solver's callback error as the cause, if any.
std::string stagnationMessage(double h_last, double t, const char* where,
                              const std::string& callback_error);

class GrainIntegrator {
 public:
  /// `linear_solver`: BDF's 6x6 solver (the Eigen pair unless measuring against SUNDIALS').
  GrainIntegrator(const IntegratorConfig& integrator, const EventsConfig& events,
                  DenseLinearSolver linear_solver = DenseLinearSolver::Eigen6);

  /// Integrates `problem` from traj.y0 at t = 0 and fills traj's samples, events, status,
  /// end time and counters. Never throws for a solver failure: it becomes the status.
  /// Returns false if `cancel` was raised during the integration (traj is then incomplete).
  bool integrate(GrainProblem& problem, const IntegrationPlan& plan, Trajectory& traj,
                 const std::atomic<bool>* cancel = nullptr);

  /// CVODE's own options for both solvers (default: CVODE's defaults), with
  /// integrator.stability_limit_detection added.
  void setCvodeOptions(const CvodeOptions& options);

  /// Minimum number of steps between two method switches (part of the hysteresis).
  static constexpr long kMinStepsBetweenSwitches = 10;
  /// A grain whose steps stay below kStagnationStep · max(t, 1/Ω_K) for kStagnationCount
  /// consecutive steps has stalled (e.g. against a region where the RHS is not finite).
  static constexpr double kStagnationStep = 1e-12;
  static constexpr long kStagnationCount = 50;

 private:
  struct Run;
  OneStepIntegrator& solverFor(Method m);
  Method chooseMethod(Method current, double inverse_stokes) const;
  Method initialMethod(GrainProblem& problem, const State6& y0) const;

  IntegratorConfig config_;
  EventsConfig events_;
  CvodeIntegrator adams_;
  CvodeIntegrator bdf_;
  std::unique_ptr<ArkodeIntegrator> ark_;  // only with method "ark-imex" or "dirk"
};

}  // namespace dustflow
