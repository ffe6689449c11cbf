// Crackle and cells ("Crackle", "Cells"): properties that follow from
// POV-Ray 3.7's definitions, checked at chosen points.
#include "cell_patterns.hpp"
#include "pigment.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace vermeer {
namespace {

using description::Pattern;
using description::Pigment;

Pigment crackle() {
  Pigment pg;
  pg.pattern = Pattern::Crackle;
  pg.noise_generator = 2;
  return pg;
}

TEST(CellPatterns, RandomTableIsBoostsMersenneTwisterOverTwoToThe32) {
  // PatternRands: mt19937 (seed 5489) draws divided by 2^32; the first
  // draw of that generator is 3499211612 (C++ [rand.predef] fixes the
  // 10000th, 4123659995, which the table's last entries cannot show).
  EXPECT_DOUBLE_EQ(pattern_random(0), 3499211612.0 / 4294967296.0);
  EXPECT_DOUBLE_EQ(pattern_random(32768), pattern_random(0));
  for (std::size_t i = 0; i < 32768; i += 97) {
    EXPECT_GE(pattern_random(i), 0.0);
    EXPECT_LT(pattern_random(i), 1.0);
  }
}

TEST(CellPatterns, CellPointLiesInItsCube) {
  for (int x = -3; x <= 3; ++x)
    for (int y = -3; y <= 3; ++y) {
      const Vec3 q = crackle_cell_point(x, y, 5);
      EXPECT_GE(q.x, x);
      EXPECT_LT(q.x, x + 1);
      EXPECT_GE(q.y, y);
      EXPECT_LT(q.y, y + 1);
      EXPECT_GE(q.z, 5);
      EXPECT_LT(q.z, 6);
    }
  // Different cubes, different points (the offsets in the cube differ).
  EXPECT_NE(crackle_cell_point(0, 0, 0) - Vec3(0.0), crackle_cell_point(1, 0, 0) - Vec3(1, 0, 0));
}

TEST(CellPatterns, CellsIsConstantInEachUnitCube) {
  const double a = cells_value({0.1, 0.2, 0.3});
  EXPECT_EQ(cells_value({0.9, 0.8, 0.7}), a);
  int differ = 0;
  for (int i = 1; i < 20; ++i) differ += cells_value({0.5 + i, 0.5, 0.5}) != a;
  EXPECT_GT(differ, 15);
  // floor, not truncation: the cubes either side of 0 are different cells.
  EXPECT_NE(cells_value({-0.5, 0.5, 0.5}), cells_value({0.5, 0.5, 0.5}));
}

TEST(CellPatterns, CrackleIsZeroAtACellPointsNeighbourBoundaryAndGrowsTowardThePoint) {
  // With the default form <-1, 1, 0> the value is (second - nearest) distance:
  // at the cell point itself it is the distance to the next point, clipped to 1.
  const Pigment pg = crackle();
  const Vec3 a = crackle_cell_point(0, 0, 0);
  const Vec3 b = crackle_cell_point(1, 0, 0);
  EXPECT_GT(pattern_value(pg, a), 0.2);
  // Walking from a to b the value falls to 0 where both are equally near
  // (if no third point is nearer there) and rises again.
  double lowest = 1.0;
  for (int i = 0; i <= 200; ++i) lowest = std::min(lowest, pattern_value(pg, a + (b - a) * (i / 200.0)));
  EXPECT_LT(lowest, 0.02);
  for (int i = 0; i < 50; ++i) {
    const double v = pattern_value(pg, {0.13 * i, 0.7 - 0.05 * i, 0.31 * i});
    EXPECT_GE(v, 0.0);
    EXPECT_LE(v, 1.0);
  }
}

TEST(CellPatterns, CrackleFormWeighsTheNearestDistances) {
  Pigment near = crackle();
  near.crackle_form = Vec3(1, 0, 0);  // the distance to the nearest point
  const Vec3 a = crackle_cell_point(2, -1, 3);
  EXPECT_NEAR(pattern_value(near, a), 0.0, 1e-12);
  EXPECT_NEAR(pattern_value(near, a + Vec3(0.01, 0, 0)), 0.01, 1e-9);
  // Metric 1: the same distance measured in x + y + z.
  near.crackle_metric = 1.0;
  EXPECT_NEAR(pattern_value(near, a + Vec3(0.01, -0.01, 0.005)), 0.025, 1e-9);
  // A general metric, 3: (sum |d|^3)^(1/3).
  near.crackle_metric = 3.0;
  EXPECT_NEAR(pattern_value(near, a + Vec3(0.02, 0.02, 0)), std::cbrt(2 * 0.02 * 0.02 * 0.02), 1e-9);
  // The offset adds to each distance before the root: sqrt(0 + 0.3^2).
  near.crackle_metric = 2.0;
  near.crackle_offset = 0.3;
  EXPECT_NEAR(pattern_value(near, a), 0.3, 1e-9);
}

TEST(CellPatterns, SolidCrackleIsOneValuePerCell) {
  Pigment pg = crackle();
  pg.crackle_solid = true;
  const Vec3 a = crackle_cell_point(4, 4, 4);
  const double v = pattern_value(pg, a);
  EXPECT_EQ(pattern_value(pg, a + Vec3(0.01, 0.01, -0.01)), v);
  EXPECT_DOUBLE_EQ(v, std::clamp(v, 0.0, 1.0));
}

}  // namespace
}  // namespace vermeer
