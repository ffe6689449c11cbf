// POV-Ray's lattice noise: range, continuity, lattice behaviour, and the
// noise patterns and turbulence built on it (POV-Ray 3.7 "Noise
// Generators", "Turbulence"; texture.cpp). Pixel-level agreement with
// POV-Ray is checked by the patterns_noise reference scene.
#include "noise.hpp"
#include "pigment.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace vermeer {
namespace {

Vec3 sample(int i) {
  // A spread of points, negative ones included, away from lattice planes.
  return {std::sin(i * 12.9898) * 37.0 + 0.123, std::cos(i * 78.233) * 29.0 - 0.377, std::sin(i * 3.7) * 41.0 + 0.71};
}

TEST(Noise, StaysInTheUnitIntervalAndUsesIt) {
  for (int generator : {1, 2}) {
    double lo = 1, hi = 0, sum = 0;
    const int n = 20000;
    for (int i = 0; i < n; ++i) {
      const double v = pov_noise(sample(i), generator);
      ASSERT_GE(v, 0.0);
      ASSERT_LE(v, 1.0);
      lo = std::min(lo, v);
      hi = std::max(hi, v);
      sum += v;
    }
    EXPECT_LT(lo, 0.2) << generator;
    EXPECT_GT(hi, 0.8) << generator;
    EXPECT_NEAR(sum / n, 0.5, 0.1) << generator;
  }
}

TEST(Noise, IsContinuousAcrossLatticeCells) {
  for (int i = 0; i < 200; ++i) {
    Vec3 p = glm::floor(sample(i));  // a lattice plane in every axis
    const double a = pov_noise(p - Vec3(1e-9), 2), b = pov_noise(p + Vec3(1e-9), 2);
    EXPECT_NEAR(a, b, 1e-6) << i;
    const Vec3 da = pov_dnoise(p - Vec3(1e-9)), db = pov_dnoise(p + Vec3(1e-9));
    EXPECT_NEAR(glm::length(da - db), 0.0, 1e-6) << i;
  }
}

TEST(Noise, DiffersBetweenCellsAndGeneratorsAndIsRepeatable) {
  const Vec3 p{0.3, 0.6, 0.2};
  EXPECT_NE(pov_noise(p, 2), pov_noise(p + Vec3(1, 0, 0), 2));
  EXPECT_NE(pov_noise(p, 1), pov_noise(p, 2));
  EXPECT_EQ(pov_noise(p, 2), pov_noise(p, 2));
  // Generator 2 is generator 1 stretched: (raw + 1.05242) * 0.48985582 vs raw + 0.5.
  const double raw = pov_noise(p, 1) - 0.5;
  ASSERT_GT(raw, -0.5);  // inside both clipping ranges at this point
  ASSERT_LT(raw, 0.5);
  EXPECT_NEAR(pov_noise(p, 2), (raw + 1.05242) * 0.48985582, 1e-12);
}

TEST(Turbulence, OneOctaveIsRescaledNoiseAndMoreOctavesAddDetail) {
  const Vec3 p{1.7, -2.2, 0.4};
  const double n = pov_noise(p, 2);
  EXPECT_NEAR(pov_turbulence(p, 1, 0.5, 2.0, 2), std::min(1.0, std::max(0.0, 2 * n - 0.5)), 1e-15);
  EXPECT_NEAR(pov_turbulence(p, 2, 0.5, 2.0, 2) - pov_turbulence(p, 1, 0.5, 2.0, 2),
              0.5 * (2 * pov_noise(p * 2.0, 2) - 0.5), 1e-15);
  EXPECT_EQ(pov_dturbulence(p, 1, 0.5, 2.0), pov_dnoise(p));
}

TEST(NoisePatterns, FollowTheirDefinitions) {
  description::Pigment pg;
  const Vec3 p{0.35, 1.25, -0.8};
  pg.pattern = description::Pattern::Bozo;
  EXPECT_EQ(pattern_value(pg, p), pov_noise(p, 2));
  pg.pattern = description::Pattern::Marble;
  EXPECT_EQ(pattern_value(pg, p), p.x);  // no turbulence: x alone
  pg.turbulent = true;
  pg.turbulence = Vec3(0.5);
  EXPECT_NEAR(pattern_value(pg, p), p.x + 0.5 * pov_turbulence(p, 6, 0.5, 2.0, 2), 1e-15);
  pg.pattern = description::Pattern::Wood;
  pg.turbulent = false;
  EXPECT_NEAR(pattern_value(pg, p), std::hypot(p.x, p.y), 1e-15);  // rings about z
  pg.pattern = description::Pattern::Granite;
  const double g = pattern_value(pg, p);
  EXPECT_GT(g, 0.0);
  EXPECT_LE(g, 1.0);  // at most 0.5 * (1 + 1/2 + ... + 1/32)
  // The turbulence warp moves the point a non-noise pattern sees.
  pg.pattern = description::Pattern::Gradient;
  pg.gradient = {1, 0, 0};
  pg.turbulent = true;
  pg.turbulence = Vec3(0.3);
  EXPECT_NEAR(pattern_value(pg, p), p.x + 0.3 * pov_dturbulence(p, 6, 0.5, 2.0).x, 1e-15);
}

}  // namespace
}  // namespace vermeer
