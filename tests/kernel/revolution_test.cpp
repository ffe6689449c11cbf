// The lathe and sor plugins (POV-Ray 3.7 "Lathe", "Surface of
// Revolution"): hits and outward normals on a tube, a washer and each
// spline kind, level and distant rays, every crossing against the inside
// rule, sor's interpolation of its points and its end discs, bad points.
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

PluginObject<Primitive> revolution(const char* keyword, const VectorList& points, std::vector<Parameter> more = {}) {
  std::vector<Parameter> ps{param("count", static_cast<double>(points.size())), param("points", points)};
  for (auto& p : more) ps.push_back(std::move(p));
  return plugins().create_primitive(call(keyword, std::move(ps)));
}

/// Random rays through the object's box: crossings in pairs, each span's
/// midpoint inside exactly when the ray entered there.
void check_crossings(const Primitive& shape, unsigned seed, int min_checked) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1, 1);
  const Bounds3 b = shape.bounds();
  const Vec3 centre = 0.5 * (b.lower + b.upper), half = 0.5 * (b.upper - b.lower);
  int checked = 0;
  for (int r = 0; r < 400; ++r) {
    const Vec3 dir = glm::normalize(Vec3{unit(rng), unit(rng), unit(rng)});
    const Vec3 target = centre + half * Vec3{unit(rng), unit(rng), unit(rng)};
    const Ray ray{target - 10.0 * glm::length(half) * dir, dir};
    Collect c;
    shape.all_hits(ray, 0, kInfinity, c);
    ASSERT_EQ(c.hits.size() % 2, 0u) << "ray " << r;
    for (std::size_t i = 0; i + 1 < c.hits.size(); ++i) {
      if (c.hits[i + 1].t - c.hits[i].t < 1e-7) continue;
      const Vec3 mid = ray.origin + 0.5 * (c.hits[i].t + c.hits[i + 1].t) * dir;
      EXPECT_EQ(shape.inside(mid), c.entering[i]) << "ray " << r << " crossing " << i;
      ++checked;
    }
  }
  EXPECT_GT(checked, min_checked);
}

TEST(Lathe, LinearTubeHitsWithOutwardNormals) {
  auto tube = revolution("lathe", VectorList{Vec3{1, 0, 0}, Vec3{1, 1, 0}});
  SurfaceHit h;
  ASSERT_TRUE(tube->intersect(Ray{Vec3{-3, 0.5, 0}, Vec3{1, 0.1, 0}}, 0, kInfinity, h));
  EXPECT_NEAR(h.t, 2.0, 1e-13);
  EXPECT_NEAR(glm::normalize(h.normal).x, -1.0, 1e-12);
  // From the axis outwards: the wall, normal along the ray (the tube's inside is r < 1).
  ASSERT_TRUE(tube->intersect(Ray{Vec3{0, 0.5, 0}, Vec3{0, 0, 2}}, 0, kInfinity, h));
  EXPECT_NEAR(h.t, 0.5, 1e-13);
  EXPECT_NEAR(glm::normalize(h.normal).z, 1.0, 1e-12);
  EXPECT_TRUE(tube->inside(Vec3{0.5, 0.5, 0}));
  EXPECT_FALSE(tube->inside(Vec3{1.5, 0.5, 0}));
  EXPECT_FALSE(tube->inside(Vec3{0.5, 1.5, 0}));
  // Misses: above, and passing outside.
  EXPECT_FALSE(tube->intersect(Ray{Vec3{-3, 1.5, 0}, Vec3{1, 0, 0}}, 0, kInfinity, h));
  EXPECT_FALSE(tube->intersect(Ray{Vec3{-3, 0.5, 1.01}, Vec3{1, 0, 0}}, 0, kInfinity, h));
}

TEST(Lathe, LevelAndNearlyLevelRaysAgree) {
  auto washer = revolution("lathe", VectorList{Vec3{0.5, 0, 0}, Vec3{1, 0, 0}, Vec3{1.2, 1, 0}, Vec3{0.5, 1, 0}, Vec3{0.5, 0, 0}});
  // Either side of the switch between the two methods (|d_y| = 1e-3 |d|).
  for (double tilt : {0.0, 1e-9, 1e-5, 0.999e-3, 1.001e-3, 2e-3}) {
    const Vec3 dir = glm::normalize(Vec3{1, tilt, 0});
    const Vec3 o{-3, 0.5, 0.2};
    Collect c;
    washer->all_hits(Ray{o, dir}, 0, kInfinity, c);
    ASSERT_EQ(c.hits.size(), 4u) << tilt;
    // The outer wall r = 1 + 0.2 y, met first: bisected in long double.
    auto f = [&](long double t) {
      const long double x = o.x + t * dir.x, y = o.y + t * dir.y, z = o.z + t * dir.z;
      return std::sqrt(x * x + z * z) - (1 + 0.2L * y);
    };
    long double lo = 0, hi = 2.5;
    for (int i = 0; i < 200; ++i) {
      const long double m = (lo + hi) / 2;
      (f(m) > 0 ? lo : hi) = m;
    }
    EXPECT_NEAR(c.hits[0].t, static_cast<double>(lo), 1e-12) << tilt;
    EXPECT_TRUE(c.entering[0]);
    EXPECT_FALSE(c.entering[1]);
  }
}

TEST(Lathe, EveryCrossingAgreesWithTheInsideRuleForEachSpline) {
  const VectorList linear{Vec3{0.5, 0, 0}, Vec3{1, 0, 0}, Vec3{1.2, 1, 0}, Vec3{0.5, 1, 0}, Vec3{0.5, 0, 0}};
  const VectorList quadratic{Vec3{0.3, -0.5, 0}, Vec3{0, 0, 0}, Vec3{1, 0.3, 0}, Vec3{0.6, 1, 0}, Vec3{0, 1.2, 0}};
  const VectorList cubic{Vec3{0, -0.3, 0}, Vec3{0, 0, 0}, Vec3{1, 0.2, 0}, Vec3{0.4, 0.6, 0}, Vec3{0.9, 1, 0},
                         Vec3{0, 1.3, 0}, Vec3{0, 1.6, 0}};
  const VectorList bezier{Vec3{0, 0, 0}, Vec3{1.5, 0, 0}, Vec3{0.2, 1, 0}, Vec3{0.8, 1.5, 0},
                          Vec3{0.8, 1.5, 0}, Vec3{0.6, 1.8, 0}, Vec3{0.3, 2, 0}, Vec3{0, 2, 0}};
  check_crossings(*revolution("lathe", linear), 1, 200);
  check_crossings(*revolution("lathe", quadratic, {param("quadratic_spline", true)}), 2, 150);
  check_crossings(*revolution("lathe", cubic, {param("cubic_spline", true)}), 3, 150);
  check_crossings(*revolution("lathe", bezier, {param("bezier_spline", true)}), 4, 150);
}

TEST(Lathe, DistantRaysKeepTheirPrecision) {
  auto tube = revolution("lathe", VectorList{Vec3{1, 0, 0}, Vec3{1, 1, 0}});
  for (double distance : {1e2, 1e5, 1e7}) {
    const Vec3 dir = glm::normalize(Vec3{1, 0.01, 0});
    SurfaceHit h;
    ASSERT_TRUE(tube->intersect(Ray{Vec3{-1, 0.5, 0} - distance * dir, dir}, 0, kInfinity, h)) << distance;
    EXPECT_NEAR(h.t, distance, 1e-15 * distance + 1e-10) << distance;
  }
}

TEST(Lathe, BadCountsAreErrors) {
  EXPECT_THROW(plugins().create_primitive(call("lathe", {param("count", 3.0), param("points", VectorList{Vec3{1}, Vec3{2}})})),
               KernelError);
  EXPECT_THROW(revolution("lathe", VectorList{Vec3{1, 0, 0}}), KernelError);
  EXPECT_THROW(revolution("lathe", VectorList{Vec3{1, 0, 0}, Vec3{1, 1, 0}, Vec3{0, 1, 0}}, {param("cubic_spline", true)}),
               KernelError);
}

TEST(Sor, CylinderWithEndDiscs) {
  auto s = revolution("sor", VectorList{Vec3{1, -1, 0}, Vec3{1, 0, 0}, Vec3{1, 1, 0}, Vec3{1, 2, 0}});
  SurfaceHit h;
  ASSERT_TRUE(s->intersect(Ray{Vec3{-3, 0.5, 0}, Vec3{1, 0, 0}}, 0, kInfinity, h));
  EXPECT_NEAR(h.t, 2.0, 1e-13);
  EXPECT_NEAR(glm::normalize(h.normal).x, -1.0, 1e-12);
  ASSERT_TRUE(s->intersect(Ray{Vec3{0.2, 3, 0}, Vec3{0, -1, 0}}, 0, kInfinity, h));
  EXPECT_NEAR(h.t, 2.0, 1e-13);
  EXPECT_EQ(glm::normalize(h.normal), Vec3(0, 1, 0));
  EXPECT_TRUE(s->inside(Vec3{0.5, 0.5, 0.5}));
  EXPECT_FALSE(s->inside(Vec3{0.5, 1.5, 0}));
  // Open: through the top, only the wall from inside.
  auto open = revolution("sor", VectorList{Vec3{1, -1, 0}, Vec3{1, 0, 0}, Vec3{1, 1, 0}, Vec3{1, 2, 0}}, {param("open", true)});
  Collect c;
  open->all_hits(Ray{Vec3{0.2, 3, 0}, Vec3{0, -1, 0}}, 0, kInfinity, c);
  EXPECT_TRUE(c.hits.empty());
}

TEST(Sor, PassesThroughItsPoints) {
  const VectorList points{Vec3{0.5, -0.5, 0}, Vec3{0.8, 0, 0}, Vec3{1.2, 0.7, 0}, Vec3{0.4, 1.5, 0}, Vec3{0.6, 2, 0}, Vec3{0.3, 2.5, 0}};
  auto s = revolution("sor", points);
  for (std::size_t i = 1; i + 1 < points.size(); ++i) {
    SurfaceHit h;
    ASSERT_TRUE(s->intersect(Ray{Vec3{-3, points[i].y + (i == 1 ? 1e-9 : 0.0), 0}, Vec3{1, 0, 0}}, 0, kInfinity, h)) << i;
    EXPECT_NEAR(3 - h.t, points[i].x, 1e-8) << i;
  }
  check_crossings(*s, 7, 200);
}

TEST(Sor, BadPointsAreErrors) {
  EXPECT_THROW(revolution("sor", VectorList{Vec3{1, 0, 0}, Vec3{1, 1, 0}, Vec3{1, 2, 0}}), KernelError);
  EXPECT_THROW(revolution("sor", VectorList{Vec3{1, 0, 0}, Vec3{1, 1, 0}, Vec3{1, 0.5, 0}, Vec3{1, 2, 0}}), KernelError);
  EXPECT_THROW(revolution("sor", VectorList{Vec3{1, 0, 0}, Vec3{-1, 1, 0}, Vec3{1, 2, 0}, Vec3{1, 3, 0}}), KernelError);
}

}  // namespace
}  // namespace vermeer
