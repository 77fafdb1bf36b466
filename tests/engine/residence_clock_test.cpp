#include "dustflow/engine/residence_clock.h"

#include <gtest/gtest.h>

#include <cmath>

#include "dustflow/engine/grain_batch_integrator.h"
#include "dustflow/engine/grain_batch_problem.h"
#include "dustflow/engine/grain_integrator.h"
#include "dustflow/engine/grain_problem.h"
#include "inclined_orbit_env.h"

namespace dustflow {
namespace {

// T(t) = 1000 + 500 sin t [K], τ(t) = 1 + 0.5 sin t: exact conditions, steps of fixed length.
GrainConditions sineConditions(double t) { return {1000.0 + 500.0 * std::sin(t), 1.0 + 0.5 * std::sin(t)}; }

Residence runClock(ResidenceClock& clock, double h, double t_end) {
  clock.start(0.0, sineConditions(0.0));
  for (double t = 0.0; t < t_end;) {
    const double tb = std::min(t + h, t_end), tm = 0.5 * (t + tb);
    clock.advance(tm, sineConditions(tm), tb, sineConditions(tb), sineConditions);
    t = tb;
  }
  return clock.residence();
}

TEST(ResidenceClock, TimesAboveLevelsOfAKnownSignal) {
  ResidenceClock clock({1250.0, 900.0});  // sin t > 0.5 and sin t > -0.2
  const double t_end = 20.0;
  const Residence r = runClock(clock, 0.3, t_end);
  ASSERT_EQ(r.above_temperature.size(), 2u);
  // The root tolerance is 1e-10 of a half step per crossing.
  EXPECT_NEAR(r.above_temperature[0], timeWithSineAbove(0.5, 1.0, t_end), 1e-9);
  EXPECT_NEAR(r.above_temperature[1], timeWithSineAbove(-0.2, 1.0, t_end), 1e-9);
  EXPECT_NEAR(r.exposed, t_end - timeWithSineAbove(0.0, 1.0, t_end), 1e-9);  // τ < 1: sin t < 0
  EXPECT_DOUBLE_EQ(clock.time(), t_end);
}

TEST(ResidenceClock, AnExcursionInsideOneStepIsFoundAtTheMidpoint) {
  // sin t > 0.9 lasts 0.902 around t = π/2; one step [0, π] has both ends below the level.
  ResidenceClock clock({1450.0});
  clock.start(0.0, sineConditions(0.0));
  clock.advance(M_PI / 2, sineConditions(M_PI / 2), M_PI, sineConditions(M_PI), sineConditions);
  EXPECT_NEAR(clock.residence().above_temperature[0], M_PI - 2.0 * std::asin(0.9), 1e-9);
  // Within one half step it is not: the documented limit of the method.
  ResidenceClock half({1450.0});
  half.start(1.0, sineConditions(1.0));  // sin t > 0.9 on (1.120, 2.022): inside [1.05, 2.1]
  half.advance(1.05, sineConditions(1.05), 2.1, sineConditions(2.1), sineConditions);
  EXPECT_EQ(half.residence().above_temperature[0], 0.0);
}

// A grain on an inclined circular Kepler orbit through T = T0 (1 + A z/r) and τ = c0 - c1 z/r:
// z/r = sin i sin Ωt, so the time above each level is known in closed form.
struct OrbitCase {
  InclinedOrbitEnv env;
  IntegratorConfig integ;
  EventsConfig events;
  double r0 = 50.0, incl = M_PI / 6, omega = std::pow(50.0, -1.5);
  double period = 2.0 * M_PI / omega, t_end = 3.3 * period;
  // Levels at sin Ωt = 0.6 and -0.2; τ < 1 where z/r > -0.2, i.e. sin Ωt > -0.4.
  std::vector<double> levels = {temperatureAt(0.6), temperatureAt(-0.2)};
  OrbitCase() {
    env.c0 = 0.9;
    env.c1 = 0.5;
    events.r_min_rstar = 1.0;
    events.r_max_rstar = 1e4;
    events.max_z_over_rho = 10.0;
    events.tau_levels = {};
  }
  double temperatureAt(double sine) const { return env.t0_k * (1.0 + env.a * std::sin(incl) * sine); }
  IntegrationPlan plan() const { return {t_end, period / 20.0, {}, levels}; }
  void expectAnalytic(const Trajectory& t, double tol) const {
    ASSERT_EQ(t.status, GrainStatus::ReachedEnd);
    ASSERT_EQ(t.residence.above_temperature.size(), 2u);
    EXPECT_NEAR(t.residence.above_temperature[0], timeWithSineAbove(0.6, omega, t_end), tol);
    EXPECT_NEAR(t.residence.above_temperature[1], timeWithSineAbove(-0.2, omega, t_end), tol);
    EXPECT_NEAR(t.residence.exposed, timeWithSineAbove(-0.4, omega, t_end), tol);
  }
};

// The crossing times are set by the orbit's phase error, which CVODE keeps at ~ rtol per orbit:
// the residence times are allowed 10 rtol per orbit, in units of the period. (Measured: at
// rtol = 1e-9 the errors are 4e-6 to 9e-6 t0, 2e-9 to 4e-9 of a period, over 3.3 orbits.)
double orbitTolerance(const OrbitCase& c) {
  const double orbits = c.t_end / c.period;
  return 10.0 * c.integ.rtol * orbits * c.period;
}

TEST(ResidenceClock, InclinedCircularOrbitMatchesTheAnalyticResidenceTimes) {
  for (double rtol : {1e-6, 1e-9}) {
    OrbitCase c;
    c.integ.rtol = rtol;
    c.integ.atol = rtol * 1e-2;
    GrainForces forces(c.env, 0.0, 0.0, RadiationMode::Off);
    GrainProblem problem(forces, c.events);
    GrainIntegrator integrator(c.integ, c.events);
    Trajectory t;
    t.y0 = inclinedCircularOrbit(c.r0, c.incl);
    integrator.integrate(problem, c.plan(), t);
    SCOPED_TRACE(rtol);
    c.expectAnalytic(t, orbitTolerance(c));
    // Every sample carries the grain temperature of the environment at its position.
    for (const Sample& s : t.samples)
      EXPECT_NEAR(s.temperature_k, c.temperatureAt(std::sin(c.omega * s.t)), 1e3 * rtol * c.env.t0_k);
  }
}

TEST(ResidenceClock, BatchIntegratorMatchesTheAnalyticResidenceTimes) {
  OrbitCase c;
  c.integ.rtol = 1e-9;
  c.integ.atol = 1e-11;
  GrainForces forces(c.env, 0.0, 0.0, RadiationMode::Off);
  GrainBatchProblem problem({&forces, &forces}, c.events);
  GrainBatchIntegrator integrator(c.integ, c.events);
  std::vector<Trajectory> ts(2);
  ts[0].y0 = inclinedCircularOrbit(c.r0, c.incl);
  ts[1].y0 = inclinedCircularOrbit(c.r0, c.incl);
  ts[1].y0[kPhi] = 1.0;  // same orbit, another azimuth: same times
  integrator.integrate(problem, c.plan(), {&ts[0], &ts[1]});
  for (const Trajectory& t : ts) c.expectAnalytic(t, orbitTolerance(c));
}

}  // namespace
}  // namespace dustflow
