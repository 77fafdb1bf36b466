#include "dustflow/physics/equations_of_motion.h"

#include <gtest/gtest.h>

#include <cmath>

#include "dustflow/core/units.h"
#include "dustflow/physics/herbig_ae_disc.h"

namespace dustflow {
namespace {

const HerbigAeDisc& disc() {
  static const HerbigAeDisc d(DiscConfig{}, StarConfig{}, TauGridExtent{20.0, 120.0, 0.5});
  return d;
}

/// A smooth analytic non-radial field with the mirror symmetry of docs/model.md §3, for tests.
class TestField final : public RadiationField {
 public:
  RadiationFieldValue evaluate(double rho, double z, double) const override {
    RadiationFieldValue v;
    const double e = std::exp(-z * z / 8.0), s = std::sin(rho / 7.0);
    v.f_r = 0.6 + 0.3 * e * s;
    v.d_f_r[0] = 0.3 * e * std::cos(rho / 7.0) / 7.0;
    v.d_f_r[1] = 0.3 * s * e * (-z / 4.0);
    v.f_theta = -0.2 * z * e * s;  // odd in z
    v.d_f_theta[0] = -0.2 * z * e * std::cos(rho / 7.0) / 7.0;
    v.d_f_theta[1] = -0.2 * s * (e + z * e * (-z / 4.0));
    return v;
  }
};

State6 numericalRow(const GrainForces& forces, const State6& y, int j, double h) {
  State6 yp = y, ym = y;
  yp[j] += h;
  ym[j] -= h;
  const State6 fp = equationsOfMotion(yp, forces.evaluate(yp[kRho], yp[kZ], 0.0));
  const State6 fm = equationsOfMotion(ym, forces.evaluate(ym[kRho], ym[kZ], 0.0));
  State6 d;
  for (int i = 0; i < 6; ++i) d[i] = (fp[i] - fm[i]) / (2 * h);
  return d;
}

void expectJacobianMatchesFiniteDifferences(const GrainForces& forces, const State6& y) {
  double jac[6][6];
  equationsOfMotionJacobian(y, forces.evaluate(y[kRho], y[kZ], 0.0), jac);
  const double steps[6] = {1e-5, 1e-5, 1e-5, 1e-7, 1e-9, 1e-7};
  for (int j = 0; j < 6; ++j) {
    const State6 col = numericalRow(forces, y, j, steps[j]);
    for (int i = 0; i < 6; ++i) {
      double row_scale = 0.0;
      for (int k = 0; k < 6; ++k) row_scale = std::max(row_scale, std::abs(jac[i][k]));
      EXPECT_NEAR(jac[i][j], col[i], 1e-5 * row_scale + 1e-12)
          << "J[" << i << "][" << j << "] at rho=" << y[kRho] << " z=" << y[kZ];
    }
  }
}

TEST(EquationsOfMotion, CircularKeplerOrbitWithoutForcesHasNoAcceleration) {
  LocalForces f;  // no drag, no radiation; point-mass gravity filled in below
  const double rho = 50.0;
  f.gravity[0] = -1.0 / (rho * rho);
  const State6 y{rho, 0.3, 0.0, 0.0, std::pow(rho, -1.5), 0.0};
  const State6 d = equationsOfMotion(y, f);
  EXPECT_NEAR(d[kVRho], 0.0, 1e-18);
  EXPECT_NEAR(d[kOmega], 0.0, 1e-18);
  EXPECT_NEAR(d[kVZ], 0.0, 1e-18);
  EXPECT_DOUBLE_EQ(d[kPhi], std::pow(rho, -1.5));
}

TEST(EquationsOfMotion, TermsOfP3Eqs6To8) {
  LocalForces f;
  f.mu = 2.0;
  f.gas_velocity[0] = 0.01;
  f.gas_velocity[1] = 0.15;
  f.gas_velocity[2] = -0.02;
  f.gravity[0] = -3e-4;
  f.gravity[1] = -1e-5;
  f.radiation[0] = 2e-4;
  f.radiation[1] = 5e-6;
  const State6 y{45.0, 0.0, 2.0, 0.003, 0.0031, -0.001};
  const State6 d = equationsOfMotion(y, f);
  EXPECT_NEAR(d[kVRho], 45.0 * 0.0031 * 0.0031 - 3e-4 - 2.0 * (0.003 - 0.01) + 2e-4, 1e-15);
  EXPECT_NEAR(d[kOmega], -2.0 * 0.003 * 0.0031 / 45.0 - 2.0 * (0.0031 - 0.15 / 45.0), 1e-15);
  EXPECT_NEAR(d[kVZ], -1e-5 - 2.0 * (-0.001 + 0.02) + 5e-6, 1e-15);
}

TEST(EquationsOfMotion, JacobianMatchesFiniteDifferencesRadialRadiation) {
  const UnitSystem units(2.0, 2.0);
  const GrainProperties g{2.0, 3000.0, 2.0};
  const GrainForces forces(disc(), herbigAeDragCoefficient(units, g),
                           radiationStrength(StarConfig{}, g), RadiationMode::Radial);
  expectJacobianMatchesFiniteDifferences(forces, {45.3, 0.1, 2.1, 1e-3, 3.2e-3, -2e-4});
  expectJacobianMatchesFiniteDifferences(forces, {52.0, 1.0, -3.5, -4e-3, 2.6e-3, 1e-3});
  expectJacobianMatchesFiniteDifferences(forces, {70.0, 2.0, 9.0, 0.02, 1.4e-3, 0.01});
}

TEST(EquationsOfMotion, JacobianMatchesFiniteDifferencesNoRadiation) {
  const UnitSystem units(2.0, 2.0);
  const GrainProperties g{0.5, 1000.0, 1.0};
  const GrainForces forces(disc(), herbigAeDragCoefficient(units, g), 0.0, RadiationMode::Off);
  expectJacobianMatchesFiniteDifferences(forces, {46.0, 0.0, 1.5, 2e-3, 3.1e-3, 5e-4});
}

TEST(EquationsOfMotion, JacobianMatchesFiniteDifferencesWithNonRadialField) {
  const UnitSystem units(2.0, 2.0);
  const GrainProperties g{2.0, 3000.0, 2.0};
  const TestField field;
  const GrainForces forces(disc(), herbigAeDragCoefficient(units, g),
                           radiationStrength(StarConfig{}, g), RadiationMode::Field, &field);
  expectJacobianMatchesFiniteDifferences(forces, {47.0, 0.0, 2.5, 1e-3, 3.0e-3, 2e-4});
  expectJacobianMatchesFiniteDifferences(forces, {60.0, 0.0, -6.0, -1e-3, 2.0e-3, -2e-4});
}

TEST(EquationsOfMotion, FieldModeConvertsToCylindricalComponents) {
  // β_ϱ = B (f_r ϱ/r + f_θ z/r), β_z = B (f_r z/r - f_θ ϱ/r) (docs/model.md §3).
  const TestField field;
  const double b = 3.0;
  const GrainForces forces(disc(), 0.0, b, RadiationMode::Field, &field);
  const double rho = 50.0, z = 4.0, r = std::hypot(rho, z);
  const LocalForces f = forces.evaluate(rho, z, 0.0);
  const RadiationFieldValue v = field.evaluate(rho, z, 0.0);
  EXPECT_NEAR(f.beta[0], b * (v.f_r * rho / r + v.f_theta * z / r), 1e-14);
  EXPECT_NEAR(f.beta[1], b * (v.f_r * z / r - v.f_theta * rho / r), 1e-14);
  EXPECT_NEAR(f.radiation[0], f.beta[0] / (r * r), 1e-16);
  // Mirror symmetry: β_ϱ even and β_z odd in z.
  const LocalForces g = forces.evaluate(rho, -z, 0.0);
  EXPECT_NEAR(g.beta[0], f.beta[0], 1e-14);
  EXPECT_NEAR(g.beta[1], -f.beta[1], 1e-14);
}

TEST(EquationsOfMotion, RadialOnlyBetaIsAttenuatedStarlight) {
  const double b = 3.325;
  const GrainForces forces(disc(), 0.0, b, RadiationMode::Radial);
  const double rho = 46.5, z = 2.7, r = std::hypot(rho, z);
  const LocalForces f = forces.evaluate(rho, z, 0.0);
  const double att = std::exp(-disc().tau(rho, z, 0.0));
  EXPECT_NEAR(f.beta[0], b * att * rho / r, 1e-12);
  EXPECT_NEAR(f.beta[1], b * att * z / r, 1e-12);
  EXPECT_NEAR(std::hypot(f.beta[0], f.beta[1]), b * att, 1e-12);
}

}  // namespace
}  // namespace dustflow
