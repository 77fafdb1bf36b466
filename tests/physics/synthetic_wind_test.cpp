// Synthetic T Tau wind (docs/model.md §5): Ṁ calibration, KK backflow, corona, moving column,
// series coverage, and the optical-depth scaling that makes the disc thick at R_in^thick.
#include "dustflow/physics/synthetic_wind.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "dustflow/engine/simulation.h"
#include "dustflow/engine/synthetic_wind_series.h"
#include "dustflow/physics/mhd_wind_environment.h"

namespace dustflow {
namespace {

namespace fs = std::filesystem;

StarConfig ttauStar() { return StarConfig{0.67, 3700.0, 2.0, 0.5}; }  // P3 Table 1

TEST(SyntheticWind, DensityScaleReproducesTheAccretionRate) {
  const SyntheticWind w(WindConfig{}, ttauStar());
  const UnitSystem u(0.5, 2.0);
  // Independent trapezoid integral of ρ v_ϱ over z at 6.38 R*, with the physical units.
  const double rho = 6.38, zmax = 0.3 * rho;
  const int n = 20000;
  double flux = 0.0;
  for (int k = 0; k <= n; ++k) {
    const double z = -zmax + 2 * zmax * k / n, r = std::hypot(rho, z);
    const WindState s = w.kkDisc(rho, z);
    flux += (k == 0 || k == n ? 0.5 : 1.0) * s.rho * s.v_r * rho / r * 2 * zmax / n;
  }
  const double mdot_kg_s = 2 * M_PI * rho * std::abs(flux) * w.densityUnit_kg_m3() *
                           u.velocity_m_s() * u.length_m() * u.length_m();
  const double mdot_msun_yr = mdot_kg_s * 365.25 * 86400 / 1.98847e30;
  EXPECT_NEAR(mdot_msun_yr, 1.14e-8, 1e-3 * 1.14e-8);  // P3 Table 1
  EXPECT_LT(flux, 0.0);                                // net inflow
  // The wind's order of magnitude (docs/ttau_wind.md): a midplane density of about 2e-8 kg m^-3
  // near 6.4 R*.
  EXPECT_GT(w.midplaneDensity_kg_m3(6.4), 1.0e-8);
  EXPECT_LT(w.midplaneDensity_kg_m3(6.4), 3.0e-8);
}

TEST(SyntheticWind, KluzniakKitaDiscWithMidplaneBackflow) {
  const WindConfig c;
  const SyntheticWind w(c, ttauStar());
  const double rho = 6.38, e = c.epsilon;
  EXPECT_GT(w.kkDisc(rho, 0.0).v_r, 0.0);                           // backflow at the midplane
  EXPECT_LT(w.kkDisc(rho, e * rho).v_r, 0.0);                       // inflow higher up
  EXPECT_NEAR(w.kkDisc(rho, 0.0).rho, std::pow(rho, -1.5), 1e-12);  // C(ϱ, 0) = 1/ϱ
  // Surface of the KK disc near s = √5 ε (C = 0).
  EXPECT_GT(w.kkDisc(rho, 0.95 * std::sqrt(5.0) * e * rho).rho, 0.0);
  EXPECT_EQ(w.kkDisc(rho, 1.1 * std::sqrt(5.0) * e * rho).rho, 0.0);
  // With α_v_radial = α_v = 1 KK has no backflow (α_crit = 0.685, Kluźniak & Kita 2000).
  WindConfig one = c;
  one.alpha_v_radial = 1.0;
  EXPECT_LT(SyntheticWind(one, ttauStar()).kkDisc(rho, 0.0).v_r, 0.0);
}

TEST(SyntheticWind, CoronaAndMovingColumn) {
  const WindConfig c;
  const SyntheticWind w(c, ttauStar());
  // Hydrostatic corona far above the disc, outside the column.
  const double r = 10.0, th = 0.4;
  const WindState s = w.at(r, th, 0.0);
  EXPECT_NEAR(s.rho, c.corona_density * std::pow(r, -1.5), 1e-12);
  EXPECT_NEAR(s.p, 0.4 * c.corona_density * std::pow(r, -2.5), 1e-12);
  // The column centre sweeps 20-26 R* over the series and moves with time.
  double lo = 1e9, hi = 0;
  for (double t = 0; t <= 60; t += 0.232)
    lo = std::min(lo, w.columnCentre_rstar(t)), hi = std::max(hi, w.columnCentre_rstar(t));
  EXPECT_NEAR(lo, 20.0, 0.05);
  EXPECT_NEAR(hi, 26.0, 0.05);
  // Dense, fast upward gas above the disc at the column centre (upper half: v_z > 0).
  const double t = 5.0, rc = w.columnCentre_rstar(t), z = 0.35 * rc;
  const double rr = std::hypot(rc, z), theta = std::atan2(rc, z);
  const WindState col = w.at(rr, theta, t);
  EXPECT_GT(col.rho, 5.0 * c.corona_density * std::pow(rr, -1.5));
  const double v_z = col.v_r * std::cos(theta) - col.v_theta * std::sin(theta);
  EXPECT_NEAR(v_z, c.column_speed / std::sqrt(rc), 0.02 / std::sqrt(rc));
  const WindState below = w.at(rr, M_PI - theta, t);  // mirror: downward in the lower half
  EXPECT_NEAR(below.v_r * std::cos(M_PI - theta) - below.v_theta * std::sin(M_PI - theta), -v_z,
              1e-12);
}

TEST(SyntheticWind, SeriesCoversSixtyDaysAndTheDiscTurnsThickAtRinThick) {
  const WindConfig c;
  const int n = static_cast<int>(std::ceil(c.duration_days / c.interval_days - 1e-9)) + 1;
  EXPECT_GE((n - 1) * c.interval_days, 60.0);
  EXPECT_DOUBLE_EQ(c.interval_days, 0.1 * 2.32);  // δt = 0.1 P* (P3 §3.2)
  // A short series through the same PLUTO reader path.
  const std::string dir = (fs::temp_directory_path() / "dustflow_synthetic_wind_test").string();
  fs::remove_all(dir);
  Config config;
  config.star = ttauStar();
  config.wind.duration_days = 0.5;
  ASSERT_EQ(writeSyntheticWind(config, dir), 4);
  MhdConfig m;
  m.directory = dir;  // ρ0 from dir/dustflow_wind.toml
  const auto env_wind =
      loadMhdWindEnvironment(m, DiscConfig{}, config.star, UnitSystem(0.5, 2.0).daysToScaled(0.5));
  const MhdWindEnvironment& env = *env_wind;
  EXPECT_EQ(env.snapshots(), 4u);
  EXPECT_NEAR(env.densityUnit_kg_m3(), SyntheticWind(config.wind, config.star).densityUnit_kg_m3(),
              1e-6 * env.densityUnit_kg_m3());
  // Midplane τ: thin inside R_in^thick, thick just outside (one grid cell, 1.7 %).
  EXPECT_LT(env.tau(0.97 * 6.38, 0.0, 0.0), 0.3);
  EXPECT_GT(env.tau(1.03 * 6.38, 0.0, 0.0), 3.0);
  EXPECT_GT(env.tau(1.2 * 6.38, 0.0, 0.0), 30.0);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace dustflow
