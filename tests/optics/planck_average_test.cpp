// Tests of the Planck-spectrum average ⟨Q⟩* (P3 eq. 5).
#include "dustflow/optics/planck_average.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "dustflow/config/config.h"
#include "optics_test_paths.h"

namespace dustflow {
namespace {

OpticalConstants olivine() { return readLnk(test::opticalDataPath(test::kOlivineMg50)); }

// Reference band fractions computed independently with scipy.integrate.quad (epsrel 1e-13) of
// (15/π⁴) u³/(e^u − 1) du, u = c2/(λT), c2 = 14387.768775 μm K.
TEST(PlanckBandFraction, MatchesIndependentQuadrature) {
  EXPECT_NEAR(1.0 - planckBandFraction(3000.0, 0.05, 1000.0), 5.6520475e-09, 1e-14);
  EXPECT_NEAR(1.0 - planckBandFraction(10000.0, 0.05, 1000.0), 1.4515105e-09, 1e-14);
  EXPECT_NEAR(1.0 - planckBandFraction(10000.0, 0.2, 500.0), 0.0667299414, 1e-9);
  EXPECT_NEAR(1.0 - planckBandFraction(3700.0, 0.2, 500.0), 4.7924576e-06, 1e-12);
  // Classic result: 25.005 % of blackbody flux lies shortward of the Wien peak λT = 2897.77 μm K.
  EXPECT_NEAR(planckBandFraction(5000.0, 1e-6, 2897.771955 / 5000.0), 0.2500545468, 1e-9);
}

// The grid captures > 1 − 1e-8 of the flux for 3000 K ≤ T* ≤ 10000 K, and the quadrature weights
// integrate the normalised Planck function to that captured fraction within 1e-9.
TEST(PlanckQuadrature, WeightsIntegrateToTheCapturedFraction) {
  for (const double t_k : {3000.0, 3700.0, 5000.0, 10000.0}) {
    const double captured = planckBandFraction(t_k, kPlanckGridMin_um, kPlanckGridMax_um);
    EXPECT_GT(captured, 1.0 - 1e-8) << t_k;
    const PlanckQuadrature quad = planckQuadrature(t_k);
    double sum = 0.0;
    for (const double w : quad.weight) sum += w;
    EXPECT_NEAR(sum, captured, 1e-9) << t_k;
    EXPECT_NEAR(sum, 1.0, 1e-8) << t_k;
    EXPECT_DOUBLE_EQ(quad.wavelength_um.front(), kPlanckGridMin_um);
    EXPECT_NEAR(quad.wavelength_um.back(), kPlanckGridMax_um, 1e-9);
  }
}

// --- Independent quadrature for ⟨Q⟩*: SI Planck function, composite 8-point Gauss–Legendre in
// ln λ on sub-panels ≤ 0.01 wide, panel edges at the table wavelengths (where n, k have kinks).
constexpr double kH = 6.62607015e-34;      // Planck constant [J s]
constexpr double kC = 299792458.0;         // speed of light [m/s]
constexpr double kKb = 1.380649e-23;       // Boltzmann constant [J/K]
constexpr double kSigma = 5.670374419e-8;  // Stefan–Boltzmann constant [W m^-2 K^-4]

/// π B_λ(T) / (σT⁴) per μm.
double normalisedPlanckPerUm(double lambda_um, double t_k) {
  const double lambda_m = lambda_um * 1e-6;
  const double b =
      2.0 * kH * kC * kC / std::pow(lambda_m, 5) / std::expm1(kH * kC / (lambda_m * kKb * t_k));
  return M_PI * b / (kSigma * std::pow(t_k, 4)) * 1e-6;
}

struct Averages {
  double q_ext = 0.0, q_pr = 0.0, norm = 0.0;
};

void addPanel(const OpticalConstants& oc, double a_um, double t_k, double ln_lo, double ln_hi,
              Averages& acc) {
  static constexpr std::array<double, 4> kNode = {0.1834346424956498, 0.5255324099163290,
                                                  0.7966664774136267, 0.9602898564975363};
  static constexpr std::array<double, 4> kWeight = {0.3626837833783620, 0.3137066458778873,
                                                    0.2223810344533745, 0.1012285362903763};
  const double mid = 0.5 * (ln_lo + ln_hi), half = 0.5 * (ln_hi - ln_lo);
  for (int i = 0; i < 4; ++i) {
    for (const double sign : {-1.0, 1.0}) {
      const double lambda_um = std::exp(mid + sign * half * kNode[i]);
      const double w = half * kWeight[i] * normalisedPlanckPerUm(lambda_um, t_k) * lambda_um;
      const MieResult q =
          mieSphere(2.0 * M_PI * a_um / lambda_um, refractiveIndexAt(oc, lambda_um));
      acc.q_ext += w * q.q_ext;
      acc.q_pr += w * q.q_pr;
      acc.norm += w;
    }
  }
}

Averages independentAverage(const OpticalConstants& oc, double a_um, double t_k) {
  std::vector<double> edges = {std::log(0.05)};
  for (const double l : oc.wavelength_um) {
    if (l > 0.05 && l < 1000.0) edges.push_back(std::log(l));
  }
  edges.push_back(std::log(1000.0));
  Averages acc;
  for (std::size_t e = 0; e + 1 < edges.size(); ++e) {
    const int pieces = static_cast<int>(std::ceil((edges[e + 1] - edges[e]) / 0.01));
    const double step = (edges[e + 1] - edges[e]) / pieces;
    for (int p = 0; p < pieces; ++p) {
      addPanel(oc, a_um, t_k, edges[e] + p * step, edges[e] + (p + 1) * step, acc);
    }
  }
  return acc;
}

// 2 μm Dorschner olivine, T* = 10000 K: x = 2πa/λ ≈ 13–60 over the bulk of the flux, so
// ⟨Q_ext⟩* should be a little above the geometric-optics limit 2. Tolerance vs the independent
// quadrature: 1e-5 relative (measured agreement 1e-7).
TEST(PlanckAveragedQ, TwoMicronOlivineMatchesIndependentQuadrature) {
  const OpticalConstants oc = olivine();
  const Averages ref = independentAverage(oc, 2.0, 10000.0);
  EXPECT_NEAR(ref.norm, 1.0, 1e-8);  // GL panels integrate the SI Planck function to 1
  const double q_ext = planckAveragedQ(oc, 2.0, 10000.0, QChoice::Extinction);
  const double q_pr = planckAveragedQ(oc, 2.0, 10000.0, QChoice::RadiationPressure);
  EXPECT_NEAR(q_ext / (ref.q_ext / ref.norm), 1.0, 1e-5);
  EXPECT_NEAR(q_pr / (ref.q_pr / ref.norm), 1.0, 1e-5);
  EXPECT_GT(q_ext, 2.0);
  EXPECT_LT(q_ext, 2.5);
  EXPECT_GT(q_pr, 0.5);
  EXPECT_LT(q_pr, q_ext);
}

TEST(PlanckAveragedQ, SmallGrainAroundCoolStarMatchesIndependentQuadrature) {
  const OpticalConstants oc = olivine();
  const Averages ref = independentAverage(oc, 0.2, 3700.0);
  const PlanckAverage avg = planckAverage(oc, 0.2, 3700.0);
  EXPECT_NEAR(avg.q_ext / (ref.q_ext / ref.norm), 1.0, 1e-5);
  EXPECT_NEAR(avg.q_pr / (ref.q_pr / ref.norm), 1.0, 1e-5);
}

TEST(PlanckAveragedQ, LargeGrainsTendToTwoAndQprNeverExceedsQext) {
  const OpticalConstants oc = olivine();
  for (const double a_um : {0.1, 0.5, 2.0, 10.0, 50.0}) {
    for (const double t_k : {3700.0, 10000.0}) {
      const PlanckAverage avg = planckAverage(oc, a_um, t_k);
      EXPECT_LE(avg.q_pr, avg.q_ext) << a_um << " um, " << t_k << " K";
      EXPECT_GT(avg.q_pr, 0.0);
    }
  }
  EXPECT_NEAR(planckAveragedQ(oc, 50.0, 10000.0, QChoice::Extinction), 2.0, 0.05);
}

TEST(PlanckAverage, ReportsCapturedAndExtrapolatedFractions) {
  const PlanckAverage avg = planckAverage(olivine(), 2.0, 10000.0);
  EXPECT_NEAR(avg.captured_fraction, 1.0 - 1.4515105e-09, 1e-14);
  EXPECT_NEAR(avg.extrapolated_fraction, 0.0667299414, 1e-9);  // outside 0.2–500 μm
}

TEST(PlanckAverage, RejectsTemperaturesOutsideTheGrid) {
  const OpticalConstants oc = olivine();
  EXPECT_THROW(planckAverage(oc, 1.0, 30000.0), InputError);
  EXPECT_THROW(planckAverage(oc, 1.0, 40.0), InputError);
  EXPECT_NO_THROW(planckAverage(oc, 1.0, 20000.0));
  EXPECT_THROW(planckAverage(oc, 0.0, 5000.0), std::invalid_argument);
}

TEST(SpectralEfficiencies, RowsMatchDirectMieCalls) {
  const OpticalConstants oc = olivine();
  const auto rows = spectralEfficiencies(oc, 1.0, {0.55, 10.0});
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_DOUBLE_EQ(rows[1].size_parameter, 2.0 * M_PI / 10.0);
  EXPECT_EQ(rows[1].m, std::complex<double>(1.38578, 0.858723));
  EXPECT_DOUBLE_EQ(rows[1].q.q_ext, mieSphere(2.0 * M_PI / 10.0, rows[1].m).q_ext);
}

}  // namespace
}  // namespace dustflow
