// integrator.linear_solver = "klu-batch": batch results agree with per-grain results, the
// sparse Jacobian equals the per-grain dense Jacobians exactly, events and limits.
#include <gtest/gtest.h>

#include <cmath>

#include "../support/run_ensemble.h"
#include "dustflow/config/config.h"
#include "dustflow/core/units.h"
#include "dustflow/engine/grain_batch_problem.h"
#include "dustflow/engine/simulation.h"
#include "dustflow/numerics/klu_batch_integrator.h"
#include "dustflow/physics/equations_of_motion.h"

namespace dustflow {
namespace {

// Six rim grains (four of the default scenario and two that leave: one pushed out through
// r_max, one starting high above the rim), on a coarse τ grid to keep the test fast.
const char* kConfig = R"(
[disc]
tau_grid_ns = 301
tau_grid_nr = 2001
[integrator]
rtol = 1e-7
atol = 1e-9
t_end_days = 150.0
[events]
r_max_rstar = 60.0
tau_levels = [0.1, 1.0]
[output]
cadence_days = 10.0
[[grains]]
rho_rstar = 45.0
tau = 0.1
[[grains]]
rho_rstar = 46.5
tau = 0.1
[[grains]]
rho_rstar = 45.0
tau = 1.0
[[grains]]
rho_rstar = 46.5
tau = 1.0
[[grains]]
rho_rstar = 58.0
z_rstar = 10.0
radius_um = 0.5
[[grains]]
rho_rstar = 50.0
tau = 0.3
)";

struct BatchRun {
  Config config;
  std::unique_ptr<UnitSystem> units;
  Environment env;
  explicit BatchRun(const std::vector<std::string>& sets) {
    config = parseConfig(kConfig, "batch_test.toml", sets);
    units = std::make_unique<UnitSystem>(config.star.mass_msun, config.star.radius_rsun);
    env = buildEnvironment(config);
  }
  std::vector<Trajectory> ensemble(int threads = 1) {
    return test::runEnsemble(config, *units, env, prepareGrains(config, *units, env), threads);
  }
};

double scaledDifference(const Trajectory& a, const Trajectory& b) {
  const double rho = a.y0[kRho], v = 1.0 / std::sqrt(rho);
  const double s[6] = {rho, 1.0, rho, v, v / rho, v};
  double d = 0.0;
  for (int i = 0; i < 6; ++i)
    d = std::max(d, std::abs(a.samples.back().y[i] - b.samples.back().y[i]) / s[i]);
  return d;
}

TEST(GrainBatch, AgreesWithPerGrainWithinScaledTolerance) {
  BatchRun dense({"integrator.method=\"bdf\""});
  BatchRun batch({"integrator.linear_solver=\"klu-batch\"", "integrator.batch_size=4"});
  const auto a = dense.ensemble();
  const auto b = batch.ensemble(2);
  ASSERT_EQ(a.size(), b.size());
  const double rtol = dense.config.integrator.rtol;
  for (size_t i = 0; i < a.size(); ++i) {
    SCOPED_TRACE("grain " + std::to_string(i));
    EXPECT_EQ(a[i].status, b[i].status);
    EXPECT_NEAR(a[i].t_end, b[i].t_end, 1e-4 * std::max(1.0, a[i].t_end));
    EXPECT_LT(scaledDifference(a[i], b[i]), 1000 * rtol);
    EXPECT_EQ(a[i].samples.size(), b[i].samples.size());
    ASSERT_EQ(a[i].events.size(), b[i].events.size());
    for (size_t e = 0; e < a[i].events.size(); ++e) {
      EXPECT_EQ(a[i].events[e].kind, b[i].events[e].kind);
      EXPECT_EQ(a[i].events[e].direction, b[i].events[e].direction);
      EXPECT_NEAR(a[i].events[e].t, b[i].events[e].t, 1e-4 * std::max(1.0, a[i].events[e].t));
    }
    EXPECT_EQ(b[i].samples.back().method, Method::Bdf);
  }
  // The set-up exercises an exit event inside a batch.
  EXPECT_EQ(a[4].status, GrainStatus::EscapedOutward);
}

TEST(GrainBatch, SparseJacobianEqualsDensePerGrainJacobians) {
  BatchRun run({});
  auto grains = prepareGrains(run.config, *run.units, run.env);
  std::vector<GrainForces> forces;
  forces.reserve(grains.size());
  std::vector<const GrainForces*> fp;
  std::vector<double> y;
  for (auto& g : grains) {
    forces.push_back(run.env.forcesFor(run.config, g.drag_coefficient, g.beta0));
    y.insert(y.end(), g.trajectory.y0.begin(), g.trajectory.y0.end());
    y[y.size() - 3] += 1e-3;  // non-zero ϱ̇ so that every pattern entry is exercised
  }
  for (auto& f : forces) fp.push_back(&f);
  GrainBatchProblem batch(fp, run.config.events);
  const CsrMatrix m = KluBatchIntegrator::assembleJacobian(batch, 0.0, y.data());
  for (size_t k = 0; k < grains.size(); ++k) {
    GrainProblem single(forces[k], run.config.events);
    double dense[36];
    single.jacobian(0.0, y.data() + 6 * k, dense);
    for (int i = 0; i < 6; ++i) {
      double row[6] = {0};
      const long r = static_cast<long>(6 * k) + i;
      for (long p = m.indptr[r]; p < m.indptr[r + 1]; ++p) {
        ASSERT_GE(m.indices[p], static_cast<long>(6 * k));
        ASSERT_LT(m.indices[p], static_cast<long>(6 * k + 6));
        row[m.indices[p] - 6 * k] = m.data[p];
      }
      for (int j = 0; j < 6; ++j) EXPECT_EQ(row[j], dense[i * 6 + j]) << k << " " << i << " " << j;
    }
  }
}

TEST(GrainBatch, AdamsIsRejected) {
  EXPECT_THROW(parseConfig(kConfig, "batch_test.toml",
                           {"integrator.linear_solver=\"klu-batch\"", "integrator.method=\"adams\""}),
               InputError);
  EXPECT_THROW(parseConfig(kConfig, "batch_test.toml", {"integrator.linear_solver=\"sparse\""}),
               InputError);
}

}  // namespace
}  // namespace dustflow
