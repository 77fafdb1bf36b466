// Which radiation-pressure vector each grain feels in a multi-band field (P3 eq. 3 with the
// grain's own σ_λ; docs/radiation_field.md "Non-grey field"): the choice per grain, the
// medium-grain check, and the grey-grain limit of the per-grain field.
#include "dustflow/engine/grain_radiation_fields.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "dustflow/core/units.h"
#include "dustflow/engine/simulation.h"
#include "dustflow/optics/band_efficiency.h"
#include "../support/test_paths.h"

namespace dustflow {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = constants::kPi;

// Three bands with analytic diffuse fluxes over the rim (r in R_in, θ colatitude), medium Q_ext
// per band `q`; the grey-grain f = e^-τ + Σ_b (τ from a smooth ramp, as the disc's is not known here).
RadiationFieldTable bandTable(const std::vector<double>& q) {
  RadiationFieldTable t;
  for (int i = 0; i <= 24; ++i) t.r.push_back(0.6 * std::pow(2.5 / 0.6, i / 24.0));
  for (int j = 0; j <= 20; ++j) t.theta.push_back((60.0 + 30.0 * j / 20.0) * kPi / 180.0);
  t.band_edges_um = {0.1, 1.0, 10.0, 1000.0};
  t.medium_q_ext_band = q;
  t.star_temperature_k = 10000.0;
  const std::vector<double> p = planckBandFractions(10000.0, t.band_edges_um);
  t.medium_q_ext_star = (q[0] * p[0] + q[1] * p[1] + q[2] * p[2]) / (p[0] + p[1] + p[2]);
  const std::size_t n = t.r.size() * t.theta.size();
  t.f_r_diff_band.assign(3 * n, 0.0);
  t.f_theta_diff_band.assign(3 * n, 0.0);
  for (std::size_t i = 0; i < t.r.size(); ++i)
    for (std::size_t j = 0; j < t.theta.size(); ++j) {
      const double r = t.r[i], elev = 0.5 * kPi - t.theta[j], tau = 50.0 * std::exp(-elev / 0.05);
      const std::size_t k = i * t.theta.size() + j;
      t.tau.push_back(tau);
      double fr = std::exp(-tau), ft = 0.0;
      for (int b = 0; b < 3; ++b) {
        const double dr = 0.03 * (b + 1) * std::sin(elev) / r;
        const double dt = -0.1 * (3 - b) * std::sin(2 * elev) * std::exp(-std::pow((r - 1.05) / 0.3, 2));
        t.f_r_diff_band[b * n + k] = dr;
        t.f_theta_diff_band[b * n + k] = dt;
        fr += dr;
        ft += dt;
      }
      t.f_r.push_back(fr);
      t.f_theta.push_back(ft);
    }
  t.attributes["medium_grain_radius_um"] = "2";
  return t;
}

struct BandRun {
  fs::path dir;
  Config config;
  BandRun(const std::vector<double>& medium_q, const std::string& grains, const std::string& extra = "") {
    dir = fs::temp_directory_path() / ("dustflow_band_fields_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    writeRadiationFieldNetcdf((dir / "field.nc").string(), bandTable(medium_q));
    std::ofstream((dir / "run.toml").string())
        << "[disc]\ntau_grid_ns = 301\n[radiation]\nmode = \"field\"\nfield_file = \"field.nc\"\n"
        << extra << "\n[integrator]\nt_end_days = 1\n" << grains;
    config = loadConfig((dir / "run.toml").string());
  }
  ~BandRun() { fs::remove_all(dir); }
};

const std::string kOlivine = test::opticalDataFile("ol-mg50-Dorschner1995.lnk");

TEST(GrainRadiationFields, EachGrainFeelsTheFieldItsOpticsAllow) {
  const std::string grains =
      "[[grains]]\nrho_rstar = 45\ntau = 0.1\nq_star = 2.2\n"
      "[[grains]]\nrho_rstar = 45\ntau = 0.1\nq_bands = \"medium\"\n"
      "[[grains]]\nrho_rstar = 46\ntau = 1\nq_bands = \"grey\"\n"
      "[[grains]]\nrho_rstar = 46\ntau = 1\nq_star = \"mie\"\noptical_constants = \"" +
      kOlivine + "\"\n";
  const BandRun run({2.4, 1.2, 0.3}, grains);
  const UnitSystem units(run.config.star.mass_msun, run.config.star.radius_rsun);
  const Environment env = buildEnvironment(run.config);
  const std::vector<PreparedGrain> g = prepareGrains(run.config, units, env);
  ASSERT_EQ(g.size(), 4u);
  EXPECT_EQ(g[0].trajectory.field_weighting, FieldWeighting::GreyRatio);
  EXPECT_EQ(g[0].field, env.field);
  EXPECT_EQ(g[1].trajectory.field_weighting, FieldWeighting::FieldMedium);
  EXPECT_NE(g[1].field, env.field);
  EXPECT_EQ(g[2].trajectory.field_weighting, FieldWeighting::GreyRatio);
  EXPECT_EQ(g[3].trajectory.field_weighting, FieldWeighting::GrainOptics);
  EXPECT_NE(g[3].field, g[1].field);
}

TEST(GrainRadiationFields, TheMediumWeightingNeedsTheMediumGrain) {
  const BandRun run({2.4, 1.2, 0.3}, "[[grains]]\nrho_rstar = 45\ntau = 0.1\nq_bands = \"medium\"\nradius_um = 5\n");
  const UnitSystem units(run.config.star.mass_msun, run.config.star.radius_rsun);
  const Environment env = buildEnvironment(run.config);
  try {
    prepareGrains(run.config, units, env);
    FAIL() << "expected an input error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("radius_um = 2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("grains[0]"), std::string::npos) << e.what();
  }
}

// A grain with one Q in every band feels the file's grey-grain f: exactly with e^-τ starlight,
// and to the transmission table's accuracy when a grey medium attenuates the bands.
TEST(GrainRadiationFields, AGreyGrainFeelsTheGreyRatio) {
  for (const bool stellar_bands : {false, true}) {
    const std::vector<double> medium = stellar_bands ? std::vector<double>{1.4, 1.4, 1.4}
                                                     : std::vector<double>{2.4, 1.2, 0.3};
    const BandRun run(medium, "[[grains]]\nrho_rstar = 45\ntau = 0.1\n",
                      std::string("stellar_bands = ") + (stellar_bands ? "true" : "false"));
    const Environment env = buildEnvironment(run.config);
    const RadiationField& grain = env.fields->forBands({1.9, 1.9, 1.9});
    const double tol = stellar_bands ? 1e-9 : 1e-13;
    for (double r : {40.0, 46.0, 60.0})
      for (double elev : {0.02, 0.06, 0.2}) {
        const double rho = r * std::cos(elev), z = r * std::sin(elev);
        const RadiationFieldValue a = grain.evaluate(rho, z, 0.0), b = env.field->evaluate(rho, z, 0.0);
        EXPECT_NEAR(a.f_r, b.f_r, tol) << r << " " << elev;
        EXPECT_NEAR(a.f_theta, b.f_theta, tol) << r << " " << elev;
        EXPECT_NEAR(a.d_f_r[1], b.d_f_r[1], 1e3 * tol) << r << " " << elev;
      }
  }
}

TEST(GrainRadiationFields, AGrainMoreEfficientInTheInfraredFeelsMoreOfTheDiffuseLight) {
  // Q twice as large in the two infrared bands as in the stellar band: on a table node the
  // grain's f_θ is Σ_b (Q_b / D) f_θ,b with D its Planck mean at T*, larger than the grey sum.
  const BandRun run({2.4, 1.2, 0.3}, "[[grains]]\nrho_rstar = 45\ntau = 0.1\n", "stellar_bands = false");
  const Environment env = buildEnvironment(run.config);
  const std::vector<double> q = {2.0, 4.0, 4.0};
  const RadiationField& ir = env.fields->forBands(q);
  const RadiationFieldTable t = bandTable({2.4, 1.2, 0.3});
  const std::vector<double> p = planckBandFractions(10000.0, t.band_edges_um);
  const double d = (q[0] * p[0] + q[1] * p[1] + q[2] * p[2]) / (p[0] + p[1] + p[2]);
  const std::size_t i = 10, j = 15, n = t.r.size() * t.theta.size(), k = i * t.theta.size() + j;
  double expected = 0.0;
  for (int b = 0; b < 3; ++b) expected += q[b] / d * t.f_theta_diff_band[b * n + k];
  const double r = t.r[i] * run.config.disc.r_in_rstar;
  const double rho = r * std::sin(t.theta[j]), z = r * std::cos(t.theta[j]);
  const double grey = env.field->evaluate(rho, z, 0.0).f_theta;
  const double mine = ir.evaluate(rho, z, 0.0).f_theta;
  ASSERT_LT(grey, -0.01);
  EXPECT_NEAR(grey, t.f_theta[k], 1e-12);
  EXPECT_NEAR(mine, expected, 1e-12);
  EXPECT_LT(mine, grey);  // a stronger upward push
}

}  // namespace
}  // namespace dustflow
