// The prism plugin (POV-Ray 3.7 "Prism"): linear sub-curves with a hole,
// spline segments, caps and sides with outward normals, misses, the inside
// rule against every crossing, open prisms, grazing rays and bad counts.
#include "primitive_test_support.hpp"

#include <vermeer/kernel/error.hpp>

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace vermeer {
namespace {

using test::call;
using test::param;
using Collect = test::CollectHits;
using test::plugins;

PluginObject<Primitive> prism(double h1, double h2, const VectorList& points, std::vector<Parameter> more = {}) {
  std::vector<Parameter> ps{param("height1", h1), param("height2", h2),
                            param("count", static_cast<double>(points.size())), param("points", points)};
  for (auto& p : more) ps.push_back(std::move(p));
  return plugins().create_primitive(call("prism", std::move(ps)));
}

/// A 2x2 square with a 1x1 square hole, as two closed sub-curves.
VectorList square_with_hole() {
  return {Vec3{-1, -1, 0}, Vec3{1, -1, 0},     Vec3{1, 1, 0},      Vec3{-1, 1, 0},     Vec3{-1, -1, 0},
          Vec3{-0.5, -0.5, 0}, Vec3{0.5, -0.5, 0}, Vec3{0.5, 0.5, 0}, Vec3{-0.5, 0.5, 0}, Vec3{-0.5, -0.5, 0}};
}

TEST(Prism, CapsAndSidesWithOutwardNormals) {
  auto p = prism(0, 1, square_with_hole());
  SurfaceHit h;
  ASSERT_TRUE(p->intersect(Ray{Vec3{0.75, 3, 0}, Vec3{0, -1, 0}}, 0, kInfinity, h));
  EXPECT_DOUBLE_EQ(h.t, 2.0);
  EXPECT_EQ(glm::normalize(h.normal), Vec3(0, 1, 0));
  ASSERT_TRUE(p->intersect(Ray{Vec3{-3, 0.5, 0.75}, Vec3{1, 0, 0}}, 0, kInfinity, h));
  EXPECT_DOUBLE_EQ(h.t, 2.0);
  EXPECT_EQ(glm::normalize(h.normal), Vec3(-1, 0, 0));
  // The hole's wall faces into the hole: from the hole's centre along +x, normal -x.
  ASSERT_TRUE(p->intersect(Ray{Vec3{0, 0.5, 0}, Vec3{1, 0, 0}}, 0, kInfinity, h));
  EXPECT_DOUBLE_EQ(h.t, 0.5);
  EXPECT_EQ(glm::normalize(h.normal), Vec3(-1, 0, 0));
}

TEST(Prism, MissesTheHoleAndTheOutside) {
  auto p = prism(1, 0, square_with_hole());  // heights in either order
  SurfaceHit h;
  EXPECT_FALSE(p->intersect(Ray{Vec3{0, 3, 0}, Vec3{0, -1, 0}}, 0, kInfinity, h));
  EXPECT_FALSE(p->intersect(Ray{Vec3{1.5, 3, 0}, Vec3{0, -1, 0}}, 0, kInfinity, h));
  EXPECT_FALSE(p->intersect(Ray{Vec3{-3, 1.5, 0.75}, Vec3{1, 0, 0}}, 0, kInfinity, h));
  EXPECT_TRUE(p->inside(Vec3{0.75, 0.5, 0}));
  EXPECT_FALSE(p->inside(Vec3{0, 0.5, 0}));
  EXPECT_FALSE(p->inside(Vec3{0.75, 1.5, 0}));
  EXPECT_FALSE(p->inside(Vec3{0.75, 1.0, 0}));  // y < height2, half-open as POV-Ray
  EXPECT_TRUE(p->inside(Vec3{0.75, 0.0, 0}));
}

TEST(Prism, OpenHasNoCaps) {
  auto p = prism(0, 1, square_with_hole(), {param("open", true)});
  SurfaceHit h;
  EXPECT_FALSE(p->intersect(Ray{Vec3{0.75, 3, 0}, Vec3{0, -1, 0}}, 0, kInfinity, h));
  ASSERT_TRUE(p->intersect(Ray{Vec3{-3, 0.5, 0.75}, Vec3{1, 0, 0}}, 0, kInfinity, h));
}

TEST(Prism, EveryCrossingAgreesWithTheInsideRuleForEachSpline) {
  const VectorList quadratic{Vec3{0, -1, 0}, Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{-1, 0, 0},
                             Vec3{0, -1, 0}, Vec3{1, 0, 0}, Vec3{0, 1, 0}};
  const VectorList cubic{Vec3{0, 0.8, 0},  Vec3{1, 0, 0},    Vec3{0.3, -0.6, 0}, Vec3{-1, -0.2, 0},
                         Vec3{-0.4, 0.9, 0}, Vec3{1, 0, 0}, Vec3{0.3, -0.6, 0}, Vec3{-1, -0.2, 0}};
  const VectorList bezier{Vec3{0, 0, 0}, Vec3{1, 0, 0},  Vec3{1, 1, 0},  Vec3{0, 1, 0},
                          Vec3{0, 1, 0}, Vec3{-1, 1, 0}, Vec3{-1, 0, 0}, Vec3{0, 0, 0}};
  std::vector<PluginObject<Primitive>> shapes;
  shapes.push_back(prism(0, 1, square_with_hole()));
  shapes.push_back(prism(0, 1, quadratic, {param("quadratic_spline", true)}));
  shapes.push_back(prism(0, 1, cubic, {param("cubic_spline", true)}));
  shapes.push_back(prism(0, 1, bezier, {param("bezier_spline", true)}));
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> unit(-1, 1);
  for (std::size_t k = 0; k < shapes.size(); ++k) {
    int checked = 0;
    for (int r = 0; r < 300; ++r) {
      const Vec3 dir = glm::normalize(Vec3{unit(rng), unit(rng), unit(rng)});
      const Vec3 target{unit(rng), 0.5 + 0.5 * unit(rng), unit(rng)};
      const Ray ray{target - 5.0 * dir, dir};
      Collect c;
      shapes[k]->all_hits(ray, 0, kInfinity, c);
      ASSERT_EQ(c.hits.size() % 2, 0u) << "shape " << k << " ray " << r;
      for (std::size_t i = 0; i + 1 < c.hits.size(); ++i) {
        if (c.hits[i + 1].t - c.hits[i].t < 1e-6) continue;
        const Vec3 mid = ray.origin + 0.5 * (c.hits[i].t + c.hits[i + 1].t) * ray.direction;
        EXPECT_EQ(shapes[k]->inside(mid), c.entering[i]) << "shape " << k << " ray " << r;
        ++checked;
      }
    }
    EXPECT_GT(checked, 100) << "shape " << k;
  }
}

TEST(Prism, GrazingRayInTheCapPlane) {
  auto p = prism(0, 1, square_with_hole());
  Collect c;
  p->all_hits(Ray{Vec3{-3, 1.0, 0.75}, Vec3{1, 0, 0}}, 0, kInfinity, c);
  // Along the top cap's plane: the sides are met at y == height2 (kept), in and out.
  ASSERT_EQ(c.hits.size(), 2u);
  EXPECT_TRUE(c.entering[0]);
  EXPECT_FALSE(c.entering[1]);
}

TEST(Prism, ConicSweepScalesTheCurveWithHeight) {
  // A square of half-width 1 at y = 1, shrinking to the apex at the origin.
  const VectorList square{Vec3{-1, -1, 0}, Vec3{1, -1, 0}, Vec3{1, 1, 0}, Vec3{-1, 1, 0}, Vec3{-1, -1, 0}};
  auto p = prism(0.2, 1, square, {param("conic_sweep", true)});
  SurfaceHit h;
  // Level ray at y = 0.5 along x: the side at x = -0.5.
  ASSERT_TRUE(p->intersect(Ray{Vec3{-3, 0.5, 0.1}, Vec3{1, 0, 0}}, 0, kInfinity, h));
  EXPECT_NEAR(h.t, 2.5, 1e-12);
  const Vec3 n = glm::normalize(h.normal);
  EXPECT_NEAR(n.x, -1 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(n.y, -1 / std::sqrt(2.0), 1e-12);  // the section grows with y: the side faces down
  // Down the axis: the top cap at y = 1, and out of the bottom cap at y = 0.2.
  Collect c;
  p->all_hits(Ray{Vec3{0.1, 3, 0.1}, Vec3{0, -1, 0}}, 0, kInfinity, c);
  ASSERT_EQ(c.hits.size(), 2u);
  EXPECT_NEAR(c.hits[0].t, 2.0, 1e-12);
  EXPECT_NEAR(c.hits[1].t, 2.8, 1e-12);
  // Beside the axis at x = 0.5: inside from y = 0.5 up (the section's half-width is y).
  EXPECT_TRUE(p->inside(Vec3{0.5, 0.6, 0}));
  EXPECT_FALSE(p->inside(Vec3{0.5, 0.4, 0}));
  EXPECT_FALSE(p->inside(Vec3{0.0, 0.1, 0}));  // below height1
  // Every crossing of random rays agrees with the inside rule.
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> unit(-1, 1);
  int checked = 0;
  for (int r = 0; r < 300; ++r) {
    const Vec3 dir = glm::normalize(Vec3{unit(rng), unit(rng), unit(rng)});
    const Vec3 target{unit(rng), 0.6 + 0.4 * unit(rng), unit(rng)};
    const Ray ray{target - 5.0 * dir, dir};
    Collect all;
    p->all_hits(ray, 0, kInfinity, all);
    ASSERT_EQ(all.hits.size() % 2, 0u) << "ray " << r;
    for (std::size_t i = 0; i + 1 < all.hits.size(); ++i) {
      if (all.hits[i + 1].t - all.hits[i].t < 1e-6) continue;
      const Vec3 mid = ray.origin + 0.5 * (all.hits[i].t + all.hits[i + 1].t) * dir;
      EXPECT_EQ(p->inside(mid), all.entering[i]) << "ray " << r;
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);
}

TEST(Prism, BadCountsAreErrors) {
  EXPECT_THROW(plugins().create_primitive(call("prism", {param("height1", 0.0), param("height2", 1.0), param("count", 4.0),
                                                         param("points", VectorList{Vec3{0}, Vec3{1, 0, 0}, Vec3{0, 1, 0}})})),
               KernelError);
  EXPECT_THROW(prism(0, 1, VectorList{Vec3{0}, Vec3{1, 0, 0}}), KernelError);
  EXPECT_THROW(prism(0, 1, VectorList{Vec3{0}, Vec3{1, 0, 0}, Vec3{1, 1, 0}, Vec3{0, 1, 0}, Vec3{0}},
                     {param("bezier_spline", true)}),
               KernelError);
}

}  // namespace
}  // namespace vermeer
