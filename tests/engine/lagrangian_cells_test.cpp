#include "dustflow/engine/lagrangian_cells.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

namespace dustflow {
namespace {

// Hand-computed: the square [ϱ0, ϱ0 + d] × [z0, z0 + d] sweeps the ring V = 2π (ϱ0 + d/2) d².
TEST(LagrangianCells, SquareRingVolume) {
  const double r0 = 45.0, z0 = 2.0, d = 0.5;
  const std::array<Point2, 4> sq = {{{r0, z0}, {r0 + d, z0}, {r0 + d, z0 + d}, {r0, z0 + d}}};
  EXPECT_NEAR(quadrilateralArea(sq), d * d, 1e-14);
  EXPECT_NEAR(ringVolume(sq), 2 * M_PI * (r0 + d / 2) * d * d, 1e-12);
  // Orientation does not matter.
  const std::array<Point2, 4> cw = {sq[0], sq[3], sq[2], sq[1]};
  EXPECT_NEAR(ringVolume(cw), ringVolume(sq), 1e-12);
}

// A trapezoid: Pappus with the area centroid, not the mean of the corners.
TEST(LagrangianCells, TrapezoidUsesTheAreaCentroid) {
  // Corners (0,0), (2,0), (1,1), (0,1): area 1.5, ∫ϱ dA = ∫0^1 (2-z)²/2 dz = 7/6.
  const std::array<Point2, 4> t = {{{0, 0}, {2, 0}, {1, 1}, {0, 1}}};
  EXPECT_NEAR(quadrilateralArea(t), 1.5, 1e-14);
  EXPECT_NEAR(ringVolume(t), 2 * M_PI * 7.0 / 6.0, 1e-13);
}

// A uniformly expanding grid, (ϱ, z) → s (ϱ, z): every cell's V/V0 = s³.
TEST(LagrangianCells, UniformExpansionDilutesAsTheCube) {
  const std::array<Point2, 4> c0 = {{{44.0, 1.0}, {44.7, 1.1}, {44.8, 1.9}, {43.9, 2.0}}};
  for (double s : {1.0, 1.5, 3.0}) {
    std::array<Point2, 4> c = c0;
    for (auto& p : c) p = {p.rho * s, p.z * s};
    EXPECT_NEAR(ringVolume(c) / ringVolume(c0), s * s * s, 1e-12 * s * s * s);
  }
}

// Four grains of the square [ϱ0, ϱ0 + d] × [z0, z0 + d] drift outward by Δϱ per cadence step:
// V/V0 = ϱ_c(k) / ϱ_c(0) (Pappus, the area is kept); a corner grain that ends after step 1 makes
// the later ratios NaN, and a sample off the cadence axis ends a path.
TEST(LagrangianCells, DriftingSquareFromTrajectories) {
  const UnitSystem units(2.0, 2.0);
  const double cadence_d = 1.0, t_end_d = 3.0, r0 = 45.0, z0 = 2.0, d = 0.5, dr = 1.5;
  const std::array<Point2, 4> corner = {{{0, 0}, {d, 0}, {d, d}, {0, d}}};
  auto trajectory = [&](int id) {
    Trajectory t;
    t.id = id;
    const int n = id == 2 ? 2 : 4;  // grain 2 ends after t = 1 d
    for (int k = 0; k < n; ++k) {
      Sample s;
      s.t = k * cadence_d / units.scaledToDays(1.0);
      s.y[kRho] = r0 + corner[id].rho + k * dr;
      s.y[kZ] = z0 + corner[id].z;
      t.samples.push_back(s);
    }
    Sample off;  // between two cadence times: not on the axis, ends the path
    off.t = 0.5 * cadence_d / units.scaledToDays(1.0);
    if (id == 0) t.samples.insert(t.samples.begin() + 1, off);
    return t;
  };
  const std::vector<Point2> p0 = cadencePath(trajectory(0), units, cadence_d);
  ASSERT_EQ(p0.size(), 1u);  // stops at the off-axis sample
  std::map<int, int> reads;
  const auto read = [&](int id) {
    ++reads[id];
    Trajectory t = trajectory(id);
    if (id == 0) t.samples.erase(t.samples.begin() + 1);
    return t;
  };
  const CellTable cells = buildCells({{0, 1, 2, 3}, {0, 1, 2, 3}}, cadence_d, t_end_d, units, read);
  EXPECT_EQ(cells.time_days, (std::vector<double>{0.0, 1.0, 2.0, 3.0}));
  ASSERT_EQ(cells.corners.size(), 2u);
  ASSERT_EQ(cells.volume_ratio.size(), 8u);
  for (int id = 0; id < 4; ++id) EXPECT_EQ(reads[id], 1) << id;  // each corner read once
  const double rc = r0 + d / 2;
  EXPECT_NEAR(cells.volume0_rstar3[0], 2 * M_PI * rc * d * d, 1e-10);
  EXPECT_NEAR(cells.volume_ratio[0], 1.0, 1e-14);
  EXPECT_NEAR(cells.volume_ratio[1], (rc + dr) / rc, 1e-12);
  EXPECT_TRUE(std::isnan(cells.volume_ratio[2]));
  EXPECT_TRUE(std::isnan(cells.volume_ratio[3]));
}

}  // namespace
}  // namespace dustflow
