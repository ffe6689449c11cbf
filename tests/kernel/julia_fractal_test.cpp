// The julia_fractal plugin (POV-Ray 3.7 "Julia Fractal"): with c = 0 the
// quaternion set is the unit ball, which gives exact hits, normals and
// inside tests; on real sets every crossing lies where the inside test
// changes, entering and leaving alternate, the last-written function
// wins, and bad slices and functions are errors.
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
using test::at;
using Collect = test::CollectHits;
using test::plugins;

PluginObject<Primitive> julia(Color5 c, std::vector<Parameter> more = {}) {
  std::vector<Parameter> ps{param("parameter", c)};
  for (auto& p : more) ps.push_back(std::move(p));
  return plugins().create_primitive(call("julia_fractal", std::move(ps)));
}

TEST(JuliaFractal, ZeroParameterIsTheUnitBall) {
  auto ball = julia(Color5{0, 0, 0, 0, 0});
  SurfaceHit h;
  // Any direction length: t is in the ray's own parameter.
  for (double length : {1.0, 0.25, 8.0}) {
    ASSERT_TRUE(ball->intersect(Ray{Vec3{0, 0, -3}, Vec3{0, 0, length}}, 0, kInfinity, h)) << length;
    EXPECT_NEAR(h.t * length, 2.0, 2e-7) << length;
    EXPECT_NEAR(glm::normalize(h.normal).z, -1.0, 1e-6);
    // The hit is the bracket's inside end, and the bracket is in its error box.
    EXPECT_TRUE(ball->inside(h.point));
    EXPECT_LE(std::abs(h.point.z + 1.0), h.point_error.z + 1e-12);
  }
  // Oblique: the sphere's normal is the point.
  const Vec3 dir = glm::normalize(Vec3{1, 0.3, 2});
  const Vec3 o = Vec3{0.2, -0.1, 0.3} - 4.0 * dir;
  ASSERT_TRUE(ball->intersect(Ray{o, dir}, 0, kInfinity, h));
  EXPECT_NEAR(glm::length(h.point), 1.0, 2e-7);
  EXPECT_GT(glm::dot(glm::normalize(h.normal), glm::normalize(h.point)), 0.999999);
  EXPECT_TRUE(ball->inside(Vec3{0.5, 0.5, 0.5}));
  EXPECT_FALSE(ball->inside(Vec3{0, 0, 1.01}));
  // Misses: beside it, behind the origin, and a t_max before it.
  EXPECT_FALSE(ball->intersect(Ray{Vec3{0, 1.2, -3}, Vec3{0, 0, 1}}, 0, kInfinity, h));
  EXPECT_FALSE(ball->intersect(Ray{Vec3{0, 0, -3}, Vec3{0, 0, -1}}, 0, kInfinity, h));
  EXPECT_FALSE(ball->intersect(Ray{Vec3{0, 0, -3}, Vec3{0, 0, 1}}, 0, 1.9, h));
}

TEST(JuliaFractal, CrossingsOfTheBallInOrder) {
  auto ball = julia(Color5{0, 0, 0, 0, 0});
  Collect c;
  ball->all_hits(Ray{Vec3{-3, 0.6, 0}, Vec3{1, 0, 0}}, 0, kInfinity, c);
  ASSERT_EQ(c.hits.size(), 2u);
  EXPECT_NEAR(c.hits[0].t, 3 - 0.8, 2e-7);
  EXPECT_NEAR(c.hits[1].t, 3 + 0.8, 2e-7);
  EXPECT_TRUE(c.entering[0]);
  EXPECT_FALSE(c.entering[1]);
  EXPECT_GT(glm::normalize(c.hits[1].normal).x, 0.79);  // out of the ball on the far side too
  // From inside (POV-Ray's "light ray starting inside"): the exit only.
  Collect inner;
  ball->all_hits(Ray{Vec3{0, 0, 0}, Vec3{0, 1, 0}}, 0, kInfinity, inner);
  ASSERT_EQ(inner.hits.size(), 1u);
  EXPECT_NEAR(inner.hits[0].t, 1.0, 2e-7);
  EXPECT_FALSE(inner.entering[0]);
  // A glancing ray, nearly tangent, finds both or neither, never one.
  for (double y : {0.999, 0.99999, 1.0000001}) {
    Collect g;
    ball->all_hits(Ray{Vec3{-3, y, 0}, Vec3{1, 0, 0}}, 0, kInfinity, g);
    EXPECT_EQ(g.hits.size() % 2, 0u) << y;
  }
}

/// Random rays at a set: each crossing lies where the inside test changes
/// within the march's tolerance, and the sense alternates.
void check_crossings(const Primitive& set, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1, 1);
  int checked = 0;
  for (int r = 0; r < 300; ++r) {
    const Vec3 dir = glm::normalize(Vec3{unit(rng), unit(rng), unit(rng)});
    const Vec3 target{0.6 * unit(rng), 0.6 * unit(rng), 0.6 * unit(rng)};
    const Ray ray{target - 5.0 * dir, dir};
    Collect c;
    set.all_hits(ray, 0, kInfinity, c);
    for (std::size_t i = 0; i < c.hits.size(); ++i) {
      const SurfaceHit& h = c.hits[i];
      EXPECT_TRUE(set.inside(h.point)) << "ray " << r << " crossing " << i;
      // The other side of the bracket (at most 1e-7 away along the ray).
      const Vec3 other = h.point + (c.entering[i] ? -2e-7 : 2e-7) * dir;
      EXPECT_FALSE(set.inside(other)) << "ray " << r << " crossing " << i;
      if (i > 0) {
        EXPECT_NE(c.entering[i], c.entering[i - 1]) << "ray " << r;
        EXPECT_GT(h.t, c.hits[i - 1].t);
      }
      ++checked;
    }
    if (!c.hits.empty()) {
      SurfaceHit first;
      ASSERT_TRUE(set.intersect(ray, 0, kInfinity, first));
      EXPECT_EQ(first.t, c.hits[0].t);
    }
  }
  EXPECT_GT(checked, 100);
}

TEST(JuliaFractal, CrossingsLieWhereTheInsideTestChanges) {
  check_crossings(*julia(Color5{-0.083, 0.0, -0.83, -0.025, 0}, {param("max_iteration", 8.0)}), 1);
  check_crossings(*julia(Color5{-0.03, 0.5, -0.2, -0.5, 0}, {param("cube", true), param("max_iteration", 8.0)}), 2);
  check_crossings(*julia(Color5{-0.745, 0, 0.113, 0.05, 0}, {param("hypercomplex", true), param("max_iteration", 9.0)}), 3);
  check_crossings(*julia(Color5{0.2, 0.1, 0.59, -0.2, 0},
                         {param("hypercomplex", true), param("reciprocal", true), param("max_iteration", 6.0)}),
                  4);
}

TEST(JuliaFractal, SliceAndFunctionChangeTheSet) {
  // With c = 0 and slice w = 0.5 - ... the slice cuts the 4D unit ball in a
  // smaller 3D ball: w = d / s_t at the origin, radius sqrt(1 - w^2).
  auto cut = julia(Color5{0, 0, 0, 0, 0}, {param("slice", Color5{0, 0, 0, 1, 0}), param("slice_distance", 0.6)});
  SurfaceHit h;
  ASSERT_TRUE(cut->intersect(Ray{Vec3{0, 0, -3}, Vec3{0, 0, 1}}, 0, kInfinity, h));
  EXPECT_NEAR(h.t, 3 - 0.8, 2e-7);
  // The last function written wins (POV-Ray reads them in order).
  const Color5 c{-0.03, 0.5, -0.2, -0.5, 0};
  auto sqr_then_cube = julia(c, {at("sqr", true, 10), at("cube", true, 20), param("max_iteration", 8.0)});
  auto cube_then_sqr = julia(c, {at("cube", true, 10), at("sqr", true, 20), param("max_iteration", 8.0)});
  auto cube = julia(c, {param("cube", true), param("max_iteration", 8.0)});
  auto sqr = julia(c, {param("max_iteration", 8.0)});
  int differ = 0;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(-1.2, 1.2);
  for (int i = 0; i < 2000; ++i) {
    const Vec3 p{unit(rng), unit(rng), unit(rng)};
    EXPECT_EQ(sqr_then_cube->inside(p), cube->inside(p));
    EXPECT_EQ(cube_then_sqr->inside(p), sqr->inside(p));
    differ += cube->inside(p) != sqr->inside(p);
  }
  EXPECT_GT(differ, 50);
}

TEST(JuliaFractal, BadSlicesAndFunctionsAreErrors) {
  const Color5 c{0.2, 0.1, 0.59, -0.2, 0};
  EXPECT_THROW(julia(c, {param("sin", true)}), KernelError);  // quaternions take sqr and cube only
  EXPECT_NO_THROW(julia(c, {param("sin", true), param("hypercomplex", true)}));
  EXPECT_THROW(julia(c, {param("slice", Color5{0, 0, 0, 0, 0})}), KernelError);
  EXPECT_THROW(julia(c, {param("slice", Color5{1, 0, 0, 0, 0})}), KernelError);
  // POV-Ray clamps these rather than failing.
  EXPECT_NO_THROW(julia(c, {param("max_iteration", -3.0), param("precision", 0.0)}));
}

}  // namespace
}  // namespace vermeer
