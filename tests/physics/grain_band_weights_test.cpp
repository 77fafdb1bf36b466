// A grain's view of a multi-band radiation field (P3 eq. 3 with the grain's own σ_λ,
// docs/model.md §7.1): weights, the band-attenuated starlight, and the grey-grain limit.
#include "dustflow/physics/grain_band_weights.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "dustflow/config/config.h"
#include "dustflow/core/units.h"
#include "dustflow/optics/band_efficiency.h"
#include "dustflow/physics/tabulated_radiation_field.h"

namespace dustflow {
namespace {

// A small band table: 3 bands, analytic diffuse flux per band, grey-grain f = e^-τ + Σ_b.
RadiationFieldTable bandTable(std::vector<double> medium_q = {2.4, 1.2, 0.3}) {
  RadiationFieldTable t;
  for (int i = 0; i <= 20; ++i) t.r.push_back(0.6 + 1.9 * i / 20.0);
  for (int j = 0; j <= 15; ++j) t.theta.push_back((60.0 + 30.0 * j / 15.0) * constants::kPi / 180.0);
  t.band_edges_um = {0.1, 1.0, 10.0, 1000.0};
  t.medium_q_ext_band = medium_q;
  t.star_temperature_k = 10000.0;
  const std::vector<double> p = planckBandFractions(10000.0, t.band_edges_um);
  double num = 0, den = 0;
  for (int b = 0; b < 3; ++b) num += medium_q[b] * p[b], den += p[b];
  t.medium_q_ext_star = num / den;
  const std::size_t n = t.r.size() * t.theta.size();
  t.f_r_diff_band.assign(3 * n, 0.0);
  t.f_theta_diff_band.assign(3 * n, 0.0);
  for (std::size_t i = 0; i < t.r.size(); ++i)
    for (std::size_t j = 0; j < t.theta.size(); ++j) {
      const double r = t.r[i], th = t.theta[j], tau = 5.0 * std::cos(th) * 0 + 3.0 * (r - 0.6);
      const std::size_t q = i * t.theta.size() + j;
      t.tau.push_back(tau);
      double fr = std::exp(-tau), ft = 0.0;
      for (int b = 0; b < 3; ++b) {
        const double dr = 0.02 * (b + 1) * std::cos(th) / r, dt = -0.05 * (3 - b) * std::sin(2 * (0.5 * constants::kPi - th));
        t.f_r_diff_band[b * n + q] = dr;
        t.f_theta_diff_band[b * n + q] = dt;
        fr += dr;
        ft += dt;
      }
      t.f_r.push_back(fr);
      t.f_theta.push_back(ft);
    }
  return t;
}

TEST(GrainBandWeights, AGreyGrainHasUnitDiffuseWeightsAndThePlanckStellarShares) {
  const RadiationFieldTable t = bandTable();
  const GrainBandWeights w = grainBandWeights(t, {1.7, 1.7, 1.7});
  const std::vector<double> p = planckBandFractions(10000.0, t.band_edges_um);
  const double ptot = p[0] + p[1] + p[2];
  EXPECT_NEAR(w.planck_mean_q, 1.7, 1e-14);
  for (int b = 0; b < 3; ++b) {
    EXPECT_NEAR(w.diffuse[b], 1.0, 1e-14);
    EXPECT_NEAR(w.stellar[b], p[b] / ptot, 1e-14);
    EXPECT_NEAR(w.tau_scale[b], t.medium_q_ext_band[b] / t.medium_q_ext_star, 1e-14);
  }
  // Its table is the file's grey-grain table, node for node.
  const RadiationFieldTable g = grainFieldTable(t, w);
  for (std::size_t q = 0; q < t.f_r.size(); ++q) {
    EXPECT_NEAR(g.f_r[q], t.f_r[q], 1e-15);
    EXPECT_NEAR(g.f_theta[q], t.f_theta[q], 1e-15);
  }
}

TEST(GrainBandWeights, ANonGreyGrainWeightsEachBandByItsEfficiencyOverItsPlanckMean) {
  const RadiationFieldTable t = bandTable();
  const std::vector<double> q = {2.0, 3.0, 0.5};
  const GrainBandWeights w = grainBandWeights(t, q);
  const std::vector<double> p = planckBandFractions(10000.0, t.band_edges_um);
  const double d = (q[0] * p[0] + q[1] * p[1] + q[2] * p[2]) / (p[0] + p[1] + p[2]);
  const RadiationFieldTable g = grainFieldTable(t, w);
  const std::size_t n = t.f_r.size();
  for (std::size_t k : {std::size_t(0), std::size_t(77), n - 1}) {
    double fr = std::exp(-t.tau[k]), ft = 0.0;
    for (int b = 0; b < 3; ++b) fr += q[b] / d * t.f_r_diff_band[b * n + k], ft += q[b] / d * t.f_theta_diff_band[b * n + k];
    EXPECT_NEAR(g.f_r[k], fr, 1e-14);
    EXPECT_NEAR(g.f_theta[k], ft, 1e-14);
  }
}

TEST(GrainBandWeights, RejectsAGreyFieldAndMismatchedBands) {
  RadiationFieldTable grey = bandTable();
  grey.band_edges_um.clear();
  EXPECT_THROW(grainBandWeights(grey, {1.0}), InputError);
  EXPECT_THROW(grainBandWeights(bandTable(), {1.0, 2.0}), InputError);
  EXPECT_THROW(grainBandWeights(bandTable(), {1.0, 0.0, 2.0}), InputError);
}

TEST(StellarTransmission, TableMatchesTheExactBandSumAndItsDerivative) {
  const GrainBandWeights w = grainBandWeights(bandTable(), {2.0, 3.0, 0.5});
  const StellarTransmission tr(w);
  double d0 = 0.0;
  EXPECT_NEAR(tr.value(0.0, d0), 1.0, 1e-14);
  for (double tau : {1e-6, 0.013, 0.4, 1.0, 3.7, 12.0, 95.0, 1234.0, 2e5, 3e6}) {
    double d = 0.0, de = 0.0;
    const double v = tr.value(tau, d), e = tr.exact(tau, de);
    EXPECT_NEAR(v, e, 1e-9) << tau;
    EXPECT_NEAR(d, de, 1e-8 * (1.0 + std::abs(de))) << tau;
  }
}

TEST(StellarTransmission, AGreyMediumGivesEToTheMinusTau) {
  const GrainBandWeights w = grainBandWeights(bandTable({1.3, 1.3, 1.3}), {2.0, 3.0, 0.5});
  const StellarTransmission tr(w);
  for (double tau : {0.0, 0.1, 1.0, 10.0, 40.0}) {
    double d = 0.0;
    EXPECT_NEAR(tr.value(tau, d), std::exp(-tau), 1e-9) << tau;
    EXPECT_NEAR(d, -std::exp(-tau), 1e-8) << tau;
  }
}

TEST(StellarTransmission, RedLightPenetratesDeeperThanTheVisualTau) {
  // Bands with Q_ext below the stellar mean attenuate less: T(τ) > e^-τ at depth.
  const GrainBandWeights w = grainBandWeights(bandTable(), {2.0, 2.0, 2.0});
  const StellarTransmission tr(w);
  double d = 0.0;
  EXPECT_GT(tr.value(5.0, d), std::exp(-5.0));
}

// τ = 0.2 (ϱ − 40) above ϱ = 40 R*, no gas: enough to place a field and attenuate its starlight.
class RampDisc final : public DiscEnvironment {
 public:
  DiscSample sample(double rho, double z, double t) const override {
    DiscSample s;
    s.tau = tau(rho, z, t);
    s.d_tau[0] = rho > 40.0 ? 0.2 : 0.0;
    pointMassGravity(rho, z, s);
    return s;
  }
  double tau(double rho, double, double) const override { return rho > 40.0 ? 0.2 * (rho - 40.0) : 0.0; }
  double dustDensity(double, double) const override { return 0.0; }
};

TEST(TabulatedRadiationField, BandTransmissionReplacesTheStellarPartOnly) {
  const RadiationFieldTable t = bandTable();
  const GrainBandWeights w = grainBandWeights(t, {2.0, 3.0, 0.5});
  const RampDisc disc;
  FieldPlacement pl;
  pl.r_in_rstar = 44.28;
  TabulatedRadiationField with(grainFieldTable(t, w), pl, &disc), without(grainFieldTable(t, w), pl, &disc);
  auto tr = std::make_shared<StellarTransmission>(w);
  with.setStellarTransmission(tr);
  for (double r : {0.8, 1.2, 2.0}) {
    const double rho = r * 44.28 * std::sin(1.45), z = r * 44.28 * std::cos(1.45);
    const DiscSample s = disc.sample(rho, z, 0.0);
    const RadiationFieldValue a = with.evaluateWithTau(rho, z, 0.0, s.tau, s.d_tau);
    const RadiationFieldValue b = without.evaluateWithTau(rho, z, 0.0, s.tau, s.d_tau);
    double dT = 0.0;
    const double T = tr->exact(s.tau, dT);
    EXPECT_NEAR(a.f_r - b.f_r, T - std::exp(-s.tau), 1e-9) << r;  // only the stellar part differs
    EXPECT_DOUBLE_EQ(a.f_theta, b.f_theta);
    EXPECT_NEAR(a.d_f_r[0] - b.d_f_r[0], (dT + std::exp(-s.tau)) * s.d_tau[0], 1e-8) << r;
  }
}

}  // namespace
}  // namespace dustflow
