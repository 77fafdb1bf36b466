#include "dustflow/engine/grain_integrator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "../support/run_ensemble.h"
#include "dustflow/engine/grain_batch_integrator.h"
#include "dustflow/engine/grain_batch_problem.h"
#include "dustflow/engine/grain_problem.h"
#include "dustflow/engine/simulation.h"
#include "inclined_orbit_env.h"

namespace dustflow {
namespace {

/// Controlled test environment: vertical oscillator gravity -Ω²z (no radial gravity),
/// prescribed μ(z) = μ0 exp(-z²/2H²) (H = 0: constant), gas at rest, and τ = c z².
/// Returns NaN for z above `nan_above` to provoke solver failures.
class TestEnv final : public DiscEnvironment {
 public:
  double omega = 0.0, mu0 = 0.0, h = 0.0, c = 0.0, nan_above = 1e300;
  DiscSample sample(double, double z, double) const override {
    DiscSample s;
    s.gravity[1] = -omega * omega * z;
    s.d_gravity[1][1] = -omega * omega;
    s.prescribes_mu = true;
    const double e = h > 0 ? std::exp(-z * z / (2 * h * h)) : 1.0;
    s.mu = mu0 * e;
    s.d_mu[1] = h > 0 ? -mu0 * e * z / (h * h) : 0.0;
    s.tau = c * z * z;
    s.d_tau[1] = 2 * c * z;
    if (z > nan_above) s.mu = std::nan("");
    return s;
  }
  double tau(double, double z, double) const override { return c * z * z; }
  double dustDensity(double, double) const override { return 1.0; }
};

struct Fixture {
  IntegratorConfig integ;
  EventsConfig events;
  TestEnv env;
  Fixture() {
    integ.rtol = 1e-10;
    integ.atol = 1e-12;
    events.r_min_rstar = 1.0;
    events.r_max_rstar = 1e6;
    events.max_z_over_rho = 10.0;
    events.tau_levels = {};
  }
  Trajectory run(const State6& y0, double t_end, double cadence) {
    GrainForces forces(env, 0.0, 0.0, RadiationMode::Off);
    GrainProblem problem(forces, events);
    GrainIntegrator integrator(integ, events);
    Trajectory t;
    t.y0 = y0;
    integrator.integrate(problem, {t_end, cadence}, t);
    return t;
  }
};

TEST(GrainIntegrator, SamplesAtTheCadenceToFullAccuracy) {
  Fixture f;
  f.env.omega = 0.5;  // undamped oscillator z = z0 cos Ωt
  const Trajectory t = f.run({50.0, 0.0, 1.0, 0.0, 0.0, 0.0}, 40.0, 0.5);
  EXPECT_EQ(t.status, GrainStatus::ReachedEnd);
  ASSERT_EQ(t.samples.size(), 81u);
  for (size_t k = 0; k < t.samples.size(); ++k) {
    const Sample& s = t.samples[k];
    EXPECT_DOUBLE_EQ(s.t, 0.5 * k);
    // CVODE controls the local error; the global error is allowed 100 rtol per orbit.
    EXPECT_NEAR(s.y[kZ], std::cos(0.5 * s.t), 100 * f.integ.rtol * (1 + 0.5 * s.t / (2 * M_PI))) << s.t;
    EXPECT_NEAR(s.y[kRho], 50.0, 1e-12);
  }
  EXPECT_DOUBLE_EQ(t.t_end, 40.0);
  EXPECT_GT(t.counters.steps, 10);
  EXPECT_GT(t.counters.rhs_evals, t.counters.steps);
}

TEST(GrainIntegrator, TauCrossingsAreTimedAndSignedExactly) {
  Fixture f;
  f.env.omega = 1.0;
  f.env.c = 2.0;                 // τ = 2 z²
  f.events.tau_levels = {0.5};   // |z| = 0.5 crossings
  // z = sin t: |z| = 0.5 at t = π/6 (τ up), 5π/6 (down), 7π/6 (up), 11π/6 (down)
  const Trajectory t = f.run({50.0, 0.0, 0.0, 0.0, 0.0, 1.0}, 2 * M_PI - 0.1, 1.0);
  ASSERT_EQ(t.events.size(), 4u);
  const double times[4] = {M_PI / 6, 5 * M_PI / 6, 7 * M_PI / 6, 11 * M_PI / 6};
  const int dirs[4] = {+1, -1, +1, -1};
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(t.events[k].kind, kEventTauBase);
    EXPECT_NEAR(t.events[k].t, times[k], 1e-8 * times[k]) << k;
    EXPECT_EQ(t.events[k].direction, dirs[k]) << k;
    EXPECT_NEAR(std::abs(t.events[k].y[kZ]), 0.5, 1e-8);
    EXPECT_DOUBLE_EQ(t.events[k].tau_level, 0.5);
  }
  EXPECT_EQ(t.status, GrainStatus::ReachedEnd);
}

TEST(GrainIntegrator, TerminalTauEventStopsTheGrain) {
  Fixture f;
  f.env.omega = 1.0;
  f.env.c = 2.0;
  f.events.tau_levels = {0.5};
  f.events.tau_terminal = true;
  const Trajectory t = f.run({50.0, 0.0, 0.0, 0.0, 0.0, 1.0}, 10.0, 1.0);
  EXPECT_EQ(t.status, GrainStatus::StoppedAtTau);
  EXPECT_NEAR(t.t_end, M_PI / 6, 1e-8);
  EXPECT_NEAR(t.samples.back().t, M_PI / 6, 1e-8);  // the trajectory ends at the event
}

TEST(GrainIntegrator, LeavingTheDomainVerticallyEndsWithStatus) {
  Fixture f;  // free flight upward at v_z = 1 from z = 0 at ϱ = 2: |z|/ϱ = 0.5 at t = 1
  f.events.max_z_over_rho = 0.5;
  const Trajectory t = f.run({2.0, 0.0, 0.0, 0.0, 0.0, 1.0}, 10.0, 0.25);
  EXPECT_EQ(t.status, GrainStatus::LeftVertically);
  EXPECT_NEAR(t.t_end, 1.0, 1e-8);
  ASSERT_EQ(t.events.size(), 1u);
  EXPECT_EQ(t.events[0].kind, kEventZLimit);
  EXPECT_EQ(t.events[0].direction, +1);
}

TEST(GrainIntegrator, EscapeAndAccretionThroughSphericalBoundaries) {
  Fixture f;
  f.events.r_min_rstar = 40.0;
  f.events.r_max_rstar = 60.0;
  // Radial free flight (no gravity, no drag): ϱ = 50 + v t.
  Trajectory out = f.run({50.0, 0.0, 0.0, 1.0, 0.0, 0.0}, 100.0, 1.0);
  EXPECT_EQ(out.status, GrainStatus::EscapedOutward);
  EXPECT_NEAR(out.t_end, 10.0, 1e-7);
  Trajectory in = f.run({50.0, 0.0, 0.0, -2.0, 0.0, 0.0}, 100.0, 1.0);
  EXPECT_EQ(in.status, GrainStatus::AccretedInward);
  EXPECT_NEAR(in.t_end, 5.0, 1e-7);
  EXPECT_EQ(in.events.back().kind, kEventRMin);
  EXPECT_EQ(in.events.back().direction, -1);
}

// h_max (docs/ensembles.md): where the error control alone would take a few huge steps, every
// step stays within max_step_orbits of the local period and within max_step_length_rstar of
// meridional displacement, also after h_max has been lowered mid-run (CVODE alone applies a
// lowered h_max only when it changes the step size; the stop time enforces it).
TEST(GrainIntegrator, EveryStepRespectsTheMaximumStep) {
  const double period = 2 * M_PI * 50.0 * std::sqrt(50.0);  // at ϱ = 50 R* [t0]
  auto steps = [](Fixture& f, const State6& y0, double t_end) {
    const Trajectory t = f.run(y0, t_end, t_end);
    EXPECT_EQ(t.status, GrainStatus::ReachedEnd);
    return t.counters.steps;
  };
  // At rest in stiff gas (μ = 100 Ω_K, no forces): the exact solution is constant.
  for (double orbits : {0.05, 0.25, 1.0}) {
    Fixture f;
    f.env.mu0 = 100.0 / std::pow(50.0, 1.5);
    f.integ.max_step_orbits = orbits;
    const long n = steps(f, {50.0, 0.0, 0.0, 0.0, 0.0, 0.0}, 10 * period);
    EXPECT_GE(n, static_cast<long>(std::floor(10 / orbits))) << orbits;
    EXPECT_LE(n, static_cast<long>(std::floor(10 / orbits)) + 30) << orbits;  // + the start-up
  }
  Fixture free_run;
  free_run.env.mu0 = 100.0 / std::pow(50.0, 1.5);
  free_run.integ.max_step_orbits = 1e6;
  EXPECT_LT(steps(free_run, {50.0, 0.0, 0.0, 0.0, 0.0, 0.0}, 10 * period), 40);
  // Displacement bound: radial free flight at 0.01 R*/t0 over 1000 t0 moves 10 R*, so steps of at
  // most 0.05 R* need >= 200 steps.
  Fixture f;
  f.integ.max_step_orbits = 1e6;
  f.integ.max_step_length_rstar = 0.05;
  EXPECT_GE(steps(f, {50.0, 0.0, 0.0, 0.01, 0.0, 0.0}, 1000.0), 200);
  // h_max falling during the run: released from rest at z = 10 R* in a slow oscillator
  // (Ω = 10^-3 / t0), the grain speeds up and falls 10 R* to the midplane in a quarter period,
  // so the displacement bound tightens as it goes; steps <= 0.05 R* need >= 200 steps.
  Fixture g;
  g.integ.rtol = 1e-6;  // loose, so that the error control alone would take far fewer
  g.integ.atol = 1e-8;
  g.integ.max_step_orbits = 1e6;
  g.integ.max_step_length_rstar = 0.05;
  g.env.omega = 1e-3;
  g.events.max_z_over_rho = 1e3;
  EXPECT_GE(steps(g, {50.0, 0.0, 10.0, 0.0, 0.0, 0.0}, 0.5 * M_PI / g.env.omega), 200);
  g.integ.max_step_length_rstar = 1e6;
  EXPECT_LT(steps(g, {50.0, 0.0, 10.0, 0.0, 0.0, 0.0}, 0.5 * M_PI / g.env.omega), 100);
}

TEST(GrainIntegrator, MaxStepsIsAStatusNotAnException) {
  Fixture f;
  f.env.omega = 1.0;
  f.integ.max_steps = 5;
  const Trajectory t = f.run({50.0, 0.0, 1.0, 0.0, 0.0, 0.0}, 100.0, 1.0);
  EXPECT_EQ(t.status, GrainStatus::MaxSteps);
  EXPECT_NE(t.message.find("max_steps"), std::string::npos);
  EXPECT_LT(t.t_end, 100.0);
}

TEST(GrainIntegrator, NanInTheEnvironmentIsASolverFailureWithMessage) {
  Fixture f;
  f.env.nan_above = 0.5;
  f.env.mu0 = 1.0;
  const Trajectory t = f.run({50.0, 0.0, 0.0, 0.0, 0.0, 1.0}, 100.0, 0.1);
  EXPECT_EQ(t.status, GrainStatus::SolverFailure);
  EXPECT_FALSE(t.message.empty());
  EXPECT_NE(t.message.find("non-finite"), std::string::npos) << t.message;
  EXPECT_LT(t.t_end, std::log(2.0));  // z = 1 - e^-t reaches 0.5 at t = ln 2
  EXPECT_GT(t.t_end, 0.3);            // the last good state is kept
  EXPECT_LE(t.samples.back().y[kZ], 0.5 + 1e-6);
}

/// The largest sample error of the damped vertical oscillator z'' = −Ω² z − μ ż (Ω = 1,
/// μ = 0.5, z0 = 1) integrated with `method` at `rtol` (atol = rtol/100), over 40 t0.
double dampedOscillatorError(MethodChoice method, double rtol, Method& used, long& switches) {
  Fixture f;
  f.env.omega = 1.0;
  f.env.mu0 = 0.5;
  f.integ.method = method;
  f.integ.rtol = rtol;
  f.integ.atol = rtol * 1e-2;
  const Trajectory t = f.run({50.0, 0.0, 1.0, 0.0, 0.0, 0.0}, 40.0, 0.5);
  EXPECT_EQ(t.status, GrainStatus::ReachedEnd) << t.message;
  EXPECT_EQ(t.samples.size(), 81u);
  const double a = 0.25, wd = std::sqrt(1.0 - a * a);
  double e = 0.0;
  for (const Sample& s : t.samples) {
    const double z = std::exp(-a * s.t) * (std::cos(wd * s.t) + a / wd * std::sin(wd * s.t));
    e = std::max(e, std::abs(s.y[kZ] - z));
  }
  used = t.samples.back().method;
  switches = t.counters.switches;
  return e;
}

// The ARKODE methods through the grain loop (dense output at the cadence, h_max, stop times):
// at rtol 1e-6 the samples are within 1e-4 of the closed form, at rtol 1e-9 within 1e-7 and
// at least 30x closer; no method switch, and the samples name the method.
TEST(GrainIntegrator, ArkodeMethodsFollowTheDampedOscillatorAtTheStatedTolerance) {
  const std::pair<MethodChoice, Method> methods[] = {{MethodChoice::ArkImex, Method::ArkImex},
                                                     {MethodChoice::Dirk, Method::Dirk}};
  for (const auto& [choice, expected] : methods) {
    Method used = Method::Adams;
    long switches = -1;
    const double loose = dampedOscillatorError(choice, 1e-6, used, switches);
    const double tight = dampedOscillatorError(choice, 1e-9, used, switches);
    EXPECT_LT(loose, 1e-4) << toString(choice);
    EXPECT_LT(tight, 1e-7) << toString(choice);
    EXPECT_LT(tight, loose / 30.0) << toString(choice) << ": " << loose << " -> " << tight;
    EXPECT_EQ(used, expected);
    EXPECT_EQ(switches, 0);
  }
}

// integrator.stability_limit_detection reaches CVODE's BDF solver: a lightly damped fast
// oscillation (Ω = 10, μ = 0.1) whose amplitude stays below the absolute tolerance, so that the
// step is limited by BDF's stability near the imaginary axis rather than by the error; the
// step count changes with the detection on, and both runs stay below the tolerance scale.
TEST(GrainIntegrator, StabilityLimitDetectionReachesTheBdfSolver) {
  auto run = [](bool detect) {
    Fixture f;
    f.env.omega = 10.0;
    f.env.mu0 = 0.1;
    f.integ.method = MethodChoice::Bdf;
    f.integ.rtol = 1e-6;
    f.integ.atol = 1e-8;  // [ϱ0] for z: 5e-7 R*
    f.integ.stability_limit_detection = detect;
    return f.run({50.0, 0.0, 1e-7, 0.0, 0.0, 0.0}, 40.0, 0.5);
  };
  const Trajectory off = run(false), on = run(true);
  ASSERT_EQ(on.status, GrainStatus::ReachedEnd) << on.message;
  EXPECT_NE(on.counters.steps, off.counters.steps);
  for (const Sample& s : on.samples) EXPECT_LT(std::abs(s.y[kZ]), 5e-7) << s.t;
}

// Settling from a weakly coupled height into the stiff midplane: Adams, then BDF; the result
// agrees with a tight BDF-only reference and the hysteresis keeps the switch count small.
TEST(GrainIntegrator, SwitchesMethodWithStiffnessAndAgreesWithBdfReference) {
  Fixture f;
  f.env.omega = 1.0;  // Ω_K is evaluated as ϱ^-3/2 for 1/St; use ϱ = 1 so Ω_K = Ω
  f.env.mu0 = 1e4;
  f.env.h = 1.0;      // μ/Ω: 1e4 at z = 0, ~0.2 at z = 4.6
  f.events.max_z_over_rho = 100.0;
  f.events.r_min_rstar = 0.5;
  f.integ.rtol = 1e-8;
  const State6 y0{1.0, 0.0, 5.0, 0.0, 0.0, 0.0};
  const Trajectory t = f.run(y0, 200.0, 1.0);
  EXPECT_EQ(t.status, GrainStatus::ReachedEnd) << t.message;
  EXPECT_GE(t.counters.switches, 1);
  EXPECT_LE(t.counters.switches, 3);
  EXPECT_GT(t.counters.bdf_steps, 0);  // the settled, stiff part is stepped with BDF
  EXPECT_LT(t.counters.bdf_steps, t.counters.steps);
  EXPECT_EQ(t.samples.front().method, Method::Adams);
  EXPECT_EQ(t.samples.back().method, Method::Bdf);
  Fixture ref;
  ref.env = f.env;
  ref.events = f.events;
  ref.integ.method = MethodChoice::Bdf;
  ref.integ.rtol = 1e-11;
  ref.integ.atol = 1e-13;
  const Trajectory r = ref.run(y0, 200.0, 1.0);
  ASSERT_EQ(r.samples.size(), t.samples.size());
  EXPECT_EQ(r.counters.switches, 0);
  EXPECT_EQ(r.counters.bdf_steps, r.counters.steps);
  for (size_t k = 0; k < t.samples.size(); ++k) {
    EXPECT_NEAR(t.samples[k].y[kZ], r.samples[k].y[kZ], 1e3 * f.integ.rtol * 5.0) << k;
  }
}

TEST(Ensemble, OneFailingGrainDoesNotStopTheOthers) {
  Config config;
  config.integrator.rtol = 1e-8;
  config.events.r_min_rstar = 1.0;
  config.events.r_max_rstar = 1e6;
  config.events.max_z_over_rho = 10.0;
  config.events.tau_levels = {};
  config.integrator.t_end_days = 1.0;
  config.output.cadence_days = 0.1;
  auto env_disc = std::make_unique<TestEnv>();
  env_disc->omega = 1e-3;
  env_disc->nan_above = 0.5;
  Environment env{std::move(env_disc), nullptr};
  const UnitSystem units(2.0, 2.0);
  std::vector<PreparedGrain> grains(3);
  grains[0].trajectory.y0 = {50.0, 0.0, 0.1, 0.0, 0.0, 0.0};
  grains[1].trajectory.y0 = {50.0, 0.0, 0.0, 0.0, 0.0, 0.1};  // flies into the NaN region
  grains[2].trajectory.y0 = {50.0, 0.0, -0.1, 0.0, 0.0, 0.0};
  for (int i = 0; i < 3; ++i) grains[i].trajectory.id = i;
  const auto out = test::runEnsemble(config, units, env, std::move(grains), 2);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[0].status, GrainStatus::ReachedEnd);
  EXPECT_EQ(out[1].status, GrainStatus::SolverFailure) << out[1].message << " t=" << out[1].t_end << " steps " << out[1].counters.steps << " z " << out[1].samples.back().y[kZ];
  EXPECT_EQ(out[2].status, GrainStatus::ReachedEnd);
  EXPECT_EQ(out[0].id, 0);
  EXPECT_EQ(out[2].id, 2);
  // Grains 0 and 2 are mirror images: identical up to the sign of z.
  ASSERT_EQ(out[0].samples.size(), out[2].samples.size());
  EXPECT_DOUBLE_EQ(out[0].samples.back().y[kZ], -out[2].samples.back().y[kZ]);
}

}  // namespace
}  // namespace dustflow

namespace dustflow {
namespace {

/// Drag that switches on at t_on (a kink in time, like a snapshot boundary), with that time
/// declared as a breakpoint.
class SwitchOnEnv final : public DiscEnvironment {
 public:
  double t_on = 1.3, mu = 5.0;
  mutable std::vector<double> calls;  // times the fields were evaluated at
  DiscSample sample(double, double, double t) const override {
    calls.push_back(t);
    DiscSample s;
    s.prescribes_mu = true;
    s.mu = t < t_on ? 0.0 : mu;
    return s;
  }
  double tau(double, double, double) const override { return 0.0; }
  double dustDensity(double, double) const override { return 1.0; }
  std::vector<double> breakpoints() const override { return {t_on}; }
};

TEST(GrainIntegrator, StopsAtEnvironmentBreakpoints) {
  SwitchOnEnv env;
  IntegratorConfig integ;
  integ.rtol = 1e-10;
  integ.atol = 1e-12;
  integ.method = MethodChoice::Bdf;
  EventsConfig events;
  events.r_min_rstar = 1.0;
  events.r_max_rstar = 1e6;
  events.max_z_over_rho = 1e3;
  events.tau_levels = {};
  GrainForces forces(env, 0.0, 0.0, RadiationMode::Off);
  GrainProblem problem(forces, events);
  GrainIntegrator integrator(integ, events);
  Trajectory t;
  t.y0 = {50.0, 0.0, 0.0, 0.0, 0.0, 1.0};
  // The first evaluation beyond t_on must come after an evaluation exactly at t_on: no step
  // straddles the breakpoint. (Without the breakpoint the solver steps across it blindly.)
  auto firstBeyondFollowsStop = [&] {
    for (size_t k = 0; k < env.calls.size(); ++k) {
      if (env.calls[k] > env.t_on) {
        for (size_t j = 0; j < k; ++j)
          if (env.calls[j] == env.t_on) return true;
        return false;
      }
    }
    return false;
  };
  integrator.integrate(problem, {4.0, 0.1, {}}, t);
  EXPECT_FALSE(firstBeyondFollowsStop());
  env.calls.clear();
  integrator.integrate(problem, {4.0, 0.1, env.breakpoints()}, t);
  ASSERT_EQ(t.status, GrainStatus::ReachedEnd) << t.message;
  EXPECT_TRUE(firstBeyondFollowsStop());
  for (const Sample& s : t.samples) {
    // z = t before t_on; then v = e^{-μ(t - t_on)}, z = t_on + (1 - e^{-μ(t - t_on)})/μ.
    const double dt = s.t - env.t_on;
    const double z = s.t <= env.t_on ? s.t : env.t_on + (1 - std::exp(-env.mu * dt)) / env.mu;
    EXPECT_NEAR(s.y[kZ], z, 1e-7) << s.t;
  }
}

}  // namespace
}  // namespace dustflow

namespace dustflow {
namespace {

// Sublimation on an analytic temperature profile: a grain on an inclined circular orbit through
// T = T0 (1 + A z/r) has T(t) = T0 (1 + A sin i sin Ωt), so T first reaches
// T_sub = T0 (1 + 0.6 A sin i) at t = asin(0.6)/Ω.
struct SublimationCase {
  InclinedOrbitEnv env;
  IntegratorConfig integ;
  EventsConfig events;
  double r0 = 50.0, incl = M_PI / 6, omega = std::pow(50.0, -1.5);
  double t_cross = std::asin(0.6) / omega;
  SublimationCase() {
    integ.rtol = 1e-9;
    integ.atol = 1e-11;
    events.r_min_rstar = 1.0;
    events.r_max_rstar = 1e4;
    events.max_z_over_rho = 10.0;
    events.tau_levels = {0.5};  // the sublimation root follows the τ roots
    events.sublimation_temperature_k = env.t0_k * (1.0 + 0.6 * env.a * std::sin(incl));
  }
  Trajectory run(const State6& y0) {
    GrainForces forces(env, 0.0, 0.0, RadiationMode::Off);
    GrainProblem problem(forces, events);
    GrainIntegrator integrator(integ, events);
    Trajectory t;
    t.y0 = y0;
    integrator.integrate(problem, {10.0 * t_cross, t_cross / 7.0}, t);
    return t;
  }
};

TEST(GrainIntegrator, SublimatesWhenTheTemperatureReachesTheEventLevel) {
  SublimationCase c;
  const Trajectory t = c.run(inclinedCircularOrbit(c.r0, c.incl));
  ASSERT_EQ(t.status, GrainStatus::Sublimated);
  // The phase error of the orbit is ~ rtol per orbit; the crossing is well inside the first.
  EXPECT_NEAR(t.t_end, c.t_cross, 100.0 * c.integ.rtol * 2.0 * M_PI / c.omega);
  ASSERT_FALSE(t.events.empty());
  const Event& e = t.events.back();
  EXPECT_EQ(e.kind, sublimationEventKind(c.events.tau_levels.size()));
  EXPECT_EQ(e.direction, 1);
  EXPECT_TRUE(std::isnan(e.tau_level));
  EXPECT_NEAR(t.samples.back().temperature_k, c.events.sublimation_temperature_k,
              1e3 * c.integ.rtol * c.env.t0_k);
  EXPECT_STREQ(statusName(t.status), "sublimated");
}

TEST(GrainIntegrator, SublimationCrossingTimeIsWithinTheToleranceAtEachTolerance) {
  for (double rtol : {1e-5, 1e-7, 1e-9}) {
    SublimationCase c;
    c.integ.rtol = rtol;
    c.integ.atol = rtol * 1e-2;
    const Trajectory t = c.run(inclinedCircularOrbit(c.r0, c.incl));
    ASSERT_EQ(t.status, GrainStatus::Sublimated);
    const double error = std::abs(t.t_end - c.t_cross);
    EXPECT_LT(error, 100.0 * rtol * 2.0 * M_PI / c.omega) << rtol;
  }
}

TEST(GrainIntegrator, AGrainStartingAboveTheSublimationTemperatureEndsAtOnce) {
  SublimationCase c;
  c.events.sublimation_temperature_k = 0.99 * c.env.t0_k;  // T(0) = T0
  const Trajectory t = c.run(inclinedCircularOrbit(c.r0, c.incl));
  EXPECT_EQ(t.status, GrainStatus::Sublimated);
  EXPECT_EQ(t.t_end, 0.0);
  ASSERT_EQ(t.events.size(), 1u);
  EXPECT_EQ(t.events[0].kind, sublimationEventKind(1));
  EXPECT_EQ(t.samples.size(), 1u);
}

TEST(GrainIntegrator, WithoutTheEventLevelTheGrainDoesNotSublimate) {
  SublimationCase c;
  c.events.sublimation_temperature_k = 0.0;
  const Trajectory t = c.run(inclinedCircularOrbit(c.r0, c.incl));
  EXPECT_EQ(t.status, GrainStatus::ReachedEnd);
}

TEST(GrainBatchIntegrator, SublimatesOneGrainWhileTheOthersGoOn) {
  SublimationCase c;
  GrainForces forces(c.env, 0.0, 0.0, RadiationMode::Off);
  GrainBatchProblem problem({&forces, &forces}, c.events);
  GrainBatchIntegrator integrator(c.integ, c.events);
  std::vector<Trajectory> ts(2);
  ts[0].y0 = inclinedCircularOrbit(c.r0, c.incl);
  ts[1].y0 = inclinedCircularOrbit(c.r0, 0.0);  // in the midplane: T = T0 throughout
  integrator.integrate(problem, {3.0 * c.t_cross, c.t_cross / 7.0}, {&ts[0], &ts[1]});
  EXPECT_EQ(ts[0].status, GrainStatus::Sublimated);
  EXPECT_NEAR(ts[0].t_end, c.t_cross, 100.0 * c.integ.rtol * 2.0 * M_PI / c.omega);
  EXPECT_EQ(ts[1].status, GrainStatus::ReachedEnd);
}

}  // namespace
}  // namespace dustflow
