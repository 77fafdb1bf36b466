// Google Benchmark micro-benchmarks (docs/performance.md): one RHS and one Jacobian
// evaluation of a rim grain (problem A's first grain, on the τ = 0.1 surface at ϱ = 45 R*),
// with the τ interpolation separated, and one whole grain integration for the overhead.
#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>
#else
#define CALLGRIND_START_INSTRUMENTATION
#define CALLGRIND_STOP_INSTRUMENTATION
#endif
#include <benchmark/benchmark.h>

#include <memory>
#include <string>

#include "dustflow/config/config.h"
#include "dustflow/core/units.h"
#include "dustflow/engine/grain_batch_problem.h"
#include "dustflow/engine/grain_integrator.h"
#include "dustflow/engine/grain_problem.h"
#include "dustflow/engine/simulation.h"
#include "dustflow/numerics/klu_batch_integrator.h"
#include "dustflow/physics/equations_of_motion.h"
#include "dustflow/physics/herbig_ae_disc.h"

using namespace dustflow;

namespace {

struct Fixture {
  Config config;
  std::unique_ptr<UnitSystem> units;
  Environment env;
  std::vector<PreparedGrain> grains;
  std::unique_ptr<GrainForces> forces;
  std::unique_ptr<GrainProblem> problem;
  State6 y{};
};

Fixture& fixture() {
  static Fixture* f = [] {
    auto* x = new Fixture;
    x->config = loadConfig(std::string(DUSTFLOW_SOURCE_DIR) + "/inputs/herbig_ae_rim.toml",
                           {"events.tau_levels=[]", "integrator.t_end_days=1350",
                            "output.cadence_days=1350"});
    x->units = std::make_unique<UnitSystem>(x->config.star.mass_msun, x->config.star.radius_rsun);
    x->env = buildEnvironment(x->config);
    x->grains = prepareGrains(x->config, *x->units, x->env);
    const PreparedGrain& g = x->grains.front();
    x->forces = std::make_unique<GrainForces>(
        x->env.forcesFor(x->config, g.drag_coefficient, g.beta0));
    x->problem = std::make_unique<GrainProblem>(*x->forces, x->config.events);
    x->y = g.trajectory.y0;
    return x;
  }();
  return *f;
}

void BM_Rhs(benchmark::State& state) {  // GrainProblem::rhs: environment + P3 eqs. 6-8
  Fixture& f = fixture();
  double d[6];
  for (auto _ : state) {
    f.problem->rhs(0.0, f.y.data(), d);
    benchmark::DoNotOptimize(d);
  }
}
BENCHMARK(BM_Rhs);

void BM_Jacobian(benchmark::State& state) {  // GrainProblem::jacobian (analytic, 6x6)
  Fixture& f = fixture();
  double j[36];
  for (auto _ : state) {
    f.problem->jacobian(0.0, f.y.data(), j);
    benchmark::DoNotOptimize(j);
  }
}
BENCHMARK(BM_Jacobian);

void BM_TauInterpolation(benchmark::State& state) {  // bicubic τ(r, s) with gradient only
  Fixture& f = fixture();
  const auto& grid = dynamic_cast<const HerbigAeDisc&>(*f.env.disc).tauGrid();
  const double r = std::hypot(f.y[kRho], f.y[kZ]), s = std::abs(f.y[kZ]) / f.y[kRho];
  for (auto _ : state) benchmark::DoNotOptimize(grid.evaluate(r, s));
}
BENCHMARK(BM_TauInterpolation);

void BM_DiscSample(benchmark::State& state) {  // D, τ, T, gravity, gas velocity + gradients
  Fixture& f = fixture();
  for (auto _ : state) benchmark::DoNotOptimize(f.env.disc->sample(f.y[kRho], f.y[kZ], 0.0));
}
BENCHMARK(BM_DiscSample);

void BM_ForcesEvaluate(benchmark::State& state) {  // + μ (eq. 9) and β (eqs. 3-4)
  Fixture& f = fixture();
  for (auto _ : state) benchmark::DoNotOptimize(f.forces->evaluate(f.y[kRho], f.y[kZ], 0.0));
}
BENCHMARK(BM_ForcesEvaluate);

void BM_EquationsOfMotionOnly(benchmark::State& state) {  // the algebra of eqs. 6-8
  Fixture& f = fixture();
  const LocalForces lf = f.forces->evaluate(f.y[kRho], f.y[kZ], 0.0);
  for (auto _ : state) benchmark::DoNotOptimize(equationsOfMotion(f.y, lf));
}
BENCHMARK(BM_EquationsOfMotionOnly);

void BM_JacobianAlgebraOnly(benchmark::State& state) {
  Fixture& f = fixture();
  const LocalForces lf = f.forces->evaluate(f.y[kRho], f.y[kZ], 0.0);
  double j[6][6];
  for (auto _ : state) {
    equationsOfMotionJacobian(f.y, lf, j);
    benchmark::DoNotOptimize(j);
  }
}
BENCHMARK(BM_JacobianAlgebraOnly);

void BM_KluBatchJacobianAssembly(benchmark::State& state) {  // sparse block-diagonal, N grains
  Fixture& f = fixture();
  const int n = static_cast<int>(state.range(0));
  std::vector<const GrainForces*> fp(n, f.forces.get());
  GrainBatchProblem batch(fp, f.config.events);
  std::vector<double> y;
  for (int k = 0; k < n; ++k) y.insert(y.end(), f.y.begin(), f.y.end());
  for (auto _ : state)
    benchmark::DoNotOptimize(KluBatchIntegrator::assembleJacobian(batch, 0.0, y.data()));
  state.SetItemsProcessed(state.iterations() * n);
}
BENCHMARK(BM_KluBatchJacobianAssembly)->Arg(64);

// Whole grain, 20 orbits, as shipped; Arg(1): BDF with SUNDIALS' dense 6x6 pair instead of the
// Eigen one (the measurement behind the default).
void BM_IntegrateOneGrainA(benchmark::State& state) {
  Fixture& f = fixture();
  GrainIntegrator integrator(f.config.integrator, f.config.events,
                             state.range(0) ? DenseLinearSolver::Sundials : DenseLinearSolver::Eigen6);
  IntegrationPlan plan{f.units->daysToScaled(f.config.integrator.t_end_days),
                       f.units->daysToScaled(f.config.output.cadence_days), {}};
  Trajectory tr = f.grains.front().trajectory;
  CALLGRIND_START_INSTRUMENTATION;  // callgrind --instr-atstart=no: count the integrations only
  for (auto _ : state) {
    integrator.integrate(*f.problem, plan, tr);
    benchmark::DoNotOptimize(tr.samples.data());
  }
  CALLGRIND_STOP_INSTRUMENTATION;
  state.counters["steps"] = static_cast<double>(tr.counters.steps);
  state.counters["rhs_evals"] = static_cast<double>(tr.counters.rhs_evals);
  state.counters["jac_evals"] = static_cast<double>(tr.counters.jac_evals);
}
BENCHMARK(BM_IntegrateOneGrainA)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// BDF only (method = "bdf"), the same grain: the linear solver's share is larger.
void BM_IntegrateOneGrainABdf(benchmark::State& state) {
  Fixture& f = fixture();
  IntegratorConfig ic = f.config.integrator;
  ic.method = MethodChoice::Bdf;
  GrainIntegrator integrator(ic, f.config.events,
                             state.range(0) ? DenseLinearSolver::Sundials : DenseLinearSolver::Eigen6);
  IntegrationPlan plan{f.units->daysToScaled(ic.t_end_days),
                       f.units->daysToScaled(f.config.output.cadence_days), {}};
  Trajectory tr = f.grains.front().trajectory;
  CALLGRIND_START_INSTRUMENTATION;  // callgrind --instr-atstart=no: count the integrations only
  for (auto _ : state) {
    integrator.integrate(*f.problem, plan, tr);
    benchmark::DoNotOptimize(tr.samples.data());
  }
  CALLGRIND_STOP_INSTRUMENTATION;
  state.counters["steps"] = static_cast<double>(tr.counters.steps);
}
BENCHMARK(BM_IntegrateOneGrainABdf)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
