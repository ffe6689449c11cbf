// The ovus plugin (POV-Ray 3.7 "Ovus"): the bottom and top spheres and the
// lemon joining them, a closed surface without steps (hits along a
// meridian move continuously), every crossing against the inside rule,
// distant rays, and POV-Ray's sphere substitute.
#include "primitive_test_support.hpp"

#include <vermeer/kernel/error.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace vermeer {
namespace {

using test::call;
using test::param;
using Collect = test::CollectHits;
using test::plugins;

PluginObject<Primitive> ovus(double bottom, double top, std::vector<std::string>* warnings = nullptr) {
  return plugins().create_primitive(call("ovus", {param("bottom_radius", bottom), param("top_radius", top)}), warnings);
}

TEST(Ovus, PolesAreTheSpheres) {
  for (auto [bottom, top] : {std::pair{1.0, 0.6}, std::pair{0.6, 1.1}}) {
    auto egg = ovus(bottom, top);
    SurfaceHit h;
    ASSERT_TRUE(egg->intersect(Ray{Vec3{0, -5, 0}, Vec3{0, 1, 0}}, 0, kInfinity, h));
    EXPECT_NEAR(h.t, 5 - bottom, 1e-13);
    EXPECT_NEAR(glm::normalize(h.normal).y, -1, 1e-12);
    ASSERT_TRUE(egg->intersect(Ray{Vec3{0, 5, 0}, Vec3{0, -1, 0}}, 0, kInfinity, h));
    EXPECT_NEAR(h.t, 5 - bottom - top, 1e-13);
    EXPECT_TRUE(egg->inside(Vec3{0, bottom * 0.5, 0}));
    EXPECT_FALSE(egg->inside(Vec3{0, bottom + top + 0.01, 0}));
    EXPECT_FALSE(egg->inside(Vec3{std::max(bottom, top) * 1.01, bottom * 0.5, 0}));
  }
}

TEST(Ovus, TheProfileIsContinuousAcrossThePieces) {
  // Horizontal rays at rising heights: the silhouette radius never jumps.
  for (auto [bottom, top] : {std::pair{1.0, 0.6}, std::pair{0.6, 1.1}}) {
    auto egg = ovus(bottom, top);
    double previous = -1;
    for (int i = 1; i < 2000; ++i) {
      const double y = -bottom + (bottom + bottom + top) * i / 2000.0;
      SurfaceHit h;
      ASSERT_TRUE(egg->intersect(Ray{Vec3{-5, y, 0}, Vec3{1, 0, 0}}, 0, kInfinity, h)) << y;
      const double radius = 5 - h.t;
      if (previous >= 0) {
        EXPECT_LT(std::abs(radius - previous), 0.06) << y;
      }
      previous = radius;
      // The normal points out and lies in the meridian plane.
      EXPECT_LT(h.normal.x, 0);
      EXPECT_NEAR(h.normal.z, 0, 1e-12);
    }
  }
}

TEST(Ovus, CrossingsAgreeWithTheInsideRule) {
  for (auto [bottom, top] : {std::pair{1.0, 0.6}, std::pair{0.6, 1.1}, std::pair{1.0, 1.0}}) {
    auto egg = ovus(bottom, top);
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> unit(-1, 1);
    int checked = 0;
    for (int r = 0; r < 400; ++r) {
      const Vec3 dir = glm::normalize(Vec3{unit(rng), unit(rng), unit(rng)});
      const Vec3 target{0.8 * unit(rng), bottom * 0.5 + unit(rng), 0.8 * unit(rng)};
      const Ray ray{target - 6.0 * dir, dir};
      Collect c;
      egg->all_hits(ray, 0, kInfinity, c);
      ASSERT_EQ(c.hits.size() % 2, 0u) << r;
      for (std::size_t i = 0; i + 1 < c.hits.size(); ++i) {
        if (c.hits[i + 1].t - c.hits[i].t < 1e-7) continue;
        const Vec3 mid = ray.origin + 0.5 * (c.hits[i].t + c.hits[i + 1].t) * dir;
        EXPECT_EQ(egg->inside(mid), c.entering[i]) << r;
        ++checked;
      }
    }
    EXPECT_GT(checked, 150);
  }
}

TEST(Ovus, DistantRaysKeepTheirPrecision) {
  auto egg = ovus(1, 0.6);
  for (double distance : {1e2, 1e5, 1e7}) {
    const Vec3 dir = glm::normalize(Vec3{1, 0.001, 0.002});
    SurfaceHit h;
    ASSERT_TRUE(egg->intersect(Ray{Vec3{0, 0.9, 0} - distance * dir, dir}, 0, kInfinity, h)) << distance;
    // The point lies on the lemon's circle, whatever the distance.
    double lo = 0, hi = 1;  // the lemon meridian at this height, by bisection on inside()
    for (int i = 0; i < 100; ++i) {
      const double m = 0.5 * (lo + hi);
      (egg->inside(Vec3{m, h.point.y, 0}) ? lo : hi) = m;
    }
    EXPECT_NEAR(std::sqrt(h.point.x * h.point.x + h.point.z * h.point.z), lo, 1e-9) << distance;
  }
}

TEST(Ovus, ATopRadiusTwiceTheBottomIsASphere) {
  std::vector<std::string> warnings;
  auto ball = ovus(0.5, 1.2, &warnings);
  ASSERT_EQ(warnings.size(), 1u);
  SurfaceHit h;
  ASSERT_TRUE(ball->intersect(Ray{Vec3{-5, 0.5, 0}, Vec3{1, 0, 0}}, 0, kInfinity, h));
  EXPECT_NEAR(h.t, 5 - 1.2, 1e-13);
  EXPECT_THROW(ovus(-1, 0.5), KernelError);
}

}  // namespace
}  // namespace vermeer
