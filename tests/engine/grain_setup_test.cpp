#include "dustflow/engine/grain_setup.h"

#include <gtest/gtest.h>

#include <cmath>

#include "dustflow/core/units.h"
#include "dustflow/physics/equations_of_motion.h"
#include "dustflow/physics/herbig_ae_disc.h"

namespace dustflow {
namespace {

const HerbigAeDisc& disc() {
  static const HerbigAeDisc d(DiscConfig{}, StarConfig{}, TauGridExtent{20.0, 120.0, 0.5});
  return d;
}

GrainForces forcesFor(double a_um, RadiationMode mode) {
  const UnitSystem units(2.0, 2.0);
  const GrainProperties g{a_um, 3000.0, 2.0};
  return GrainForces(disc(), herbigAeDragCoefficient(units, g), radiationStrength(StarConfig{}, g),
                     mode);
}

TEST(GrainSetup, StartOnTauSurface) {
  for (double tau0 : {0.1, 1.0, 5.0}) {
    const double z = heightOfTauSurface(disc(), 46.0, tau0, 0.5);
    EXPECT_NEAR(disc().tau(46.0, z, 0.0), tau0, 1e-9 * tau0);
    EXPECT_GT(z, 0.0);
  }
  // Higher τ lies deeper.
  EXPECT_LT(heightOfTauSurface(disc(), 46.0, 1.0, 0.5), heightOfTauSurface(disc(), 46.0, 0.1, 0.5));
  EXPECT_THROW(heightOfTauSurface(disc(), 46.0, 1e4, 0.5), InputError);  // beyond τ_mid
}

// docs/model.md §4 [R]: the steady mode sets all three accelerations to zero at the start.
TEST(GrainSetup, SteadyDriftHasZeroAcceleration) {
  for (RadiationMode mode : {RadiationMode::Radial, RadiationMode::Off}) {
    for (double a : {0.5, 2.0, 20.0}) {
      const GrainForces f = forcesFor(a, mode);
      for (double z : {1.0, 2.0, 2.5}) {
        const State6 y = initialState(46.0, 0.2, z, InitialVelocity::Steady, f);
        const State6 d = equationsOfMotion(y, f.evaluate(y[kRho], y[kZ], 0.0));
        const double scale = 1.0 / (46.0 * 46.0);  // gravity scale at the start
        EXPECT_NEAR(d[kVRho], 0.0, 1e-10 * scale) << a << " " << z;
        EXPECT_NEAR(d[kOmega] * 46.0, 0.0, 1e-10 * scale) << a << " " << z;
        EXPECT_NEAR(d[kVZ], 0.0, 1e-10 * scale) << a << " " << z;
        EXPECT_DOUBLE_EQ(y[kRho], 46.0);
        EXPECT_DOUBLE_EQ(y[kZ], z);
      }
    }
  }
}

// In the weak-drag limit the steady mode tends to the reduced-gravity circular orbit.
TEST(GrainSetup, SteadyTendsToReducedGravityOrbitForWeakDrag) {
  const GrainForces f = forcesFor(1e6, RadiationMode::Off);  // a = 1 m: St ≫ 1 at the midplane
  const double rho = 60.0;
  const LocalForces lf = f.evaluate(rho, 0.0, 0.0);
  ASSERT_LT(lf.mu / std::pow(rho, -1.5), 1e-2);
  const State6 y = initialState(rho, 0.0, 0.0, InitialVelocity::Steady, f);
  EXPECT_NEAR(y[kOmega], std::pow(rho, -1.5), 1e-6 * std::pow(rho, -1.5));
  EXPECT_NEAR(y[kVRho], 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(y[kVZ], 0.0);
  // Off the midplane a steady state needs drag to hold the grain up: a clear error instead.
  EXPECT_THROW(initialState(rho, 0.0, 5.0, InitialVelocity::Steady, f), InputError);
}

// With B > 1 (unattenuated) and no drag there is no steady state: a clear error.
TEST(GrainSetup, SteadyFailsClearlyWhenRadiationWinsWithoutDrag) {
  const GrainForces f = forcesFor(2.0, RadiationMode::Radial);
  EXPECT_THROW(initialState(100.0, 0.0, 40.0, InitialVelocity::Steady, f), InputError);
}

TEST(GrainSetup, GasAndKeplerianModes) {
  const GrainForces f = forcesFor(2.0, RadiationMode::Radial);
  const State6 gas = initialState(50.0, 0.0, 2.0, InitialVelocity::Gas, f);
  EXPECT_DOUBLE_EQ(gas[kOmega], std::pow(50.0, -1.5));  // Keplerian gas: v_φ/ϱ = ϱ^-3/2
  EXPECT_DOUBLE_EQ(gas[kVRho], 0.0);
  EXPECT_DOUBLE_EQ(gas[kVZ], 0.0);
  const State6 kep = initialState(50.0, 1.0, 2.0, InitialVelocity::Keplerian, f);
  EXPECT_DOUBLE_EQ(kep[kOmega], std::pow(50.0, -1.5));
  EXPECT_DOUBLE_EQ(kep[kPhi], 1.0);
}

}  // namespace
}  // namespace dustflow

#include "dustflow/physics/analytic_environment.h"

namespace dustflow {
namespace {

// The steady mode balances the environment's own gravity: with none (uniform gas) the
// accelerations vanish too, and the vertical drift equals the gas's.
TEST(GrainSetup, SteadyUsesTheEnvironmentsGravity) {
  AnalyticConfig a;
  a.mu_per_t0 = 1.0;
  a.gravity = AnalyticGravity::None;
  a.gas_velocity_rstar_per_t0 = {0.01, 0.1, 0.02};
  const AnalyticEnvironment env(DiscModel::Uniform, a);
  const GrainForces f(env, 0.0, 0.0, RadiationMode::Off);
  const State6 y = initialState(100.0, 0.0, 10.0, InitialVelocity::Steady, f);
  const State6 d = equationsOfMotion(y, f.evaluate(y[kRho], y[kZ], 0.0));
  EXPECT_NEAR(d[kVRho], 0.0, 1e-14);
  EXPECT_NEAR(d[kOmega], 0.0, 1e-14);
  EXPECT_NEAR(d[kVZ], 0.0, 1e-14);
  EXPECT_NEAR(y[kVZ], 0.02, 1e-14);  // no vertical gravity to fall under
}

}  // namespace
}  // namespace dustflow
