// The primitive plugins' intersections: hits, misses, normals, inside,
// grazing rays, rays from inside, and the error bound: a ray spawned from
// a hit (offset by the bound) never re-hits the surface it left, at any
// scale from 1e-4 to 1e6.
#include "kernel_test_support.hpp"
#include "sampler.hpp"
#include "spawn.hpp"

#include <vermeer/kernel/error.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace vermeer {
namespace {

using test::call;
using test::param;
using test::plugins;

PluginObject<Primitive> make_sphere(Vec3 c, double r) {
  return plugins().create_primitive(call("sphere", {param("center", c), param("radius", r)}));
}
PluginObject<Primitive> make_plane(Vec3 n, double d) {
  return plugins().create_primitive(call("plane", {param("normal", n), param("distance", d)}));
}
PluginObject<Primitive> make_box(Vec3 a, Vec3 b) {
  return plugins().create_primitive(call("box", {param("corner1", a), param("corner2", b)}));
}

TEST(Sphere, HitFromOutside) {
  auto s = make_sphere({0, 0, 5}, 2);
  SurfaceHit h;
  ASSERT_TRUE(s->intersect(Ray{{0, 0, 0}, {0, 0, 1}}, 0, kInfinity, h));
  EXPECT_DOUBLE_EQ(h.t, 3.0);
  EXPECT_DOUBLE_EQ(h.point.z, 3.0);
  EXPECT_LT(glm::dot(glm::normalize(h.normal), Vec3{0, 0, -1}) - 1.0, 1e-15);
  EXPECT_TRUE(s->occluded(Ray{{0, 0, 0}, {0, 0, 1}}, 0, 4));
  EXPECT_FALSE(s->occluded(Ray{{0, 0, 0}, {0, 0, 1}}, 0, 2.5));
}

TEST(Sphere, UnnormalisedDirectionKeepsT) {
  auto s = make_sphere({0, 0, 5}, 2);
  SurfaceHit h;
  ASSERT_TRUE(s->intersect(Ray{{0, 0, 0}, {0, 0, 2}}, 0, kInfinity, h));
  EXPECT_DOUBLE_EQ(h.t, 1.5);
}

TEST(Sphere, Miss) {
  auto s = make_sphere({0, 0, 5}, 2);
  SurfaceHit h;
  EXPECT_FALSE(s->intersect(Ray{{0, 2.5, 0}, {0, 0, 1}}, 0, kInfinity, h));
  EXPECT_FALSE(s->intersect(Ray{{0, 0, 0}, {0, 0, -1}}, 0, kInfinity, h));  // behind
  EXPECT_FALSE(s->intersect(Ray{{0, 0, 0}, {0, 0, 1}}, 0, 2.9, h));         // beyond t_max
}

TEST(Sphere, RayFromInsideHitsFarSideWithOutwardNormal) {
  auto s = make_sphere({1, 1, 1}, 3);
  SurfaceHit h;
  ASSERT_TRUE(s->intersect(Ray{{1, 1, 1}, {1, 0, 0}}, 0, kInfinity, h));
  EXPECT_DOUBLE_EQ(h.t, 3.0);
  EXPECT_GT(h.normal.x, 0);  // out of the solid
  EXPECT_TRUE(s->inside({1, 2, 1}));
  EXPECT_FALSE(s->inside({5, 1, 1}));
}

TEST(Sphere, GrazingRayTouchesOrMissesWithoutNonsense) {
  auto s = make_sphere({0, 0, 0}, 1);
  SurfaceHit h;
  const bool hit = s->intersect(Ray{{-5, 1, 0}, {1, 0, 0}}, 0, kInfinity, h);
  if (hit) {
    EXPECT_NEAR(h.t, 5.0, 1e-6);
    EXPECT_TRUE(std::isfinite(h.point.x));
  }
  EXPECT_FALSE(s->intersect(Ray{{-5, 1.0000001, 0}, {1, 0, 0}}, 0, kInfinity, h));
  EXPECT_TRUE(s->intersect(Ray{{-5, 0.9999999, 0}, {1, 0, 0}}, 0, kInfinity, h));
}

TEST(Sphere, RejectsNonPositiveRadius) {
  EXPECT_THROW(make_sphere({0, 0, 0}, 0.0), KernelError);
  EXPECT_THROW(make_sphere({0, 0, 0}, -1.0), KernelError);
}

TEST(Plane, HitNormalAndInside) {
  auto p = make_plane({0, 2, 0}, 1);  // y = 0.5, like POV-Ray
  SurfaceHit h;
  ASSERT_TRUE(p->intersect(Ray{{0, 3, 0}, {0, -1, 0}}, 0, kInfinity, h));
  EXPECT_DOUBLE_EQ(h.t, 2.5);
  EXPECT_DOUBLE_EQ(h.point.y, 0.5);
  EXPECT_GT(h.normal.y, 0);
  EXPECT_TRUE(p->inside({0, 0, 0}));
  EXPECT_FALSE(p->inside({0, 1, 0}));
  EXPECT_FALSE(p->bounds().finite());
}

TEST(Plane, ParallelAndAwayRaysMiss) {
  auto p = make_plane({0, 1, 0}, 0);
  SurfaceHit h;
  EXPECT_FALSE(p->intersect(Ray{{0, 1, 0}, {1, 0, 0}}, 0, kInfinity, h));
  EXPECT_FALSE(p->intersect(Ray{{0, 1, 0}, {0, 1, 0}}, 0, kInfinity, h));
  EXPECT_TRUE(p->intersect(Ray{{0, -1, 0}, {0, 1, 0}}, 0, kInfinity, h));  // from inside
}

TEST(Plane, RejectsZeroNormal) { EXPECT_THROW(make_plane({0, 0, 0}, 1), KernelError); }

TEST(Box, HitsEachFaceWithItsNormal) {
  auto b = make_box({1, 1, 1}, {-1, -1, -1});  // corners in either order
  const Vec3 dirs[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (const Vec3& d : dirs) {
    SurfaceHit h;
    ASSERT_TRUE(b->intersect(Ray{-5.0 * d + Vec3{0.1, 0.2, 0.3} * (Vec3{1} - glm::abs(d)), d}, 0, kInfinity, h));
    EXPECT_DOUBLE_EQ(h.t, 4.0);
    EXPECT_EQ(h.normal, -d);
  }
}

TEST(Box, InsideMissAndFromInside) {
  auto b = make_box({0, 0, 0}, {1, 2, 3});
  EXPECT_TRUE(b->inside({0.5, 1, 1}));
  EXPECT_FALSE(b->inside({1.5, 1, 1}));
  SurfaceHit h;
  EXPECT_FALSE(b->intersect(Ray{{2, 2.5, 1}, {-1, 0, 0}}, 0, kInfinity, h));
  ASSERT_TRUE(b->intersect(Ray{{0.5, 1, 1}, {0, 0, 1}}, 0, kInfinity, h));
  EXPECT_DOUBLE_EQ(h.t, 2.0);
  EXPECT_EQ(h.normal, (Vec3{0, 0, 1}));
}

// The exact hit point lies within the reported error of the computed one,
// and rays spawned from it do not re-hit the surface (t near 0).
class Reintersect : public ::testing::TestWithParam<double> {};

bool check_reintersection(const Primitive& prim, const Ray& ray, double scale, uint32_t i) {
  SurfaceHit h;
  if (!prim.intersect(ray, 0, kInfinity, h)) return false;
  const Sampler s(1234);
  // Spawn in a random direction on each side of the surface.
  for (int side = 0; side < 2; ++side) {
    Vec3 w{s.get_1d(i, 0, side, 0) - 0.5, s.get_1d(i, 0, side, 1) - 0.5, s.get_1d(i, 0, side, 2) - 0.5};
    w = glm::normalize(w);
    if ((glm::dot(w, h.normal) > 0) != (side == 0)) w = -w;
    const Vec3 o = offset_ray_origin(h.point, h.point_error, h.normal, w);
    SurfaceHit again;
    if (prim.intersect(Ray{o, w}, 0, kInfinity, again)) {
      // A hit is fine only on another part of the surface, well away.
      EXPECT_GT(again.t, 1e-9 * scale) << "scale " << scale << " ray " << i << " side " << side;
    }
  }
  return true;
}

TEST_P(Reintersect, SphereNeverReHitsItself) {
  const double scale = GetParam();
  const Sampler s(99);
  int hits = 0;
  for (uint32_t i = 0; i < 2000; ++i) {
    const Vec3 c = scale * Vec3{s.get_1d(i, 1, 0, 0), s.get_1d(i, 1, 0, 1), s.get_1d(i, 1, 0, 2)} * 10.0;
    const double r = scale * (0.1 + s.get_1d(i, 1, 0, 3));
    auto sph = make_sphere(c, r);
    const Vec3 o = c + scale * 5.0 * Vec3{s.get_1d(i, 2, 0, 0) - 0.5, s.get_1d(i, 2, 0, 1) - 0.5, -1.0};
    const Vec3 target = c + r * 0.9 * Vec3{s.get_1d(i, 3, 0, 0) - 0.5, s.get_1d(i, 3, 0, 1) - 0.5, 0};
    hits += check_reintersection(*sph, Ray{o, target - o}, scale, i);
  }
  EXPECT_EQ(hits, 2000);  // every ray aims inside the sphere
}

TEST_P(Reintersect, BoxNeverReHitsItself) {
  const double scale = GetParam();
  const Sampler s(98);
  int hits = 0;
  for (uint32_t i = 0; i < 2000; ++i) {
    const Vec3 a = scale * 10.0 * Vec3{s.get_1d(i, 1, 0, 0), s.get_1d(i, 1, 0, 1), s.get_1d(i, 1, 0, 2)};
    const Vec3 b = a + scale * Vec3{0.1 + s.get_1d(i, 1, 0, 3), 0.1 + s.get_1d(i, 1, 0, 4), 0.1 + s.get_1d(i, 1, 0, 5)};
    auto box = make_box(a, b);
    const Vec3 centre = 0.5 * (a + b);
    const Vec3 o = centre + scale * 5.0 * glm::normalize(Vec3{s.get_1d(i, 2, 0, 0) - 0.5, s.get_1d(i, 2, 0, 1) - 0.5,
                                                             s.get_1d(i, 2, 0, 2) - 0.5});
    const Vec3 target = centre + 0.4 * (b - a) * Vec3{s.get_1d(i, 3, 0, 0) - 0.5, s.get_1d(i, 3, 0, 1) - 0.5,
                                                     s.get_1d(i, 3, 0, 2) - 0.5};
    hits += check_reintersection(*box, Ray{o, target - o}, scale, i);
  }
  EXPECT_EQ(hits, 2000);  // every ray aims inside the box
}

TEST_P(Reintersect, PlaneNeverReHitsItself) {
  const double scale = GetParam();
  const Sampler s(97);
  int hits = 0;
  for (uint32_t i = 0; i < 2000; ++i) {
    const Vec3 n = glm::normalize(Vec3{s.get_1d(i, 1, 0, 0) - 0.5, s.get_1d(i, 1, 0, 1) - 0.5, s.get_1d(i, 1, 0, 2) - 0.5});
    const double d = scale * (s.get_1d(i, 1, 0, 3) - 0.5) * 10.0;
    auto plane = make_plane(n, d);
    const Vec3 o = scale * 10.0 * Vec3{s.get_1d(i, 2, 0, 0) - 0.5, s.get_1d(i, 2, 0, 1) - 0.5, s.get_1d(i, 2, 0, 2) - 0.5};
    const Vec3 w = Vec3{s.get_1d(i, 3, 0, 0) - 0.5, s.get_1d(i, 3, 0, 1) - 0.5, s.get_1d(i, 3, 0, 2) - 0.5};
    hits += check_reintersection(*plane, Ray{o, w}, scale, i);
  }
  EXPECT_GT(hits, 500);  // about half the random rays face the plane
}

TEST_P(Reintersect, ErrorBoundContainsTheExactSpherePoint) {
  const double scale = GetParam();
  const Sampler s(96);
  for (uint32_t i = 0; i < 500; ++i) {
    const Vec3 c = scale * 3.0 * Vec3{s.get_1d(i, 1, 0, 0), s.get_1d(i, 1, 0, 1), s.get_1d(i, 1, 0, 2)};
    const double r = scale * (0.5 + s.get_1d(i, 1, 0, 3));
    auto sph = make_sphere(c, r);
    const Vec3 o = c + Vec3{0, 0, -4 * r};
    const Vec3 w = glm::normalize(Vec3{0.2 * (s.get_1d(i, 2, 0, 0) - 0.5), 0.2 * (s.get_1d(i, 2, 0, 1) - 0.5), 1.0});
    SurfaceHit h;
    ASSERT_TRUE(sph->intersect(Ray{o, w}, 0, kInfinity, h));
    // The exact point is on the sphere: its distance from the centre in
    // long double differs from r by less than the error box's diagonal.
    const long double dx = static_cast<long double>(h.point.x) - c.x, dy = static_cast<long double>(h.point.y) - c.y,
                      dz = static_cast<long double>(h.point.z) - c.z;
    const long double dist = std::sqrt(dx * dx + dy * dy + dz * dz);
    EXPECT_LE(std::abs(dist - static_cast<long double>(r)), static_cast<long double>(glm::length(h.point_error)))
        << "scale " << scale;
  }
}

INSTANTIATE_TEST_SUITE_P(Scales, Reintersect, ::testing::Values(1e-4, 1e-2, 1.0, 1e2, 1e4, 1e6));

}  // namespace
}  // namespace vermeer
