// Tests of the grain-mixture band solver and the sublimation rim (docs/model.md §7.2;
// docs/radiation_field.md "Grain mixtures and the sublimation rim"): one species reproduces the
// one-species band solver, identical species add up, an absent species changes nothing, each
// species solves its own Planck-mean balance in thin dust, energy balance, and a converged
// sublimation front is stationary under one more iteration.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "../support/test_paths.h"
#include "small_disc.h"
#include "dustflow/config/config.h"
#include "dustflow/optics/optical_constants.h"
#include "dustflow/physics/herbig_ae_disc.h"
#include "dustflow/radiative_transfer/band_radiative_transfer.h"
#include "dustflow/radiative_transfer/mixture_radiative_transfer.h"
#include "dustflow/radiative_transfer/sublimation_rim.h"

namespace dustflow::rt {
namespace {

// A small Herbig Ae disc (P3 §2) on coarse grids, 3 bands, HG scattering.
struct SmallDisc {
  Config config;
  std::unique_ptr<HerbigAeDisc> disc;
  std::unique_ptr<GreyMedium> medium;
  BandRTSettings bs;
  BandOptics big, small;
};

const SmallDisc& smallDisc() {
  static const std::unique_ptr<SmallDisc> d = [] {
    auto c = std::make_unique<SmallDisc>();
    RadfieldConfig& rf = c->config.radfield;
    rf = test::smallDiscRadfield();
    const double rin = c->config.disc.r_in_rstar;
    c->disc = std::make_unique<HerbigAeDisc>(c->config.disc, c->config.star,
                                             TauGridExtent{20.0, 1.6 * rin, 0.25});
    c->medium = std::make_unique<GreyMedium>(herbigAeMedium(*c->disc, rf));
    c->bs.grid = radfieldSettings(rf, rin, 2);
    c->bs.grid.iteration.tolerance = 1e-10;  // the comparisons below are far below 1e-5
    c->bs.scattering = Scattering::HenyeyGreenstein;
    c->bs.energy_n_mu = 0;
    const OpticalConstants ol = readLnk(test::opticalDataFile("ol-mg50-Dorschner1995.lnk"));
    const std::vector<double> edges = logBandEdges(0.1, 1000.0, 3);
    c->big = mieBandOptics(ol, 2.0, c->config.star.temperature_k, edges);
    c->small = mieBandOptics(ol, 0.1, c->config.star.temperature_k, edges);
    return c;
  }();
  return *d;
}

std::vector<double> present(std::size_t species, const BandRTSettings& bs) {
  return std::vector<double>(species * bs.grid.rho_nodes.size() * bs.grid.s_nodes.size(), 1.0);
}

// Largest |a − b| over two equally long arrays.
double maxDiff(const std::vector<double>& a, const std::vector<double>& b) {
  EXPECT_EQ(a.size(), b.size());
  double worst = 0.0;
  for (std::size_t k = 0; k < a.size() && k < b.size(); ++k)
    worst = std::max(worst, std::abs(a[k] - b[k]));
  return worst;
}

// Largest |a/b − 1| over the first a.size() entries of b.
double maxRatio(const std::vector<double>& a, const std::vector<double>& b) {
  double worst = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) worst = std::max(worst, std::abs(a[k] / b[k] - 1.0));
  return worst;
}

// One species present everywhere is the one-species band solver: f and the band fluxes within
// 1e-6 (the operators' float weights; both iterations converged to |ΔT/T| < 1e-10), T within
// 1e-6 relative.
TEST(MixtureRt, OneSpeciesReproducesTheBandSolver) {
  const SmallDisc& d = smallDisc();
  const BandRTResult one = solveBandRadiativeTransfer(*d.medium, d.big, d.bs);
  const MixtureRTResult mix =
      solveMixtureRadiativeTransfer(*d.medium, {{d.big, 1.0}}, present(1, d.bs), d.bs);
  ASSERT_TRUE(one.iteration.converged);
  ASSERT_TRUE(mix.iteration.converged);
  EXPECT_LT(maxDiff(mix.f_r, one.f_r), 1e-6);
  EXPECT_LT(maxDiff(mix.f_theta, one.f_theta), 1e-6);
  EXPECT_LT(maxDiff(mix.f_r_diff_band, one.f_r_diff_band), 1e-6);
  EXPECT_LT(maxDiff(mix.f_theta_diff_band, one.f_theta_diff_band), 1e-6);
  EXPECT_LT(maxDiff(mix.tau, one.tau), 1e-9);
  EXPECT_LT(maxRatio(mix.temperature_ratio, one.temperature_ratio), 1e-6);
  EXPECT_LT(maxRatio(mix.src_t_ratio, one.src_t_ratio), 1e-6);
}

// Two identical species with shares 0.3 and 0.7 are one species of share 1: both temperatures
// equal the one species' and f is the same, within 1e-6 (iterations converged to 1e-10).
TEST(MixtureRt, TwoIdenticalSpeciesEqualOneWithTheSummedAbundance) {
  const SmallDisc& d = smallDisc();
  const MixtureRTResult one =
      solveMixtureRadiativeTransfer(*d.medium, {{d.big, 1.0}}, present(1, d.bs), d.bs);
  const MixtureRTResult two = solveMixtureRadiativeTransfer(*d.medium, {{d.big, 0.3}, {d.big, 0.7}},
                                                            present(2, d.bs), d.bs);
  ASSERT_TRUE(two.iteration.converged);
  EXPECT_LT(maxDiff(two.f_r, one.f_r), 1e-6);
  EXPECT_LT(maxDiff(two.f_theta, one.f_theta), 1e-6);
  EXPECT_LT(maxDiff(two.tau, one.tau), 1e-9);
  const std::size_t nout = one.f_r.size();
  const std::vector<double> t0(two.temperature_ratio.begin(), two.temperature_ratio.begin() + nout);
  const std::vector<double> t1(two.temperature_ratio.begin() + nout, two.temperature_ratio.end());
  EXPECT_LT(maxRatio(t0, one.temperature_ratio), 1e-6);
  EXPECT_LT(maxRatio(t1, one.temperature_ratio), 1e-6);
}

// A second species of abundance 0 (0.1 μm grains) changes nothing: f within 1e-6 of the one
// species, whose temperature is unchanged within 1e-6; the absent species still has the
// temperature it would have there, hotter than the big grains' in the starlit rim (small
// silicate grains absorb the starlight better than they emit in the infrared).
TEST(MixtureRt, AbsentSecondSpeciesEqualsOneSpecies) {
  const SmallDisc& d = smallDisc();
  const MixtureRTResult one =
      solveMixtureRadiativeTransfer(*d.medium, {{d.big, 1.0}}, present(1, d.bs), d.bs);
  const MixtureRTResult two = solveMixtureRadiativeTransfer(
      *d.medium, {{d.big, 1.0}, {d.small, 0.0}}, present(2, d.bs), d.bs);
  ASSERT_TRUE(two.iteration.converged);
  EXPECT_LT(maxDiff(two.f_r, one.f_r), 1e-6);
  EXPECT_LT(maxDiff(two.f_theta, one.f_theta), 1e-6);
  const std::size_t nout = one.f_r.size();
  const std::vector<double> t0(two.temperature_ratio.begin(), two.temperature_ratio.begin() + nout);
  EXPECT_LT(maxRatio(t0, one.temperature_ratio), 1e-6);
  int hotter = 0;
  for (std::size_t k = 0; k < nout; ++k)
    if (one.tau[k] < 0.1 && two.temperature_ratio[nout + k] > 1.1 * t0[k]) ++hotter;
  EXPECT_GT(hotter, 0);
}


// T [K] with ⟨Q_abs⟩*(T*) T*⁴ (R*/2r)² = ⟨Q_abs⟩_T T⁴ (bisection in ln T).
double thinTemperature(const std::vector<double>& edges, const std::vector<double>& q,
                       double t_star, double r) {
  const double q_star = test::planckMeanQ(edges, q, t_star);
  double lo = 1.0, hi = t_star;
  for (int it = 0; it < 60; ++it) {
    const double t = std::sqrt(lo * hi);
    const double excess = q_star * std::pow(t_star, 4) * std::pow(0.5 / r, 2) -
                          test::planckMeanQ(edges, q, t) * std::pow(t, 4);
    (excess > 0 ? lo : hi) = t;
  }
  return std::sqrt(lo * hi);
}

// Optically thin dust of two species (τ ~ 0.004): each species' temperature solves its own
// Planck-mean balance, computed independently here, within 0.3 % (the residual diffuse heating).
TEST(MixtureRt, ThinDustEachSpeciesSolvesItsOwnPlanckBalance) {
  const DustBounds b{20.0, 60.0, 0.2};
  const GreyMedium med([](double, double) { return 1e-4; }, b);
  BandRTSettings bs;
  bs.grid.rho_nodes = stretchedAxis(20.0, 60.0, 20.0, 8.0, 1.0);
  bs.grid.s_nodes = fineThenGrowingAxis(0.0, 0.2, 0.2, 0.1, 1.0);
  bs.grid.out_r = {25.0, 55.0};
  bs.grid.out_theta = {1.45, 0.5 * 3.14159265358979323846};
  bs.grid.n_mu = 2;
  bs.grid.n_phi = 3;
  bs.grid.threads = 2;
  bs.scattering = Scattering::None;
  bs.energy_n_mu = 0;
  const double t_star = 10000.0;
  const std::vector<double> edges = logBandEdges(0.1, 1000.0, 5);
  BandOptics hot = constantBandOptics(edges, t_star, 1.0, 0.0, 0.0), cool = hot;
  hot.q_abs = {2.0, 1.5, 0.4, 0.1, 0.02};  // small grains: absorb blue, emit poorly
  cool.q_abs = {1.0, 1.0, 0.9, 0.7, 0.3};  // big grains: nearly grey
  for (BandOptics* o : {&hot, &cool}) o->q_ext_star = test::planckMeanQ(edges, o->q_abs, t_star);
  const MixtureRTResult res =
      solveMixtureRadiativeTransfer(med, {{hot, 0.4}, {cool, 0.6}}, present(2, bs), bs);
  ASSERT_TRUE(res.iteration.converged);
  const std::size_t n = res.src_rho.size(), nout = res.f_r.size();
  for (std::size_t k = 0; k < n; k += 5) {
    const double r = res.src_rho[k] * std::sqrt(1 + res.src_s[k] * res.src_s[k]);
    EXPECT_NEAR(res.src_t_ratio[k] * t_star / thinTemperature(edges, hot.q_abs, t_star, r), 1.0,
                3e-3) << "r = " << r;
    EXPECT_NEAR(res.src_t_ratio[n + k] * t_star / thinTemperature(edges, cool.q_abs, t_star, r),
                1.0, 3e-3) << "r = " << r;
  }
  for (std::size_t i = 0; i < 2; ++i) {
    const double r = bs.grid.out_r[i];
    EXPECT_NEAR(res.temperature_ratio[i * 2] * t_star / thinTemperature(edges, hot.q_abs, t_star, r),
                1.0, 3e-3);
    EXPECT_NEAR(res.temperature_ratio[nout + i * 2] * t_star /
                    thinTemperature(edges, cool.q_abs, t_star, r),
                1.0, 3e-3);
  }
}

// Energy balance of the two-species small disc (2 μm and 0.1 μm olivine, Mie, HG): the diffuse
// luminosity leaving the dust equals the starlight it removes within 1 % (1024 stratified
// directions per sphere point: ~0.5 % noise). The small grains absorb the starlight in a thin
// surface layer, which needs the finer source grid (Δs = 0.0025, Δϱ = 0.001 R_in at the rim;
// with the coarse grid of the other tests the one-species band solver of 0.1 μm grains alone
// misses by 5.6 %, on this grid by 0.7 %).
TEST(MixtureRtDisc, TwoSpeciesConserveEnergy) {
  const SmallDisc& d = smallDisc();
  BandRTSettings bs = d.bs;
  RadfieldConfig rf = d.config.radfield;
  rf.drho_min_rin = 0.001;
  rf.rho_growth = 1.1;
  rf.ds = 0.0025;
  bs.grid = radfieldSettings(rf, d.config.disc.r_in_rstar, 2);
  bs.grid.iteration.tolerance = 1e-6;
  bs.energy_n_mu = 16;
  bs.energy_n_phi = 32;
  bs.energy_n_points = 48;
  const MixtureRTResult res = solveMixtureRadiativeTransfer(
      *d.medium, {{d.big, 0.5}, {d.small, 0.5}}, present(2, bs), bs);
  ASSERT_TRUE(res.iteration.converged);
  EXPECT_GT(res.energy.extincted, 0.02);
  EXPECT_NEAR(res.energy.relativeError(), 0.0, 0.01)
      << "extincted " << res.energy.extincted << " escaped " << res.energy.escaped;
}

// The sublimation rim on the small disc (bounded reservoir, 1500 K): it converges; its front is
// stationary under one more unrelaxed iteration to the tolerance (recomputed here from the
// returned field); the small grains, which run hotter, start behind the big grains' front.
TEST(MixtureRtDisc, SublimationFrontIsStationary) {
  const SmallDisc& d = smallDisc();
  BandRTSettings bs = d.bs;
  bs.grid.iteration.tolerance = 1e-5;
  SublimationSettings sub;
  sub.tolerance = 2e-3;
  sub.max_iterations = 40;
  const std::vector<MixtureSpecies> species = {{d.big, 0.3}, {d.small, 0.7}};
  const SublimationRimResult rim = solveSublimationRim(
      *d.medium, species, {SublimationLaw{}, SublimationLaw{}},
      [](double, double) { return 1e-11; }, bs, sub);
  ASSERT_TRUE(rim.converged) << rim.steps.size() << " iterations";
  const MixtureRTResult& f = rim.field;
  const GreyRTSettings& st = bs.grid;
  const std::size_t nz = st.s_nodes.size(), n = st.rho_nodes.size() * nz;
  std::vector<double> next(f.src_weight.size());
  for (std::size_t k = 0; k < next.size(); ++k)
    next[k] = sublimationCut(f.src_t_ratio[k] * 10000.0, 1500.0, sub.width);
  for (std::size_t s = 0; s < 2; ++s) {
    for (std::size_t j = 0; j < nz; ++j) {
      const double a = frontRadius(f.src_weight, st.rho_nodes, nz, s * n, j);
      const double b = frontRadius(next, st.rho_nodes, nz, s * n, j);
      ASSERT_EQ(std::isnan(a), std::isnan(b)) << "species " << s << " row " << j;
      if (!std::isnan(a)) EXPECT_LT(std::abs(a - b) / a, 1.5 * sub.tolerance);
    }
  }
  const double big = frontRadius(f.src_weight, st.rho_nodes, nz, 0, 0);
  const double small = frontRadius(f.src_weight, st.rho_nodes, nz, n, 0);
  EXPECT_GT(small, big);
}

}  // namespace
}  // namespace dustflow::rt
