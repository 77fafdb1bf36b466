// Tests of disc.tau_source = "field": the field table's τ over a disc (FieldTauDisc), the
// coverage rule outside the table, and the species-temperature choice of a multi-species field.
#include "dustflow/physics/field_tau_disc.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "../support/analytic_tau_table.h"
#include "dustflow/core/input_error.h"
#include "dustflow/core/units.h"
#include "dustflow/physics/herbig_ae_disc.h"
#include "dustflow/physics/tabulated_radiation_field.h"

namespace dustflow {
namespace {

constexpr double kPi = constants::kPi;

struct TauCase {
  Config config;
  std::unique_ptr<HerbigAeDisc> disc;
  RadiationFieldTable table;
  FieldPlacement placement;
};

const TauCase& tauCase() {
  static const std::unique_ptr<TauCase> c = [] {
    auto t = std::make_unique<TauCase>();
    t->disc = std::make_unique<HerbigAeDisc>(t->config.disc, t->config.star,
                                             TauGridExtent{20.0, 120.0, 0.5});
    t->table = test::analyticTauTable(*t->disc);
    t->placement.r_in_rstar = t->config.disc.r_in_rstar;
    return t;
  }();
  return *c;
}

std::unique_ptr<FieldTauDisc> fieldTauDisc(const TauCase& c) {
  auto copy = std::make_unique<HerbigAeDisc>(c.config.disc, c.config.star,
                                             TauGridExtent{20.0, 120.0, 0.5});
  return std::make_unique<FieldTauDisc>(std::move(copy), c.table, c.placement);
}

// Tolerance: twice the a-priori bound h²|∂²τ|/8 of the grid where 0.05 <= τ <= 1.5 (about the
// levels 0.1 and 1), from the table's own second differences (tests/support/analytic_tau_table.h).
TEST(FieldTauDisc, ReproducesTheAnalyticTauToTheTableInterpolationError) {
  const TauCase& c = tauCase();
  const auto disc = fieldTauDisc(c);
  const double bound = test::tauInterpolationBound(c.table, 0.05, 1.5);
  ASSERT_GT(bound, 0.0);
  double worst = 0.0;
  for (double rho = 44.6; rho <= 60.0; rho += 0.173) {  // off the nodes, across the rim
    for (double z = 0.0; z <= 0.14 * rho; z += 0.0371) {
      const double analytic = c.disc->tau(rho, z, 0.0);
      if (analytic < 0.05 || analytic > 1.5) continue;
      const double field = disc->tau(rho, z, 0.0);
      worst = std::max(worst, std::abs(field - analytic));
      EXPECT_NEAR(field, analytic, 2.0 * bound) << rho << " " << z;
    }
  }
  RecordProperty("max_abs_tau_difference", std::to_string(worst));
  RecordProperty("tau_interpolation_bound", std::to_string(bound));
  std::cout << "max |tau_field - tau_analytic| (0.05 <= tau <= 1.5) = " << worst
            << ", a-priori bound = " << bound << "\n";
}

// The gradient is the interpolant's own: central differences of τ, step 1e-5 R*, to 1e-6 of
// |∇τ| + 1e-8 (the interpolant is C¹; the step's truncation error is far below that).
TEST(FieldTauDisc, GradientIsTheDerivativeOfItsTau) {
  const auto disc = fieldTauDisc(tauCase());
  for (const auto& [rho, z] : {std::pair{45.0, 1.3}, std::pair{46.5, 2.1}, std::pair{52.0, 3.7}}) {
    const DiscSample s = disc->sample(rho, z, 0.0);
    const double h = 1e-5;
    const double d_rho = (disc->tau(rho + h, z, 0.0) - disc->tau(rho - h, z, 0.0)) / (2 * h);
    const double d_z = (disc->tau(rho, z + h, 0.0) - disc->tau(rho, z - h, 0.0)) / (2 * h);
    const double scale = std::hypot(d_rho, d_z);
    EXPECT_NEAR(s.d_tau[0], d_rho, 1e-6 * scale + 1e-8);
    EXPECT_NEAR(s.d_tau[1], d_z, 1e-6 * scale + 1e-8);
    EXPECT_DOUBLE_EQ(s.tau, disc->conditions(rho, z, 0.0).tau);
    // Mirrored about the midplane, to the rounding of the mirrored axis π - θ.
    EXPECT_NEAR(disc->tau(rho, -z, 0.0), disc->tau(rho, z, 0.0), 1e-12 * s.tau);
  }
}

// Gas and temperature are the wrapped disc's, bitwise (P3 eq. 1 keeps the drag).
TEST(FieldTauDisc, KeepsTheWrappedDiscsGasAndTemperature) {
  const TauCase& c = tauCase();
  const auto disc = fieldTauDisc(c);
  const DiscSample a = c.disc->sample(47.0, 2.0, 0.0), f = disc->sample(47.0, 2.0, 0.0);
  EXPECT_EQ(a.gas_density, f.gas_density);
  EXPECT_EQ(a.temperature_k, f.temperature_k);
  EXPECT_EQ(a.gravity[0], f.gravity[0]);
  EXPECT_EQ(c.disc->dustDensity(47.0, 2.0), disc->dustDensity(47.0, 2.0));
}

TEST(FieldTauDisc, CoverageOfTheEventsDomain) {
  const TauCase& c = tauCase();
  const auto disc = fieldTauDisc(c);  // r = 19.9-124 R*, elevations up to 35 deg
  EXPECT_EQ(disc->coverageProblem(20.0, 120.0, 0.5), "");
  EXPECT_NE(disc->coverageProblem(20.0, 150.0, 0.5).find("outer edge"), std::string::npos);
  // The table's τ is 0 along its inner edge (inside the dust rim) and its top edge: τ = 0
  // beyond them is exact, so a domain reaching further in or higher is covered.
  EXPECT_EQ(disc->coverageProblem(5.0, 120.0, 1.5), "");
  // A table that starts inside the dust: τ inside its inner edge is unknown.
  RadiationFieldTable cut = c.table;
  std::size_t first = 0;
  while (cut.r[first] < 1.01) ++first;  // the table starts 0.01 R_in inside the dust
  const std::size_t nt = cut.nTheta();
  cut.r.erase(cut.r.begin(), cut.r.begin() + first);
  for (auto* v : {&cut.tau, &cut.f_r, &cut.f_theta}) v->erase(v->begin(), v->begin() + first * nt);
  ASSERT_GT(cut.r.front(), 1.0);
  const FieldTauDisc inner(std::make_unique<HerbigAeDisc>(c.config.disc, c.config.star,
                                                          TauGridExtent{20.0, 120.0, 0.5}),
                           cut, c.placement);
  EXPECT_NE(inner.coverageProblem(20.0, 120.0, 0.5).find("inner edge"), std::string::npos);
}

TEST(FieldTauDisc, NeedsATauVariable) {
  const TauCase& c = tauCase();
  RadiationFieldTable no_tau = c.table;
  no_tau.tau.clear();
  EXPECT_THROW(FieldTauDisc(std::make_unique<HerbigAeDisc>(c.config.disc, c.config.star,
                                                           TauGridExtent{20.0, 120.0, 0.5}),
                            no_tau, c.placement),
               InputError);
}

// --- species temperatures ---------------------------------------------------------------------

TEST(SpeciesTemperature, ExactRadiusElseNearestInLogRadius) {
  const std::vector<double> radii = {0.1, 1.0, 10.0};
  EXPECT_EQ(nearestSpecies(radii, 1.0), 1u);
  EXPECT_EQ(nearestSpecies(radii, 10.0 * (1.0 + 1e-12)), 2u);  // equal to rounding
  EXPECT_EQ(nearestSpecies(radii, 0.05), 0u);
  // 3.3 um: nearer 1 um in radius (2.3 vs 6.7) but nearer 10 um in ln radius (1.109 vs 1.194).
  EXPECT_EQ(nearestSpecies(radii, 3.3), 2u);
  EXPECT_EQ(nearestSpecies(radii, 3.0), 1u);  // ln 3 = 1.099 < ln(10/3) = 1.204
  EXPECT_EQ(nearestSpecies({2.0}, 0.1), 0u);
}

// Inside the table the species' own temperature, exactly at the nodes (tolerance 1e-9 K), and the
// law beyond the table's blend band (exactly).
TEST(SpeciesTemperature, EachSpeciesBlendsItsOwnTemperature) {
  RadiationFieldTable t;
  t.r = {0.5, 1.0, 2.0, 3.0};
  t.theta = {kPi / 4, kPi / 3, kPi / 2};
  const std::size_t n = t.nR() * t.nTheta();
  t.f_r.assign(n, 0.5);
  t.f_theta.assign(n, 0.0);
  t.tau.assign(n, 0.0);
  t.temperature_k.assign(n, 500.0);
  t.species_radius_um = {0.1, 2.0};
  for (double k : {300.0, 900.0})
    for (std::size_t q = 0; q < n; ++q) t.species_temperature_k.push_back(k + q);
  FieldPlacement pl;
  pl.r_in_rstar = 40.0;
  const TabulatedRadiationField field(t, pl, nullptr);
  ASSERT_EQ(field.speciesRadii_um().size(), 2u);
  const double r = 2.0 * 40.0, th = kPi / 3;  // node (i = 2, j = 1): q = 7
  for (std::size_t s = 0; s < 2; ++s) {
    double t_k = 100.0, d[2] = {0.0, 0.0};
    field.blendSpeciesTemperature(s, r * std::sin(th), r * std::cos(th), t_k, d);
    EXPECT_NEAR(t_k, (s == 0 ? 300.0 : 900.0) + 7.0, 1e-9);
    double outside = 100.0, d_out[2] = {0.0, 0.0};
    field.blendSpeciesTemperature(s, 200.0, 1.0, outside, d_out);  // r = 200 R* > 120 R*
    EXPECT_EQ(outside, 100.0);
  }
}

}  // namespace
}  // namespace dustflow
