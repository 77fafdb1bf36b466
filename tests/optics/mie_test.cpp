// Tests of the BHMIE Mie solution (Bohren & Huffman 1983, App. A).
#include "dustflow/optics/mie.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <stdexcept>
#include <vector>

#include "dustflow/core/input_error.h"
#include "dustflow/optics/optical_constants.h"
#include "optics_test_paths.h"

namespace dustflow {
namespace {

using Complex = std::complex<double>;

// BH App. A test case: sphere of radius 0.525 μm at λ = 0.6328 μm, m = 1.55, so
// x = 2π·0.525/0.6328 = 5.21282 ("x = 5.213"). BH list Q_ext = Q_sca = 3.10543 and g = 0.63314.
// The rounded x = 5.213 itself gives Q_ext = 3.10500, outside 1e-5, so the exact x is used.
TEST(MieSphere, BohrenHuffmanReferenceCase) {
  const double x = 2.0 * M_PI * 0.525 / 0.6328;
  const MieResult r = mieSphere(x, Complex(1.55, 0.0));
  EXPECT_NEAR(r.q_ext, 3.10543, 1e-5);
  EXPECT_NEAR(r.q_sca, 3.10543, 1e-5);
  EXPECT_NEAR(r.g, 0.63314, 1e-5);
  EXPECT_NEAR(r.q_abs, 0.0, 1e-12);  // non-absorbing
  EXPECT_NEAR(r.q_pr, r.q_ext - r.g * r.q_sca, 1e-14);
}

// Independent reference: BH eqs. 4.53, 4.61, 4.62 evaluated with mpmath (40 digits) from
// spherical Bessel functions j_n = sqrt(π/2z) J_{n+1/2}, y_n = sqrt(π/2z) Y_{n+1/2}, no
// recurrences, 10 terms beyond nstop. Tolerance 1e-8 relative (Wiscombe truncation is ~1e-10).
struct ReferenceCase {
  double x;
  Complex m;
  double q_ext, q_sca, g;
};

TEST(MieSphere, MatchesDirectBesselEvaluation) {
  const std::vector<ReferenceCase> cases = {
      {0.001, {1.5, 1.0}, 0.00184025725096087, 1.23535725905542e-12, 1.62484234858871e-07},
      {0.5, {1.33, 0.001}, 0.00799513626546074, 0.00677255461296983, 0.0454671782876411},
      {3.0, {1.758, 0.0844}, 3.99579649138421, 2.93289783695463, 0.697932700145947},
      {30.0, {1.786, 0.0315}, 2.20056060319167, 1.22550179715378, 0.90679623486646},
      {50.0, {3.1, 0.29}, 2.1372782866318, 1.34723283453596, 0.794504135464922},
      {100.0, {1.33, 1e-8}, 2.10108983456124, 2.1010850272476, 0.868315509182908},
      {150.0, {1.758, 0.0844}, 2.06946387891815, 1.16376443742044, 0.921572109244993},
  };
  for (const auto& c : cases) {
    const MieResult r = mieSphere(c.x, c.m);
    EXPECT_NEAR(r.q_ext / c.q_ext, 1.0, 1e-8) << "x = " << c.x;
    EXPECT_NEAR(r.q_sca / c.q_sca, 1.0, 1e-8) << "x = " << c.x;
    EXPECT_NEAR(r.g / c.g, 1.0, 1e-8) << "x = " << c.x;
  }
}

Complex polarisability(Complex m) { return (m * m - 1.0) / (m * m + 2.0); }

// Rayleigh limit (BH eqs. 5.11–5.12): Q_abs = 4x Im[(m²−1)/(m²+2)] (1 + O(x²)) and
// Q_sca = (8/3) x⁴ |(m²−1)/(m²+2)|² (1 + O(x²)). Tolerance: relative error ≤ 3 x² |m|².
TEST(MieSphere, RayleighLimit) {
  const std::vector<Complex> indices = {{1.5, 1.0}, {1.739, 0.268}, {1.386, 0.859}, {3.1, 0.058}};
  for (const Complex m : indices) {
    for (const double x : {1e-3, 3e-3, 1e-2}) {
      const MieResult r = mieSphere(x, m);
      const double tol = 3.0 * x * x * std::norm(m);
      const double q_abs_rayleigh = 4.0 * x * polarisability(m).imag();
      const double q_sca_rayleigh = 8.0 / 3.0 * std::pow(x, 4) * std::norm(polarisability(m));
      EXPECT_NEAR(r.q_abs / q_abs_rayleigh, 1.0, tol) << "x = " << x << " m = " << m;
      EXPECT_NEAR(r.q_sca / q_sca_rayleigh, 1.0, tol) << "x = " << x << " m = " << m;
    }
  }
}

// Extinction paradox: Q_ext → 2 for large absorbing spheres (BH §4.4.4); within 1 %.
TEST(MieSphere, LargeAbsorbingSphereExtinctionTendsToTwo) {
  const MieResult r = mieSphere(1e4, Complex(1.5, 1.0));
  EXPECT_NEAR(r.q_ext, 2.0, 0.02);
  EXPECT_GT(r.q_abs, 0.0);
  EXPECT_LT(r.g, 1.0);
  EXPECT_LE(r.q_pr, r.q_ext);
}

TEST(MieSphere, NegativeAsymmetryGivesQprAboveQext) {
  const MieResult r = mieSphere(1.7782794100389228, Complex(3.1, 0.058));
  EXPECT_NEAR(r.g, -0.00387556654774353, 1e-12);  // direct Bessel evaluation (see above)
  EXPECT_GT(r.q_pr, r.q_ext);
}

/// Q_sca ≥ 0, Q_abs ≥ 0, |g| ≤ 1 and hence Q_abs ≤ Q_pr ≤ Q_ext + Q_sca; Q_pr ≤ Q_ext exactly
/// when g ≥ 0 (high-index spheres near x ≈ 2 can have g < 0, e.g. x = 1.778, m = 3.1 + 0.058i
/// gives g = −0.0039 in the direct Bessel evaluation too). Rounding allowance 1e-9 Q_ext.
bool physical(const MieResult& r) {
  const double eps = 1e-9 * r.q_ext;
  const bool finite = std::isfinite(r.q_ext) && std::isfinite(r.q_sca) && std::isfinite(r.g) &&
                      std::isfinite(r.q_pr);
  return finite && r.q_sca >= 0.0 && r.q_abs >= -eps && std::abs(r.g) <= 1.0 &&
         r.q_pr >= r.q_abs - eps && r.q_pr <= r.q_ext + r.q_sca + eps &&
         (r.g < 0.0 || r.q_pr <= r.q_ext + eps);
}

TEST(MieSphere, StableAcrossSizeParametersForOlivine) {
  const OpticalConstants oc = readLnk(test::opticalDataPath(test::kOlivineMg50));
  for (std::size_t i = 0; i < oc.n.size(); i += 2) {
    const Complex m(oc.n[i], oc.k[i]);
    for (int j = 0; j <= 28; ++j) {
      const double x = std::pow(10.0, -3.0 + 0.25 * j);
      const MieResult r = mieSphere(x, m);
      EXPECT_TRUE(physical(r)) << "x = " << x << " m = " << m << " Q_ext = " << r.q_ext
                               << " Q_sca = " << r.q_sca << " g = " << r.g;
      if (x >= 100.0) {  // extinction paradox with the x^(-2/3) edge term (van de Hulst 1957)
        EXPECT_NEAR(r.q_ext, 2.0, 3.0 * std::pow(x, -2.0 / 3.0)) << "x = " << x << " m = " << m;
      }
    }
  }
}

TEST(MieSphere, RejectsNonPhysicalArguments) {
  EXPECT_THROW(mieSphere(0.0, Complex(1.5, 0.1)), std::invalid_argument);
  EXPECT_THROW(mieSphere(-1.0, Complex(1.5, 0.1)), std::invalid_argument);
  EXPECT_THROW(mieSphere(1.0, Complex(1.5, -0.1)), std::invalid_argument);
  EXPECT_THROW(mieSphere(1.0, Complex(0.0, 0.0)), std::invalid_argument);
}

TEST(MieSphere, ASeriesBeyondTheTermLimitIsAnInputError) {
  // |m x| = 1.5e9 would need 1.5e9 terms (24 GB): a broken table or radius, not a grain.
  try {
    mieSphere(1e9, {1.5, 0.1});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("the limit is"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(mieSphere(1e3, {1.5, 0.1}));  // a 160 μm grain at 1 μm is fine
}

}  // namespace
}  // namespace dustflow
