// The isosurface plugin (POV-Ray 3.7 "Isosurface Object") with compiled
// user functions (vermeer::Function): hits on the function's surface and
// on the container, misses, inside, normals, grazing rays, the sense of
// every crossing, open containers, max_trace, and spawned rays.
#include "primitive_test_support.hpp"

#include <vermeer/function.hpp>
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

using C = FunctionOpCode;

/// x*x + y*y + z*z - r*r, built as lang would compile it.
FunctionRef sphere_function(double r) {
  auto f = std::make_shared<Function>();
  f->parameters = {"x", "y", "z"};
  f->constants = {r * r};
  f->code = {{C::Argument, 0}, {C::Sqr, 0},      {C::Argument, 1}, {C::Sqr, 0}, {C::Add, 0},
             {C::Argument, 2}, {C::Sqr, 0},      {C::Add, 0},      {C::Constant, 0}, {C::Subtract, 0}};
  return f;
}
/// y - x (a tilted plane).
FunctionRef plane_function() {
  auto f = std::make_shared<Function>();
  f->parameters = {"x", "y", "z"};
  f->code = {{C::Argument, 1}, {C::Argument, 0}, {C::Subtract, 0}};
  return f;
}

/// The sphere function's gradient, 2 r, is at most 2 sqrt(3) in box { -1, 1 }:
/// max_gradient 4 keeps the root search safe (POV-Ray's default 1.1 would miss roots).
PluginObject<Primitive> iso(FunctionRef f, std::vector<Parameter> more = {}) {
  std::vector<Parameter> ps{param("function", std::move(f)), param("max_gradient", 4.0)};
  for (auto& p : more) ps.push_back(std::move(p));
  return plugins().create_primitive(call("isosurface", std::move(ps)));
}

TEST(Function, StackProgramEvaluatesAndReportsItsDepth) {
  const FunctionRef f = sphere_function(2);
  EXPECT_DOUBLE_EQ((*f)(1, 2, 3), 14 - 4);
  EXPECT_EQ(f->stack_depth(), 2);
  Function g;
  g.parameters = {"x", "y", "z"};
  g.constants = {-1, 5, 7};
  g.code = {{C::Argument, 0}, {C::Constant, 1}, {C::Constant, 2}, {C::Choose, 0}};  // x ? 5 : 7
  EXPECT_EQ(g(0, 0, 0), 7);
  EXPECT_EQ(g(2, 0, 0), 5);
  g.code = {{C::Argument, 0}, {C::Constant, 0}, {C::Constant, 1}, {C::Constant, 2}, {C::Select, 4}};
  EXPECT_EQ(g(-3, 0, 0), -1);
  EXPECT_EQ(g(0, 0, 0), 5);
  EXPECT_EQ(g(3, 0, 0), 7);
  g.code = {{C::Argument, 0}, {C::Argument, 1}, {C::Argument, 2}, {C::Constant, 1}, {C::Internal, 61}};  // f_sphere
  EXPECT_DOUBLE_EQ(g(3, 4, 0), 0.0);
}

TEST(Isosurface, HitsTheSphereOfTheFunctionWithItsNormal) {
  auto s = iso(sphere_function(0.5));
  SurfaceHit h;
  ASSERT_TRUE(s->intersect(Ray{Vec3{0, 0, -3}, Vec3{0, 0, 1}}, 0, kInfinity, h));
  EXPECT_NEAR(h.t, 2.5, 1e-9);  // the bracket is bisected to the root
  const Vec3 n = glm::normalize(h.normal);
  EXPECT_NEAR(n.z, -1, 2e-3);  // forward differences with step accuracy
  // An oblique ray: the hit is on the sphere.
  ASSERT_TRUE(s->intersect(Ray{Vec3{0.3, 2, -3}, glm::normalize(Vec3{0, -2, 3})}, 0, kInfinity, h));
  EXPECT_NEAR(glm::length(h.point), 0.5, 1e-9);
  EXPECT_GT(glm::dot(glm::normalize(h.normal), glm::normalize(h.point)), 0.99);
}

TEST(Isosurface, MissesBesideAndBeyondTheContainer) {
  auto s = iso(sphere_function(0.5));
  SurfaceHit h;
  EXPECT_FALSE(s->intersect(Ray{Vec3{0.6, 0, -3}, Vec3{0, 0, 1}}, 0, kInfinity, h));
  EXPECT_FALSE(s->intersect(Ray{Vec3{0, 0, -3}, Vec3{0, 0, 1}}, 0, 2.4, h));
  // The default container is box { -1, 1 }: a sphere of radius 2 fills it.
  auto big = iso(sphere_function(2));
  EXPECT_FALSE(big->intersect(Ray{Vec3{1.5, 0, -3}, Vec3{0, 0, 1}}, 0, kInfinity, h));
}

TEST(Isosurface, TheContainerIsSurfaceWhereItCutsTheSolidUnlessOpen) {
  auto big = iso(sphere_function(2));
  SurfaceHit h;
  ASSERT_TRUE(big->intersect(Ray{Vec3{0, 0, -3}, Vec3{0, 0, 1}}, 0, kInfinity, h));
  EXPECT_DOUBLE_EQ(h.t, 2.0);
  EXPECT_EQ(glm::normalize(h.normal), Vec3(0, 0, -1));
  Collect c;
  big->all_hits(Ray{Vec3{0, 0, -3}, Vec3{0, 0, 1}}, 0, kInfinity, c);
  ASSERT_EQ(c.hits.size(), 2u);
  EXPECT_TRUE(c.entering[0]);
  EXPECT_FALSE(c.entering[1]);
  EXPECT_DOUBLE_EQ(c.hits[1].t, 4.0);
  auto open = iso(sphere_function(2), {param("open", true)});
  EXPECT_FALSE(open->intersect(Ray{Vec3{0, 0, -3}, Vec3{0, 0, 1}}, 0, kInfinity, h));
  // A sphere container: its own normal.
  auto in_sphere = iso(sphere_function(2), {param("contained_by_sphere", VectorList{Vec3{0, 1, 0}, Vec3{0.5}})});
  ASSERT_TRUE(in_sphere->intersect(Ray{Vec3{0, 1, -3}, Vec3{0, 0, 1}}, 0, kInfinity, h));
  EXPECT_NEAR(h.t, 2.5, 1e-12);
  EXPECT_NEAR(glm::normalize(h.normal).z, -1, 1e-12);
}

TEST(Isosurface, InsideIsBelowTheThresholdWithinTheContainer) {
  auto s = iso(sphere_function(0.5), {param("threshold", 0.75)});  // r^2 < 1: radius 1
  EXPECT_TRUE(s->inside(Vec3{0.9, 0, 0}));
  EXPECT_FALSE(s->inside(Vec3{0.75, 0.75, 0}));
  auto boxed = iso(sphere_function(5), {param("contained_by_box", VectorList{Vec3{-1}, Vec3{1, 2, 3}})});
  EXPECT_TRUE(boxed->inside(Vec3{0.5, 1.5, 2.5}));
  EXPECT_FALSE(boxed->inside(Vec3{0.5, 2.5, 2.5}));
  const Bounds3 b = boxed->bounds();
  EXPECT_NEAR(b.upper.z, 3, 1e-9);
  EXPECT_NEAR(b.lower.x, -1, 1e-9);
}

TEST(Isosurface, EveryCrossingHasTheRightSense) {
  auto s = iso(sphere_function(0.6), {param("all_intersections", true)});
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(-1, 1);
  int checked = 0;
  for (int k = 0; k < 200; ++k) {
    const Vec3 dir = glm::normalize(Vec3{unit(rng), unit(rng), unit(rng)});
    const Vec3 target{0.5 * unit(rng), 0.5 * unit(rng), 0.5 * unit(rng)};
    const Ray ray{target - 4.0 * dir, dir};
    Collect c;
    s->all_hits(ray, 0, kInfinity, c);
    ASSERT_EQ(c.hits.size() % 2, 0u);
    for (std::size_t i = 0; i + 1 < c.hits.size(); ++i) {
      const Vec3 mid = ray.origin + 0.5 * (c.hits[i].t + c.hits[i + 1].t) * ray.direction;
      EXPECT_EQ(s->inside(mid), c.entering[i]);
      ++checked;
    }
  }
  EXPECT_GT(checked, 50);
}

TEST(Isosurface, MaxTraceLimitsTheRootsCsgSees) {
  // Two sheets y = x and, inside a box that holds both, their sense.
  auto one = iso(sphere_function(0.5));
  auto all = iso(sphere_function(0.5), {param("max_trace", 2.0)});
  Collect c1, c2;
  one->all_hits(Ray{Vec3{0, 0, -3}, Vec3{0, 0, 1}}, 0, kInfinity, c1);
  all->all_hits(Ray{Vec3{0, 0, -3}, Vec3{0, 0, 1}}, 0, kInfinity, c2);
  EXPECT_EQ(c1.hits.size(), 1u);
  ASSERT_EQ(c2.hits.size(), 2u);
  EXPECT_NEAR(c2.hits[1].t, 3.5, 1e-9);
}

TEST(Isosurface, GrazingRayAlongATiltedPlane) {
  // y - x = 0 inside box { -1, 1 }: a ray just above the plane, parallel to it, misses
  // the function's surface; a ray crossing it at a shallow angle hits where y = x.
  auto p = iso(plane_function());
  SurfaceHit h;
  const Vec3 along = glm::normalize(Vec3{1, 1, 0});
  // g = y - x = 0.01 along the whole ray: outside, never crossing.
  EXPECT_FALSE(p->intersect(Ray{Vec3{-1.5, -1.5 + 0.01, 0}, along}, 0, kInfinity, h));
  // Just below the plane the ray is inside: the container's faces are hit.
  ASSERT_TRUE(p->intersect(Ray{Vec3{-1.5, -1.5 - 0.01, 0}, along}, 0, kInfinity, h));
  EXPECT_EQ(std::abs(glm::normalize(h.normal).x) + std::abs(glm::normalize(h.normal).y), 1.0);
  const Vec3 shallow = glm::normalize(Vec3{1, 1.1, 0});
  ASSERT_TRUE(p->intersect(Ray{Vec3{-0.9, -0.95, 0}, shallow}, 0, kInfinity, h));
  EXPECT_NEAR(h.point.y, h.point.x, 1e-9);
}

TEST(Isosurface, SpawnedRaysLeaveTheSurface) {
  auto s = iso(sphere_function(0.5), {param("all_intersections", true)});
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(-1, 1);
  for (int k = 0; k < 200; ++k) {
    const Vec3 dir = glm::normalize(Vec3{unit(rng), unit(rng), unit(rng)});
    SurfaceHit h;
    if (!s->intersect(Ray{-3.0 * dir + 0.3 * Vec3{unit(rng), unit(rng), 0}, dir}, 0, kInfinity, h)) continue;
    const Vec3 n = glm::normalize(h.normal);
    const Vec3 origin = h.point + 2.0 * glm::length(h.point_error) * n;
    // Outwards: nothing; inwards: the far side, not the point left.
    SurfaceHit again;
    Vec3 out = glm::normalize(n + 0.5 * Vec3{unit(rng), unit(rng), unit(rng)});
    if (glm::dot(out, n) > 0.05) {
      EXPECT_FALSE(s->intersect(Ray{origin, out}, 0, kInfinity, again))
          << k << " hit at " << h.t << " r " << glm::length(h.point) << " n " << n.x << "," << n.y << "," << n.z << " again " << again.t;
    }
    const Vec3 in_origin = h.point - 2.0 * glm::length(h.point_error) * n;
    if (s->intersect(Ray{in_origin, -n}, 0, kInfinity, again)) {
      EXPECT_NEAR(again.t, 1.0, 1e-3) << k;
    }
  }
}

TEST(Isosurface, BadParametersAreErrors) {
  EXPECT_THROW(iso(sphere_function(1), {param("accuracy", 0.0)}), KernelError);
  EXPECT_THROW(iso(sphere_function(1), {param("max_trace", 0.0)}), KernelError);
  EXPECT_THROW(iso(sphere_function(1), {param("contained_by_box", VectorList{Vec3{0}})}), KernelError);
}

}  // namespace
}  // namespace vermeer
