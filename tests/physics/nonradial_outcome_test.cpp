// The P3 §2.3 outcome with dustflow's own grey radiative-equilibrium field:
// inputs/herbig_ae_rim_nonradial.toml with inputs/herbig_ae_rim_field.nc (written by
// `dustflow radfield inputs/herbig_ae_rim_nonradial.toml -o inputs/herbig_ae_rim_field.nc`).
// Tested: from every start the grain with f_θ ends further out than with radial-only pressure,
// and the grains of the upper surface layer nearest the rim (τ = 0.1) are lifted and leave the
// domain outward; the exit times are reported (docs/radiation_field.md has the full table).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "../support/run_ensemble.h"
#include "dustflow/config/config.h"
#include "dustflow/core/units.h"
#include "dustflow/engine/simulation.h"

namespace dustflow {
namespace {

const std::string kSource = DUSTFLOW_SOURCE_DIR;

struct Outcome {
  std::vector<Trajectory> trajectories;
  UnitSystem units{2.0, 2.0};
};

Outcome runScenario(RadiationMode mode, double field_scale, bool field_temperature = false) {
  Config c = loadConfig(kSource + "/inputs/herbig_ae_rim_nonradial.toml");
  c.radiation.mode = mode;
  c.radiation.field_scale = field_scale;
  c.radiation.field_temperature = field_temperature;
  Outcome o;
  o.units = UnitSystem(c.star.mass_msun, c.star.radius_rsun);
  const Environment env = buildEnvironment(c);  // the run's own path (field_file from the TOML)
  o.trajectories = test::runEnsemble(c, o.units, env, prepareGrains(c, o.units, env), 2);
  return o;
}

double finalRadius(const Trajectory& t) {
  const State6& y = t.samples.back().y;
  return std::hypot(y[kRho], y[kZ]);
}

double maxZOverRho(const Trajectory& t) {
  double m = 0.0;
  for (const Sample& s : t.samples) m = std::max(m, s.y[kZ] / s.y[kRho]);
  return m;
}

TEST(NonRadialOutcome, FThetaCarriesEveryGrainFurtherOutAndLiftsTheSurfaceGrains) {
  ASSERT_TRUE(std::filesystem::exists(kSource + "/inputs/herbig_ae_rim_field.nc"))
      << "run: dustflow radfield inputs/herbig_ae_rim_nonradial.toml -o inputs/herbig_ae_rim_field.nc";
  const Outcome radial = runScenario(RadiationMode::Radial, 1.0);
  const Outcome field = runScenario(RadiationMode::Field, 1.0);
  ASSERT_EQ(radial.trajectories.size(), 4u);
  ASSERT_EQ(field.trajectories.size(), 4u);
  for (size_t i = 0; i < 4; ++i) {
    const Trajectory& a = radial.trajectories[i];
    const Trajectory& b = field.trajectories[i];
    ASSERT_EQ(a.label, b.label);
    // Radial-only: pushed deeper into the disc (Takeuchi & Lin 2003), still inside at the end.
    EXPECT_EQ(a.status, GrainStatus::ReachedEnd) << a.label;
    EXPECT_GT(a.samples.back().tau, a.samples.front().tau) << a.label;
    // With f_θ: further out than with radial-only pressure, and lifted higher.
    EXPECT_GT(finalRadius(b), finalRadius(a)) << b.label;
    EXPECT_GT(maxZOverRho(b), maxZOverRho(a)) << b.label;
    std::printf("%-13s radial-only: %s at %.0f d, r = %.2f R*, tau %.2f -> %.2f | with f_theta: %s at "
                "%.1f d, r = %.2f R*, max z/rho %.3f\n",
                a.label.c_str(), statusName(a.status), field.units.scaledToDays(a.t_end), finalRadius(a),
                a.samples.front().tau, a.samples.back().tau, statusName(b.status),
                field.units.scaledToDays(b.t_end), finalRadius(b), maxZOverRho(b));
    RecordProperty(b.label + "_exit_days", std::to_string(field.units.scaledToDays(b.t_end)));
  }
  // The τ = 0.1 grains nearest the rim are lifted out of the surface and leave outward.
  for (size_t i : {0u, 1u}) {
    const Trajectory& b = field.trajectories[i];
    EXPECT_EQ(b.status, GrainStatus::EscapedOutward) << b.label << ": " << statusName(b.status);
    EXPECT_LT(field.units.scaledToDays(b.t_end), 700.0) << b.label;
  }
}

// field_scale = 0 is the radial-only limit (the stellar part is the disc's own e^-τ): the two
// right-hand sides agree to rounding (different evaluation order of the same β), so the runs
// agree to the integration error: C rtol r with C = 100 over 700 d (> 10 orbits).
TEST(NonRadialOutcome, ZeroFieldScaleReproducesTheRadialOnlyRun) {
  const Outcome radial = runScenario(RadiationMode::Radial, 1.0);
  const Outcome zero = runScenario(RadiationMode::Field, 0.0);
  const double rtol = loadConfig(kSource + "/inputs/herbig_ae_rim_nonradial.toml").integrator.rtol;
  for (size_t i = 0; i < radial.trajectories.size(); ++i) {
    EXPECT_EQ(zero.trajectories[i].status, radial.trajectories[i].status);
    const double r = finalRadius(radial.trajectories[i]);
    EXPECT_NEAR(finalRadius(zero.trajectories[i]), r, 100.0 * rtol * r) << radial.trajectories[i].label;
  }
}

// radiation.field_temperature: the drag's T from the field's converged temperature instead of
// the [R] law. μ ∝ T^1/2 (P3 eq. 9) and the grains stay well coupled, so the outcome keeps its
// shape: the τ = 0.1 grains still leave, within a day of the law's exit time, and the τ = 1
// grains end within 1 R* of the law's radius (measured: 0.08 d and 0.24 R* at most).
TEST(NonRadialOutcome, FieldTemperatureForTheDragKeepsTheOutcome) {
  const Outcome law = runScenario(RadiationMode::Field, 1.0, false);
  const Outcome field_t = runScenario(RadiationMode::Field, 1.0, true);
  for (size_t i = 0; i < law.trajectories.size(); ++i) {
    const Trajectory& a = law.trajectories[i];
    const Trajectory& b = field_t.trajectories[i];
    EXPECT_EQ(a.status, b.status) << a.label;
    EXPECT_NEAR(law.units.scaledToDays(b.t_end), law.units.scaledToDays(a.t_end), 1.0) << a.label;
    EXPECT_NEAR(finalRadius(b), finalRadius(a), 1.0) << a.label;
    EXPECT_TRUE(finalRadius(b) != finalRadius(a) || b.t_end != a.t_end)
        << a.label << ": the option had no effect";
    std::printf("%-13s law T: %s at %.2f d, r = %.2f R* | field T: %s at %.2f d, r = %.2f R*\n",
                a.label.c_str(), statusName(a.status), law.units.scaledToDays(a.t_end), finalRadius(a),
                statusName(b.status), law.units.scaledToDays(b.t_end), finalRadius(b));
  }
}

}  // namespace
}  // namespace dustflow
