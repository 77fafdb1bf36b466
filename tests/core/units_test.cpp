#include "dustflow/core/units.h"

#include <gtest/gtest.h>

namespace dustflow {

// docs/model.md §1 checks of the time unit.
TEST(Units, HerbigAeTimeUnitAndPeriod) {
  const UnitSystem u(2.0, 2.0);
  EXPECT_NEAR(u.time_s(), 3185.0, 3.0);  // t0 ≈ 3185 s
  const double p = u.keplerPeriod_days(44.28);
  EXPECT_GT(p, 67.0);  // ≈ 67–68 d at R_in (P3 quotes 67 d)
  EXPECT_LT(p, 68.5);  // IAU constants give 68.26 d
}

TEST(Units, TTauPeriodLaw) {
  const UnitSystem u(0.5, 2.0);
  // 0.464 (R/R*)^1.5 d: 7.47 d at 6.38 R*, 41.5 d at 20 R*
  EXPECT_NEAR(u.keplerPeriod_days(1.0), 0.464, 0.001);
  EXPECT_NEAR(u.keplerPeriod_days(6.38), 7.47, 0.02);
  EXPECT_NEAR(u.keplerPeriod_days(20.0), 41.5, 0.1);
}

TEST(Units, AuConversionRoundTrip) {
  const UnitSystem u(2.0, 2.0);
  EXPECT_NEAR(u.scaledToAu(44.28), 0.412, 0.001);  // R_in = 44.28 R* = 0.412 au (P3 §2.1)
  EXPECT_NEAR(u.auToScaled(u.scaledToAu(12.5)), 12.5, 1e-12);
  EXPECT_NEAR(u.scaledToDays(u.daysToScaled(3.0)), 3.0, 1e-12);
}

TEST(Units, RejectsNonPositive) {
  EXPECT_THROW(UnitSystem(0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(UnitSystem(1.0, -1.0), std::invalid_argument);
}

}  // namespace dustflow
