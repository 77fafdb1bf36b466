#include "dustflow/physics/herbig_ae_disc.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "dustflow/core/thread_pool.h"
#include "dustflow/core/units.h"
#include "dustflow/physics/grain_forces.h"

namespace dustflow {
namespace {

class HerbigAeDiscTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    disc_ = new HerbigAeDisc(DiscConfig{}, StarConfig{}, TauGridExtent{20.0, 120.0, 0.5});
  }
  static void TearDownTestSuite() { delete disc_; }
  static HerbigAeDisc* disc_;
};
HerbigAeDisc* HerbigAeDiscTest::disc_ = nullptr;

// docs/model.md §4 closed form for a sharp rim along the ray s = z/ϱ, plus the exact leading
// correction for the logistic rim step of width w: Δτ = 790 √(1+s²) e^-a (p - a/2) (w/R_in)² π²/6
// (from ∫ x (S(x) - H(x)) dx = -π² w²/6 for the logistic S).
double smoothRimTau(double rho, double z) {
  const double rin = 44.28, h0 = 1800.0, p = 2.0, w = 0.005, s = z / rho, a = h0 * s * s;
  const double u = std::pow(rho / rin, -0.5), path = std::sqrt(1 + s * s);
  const double smoothing = 790.0 * path * std::exp(-a) * (p - 0.5 * a) * w * w * M_PI * M_PI / 6;
  if (a < 1e-8) return 790.0 * path * (1.0 - rin / rho) + smoothing;
  return 790.0 * path * 2.0 *
             ((u / a + 1 / (a * a)) * std::exp(-a * u) - (1 / a + 1 / (a * a)) * std::exp(-a)) +
         smoothing;
}

TEST_F(HerbigAeDiscTest, DensityIsP3Eq1) {
  EXPECT_DOUBLE_EQ(disc_->gasDensity(44.28, 0.0), 1.0);
  const double rho = 60.0, z = 3.0, x = rho / 44.28;
  EXPECT_NEAR(disc_->gasDensity(rho, z),
              std::pow(x, -2.0) * std::exp(-1800.0 * std::pow(z / 44.28, 2) / std::pow(x, 2.5)),
              1e-15);
  EXPECT_NEAR(disc_->rimStep(44.28), 0.5, 1e-15);
  EXPECT_LT(disc_->rimStep(44.28 * 0.95), 1e-4);  // 10 rim widths inside
  EXPECT_GT(disc_->rimStep(44.28 * 1.05), 1.0 - 1e-4);
}

// The midplane check of docs/model.md §4: τ_mid = 790 (1 - R_in/ϱ), away from the smooth rim,
// with the rim-smoothing offset 790 p (w/R_in)² π²/6 = 0.065 for the default w.
TEST_F(HerbigAeDiscTest, MidplaneTauMatches790) {
  for (double rho : {46.0, 50.0, 60.0, 80.0, 110.0}) {
    const double expected = smoothRimTau(rho, 0.0);
    EXPECT_NEAR(disc_->tau(rho, 0.0, 0.0), expected, 1e-4 * expected) << "rho = " << rho;
    EXPECT_NEAR(disc_->tau(rho, 0.0, 0.0), 790.0 * (1.0 - 44.28 / rho), 0.07);
  }
}

// Off the midplane the grid must match the sharp-rim closed form (relative 1e-3 where
// τ > 1e-3 outside the rim zone).
TEST_F(HerbigAeDiscTest, TauMatchesClosedFormOffMidplane) {
  for (double rho : {47.0, 55.0, 70.0, 100.0}) {
    for (double s : {0.02, 0.05, 0.08, 0.12, 0.2}) {
      const double z = s * rho, expected = smoothRimTau(rho, z);
      if (expected < 1e-3) continue;
      EXPECT_NEAR(disc_->tau(rho, z, 0.0), expected, 1e-3 * expected + 1e-6)
          << "rho = " << rho << " s = " << s;
      EXPECT_NEAR(disc_->tauByQuadrature(rho, z, 4000), expected, 1e-4 * expected + 1e-6);
    }
  }
}

TEST_F(HerbigAeDiscTest, TauIsMirrorSymmetricAndGradientMatchesFiniteDifferences) {
  for (double rho : {45.5, 52.0, 80.0}) {
    for (double z : {0.0, 0.7, 2.0, -2.0, 6.0}) {
      EXPECT_DOUBLE_EQ(disc_->tau(rho, z, 0), disc_->tau(rho, -z, 0));
      const DiscSample s = disc_->sample(rho, z, 0.0);
      const double h = 1e-4;
      const double dr = (disc_->tau(rho + h, z, 0) - disc_->tau(rho - h, z, 0)) / (2 * h);
      const double dz = (disc_->tau(rho, z + h, 0) - disc_->tau(rho, z - h, 0)) / (2 * h);
      const double scale = std::abs(dr) + std::abs(dz) + 1e-8;
      EXPECT_NEAR(s.d_tau[0], dr, 1e-4 * scale) << rho << " " << z;
      EXPECT_NEAR(s.d_tau[1], dz, 1e-4 * scale) << rho << " " << z;
    }
  }
}

TEST_F(HerbigAeDiscTest, TemperatureLawLimits) {
  // Ψ = 1 thin: T = T* (R*/2r)^1/2; Ψ = 4 thick: T = T* (R*/r)^1/2 (docs/model.md §4).
  EXPECT_NEAR(disc_->temperature_k(44.28, 0.0), 10000.0 * std::sqrt(1.0 / (2 * 44.28)), 1e-9);
  EXPECT_NEAR(disc_->temperature_k(44.28, 1e6), 10000.0 * std::sqrt(1.0 / 44.28), 1e-9);
  // R_in = (T*/T_sub)^2 R* with T_sub ≈ 1500 K
  EXPECT_NEAR(disc_->temperature_k(44.28, 1e6), 1500.0, 5.0);
}

// The residence clock's T and τ (conditions) are the whole sample's, bitwise, over the rim,
// the surface layers, below the midplane and inside R_in; also with the temperature cap.
TEST_F(HerbigAeDiscTest, ConditionsAreTheSamplesTemperatureAndTauBitwise) {
  DiscConfig capped;
  capped.temperature_cap_k = 1400.0;
  const HerbigAeDisc cap_disc(capped, StarConfig{}, TauGridExtent{20.0, 120.0, 0.5});
  int n_capped = 0;
  for (const HerbigAeDisc* d : {static_cast<const HerbigAeDisc*>(disc_), &cap_disc}) {
    for (double rho : {30.0, 44.0, 44.3, 45.0, 46.5, 57.5, 100.0}) {
      for (double zr : {-0.2, -0.03, 0.0, 0.01, 0.03, 0.07, 0.3}) {
        const DiscSample s = d->sample(rho, zr * rho, 0.0);
        const DiscConditions c = d->conditions(rho, zr * rho, 0.0);
        EXPECT_EQ(c.tau, s.tau) << rho << " " << zr;
        EXPECT_EQ(c.temperature_k, s.temperature_k) << rho << " " << zr;
        n_capped += d == &cap_disc && s.temperature_k == 1400.0;
      }
    }
  }
  EXPECT_GT(n_capped, 0);  // the cap case was exercised
}

TEST(UniformCubicGrid2D, ValueIsEvaluatesValueBitwise) {
  std::vector<double> data;
  for (int i = 0; i < 7; ++i)
    for (int j = 0; j < 5; ++j)
      data.push_back(std::sin(0.7 * i) * std::exp(-0.3 * j) + 0.1 * i * j);
  const UniformCubicGrid2D g(1.0, 4.0, 7, 0.0, 2.0, 5, data, true);
  for (double x : {0.5, 1.0, 1.37, 2.9, 4.0, 4.4})
    for (double y : {-0.3, 0.0, 0.21, 1.0, 1.99, 2.5})
      EXPECT_EQ(g.value(x, y), g.evaluate(x, y).value) << x << " " << y;
}

// docs/model.md §4: a = 2 μm at the rim midplane (T ≈ 1500 K): μ ≈ 19, Ω_K ≈ 3.4e-3, St ≈ 2e-4.
TEST_F(HerbigAeDiscTest, DragCoefficientAtTheRimMidplane) {
  const UnitSystem units(2.0, 2.0);
  const GrainProperties grain{2.0, 3000.0, 2.0};
  const GrainForces forces(*disc_, herbigAeDragCoefficient(units, grain), 0.0, RadiationMode::Off);
  const double k = herbigAeDragCoefficient(units, grain);
  const double mu_rim = k * std::sqrt(1500.0) * 1.0;  // D(R_in, 0) = 1
  EXPECT_NEAR(mu_rim, 19.0, 0.5);
  const double rho = 44.28 * 1.06;  // just outside the rim step, τ ≫ 1
  const LocalForces f = forces.evaluate(rho, 0.0, 0.0);
  EXPECT_NEAR(f.mu, k * std::sqrt(disc_->temperature_k(rho, 1e3)) * disc_->gasDensity(rho, 0.0),
              1e-9 * f.mu);
  const double omega = std::pow(44.28, -1.5);
  EXPECT_NEAR(omega, 3.4e-3, 0.05e-3);
  EXPECT_NEAR(omega / mu_rim, 1.8e-4, 0.1e-4);
  // ρ_grain generalisation: μ ∝ 3000/ρ_grain.
  const GrainProperties light{2.0, 1000.0, 2.0};
  EXPECT_NEAR(herbigAeDragCoefficient(units, light), 3.0 * herbigAeDragCoefficient(units, grain),
              1e-12);
}

// Cross-check of P3 eq. 9 against Epstein drag (docs/model.md §6, μ_mol = 2.3): eq. 9 implies a
// gas density of about 9.5e-9 kg m^-3 (2 R_sun/R*) where D = 1.
TEST(HerbigAeDrag, Eq9IsEpsteinWithTheDensityNormalisation) {
  const UnitSystem units(2.0, 2.0);
  const GrainProperties grain{2.0, 3000.0, 1.0};
  const double k = herbigAeDragCoefficient(units, grain);  // μ = K T^1/2 D
  const double temp = 1500.0;
  const double vth = std::sqrt(8 * constants::kBoltzmann_J_K * temp /
                               (constants::kPi * 2.3 * constants::kHydrogenMass_kg));
  // Epstein: μ = t0 ρ_gas v_th / (ρ_grain a)  =>  ρ_gas = μ ρ_grain a / (t0 v_th)
  const double rho_gas = k * std::sqrt(temp) * 3000.0 * 2e-6 / (units.time_s() * vth);
  EXPECT_NEAR(rho_gas, 9.5e-9, 0.1e-9);
}

TEST(RadiationStrength, IsP3Eq4) {
  const StarConfig star;  // 35 L_sun, 2 M_sun
  EXPECT_NEAR(radiationStrength(star, {2.0, 3000.0, 1.0}), 0.19 * 35 / 2 / 2, 1e-12);
  EXPECT_NEAR(radiationStrength(star, {1.0, 1000.0, 2.0}), 0.19 * 35 / 2 * 3 * 2, 1e-12);
}

}  // namespace
}  // namespace dustflow

namespace dustflow {
namespace {

// Discs with the same density, rim, τ coefficient, grid sizes and extent share one τ grid (the
// variants of a run that change only the grain); any of those changed gives its own grid. The
// shared grid is the one a disc would compute alone.
TEST(HerbigAeDiscTauGrid, IsSharedExactlyWhenEverythingItDependsOnIsEqual) {
  DiscConfig d;
  d.tau_grid_ns = 101;
  const TauGridExtent extent{40.0, 80.0, 0.3};
  const HerbigAeDisc a(d, StarConfig{}, extent);
  StarConfig hotter;
  hotter.temperature_k = 12000.0;  // the temperature law only: the τ grid is the same
  const HerbigAeDisc b(d, hotter, extent);
  EXPECT_EQ(&a.tauGrid(), &b.tauGrid());
  DiscConfig other = d;
  other.h0 = 1700.0;
  const HerbigAeDisc c(other, StarConfig{}, extent);
  EXPECT_NE(&a.tauGrid(), &c.tauGrid());
  const HerbigAeDisc wider(d, StarConfig{}, TauGridExtent{40.0, 90.0, 0.3});
  EXPECT_NE(&a.tauGrid(), &wider.tauGrid());
  for (double rho : {44.0, 44.3, 50.0, 70.0})
    for (double z : {0.0, 1.0, 5.0}) {
      EXPECT_EQ(a.tau(rho, z, 0.0), b.tau(rho, z, 0.0));
      EXPECT_NE(a.temperature_k(rho, 1.0), b.temperature_k(rho, 1.0));
    }
}

TEST(HerbigAeDiscTauGrid, AGridComputedAnewGivesTheSameNumbers) {
  DiscConfig d;
  d.tau_grid_ns = 51;
  d.p = 2.1;  // a key no other test uses
  const TauGridExtent extent{40.0, 60.0, 0.2};
  std::vector<double> first;
  {
    const HerbigAeDisc a(d, StarConfig{}, extent);
    for (double rho : {44.0, 44.3, 50.0}) first.push_back(a.tau(rho, 0.5, 0.0));
  }
  const HerbigAeDisc again(d, StarConfig{}, extent);  // computed anew: the same numbers
  std::vector<double> second;
  for (double rho : {44.0, 44.3, 50.0}) second.push_back(again.tau(rho, 0.5, 0.0));
  EXPECT_EQ(first, second);
}

// The τ grid takes its thread count from the caller (a run's --threads): with 1 it is built on
// the calling thread, with N through the thread pool's N - 1 threads started for it, and every
// count gives the same grid bit for bit (each ray computed by the same code on one worker).
TEST(HerbigAeDiscTauGrid, ThreadCountChangesNoBitAndStartsNoMoreThreadsThanAsked) {
  DiscConfig d;
  d.tau_grid_ns = 61;
  d.p = 2.05;  // a key no other test uses: every disc below computes its grid anew
  const TauGridExtent extent{40.0, 70.0, 0.25};
  std::vector<double> first;
  for (int threads : {1, 2, 3}) {
    const std::size_t before = threadsStarted();
    const HerbigAeDisc disc(d, StarConfig{}, extent, threads);
    EXPECT_EQ(threadsStarted() - before, static_cast<std::size_t>(threads - 1)) << threads;
    const UniformCubicGrid2D& g = disc.tauGrid();
    std::vector<double> nodes;
    for (int ix = 0; ix < g.nx(); ++ix)
      for (int iy = 0; iy < g.ny(); ++iy) nodes.push_back(g.node(ix, iy));
    ASSERT_GT(nodes.size(), 1000u);
    if (first.empty()) {
      first = nodes;
      EXPECT_GT(*std::max_element(first.begin(), first.end()), 100.0);  // the midplane's τ
      continue;
    }
    ASSERT_EQ(nodes.size(), first.size()) << threads;
    EXPECT_EQ(std::memcmp(nodes.data(), first.data(), nodes.size() * sizeof(double)), 0)
        << threads << " threads";
  }
}

}  // namespace
}  // namespace dustflow
