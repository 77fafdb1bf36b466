// Band-mean efficiencies (uniform in ln λ) and the star's Planck flux per band, the ingredients
// of a grain's weights in a multi-band radiation field.
#include "dustflow/optics/band_efficiency.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "dustflow/config/config.h"
#include "dustflow/core/units.h"
#include "dustflow/optics/mie.h"
#include "optics_test_paths.h"

namespace dustflow {
namespace {

std::vector<double> logEdges(double lo_um, double hi_um, int n) {
  std::vector<double> e;
  for (int b = 0; b <= n; ++b) e.push_back(lo_um * std::pow(hi_um / lo_um, double(b) / n));
  return e;
}

TEST(PlanckBandFractions, AddUpToOneWithOpenOuterBandsAndMatchTheSingleBandIntegral) {
  const std::vector<double> edges = logEdges(0.1, 1000.0, 24);
  for (double t : {1500.0, 10000.0}) {
    const std::vector<double> p = planckBandFractions(t, edges);
    double sum = 0.0;
    for (double x : p) sum += x;
    EXPECT_NEAR(sum, 1.0, 1e-9) << t;
    EXPECT_NEAR(p[5], planckBandFraction(t, edges[5], edges[6]), 1e-15);
    EXPECT_NEAR(p[0], planckBandFraction(t, 1e-4, edges[1]), 1e-15);
  }
}

TEST(BandMeanEfficiency, NarrowBandsApproachTheMieValueAndWideOnesTheLogMean) {
  const OpticalConstants oc = readLnk(test::opticalDataPath(test::kOlivineMg50));
  // A narrow band around 10 μm: the mean equals Q at its centre to second order in the width.
  const double c = 10.1, half = 1.001;  // between two table rows (n, k linear there)
  const std::vector<double> q = bandMeanEfficiency(oc, 2.0, QChoice::Extinction, {c / half, c * half});
  const MieResult m = mieSphere(2.0 * constants::kPi * 2.0 / c, refractiveIndexAt(oc, c));
  EXPECT_NEAR(q[0], m.q_ext, 1e-5 * m.q_ext);
  // A wide band (1–3 μm): the default midpoint rule against 4000 points, uniform in ln λ.
  const double a = 1.0, b = 3.0;
  double ref = 0.0;
  const int n = 4000;
  for (int k = 0; k < n; ++k) {
    const double lam = a * std::pow(b / a, (k + 0.5) / n);
    const MieResult r = mieSphere(2.0 * constants::kPi * 2.0 / lam, refractiveIndexAt(oc, lam));
    ref += r.q_pr / n;
  }
  const std::vector<double> w = bandMeanEfficiency(oc, 2.0, QChoice::RadiationPressure, {a, b});
  EXPECT_NEAR(w[0], ref, 1e-3 * ref);
}

TEST(BandMeanEfficiency, RejectsEdgesThatAreNotIncreasing) {
  const OpticalConstants oc = readLnk(test::opticalDataPath(test::kOlivineMg50));
  EXPECT_THROW(bandMeanEfficiency(oc, 2.0, QChoice::Extinction, {1.0, 1.0}), InputError);
  EXPECT_THROW(planckBandFractions(5000.0, {2.0, -1.0}), InputError);
}

}  // namespace
}  // namespace dustflow
