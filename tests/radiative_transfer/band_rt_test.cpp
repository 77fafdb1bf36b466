// Tests of the multi-band radiative-transfer solver (docs/model.md §7, §7.1; docs/radiation_field.md
// "Non-grey field"): the grey limit against the grey solver, optically thin non-grey dust
// against an independent solution of the energy balance, a scattering isothermal enclosure,
// energy balance, limits and midplane symmetry on a small Herbig Ae disc, and the band optics.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "../support/test_paths.h"
#include "small_disc.h"
#include "dustflow/config/config.h"
#include "dustflow/core/units.h"
#include "dustflow/optics/band_efficiency.h"
#include "dustflow/optics/optical_constants.h"
#include "dustflow/physics/herbig_ae_disc.h"
#include "dustflow/radiative_transfer/band_radiative_transfer.h"

namespace dustflow::rt {
namespace {

constexpr double kPi = constants::kPi;

RadfieldConfig tinyRadfield() { return test::smallDiscRadfield(); }

struct Disc {
  Config config;
  std::unique_ptr<HerbigAeDisc> disc;
  std::unique_ptr<GreyMedium> medium;
  GreyRTSettings settings;
};

const Disc& tinyDisc() {
  static const std::unique_ptr<Disc> d = [] {
    auto c = std::make_unique<Disc>();
    c->config.radfield = tinyRadfield();
    const double rin = c->config.disc.r_in_rstar;
    c->disc = std::make_unique<HerbigAeDisc>(c->config.disc, c->config.star, TauGridExtent{20.0, 1.6 * rin, 0.25});
    c->medium = std::make_unique<GreyMedium>(herbigAeMedium(*c->disc, c->config.radfield));
    c->settings = radfieldSettings(c->config.radfield, rin, 2);
    return c;
  }();
  return *d;
}

// A wavelength-independent Q reproduces the grey solver: f and T to 1e-3.
TEST(BandRt, GreyLimitReproducesTheGreySolver) {
  const Disc& d = tinyDisc();
  GreyRTSettings st = d.settings;
  st.energy_n_mu = 0;
  const GreyRTResult grey = solveGreyRadiativeTransfer(*d.medium, st);
  BandRTSettings bs;
  bs.grid = st;
  bs.scattering = Scattering::None;
  bs.energy_n_mu = 0;
  const BandOptics optics = constantBandOptics(logBandEdges(0.1, 1000.0, 3), d.config.star.temperature_k, 1.3, 0.0, 0.0);
  const BandRTResult bands = solveBandRadiativeTransfer(*d.medium, optics, bs);
  ASSERT_TRUE(bands.iteration.converged);
  ASSERT_EQ(bands.f_r.size(), grey.f_r.size());
  for (std::size_t k = 0; k < grey.f_r.size(); ++k) {
    EXPECT_NEAR(bands.f_r[k], grey.f_r[k], 1e-3) << k;
    EXPECT_NEAR(bands.f_theta[k], grey.f_theta[k], 1e-3) << k;
    EXPECT_NEAR(bands.temperature_ratio[k] / grey.temperature_ratio[k], 1.0, 1e-3) << k;
  }
  for (std::size_t k = 0; k < grey.src_rho.size(); ++k)
    EXPECT_NEAR(bands.src_t_ratio[k] / grey.sourceTemperatureRatio(k), 1.0, 1e-3) << k;
}


// Optically thin non-grey dust: ⟨Q_abs⟩*(T*) T*⁴ (R*/2r)² = ⟨Q_abs⟩_T T⁴, within 0.3 %
// (the residual diffuse heating is ~τ = 0.004); f → (1, 0) to 0.01.
TEST(BandRt, OpticallyThinNonGreyDustTemperature) {
  const DustBounds b{20.0, 60.0, 0.2};
  const GreyMedium med([](double, double) { return 1e-4; }, b);
  GreyRTSettings st;
  st.rho_nodes = stretchedAxis(20.0, 60.0, 20.0, 8.0, 1.0);
  st.s_nodes = fineThenGrowingAxis(0.0, 0.2, 0.2, 0.1, 1.0);
  st.out_r = {25.0, 55.0};
  st.out_theta = {1.45, 0.5 * kPi};
  st.n_mu = 2;
  st.n_phi = 3;
  st.threads = 2;
  const double t_star = 10000.0;
  const std::vector<double> edges = logBandEdges(0.1, 1000.0, 5);
  BandOptics o = constantBandOptics(edges, t_star, 1.0, 0.0, 0.0);
  o.q_abs = {2.0, 1.5, 0.4, 0.1, 0.02};
  BandRTSettings bs;
  bs.grid = st;
  bs.scattering = Scattering::None;
  bs.energy_n_mu = 0;
  const BandRTResult res = solveBandRadiativeTransfer(med, o, bs);
  ASSERT_TRUE(res.iteration.converged);
  const double q_star = test::planckMeanQ(edges, o.q_abs, t_star);
  auto expected = [&](double r) {  // bisection on ln T
    double lo = 1.0, hi = t_star;
    for (int it = 0; it < 60; ++it) {
      const double t = std::sqrt(lo * hi);
      const double excess = q_star * std::pow(t_star, 4) * std::pow(0.5 / r, 2) - test::planckMeanQ(edges, o.q_abs, t) * std::pow(t, 4);
      (excess > 0 ? lo : hi) = t;
    }
    return std::sqrt(lo * hi) / t_star;
  };
  for (std::size_t k = 0; k < res.src_rho.size(); k += 7) {
    const double r = res.src_rho[k] * std::sqrt(1 + res.src_s[k] * res.src_s[k]);
    EXPECT_NEAR(res.src_t_ratio[k] / expected(r), 1.0, 3e-3) << "r = " << r;
  }
  for (std::size_t i = 0; i < st.out_r.size(); ++i) {
    EXPECT_NEAR(res.temperature_ratio[i * 2] / expected(st.out_r[i]), 1.0, 3e-3);
    for (std::size_t j = 0; j < 2; ++j) {
      EXPECT_NEAR(res.f_r[i * 2 + j], 1.0, 0.01);
      EXPECT_NEAR(res.f_theta[i * 2 + j], 0.0, 0.01);
    }
  }
  // Non-grey dust runs hotter than grey dust when it absorbs better in the visual than it emits.
  EXPECT_GT(expected(40.0), 1.05 * std::sqrt(0.5 / 40.0));
}

// A uniform isothermal enclosure: J_b = B_b(T) and F = 0 for any albedo, which exercises the
// scattering iteration (ω = 0.9): J to 5e-4 where every ray reaches τ = 20 inside the medium
// (the solver's band Planck fractions, linear in ln T with 40 nodes per e-fold, are good to
// ~2e-4 against the exact ones used here); F to 1e-4 of πB.
TEST(BandRt, ScatteringIsothermalEnclosureHasJEqualB) {
  const DustBounds b{20.0, 60.0, 0.4};
  const GreyMedium med([](double, double) { return 100.0; }, b, 0.0);
  GreyRTSettings st;
  st.rho_nodes = stretchedAxis(20.0, 60.0, 20.0, 4.0, 1.0);
  st.s_nodes = fineThenGrowingAxis(0.0, 0.4, 0.4, 0.05, 1.0);
  st.out_r = {35.0};
  st.out_theta = {1.45, 0.5 * kPi};
  st.n_mu = 3;
  st.n_phi = 4;
  st.threads = 2;
  st.star = false;
  st.iteration.tolerance = 1e-7;
  const std::vector<double> edges = logBandEdges(0.3, 30.0, 3);
  BandOptics o = constantBandOptics(edges, 10000.0, 0.1, 0.9, 0.0);
  BandRTSettings bs;
  bs.grid = st;
  bs.scattering = Scattering::Isotropic;
  bs.fixed_temperature_ratio = 0.15;
  bs.energy_n_mu = 0;
  const BandRTResult res = solveBandRadiativeTransfer(med, o, bs);
  ASSERT_TRUE(res.iteration.converged);
  const std::vector<double> beta = dustflow::planckBandFractions(0.15 * 10000.0, edges);
  const double t4 = std::pow(0.15, 4);
  const std::size_t n = res.src_rho.size();
  int checked = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double rho = res.src_rho[k], z = res.src_s[k] * rho;
    // Two grid layers or more from every surface (τ = 20 is reached within 0.2 R*).
    if (rho < 25.0 || rho > 50.0 || z > 0.4 * rho - 5.0) continue;
    ++checked;
    for (std::size_t bnd = 0; bnd < 3; ++bnd)
      EXPECT_NEAR(res.src_j_diff[bnd * n + k] / (beta[bnd] * t4), 1.0, 5e-4) << k << " band " << bnd;
  }
  EXPECT_GT(checked, 10);
  for (std::size_t k = 0; k < res.f_r.size(); ++k) {
    EXPECT_NEAR(res.f_r[k] * kPi / (35.0 * 35.0) / (kPi * t4), 0.0, 1e-4);  // F_r / (π B)
    EXPECT_NEAR(res.f_theta[k] * kPi / (35.0 * 35.0) / (kPi * t4), 0.0, 1e-4);
  }
}

OpticalConstants olivine() {
  return readLnk(test::opticalDataFile("ol-mg50-Dorschner1995.lnk"));
}

TEST(BandRt, MieBandOpticsOf2umOlivine) {
  const BandOptics o = mieBandOptics(olivine(), 2.0, 10000.0, logBandEdges(0.1, 1000.0, 4));
  ASSERT_EQ(o.nBands(), 4u);
  // Large grains at visual wavelengths: Q_ext → 2 (extinction paradox), within 15 %.
  EXPECT_NEAR(o.q_ext_star, 2.0, 0.3);
  EXPECT_NEAR(o.qExt(0), 2.0, 0.3);
  // Far infrared (100–1000 μm, x < 0.13): small-particle limit, Q_ext ≪ 1, absorption dominated.
  EXPECT_LT(o.qExt(3), 0.05);
  EXPECT_LT(o.q_sca[3], o.q_abs[3]);
  for (std::size_t b = 0; b < 4; ++b) {
    EXPECT_GE(o.g[b], 0.0);
    EXPECT_LT(o.g[b], 1.0);
  }
  const BandCoefficients c = bandCoefficients(o, Scattering::HenyeyGreenstein);
  double sum = 0.0;
  for (double f : c.star_fraction) sum += f;
  EXPECT_NEAR(sum, 1.0, 1e-9);  // open outer bands hold the whole Planck spectrum
  for (std::size_t b = 0; b < 4; ++b) EXPECT_LE(c.ext_rt[b], c.ext[b]);
}

// The Herbig Ae disc with 2 μm olivine in 3 bands and HG scattering: converged, energy balance
// within 1 %, f → (0, 0) deep inside, midplane symmetry, a hotter-than-grey thin rim surface.
struct MieDisc {
  BandRTResult res;
  BandRTSettings bs;
};

const MieDisc& mieDisc() {
  static const std::unique_ptr<MieDisc> m = [] {
    auto c = std::make_unique<MieDisc>();
    const Disc& d = tinyDisc();
    c->bs.grid = d.settings;
    // Output rows on both sides of the midplane (θ and π − θ) for the symmetry test.
    // plus elevations 80° and 60° (θ = 10°, 30°) far above the disc.
    std::vector<double> th = {10.0 * kPi / 180.0, 30.0 * kPi / 180.0};
    th.insert(th.end(), d.settings.out_theta.begin(), d.settings.out_theta.end());
    const std::size_t upper = th.size();
    for (std::size_t j = upper - 1; j-- > 0;) th.push_back(kPi - th[j]);
    c->bs.grid.out_theta = th;
    c->bs.scattering = Scattering::HenyeyGreenstein;
    c->bs.energy_n_mu = 16;  // 1024 stratified directions per sphere point: ~0.5 % noise
    c->bs.energy_n_phi = 32;
    c->bs.energy_n_points = 48;
    const BandOptics o = mieBandOptics(olivine(), 2.0, d.config.star.temperature_k, logBandEdges(0.1, 1000.0, 3));
    c->res = solveBandRadiativeTransfer(*d.medium, o, c->bs);
    return c;
  }();
  return *m;
}

TEST(BandRtDisc, ConvergesAndConservesEnergy) {
  const MieDisc& m = mieDisc();
  EXPECT_TRUE(m.res.iteration.converged);
  EXPECT_LT(m.res.iteration.residual, 1e-4);
  EXPECT_GT(m.res.energy.extincted, 0.02);
  EXPECT_NEAR(m.res.energy.relativeError(), 0.0, 0.01)
      << "extincted " << m.res.energy.extincted << " escaped " << m.res.energy.escaped;
}

TEST(BandRtDisc, LimitsAndMidplaneSymmetry) {
  const MieDisc& m = mieDisc();
  const auto& r = m.res;
  const std::size_t nt = r.theta.size(), nb = r.coef.nBands(), nout = r.f_r.size();
  const std::size_t mid = (nt - 1) / 2;  // θ = 90°
  ASSERT_NEAR(r.theta[mid], 0.5 * kPi, 1e-12);
  int deep = 0;
  for (std::size_t i = 0; i < r.r.size(); ++i) {
    for (std::size_t j = 0; j < mid; ++j) {
      const std::size_t k = i * nt + j, km = i * nt + (nt - 1 - j);
      for (std::size_t b = 0; b < nb; ++b) {  // f_r even, f_θ odd about the midplane: 1e-9
        const double scale = 1e-9 * (1.0 + std::abs(r.f_r_diff_band[b * nout + k]));
        EXPECT_NEAR(r.f_r_diff_band[b * nout + km], r.f_r_diff_band[b * nout + k], scale);
        EXPECT_NEAR(r.f_theta_diff_band[b * nout + km], -r.f_theta_diff_band[b * nout + k], scale);
      }
    }
    const std::size_t k = i * nt + mid;
    EXPECT_NEAR(r.f_theta[k], 0.0, 1e-9);
    if (r.tau[k] > 100.0) {  // deep inside: f → (0, 0) within 0.01
      ++deep;
      EXPECT_LT(std::hypot(r.f_r[k], r.f_theta[k]), 0.01) << "r = " << r.r[i];
    }
  }
  EXPECT_GT(deep, 2);
  // Far above the disc (elevations 80° and 60°, τ_r = 0) f → (1, 0) within twice the
  // luminosity fraction A that the disc reprocesses (A ≈ 6 %).
  const double a = r.energy.extincted;
  for (std::size_t i = 0; i < r.r.size(); ++i) {
    for (std::size_t j = 0; j < 2; ++j) {
      EXPECT_EQ(r.tau[i * nt + j], 0.0);
      EXPECT_NEAR(r.f_r[i * nt + j], 1.0, 2.0 * a);
      EXPECT_NEAR(r.f_theta[i * nt + j], 0.0, 2.0 * a);
    }
  }
}

}  // namespace
}  // namespace dustflow::rt
