#include "dustflow/engine/grain_optics.h"

#include <gtest/gtest.h>

#include "../support/test_paths.h"
#include "dustflow/optics/planck_average.h"

namespace dustflow {
namespace {

std::string olivine() { return test::opticalDataFile("ol-mg50-Dorschner1995.lnk"); }

TEST(GrainOpticsResolver, NumbersPassThrough) {
  GrainConfig g;
  g.q_star = 1.7;
  g.density_kg_m3 = 2500;
  const ResolvedOptics r = GrainOpticsResolver().resolve(g, 10000.0);
  EXPECT_DOUBLE_EQ(r.q_star, 1.7);
  EXPECT_DOUBLE_EQ(r.density_kg_m3, 2500.0);
}

TEST(GrainOpticsResolver, MieAndFileDensity) {
  GrainConfig g;
  g.q_star_mie = true;
  g.density_from_file = true;
  g.optical_constants = olivine();
  GrainOpticsResolver resolver;
  const ResolvedOptics r = resolver.resolve(g, 10000.0);
  EXPECT_DOUBLE_EQ(r.q_star, planckAveragedQ(readLnk(olivine()), 2.0, 10000.0, QChoice::Extinction));
  EXPECT_NEAR(r.q_star, 2.2, 0.1);       // x ≈ 25 at 0.5 μm: close to the extinction limit 2
  EXPECT_DOUBLE_EQ(r.density_kg_m3, 3710.0);  // Dorschner header 3.71 g cm^-3
  g.q_choice = QStarChoice::RadiationPressure;
  EXPECT_LT(resolver.resolve(g, 10000.0).q_star, r.q_star);  // Q_pr < Q_ext (forward scattering)
}

TEST(GrainOpticsResolver, MissingTableIsAnInputErrorNamingIt) {
  GrainConfig g;
  g.q_star_mie = true;
  g.optical_constants = "/nonexistent/table.lnk";
  try {
    GrainOpticsResolver().resolve(g, 10000.0);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/table.lnk"), std::string::npos);
  }
}

}  // namespace
}  // namespace dustflow
