// Tests of the imported radiation field: monotone bicubic interpolation, placement,
// mirror symmetry, the smooth fall-back to the radial-only limit, the scale factor, the
// analytic gradients and the sign convention of f_θ as the grains feel it.
#include "dustflow/physics/tabulated_radiation_field.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "dustflow/core/units.h"
#include "dustflow/physics/field_temperature_disc.h"
#include "dustflow/physics/grain_forces.h"
#include "dustflow/physics/herbig_ae_disc.h"

namespace dustflow {
namespace {

constexpr double kPi = constants::kPi;

TEST(SteffenSlopes, MonotoneDataGiveAMonotoneInterpolantWithoutOvershoot) {
  const std::vector<double> x = {0.0, 1.0, 1.5, 4.0, 5.0, 7.0};
  const std::vector<double> y = {0.0, 0.0, 0.1, 1.0, 1.0, 3.0};  // a step-like, monotone profile
  std::vector<double> v;
  for (double yy : y) v.insert(v.end(), {yy, yy});  // constant along the second axis
  const MonotoneBicubic f(x, {0.0, 1.0}, v);
  double prev = -1.0;
  for (int k = 0; k <= 700; ++k) {
    const double xq = 7.0 * k / 700.0;
    const double val = f.evaluate(xq, 0.3).value;
    EXPECT_GE(val, prev - 1e-14) << xq;
    prev = val;
    if (xq >= 4.0 && xq <= 5.0) EXPECT_NEAR(val, 1.0, 1e-14);  // flat interval stays flat
    if (xq <= 1.0) EXPECT_NEAR(val, 0.0, 1e-14);
  }
}

TEST(MonotoneBicubic, ReproducesBilinearFunctionsAndIsC1) {
  const std::vector<double> x = {0.0, 0.3, 1.0, 1.2, 2.5}, y = {-1.0, 0.0, 0.5, 2.0};
  std::vector<double> v;
  for (double a : x)
    for (double b : y) v.push_back(1.0 + 2.0 * a - 0.5 * b + 0.75 * a * b);
  const MonotoneBicubic f(x, y, v);
  for (double a : {0.05, 0.7, 1.1, 2.2})
    for (double b : {-0.7, 0.2, 1.4}) {
      const GridValue g = f.evaluate(a, b);
      EXPECT_NEAR(g.value, 1.0 + 2.0 * a - 0.5 * b + 0.75 * a * b, 1e-12);
      EXPECT_NEAR(g.d_dx, 2.0 + 0.75 * b, 1e-12);
      EXPECT_NEAR(g.d_dy, -0.5 + 0.75 * a, 1e-12);
    }
  // C1 across a node line of curved data.
  std::vector<double> w;
  for (double a : x)
    for (double b : y) w.push_back(std::sin(2 * a) * std::exp(-b * b));
  const MonotoneBicubic g(x, y, w);
  const double eps = 1e-7;
  for (double b : {-0.4, 0.3, 1.1}) {
    const GridValue lo = g.evaluate(1.0 - eps, b), hi = g.evaluate(1.0 + eps, b);
    EXPECT_NEAR(lo.value, hi.value, 1e-6);
    EXPECT_NEAR(lo.d_dx, hi.d_dx, 1e-5);
  }
}

// A Herbig Ae disc with a coarse τ grid (fast) and an analytic "diffuse" field on a table.
struct FieldCase {
  Config config;
  std::unique_ptr<HerbigAeDisc> disc;
  RadiationFieldTable table;
  static double diffTheta(double r, double th) {  // upward along the surface: f_θ < 0 for z > 0
    const double elev = 0.5 * kPi - th;
    return -0.3 * std::sin(2.0 * elev) * std::exp(-std::pow((r - 1.05) / 0.2, 2));
  }
  static double diffR(double r, double th) { return 0.1 * std::cos(th) / r; }
};

const FieldCase& fieldCase() {
  static const std::unique_ptr<FieldCase> c = [] {
    auto f = std::make_unique<FieldCase>();
    f->config.disc.tau_grid_ns = 301;
    f->disc = std::make_unique<HerbigAeDisc>(f->config.disc, f->config.star, TauGridExtent{20.0, 130.0, 0.6});
    RadiationFieldTable& t = f->table;
    for (int i = 0; i <= 60; ++i) t.r.push_back(0.6 * std::pow(2.5 / 0.6, i / 60.0));
    for (int j = 0; j <= 40; ++j) t.theta.push_back((60.0 + 30.0 * j / 40.0) * kPi / 180.0);
    const double rin = f->config.disc.r_in_rstar;
    for (double r : t.r)
      for (double th : t.theta) {
        const double tau = f->disc->tau(r * rin * std::sin(th), r * rin * std::cos(th), 0.0);
        t.tau.push_back(tau);
        t.f_r.push_back(std::exp(-tau) + FieldCase::diffR(r, th));
        t.f_theta.push_back(FieldCase::diffTheta(r, th));
      }
    return f;
  }();
  return *c;
}

TabulatedRadiationField makeField(double scale = 1.0, double r_in = 0.0, bool with_disc = true) {
  const FieldCase& c = fieldCase();
  FieldPlacement pl;
  pl.r_in_rstar = r_in > 0 ? r_in : c.config.disc.r_in_rstar;
  pl.scale = scale;
  pl.blend_fraction = 0.05;
  return TabulatedRadiationField(c.table, pl, with_disc ? c.disc.get() : nullptr);
}

TEST(TabulatedRadiationField, InterpolatesTheTableInsideAndIsRadialOnlyOutside) {
  const FieldCase& c = fieldCase();
  const TabulatedRadiationField f = makeField();
  const double rin = c.config.disc.r_in_rstar;
  for (double r : {0.9, 1.0, 1.1, 1.5}) {
    for (double elev_deg : {1.0, 3.0, 8.0, 20.0}) {
      const double th = (90.0 - elev_deg) * kPi / 180.0, rho = r * rin * std::sin(th), z = r * rin * std::cos(th);
      ASSERT_DOUBLE_EQ(f.blendWeight(rho, z), 1.0);
      const RadiationFieldValue v = f.evaluate(rho, z, 0.0);
      EXPECT_NEAR(v.f_theta, FieldCase::diffTheta(r, th), 2e-3) << r << " " << elev_deg;
      EXPECT_NEAR(v.f_r - std::exp(-c.disc->tau(rho, z, 0.0)), FieldCase::diffR(r, th), 2e-3);
    }
  }
  // Outside the table (r < 0.6 R_in, r > 2.5 R_in, elevation > 30°): exactly e^-τ r̂.
  for (const auto& p : {std::pair{20.0, 1.0}, std::pair{125.0, 5.0}, std::pair{40.0, 30.0}}) {
    const RadiationFieldValue v = f.evaluate(p.first, p.second, 0.0);
    const DiscSample s = c.disc->sample(p.first, p.second, 0.0);
    EXPECT_DOUBLE_EQ(v.f_r, std::exp(-s.tau));
    EXPECT_DOUBLE_EQ(v.f_theta, 0.0);
    EXPECT_DOUBLE_EQ(v.d_f_r[1], -std::exp(-s.tau) * s.d_tau[1]);
  }
}

TEST(TabulatedRadiationField, MirrorSymmetryAboutTheMidplane) {
  const TabulatedRadiationField f = makeField();
  for (const auto& p : {std::pair{46.0, 1.5}, std::pair{60.0, 6.0}, std::pair{44.5, 0.2}}) {
    const RadiationFieldValue up = f.evaluate(p.first, p.second, 0.0);
    const RadiationFieldValue dn = f.evaluate(p.first, -p.second, 0.0);
    EXPECT_NEAR(dn.f_r, up.f_r, 1e-12);
    EXPECT_NEAR(dn.f_theta, -up.f_theta, 1e-12);
    EXPECT_NEAR(dn.d_f_r[0], up.d_f_r[0], 1e-9);
    EXPECT_NEAR(dn.d_f_r[1], -up.d_f_r[1], 1e-9);
    EXPECT_NEAR(dn.d_f_theta[1], up.d_f_theta[1], 1e-9);
  }
  EXPECT_NEAR(f.evaluate(50.0, 0.0, 0.0).f_theta, 0.0, 1e-14);
}

// Analytic gradients against central differences, inside, in the blend band and across it;
// and no kink: the derivative is continuous across the table edge.
TEST(TabulatedRadiationField, GradientsAreConsistentAndTheBlendHasNoKink) {
  const TabulatedRadiationField f = makeField();
  const double h = 1e-5;
  const double r_edge = f.rMax();
  for (const auto& p : {std::pair{45.5, 2.0}, std::pair{70.0, 4.0}, std::pair{0.985 * r_edge, 3.0},
                        std::pair{28.0, 1.0}, std::pair{52.0, -3.0}}) {
    const RadiationFieldValue v = f.evaluate(p.first, p.second, 0.0);
    for (int j = 0; j < 2; ++j) {
      const double dr = j == 0 ? h : 0.0, dz = j == 1 ? h : 0.0;
      const RadiationFieldValue a = f.evaluate(p.first + dr, p.second + dz, 0.0);
      const RadiationFieldValue b = f.evaluate(p.first - dr, p.second - dz, 0.0);
      EXPECT_NEAR(v.d_f_theta[j], (a.f_theta - b.f_theta) / (2 * h), 1e-5) << p.first << " " << j;
      EXPECT_NEAR(v.d_f_r[j], (a.f_r - b.f_r) / (2 * h), 1e-4 * (1 + std::abs(v.d_f_r[j]))) << p.first << " " << j;
    }
  }
  // Along the ray θ = 85°, the diffuse part tapers to 0 at r_max with zero slope (C²).
  const double th = 85.0 * kPi / 180.0;
  auto ft = [&](double r) { return f.evaluate(r * std::sin(th), r * std::cos(th), 0.0).f_theta; };
  const double eps = 1e-4;
  EXPECT_NEAR((ft(r_edge) - ft(r_edge - eps)) / eps, 0.0, 1e-6);
  EXPECT_NEAR((ft(r_edge + eps) - ft(r_edge)) / eps, 0.0, 1e-12);
  EXPECT_LT(f.blendWeight(0.99 * r_edge * std::sin(th), 0.99 * r_edge * std::cos(th)), 1.0);
}

TEST(TabulatedRadiationField, PlacementMapsTheFieldRimOntoTheConfiguredRadius) {
  const FieldCase& c = fieldCase();
  const double rin = c.config.disc.r_in_rstar;
  const TabulatedRadiationField a = makeField(1.0, rin), b = makeField(1.0, 1.2 * rin);
  EXPECT_NEAR(b.rMax() / a.rMax(), 1.2, 1e-12);
  // The f_θ peak at r = 1.05 R_in of the field moves to 1.05 × 1.2 R_in; compare the diffuse
  // part at corresponding points, inside the table where both weights are 1.
  const double th = 87.0 * kPi / 180.0;
  for (double x : {0.95, 1.05, 1.3}) {
    const double ra = x * rin, rb = x * 1.2 * rin;
    EXPECT_NEAR(b.evaluate(rb * std::sin(th), rb * std::cos(th), 0.0).f_theta,
                a.evaluate(ra * std::sin(th), ra * std::cos(th), 0.0).f_theta, 1e-12);
  }
}

TEST(TabulatedRadiationField, ScaleFactorMultipliesTheDiffusePartOnly) {
  const FieldCase& c = fieldCase();
  const TabulatedRadiationField one = makeField(1.0), two = makeField(2.0), zero = makeField(0.0);
  for (const auto& p : {std::pair{45.5, 2.0}, std::pair{60.0, 4.0}}) {
    const double star = std::exp(-c.disc->tau(p.first, p.second, 0.0));
    const RadiationFieldValue v1 = one.evaluate(p.first, p.second, 0.0);
    const RadiationFieldValue v2 = two.evaluate(p.first, p.second, 0.0);
    const RadiationFieldValue v0 = zero.evaluate(p.first, p.second, 0.0);
    EXPECT_NEAR(v2.f_theta, 2.0 * v1.f_theta, 1e-14);
    EXPECT_NEAR(v2.f_r - star, 2.0 * (v1.f_r - star), 1e-14);
    EXPECT_DOUBLE_EQ(v0.f_r, star);
    EXPECT_DOUBLE_EQ(v0.f_theta, 0.0);
  }
}

// Without a disc the stellar part is the table's own e^-τ (held at its edge value outside).
TEST(TabulatedRadiationField, WithoutDiscUsesTheTableTau) {
  const TabulatedRadiationField with = makeField(1.0, 0.0, true), without = makeField(1.0, 0.0, false);
  for (const auto& p : {std::pair{47.0, 2.5}, std::pair{60.0, 10.0}, std::pair{80.0, 3.0}}) {
    EXPECT_NEAR(without.evaluate(p.first, p.second, 0.0).f_r, with.evaluate(p.first, p.second, 0.0).f_r, 0.02);
    EXPECT_DOUBLE_EQ(without.evaluate(p.first, p.second, 0.0).f_theta, with.evaluate(p.first, p.second, 0.0).f_theta);
  }
}

// The sign convention, end to end: a field pointing up along the surface (f_θ < 0 for z > 0,
// since θ̂ points toward the midplane there) lifts a grain: β_z exceeds the radial-only value.
TEST(TabulatedRadiationField, NegativeFThetaPushesUpInTheUpperHalf) {
  const FieldCase& c = fieldCase();
  const TabulatedRadiationField f = makeField();
  const double rho = 45.5, z = 2.0;
  const RadiationFieldValue v = f.evaluate(rho, z, 0.0);
  ASSERT_LT(v.f_theta, -0.01);
  const GrainForces field(*c.disc, 1.0, 3.0, RadiationMode::Field, &f);
  const GrainForces radial(*c.disc, 1.0, 3.0, RadiationMode::Radial);
  const LocalForces a = field.evaluate(rho, z, 0.0), b = radial.evaluate(rho, z, 0.0);
  const double r = std::hypot(rho, z);
  // β_z = B (f_r z/r - f_θ ϱ/r): the f_θ term adds -B f_θ ϱ/r > 0.
  EXPECT_NEAR(a.beta[1] - 3.0 * v.f_r * z / r, -3.0 * v.f_theta * rho / r, 1e-12);
  EXPECT_GT(a.beta[1], b.beta[1]);
  // Below the midplane the same field pushes down (away from the midplane).
  EXPECT_LT(field.evaluate(rho, -z, 0.0).beta[1], radial.evaluate(rho, -z, 0.0).beta[1]);
}

}  // namespace
}  // namespace dustflow

namespace dustflow {
namespace {

// radiation.field_temperature: the drag's T from the table, the disc's law outside.
double tableTemperature(double r, double th) {  // [K], r in R_in, colatitude th
  return 1500.0 / std::sqrt(r) * (1.0 + 0.2 * std::cos(th) * std::cos(th));
}

TEST(FieldTemperature, TableInsideLawOutsideGradientsConsistentAndDragFollows) {
  const FieldCase& c = fieldCase();
  RadiationFieldTable t = c.table;
  for (double r : t.r)
    for (double th : t.theta) t.temperature_k.push_back(tableTemperature(r, th));
  FieldPlacement pl;
  pl.r_in_rstar = c.config.disc.r_in_rstar;
  const TabulatedRadiationField field(t, pl, c.disc.get());
  ASSERT_TRUE(field.hasTemperature());
  // The wrapped disc owns its own copy of the Herbig Ae disc (same configuration).
  const FieldTemperatureDisc disc(
      std::make_unique<HerbigAeDisc>(c.config.disc, c.config.star, TauGridExtent{20.0, 130.0, 0.6}), field);
  const double rin = c.config.disc.r_in_rstar;
  for (double r : {0.9, 1.2, 2.0})
    for (double elev_deg : {0.0, 4.0, 15.0, -6.0}) {
      const double th = (90.0 - elev_deg) * kPi / 180.0;
      const double rho = r * rin * std::sin(th), z = r * rin * std::cos(th);
      EXPECT_NEAR(disc.sample(rho, z, 0.0).temperature_k, tableTemperature(r, th), 1e-3 * 1500.0)
          << r << " " << elev_deg;
    }
  // Outside the table: exactly the law, as are all the other fields everywhere.
  for (const auto& p : {std::pair{20.0, 1.0}, std::pair{125.0, 5.0}, std::pair{40.0, 30.0}}) {
    const DiscSample a = disc.sample(p.first, p.second, 0.0), b = c.disc->sample(p.first, p.second, 0.0);
    EXPECT_DOUBLE_EQ(a.temperature_k, b.temperature_k);
    EXPECT_DOUBLE_EQ(a.gas_density, b.gas_density);
    EXPECT_DOUBLE_EQ(a.tau, b.tau);
  }
  // Analytic gradients against central differences, inside, in the blend band and outside
  // (the band is 5 % of ln(2.5/0.6) in ln r, i.e. r within 7 % of the table's edges).
  for (const auto& p : {std::pair{50.0, 3.0}, std::pair{27.2, 1.0}, std::pair{108.0, 4.0},
                        std::pair{60.0, 33.0}, std::pair{80.0, -2.0}}) {
    const DiscSample s = disc.sample(p.first, p.second, 0.0);
    const double h = 1e-5 * p.first;
    const double d_rho = (disc.sample(p.first + h, p.second, 0.0).temperature_k -
                          disc.sample(p.first - h, p.second, 0.0).temperature_k) / (2 * h);
    const double d_z = (disc.sample(p.first, p.second + h, 0.0).temperature_k -
                        disc.sample(p.first, p.second - h, 0.0).temperature_k) / (2 * h);
    const double scale = 1e-6 * s.temperature_k / p.first + 1e-9;
    EXPECT_NEAR(s.d_temperature_k[0], d_rho, 100 * scale) << p.first << " " << p.second;
    EXPECT_NEAR(s.d_temperature_k[1], d_z, 100 * scale) << p.first << " " << p.second;
  }
  // The drag coefficient follows μ = K T^1/2 D (P3 eq. 9).
  const GrainForces with(disc, 1.0, 0.0, RadiationMode::Off, nullptr);
  const GrainForces without(*c.disc, 1.0, 0.0, RadiationMode::Off, nullptr);
  const double rho = 1.1 * rin, z = 0.02 * rho;
  EXPECT_NEAR(with.evaluate(rho, z, 0.0).mu / without.evaluate(rho, z, 0.0).mu,
              std::sqrt(disc.sample(rho, z, 0.0).temperature_k / c.disc->sample(rho, z, 0.0).temperature_k),
              1e-12);
  // A table without temperature cannot supply it.
  EXPECT_THROW(FieldTemperatureDisc(std::make_unique<HerbigAeDisc>(c.config.disc, c.config.star,
                                                                   TauGridExtent{20.0, 130.0, 0.6}),
                                    makeField()),
               InputError);
}

}  // namespace
}  // namespace dustflow

namespace dustflow {
namespace {

// The right-hand side hands the field its own disc sample's τ (GrainForces): the result is the
// same as the field sampling the disc itself, bit for bit; without a disc the table's τ holds.
TEST(TabulatedRadiationField, EvaluateWithTheDiscTauEqualsEvaluate) {
  const FieldCase& c = fieldCase();
  const TabulatedRadiationField with = makeField(), without = makeField(1.0, 0.0, false);
  for (const auto& p : {std::pair{47.0, 2.5}, std::pair{50.0, 1.0}, std::pair{125.0, 5.0}}) {
    const DiscSample s = c.disc->sample(p.first, p.second, 0.0);
    for (const TabulatedRadiationField* f : {&with, &without}) {
      const RadiationFieldValue a = f->evaluate(p.first, p.second, 0.0);
      const RadiationFieldValue b = f->evaluateWithTau(p.first, p.second, 0.0, s.tau, s.d_tau);
      EXPECT_EQ(a.f_r, b.f_r);
      EXPECT_EQ(a.f_theta, b.f_theta);
      for (int j = 0; j < 2; ++j) {
        EXPECT_EQ(a.d_f_r[j], b.d_f_r[j]);
        EXPECT_EQ(a.d_f_theta[j], b.d_f_theta[j]);
      }
    }
  }
}

}  // namespace
}  // namespace dustflow
