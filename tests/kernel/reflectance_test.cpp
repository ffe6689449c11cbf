// POV-Ray's reflection and refraction formulas (reflectance.hpp) checked
// against the physics they approximate or state, and the interior list.
#include "interior_list.hpp"
#include "reflectance.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace vermeer {
namespace {

/// Textbook Fresnel reflectance of unpolarised light, (Rs + Rp) / 2, for
/// light going from index n1 into n2.
double textbook_fresnel(double cos_i, double n1, double n2) {
  const double sin_t = n1 / n2 * std::sqrt(1 - cos_i * cos_i);
  if (sin_t >= 1) return 1;
  const double cos_t = std::sqrt(1 - sin_t * sin_t);
  const double rs = (n1 * cos_i - n2 * cos_t) / (n1 * cos_i + n2 * cos_t);
  const double rp = (n1 * cos_t - n2 * cos_i) / (n1 * cos_t + n2 * cos_i);
  return 0.5 * (rs * rs + rp * rp);
}

TEST(Fresnel, MatchesTheFresnelEquationsForEveryAngle) {
  // POV-Ray's g-form takes the relative index n2/n1 (its ComputeRelativeIOR).
  for (double n2 : {1.33, 1.5, 2.4})
    for (double c = 0.02; c <= 1.0; c += 0.07) {
      EXPECT_NEAR(fresnel_reflectance(c, n2 / 1.0), textbook_fresnel(c, 1.0, n2), 1e-12) << n2 << " " << c;
    }
}

TEST(Fresnel, HeadOnGlassReflectsFourPercent) {
  EXPECT_NEAR(fresnel_reflectance(1.0, 1.5), 0.04, 1e-12);
  // Without a real g (a relative index below 1 past the critical angle) all
  // light is reflected.
  EXPECT_DOUBLE_EQ(fresnel_reflectance(0.1, 0.5), 1.0);
}

TEST(Schlick, AgreesHeadOnAndAtGrazingAndStaysCloseBetween) {
  for (double n : {1.33, 1.5, 2.4, 1 / 1.5}) {
    EXPECT_NEAR(schlick_reflectance(1.0, n), fresnel_reflectance(1.0, n), 1e-12) << n;
    double worst = 0;
    for (double c = 0.0; c <= 1.0; c += 0.01) worst = std::max(worst, std::abs(schlick_reflectance(c, n) - fresnel_reflectance(c, n)));
    // Schlick's error peaks near grazing (entering) or near the critical
    // angle (leaving): measured 0.060 (water), 0.036 (glass), 0.074
    // (diamond), 0.032 (leaving glass); docs/accuracy.md measures it in images.
    EXPECT_LT(worst, 0.08) << n;
    EXPECT_GT(worst, 1e-4) << "an approximation, not the same formula";
  }
  EXPECT_NEAR(schlick_reflectance(0.0, 1.5), 1.0, 1e-12);
  // Past the critical angle leaving glass, both reflect everything.
  EXPECT_DOUBLE_EQ(schlick_reflectance(0.3, 1 / 1.5), 1.0);
  EXPECT_DOUBLE_EQ(fresnel_reflectance(0.3, 1 / 1.5), 1.0);
}

TEST(Reflectivity, FalloffGoesFromMinFacingToMaxGrazing) {
  description::Finish f;
  f.reflection_min = Rgb(0.2);
  f.reflection_max = Rgb(0.8);
  f.reflection_falloff = 2;
  double w = 1;
  EXPECT_EQ(reflectivity(f, 1.0, 1.0, w), Rgb(0.2));
  EXPECT_DOUBLE_EQ(w, 0.8);  // weight: the larger of the two, whatever the angle
  w = 1;
  EXPECT_EQ(reflectivity(f, 0.0, 1.0, w), Rgb(0.8));
  w = 1;
  // (1 - cos)^falloff of the way from min to max.
  EXPECT_NEAR(reflectivity(f, 0.5, 1.0, w).x, 0.25 * 0.8 + 0.75 * 0.2, 1e-15);
}

TEST(Reflectivity, FresnelScalesBetweenMinAndMaxAndSetsTheWeight) {
  description::Finish f;
  f.reflection_min = Rgb(0.0);
  f.reflection_max = Rgb(1.0, 0.5, 0.25);
  f.reflection_fresnel = true;
  double w = 0.5;
  const Rgb r = reflectivity(f, 1.0, 1.5, w);
  EXPECT_NEAR(r.x, 0.04, 1e-12);
  EXPECT_NEAR(r.y, 0.02, 1e-12);
  EXPECT_NEAR(w, 0.5 * 0.04, 1e-12);
}

TEST(Metallic, FresnelCurveIsZeroFacingAndOneGrazing) {
  EXPECT_NEAR(metallic_fresnel(1.0), 0.0, 1e-6);
  EXPECT_NEAR(metallic_fresnel(0.0), 1.0, 1e-6);
  // Rises monotonically with the angle.
  double last = -1;
  for (double a = 0; a <= kPi / 2; a += 0.05) {
    const double F = metallic_fresnel(std::cos(a));
    EXPECT_GE(F, last);
    last = F;
  }
  // Facing: fully tinted by the surface colour.
  const Rgb c = metallic_tint(Rgb(1.0), Rgb(0.9, 0.5, 0.1), 1.0, 0.0);
  EXPECT_NEAR(c.y, 0.5, 1e-15);
}

TEST(Refract, ObeysSnellsLaw) {
  const Vec3 n{0, 1, 0};
  for (double ior : {1.0 / 1.5, 1.5 / 1.0, 1.0 / 2.4})
    for (double angle = 0.0; angle < 1.5; angle += 0.1) {
      const Vec3 d{std::sin(angle), -std::cos(angle), 0};
      Vec3 t;
      const double sin_t = ior * std::sin(angle);
      if (sin_t > 1) {
        EXPECT_FALSE(refract(d, n, ior, t)) << ior << " " << angle;
        continue;
      }
      ASSERT_TRUE(refract(d, n, ior, t));
      EXPECT_NEAR(glm::length(t), 1.0, 1e-12);
      EXPECT_NEAR(t.x, sin_t, 1e-12);  // the tangential part scales by the ior ratio
      EXPECT_LT(t.y, 0);               // and the ray goes on through the surface
    }
}

TEST(Refract, WorksWithTheNormalOnEitherSide) {
  const Vec3 d = glm::normalize(Vec3{1, -1, 0});
  Vec3 a, b;
  ASSERT_TRUE(refract(d, Vec3{0, 1, 0}, 0.8, a));
  ASSERT_TRUE(refract(d, Vec3{0, -1, 0}, 0.8, b));
  EXPECT_NEAR(glm::length(a - b), 0.0, 1e-15);
}

TEST(InteriorList, EntersAndLeavesInAnyOrder) {
  InteriorList l;
  EXPECT_TRUE(l.empty());
  l.append(3);
  l.append(7);
  l.append(9);
  EXPECT_EQ(l.back(), 9);
  EXPECT_TRUE(l.contains(7));
  EXPECT_TRUE(l.remove(7));
  EXPECT_FALSE(l.contains(7));
  EXPECT_FALSE(l.remove(7));
  EXPECT_EQ(l.size(), 2);
  EXPECT_EQ(l[0], 3);
  EXPECT_EQ(l[1], 9);
  for (int i = 0; i < InteriorList::kCapacity; ++i) l.append(100 + i);
  EXPECT_EQ(l.size(), InteriorList::kCapacity);
  EXPECT_FALSE(l.append(1));
}

}  // namespace
}  // namespace vermeer
