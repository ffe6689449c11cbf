// The second wave of primitive plugins (cylinder, cone, torus, disc,
// triangle, smooth_triangle, quadric, superellipsoid) and the all-hits
// query CSG relies on: hits, misses, normals, inside, grazing rays, every
// crossing with its entering/leaving sense, and the error bounds (a ray
// spawned from a hit never re-hits the surface it left, from 1e-4 to 1e6).
// The torus is checked against an independent long double reference.
#include "kernel_test_support.hpp"
#include "primitive_test_support.hpp"
#include "sampler.hpp"
#include "spawn.hpp"

#include <vermeer/kernel/error.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace vermeer {
namespace {

using test::call;
using test::param;
using test::plugins;

PluginObject<Primitive> make(const std::string& keyword, std::vector<Parameter> ps) {
  return plugins().create_primitive(call(keyword, std::move(ps)));
}
PluginObject<Primitive> cylinder(Vec3 a, Vec3 b, double r, bool open = false) {
  std::vector<Parameter> ps{param("base", a), param("cap", b), param("radius", r)};
  if (open) ps.push_back(param("open", true));
  return make("cylinder", ps);
}
PluginObject<Primitive> cone(Vec3 a, double ra, Vec3 b, double rb, bool open = false) {
  std::vector<Parameter> ps{param("base", a), param("base_radius", ra), param("cap", b), param("cap_radius", rb)};
  if (open) ps.push_back(param("open", true));
  return make("cone", ps);
}
PluginObject<Primitive> torus(double major, double minor) {
  return make("torus", {param("major", major), param("minor", minor)});
}
PluginObject<Primitive> disc(Vec3 c, Vec3 n, double r, double hole = 0) {
  return make("disc", {param("center", c), param("normal", n), param("radius", r), param("hole_radius", hole)});
}
PluginObject<Primitive> triangle(Vec3 a, Vec3 b, Vec3 c) {
  return make("triangle", {param("corner1", a), param("corner2", b), param("corner3", c)});
}
PluginObject<Primitive> quadric(Vec3 sq, Vec3 mixed, Vec3 lin, double k) {
  return make("quadric", {param("square", sq), param("mixed", mixed), param("linear", lin), param("constant", k)});
}
PluginObject<Primitive> superellipsoid(double e, double n) {
  return make("superellipsoid", {param("exponents", Vec3{e, n, 0})});
}

using Collect = test::CollectHits;

Collect all_hits(const Primitive& p, const Ray& r) {
  Collect c;
  p.all_hits(r, 0, kInfinity, c);
  return c;
}

Vec3 unit(const Vec3& v) { return glm::normalize(v); }

// ---------------------------------------------------------------- all hits

TEST(AllHits, DefaultWalkGivesBothSphereCrossingsInOrder) {
  auto s = plugins().create_primitive(call("sphere", {param("center", Vec3{0, 0, 5}), param("radius", 2.0)}));
  const Collect c = all_hits(*s, Ray{{0, 0, 0}, {0, 0, 1}});
  ASSERT_EQ(c.hits.size(), 2u);
  EXPECT_DOUBLE_EQ(c.hits[0].t, 3.0);
  EXPECT_DOUBLE_EQ(c.hits[1].t, 7.0);
  EXPECT_TRUE(c.entering[0]);
  EXPECT_FALSE(c.entering[1]);
}

TEST(AllHits, StopsWhenTheSinkSaysSo) {
  struct First final : HitSink {
    int n = 0;
    bool add(const SurfaceHit&, bool) noexcept override { return ++n < 1; }
  } first;
  auto t = torus(2, 0.5);
  t->all_hits(Ray{{-5, 0, 0}, {1, 0, 0}}, 0, kInfinity, first);
  EXPECT_EQ(first.n, 1);
}

// ---------------------------------------------------------------- cylinder

TEST(Cylinder, SideAndCapHitsWithNormals) {
  auto c = cylinder({0, 0, 0}, {0, 2, 0}, 1);
  SurfaceHit h;
  ASSERT_TRUE(c->intersect(Ray{{-5, 1, 0}, {1, 0, 0}}, 0, kInfinity, h));
  EXPECT_DOUBLE_EQ(h.t, 4.0);
  EXPECT_NEAR(unit(h.normal).x, -1.0, 1e-15);
  ASSERT_TRUE(c->intersect(Ray{{0.5, 5, 0}, {0, -1, 0}}, 0, kInfinity, h));
  EXPECT_DOUBLE_EQ(h.t, 3.0);
  EXPECT_DOUBLE_EQ(h.point.y, 2.0);
  EXPECT_NEAR(unit(h.normal).y, 1.0, 1e-15);
  ASSERT_TRUE(c->intersect(Ray{{0.5, -5, 0}, {0, 1, 0}}, 0, kInfinity, h));
  EXPECT_DOUBLE_EQ(h.t, 5.0);
  EXPECT_NEAR(unit(h.normal).y, -1.0, 1e-15);
}

TEST(Cylinder, ObliqueRayEntersAndLeavesInOrder) {
  auto c = cylinder({0, 0, 0}, {0, 2, 0}, 1);
  const Collect all = all_hits(*c, Ray{{-3, 3, 0}, unit(Vec3{1, -1, 0})});
  ASSERT_EQ(all.hits.size(), 2u);  // in through the side, out through the base
  EXPECT_LT(all.hits[0].t, all.hits[1].t);
  EXPECT_TRUE(all.entering[0]);
  EXPECT_FALSE(all.entering[1]);
}

TEST(Cylinder, OpenHasNoCapsButTheSameInside) {
  auto open = cylinder({0, 0, 0}, {0, 2, 0}, 1, true);
  SurfaceHit h;
  ASSERT_TRUE(open->intersect(Ray{{0.5, 5, 0}, {0, -1, 0}}, 0, kInfinity, h) == false);
  // Looking down an open tube at an angle, the inner wall is hit.
  ASSERT_TRUE(open->intersect(Ray{{0, 2.5, 0}, unit(Vec3{0.5, -1, 0})}, 0, kInfinity, h));
  EXPECT_NEAR(std::hypot(h.point.x, h.point.z), 1.0, 1e-14);
  EXPECT_TRUE(open->inside({0, 1, 0}));
  EXPECT_FALSE(open->inside({0, 3, 0}));
  EXPECT_FALSE(open->inside({1.5, 1, 0}));
}

TEST(Cylinder, MissesAndGrazing) {
  auto c = cylinder({0, 0, 0}, {0, 0, 4}, 1);
  SurfaceHit h;
  EXPECT_FALSE(c->intersect(Ray{{-5, 1.0000001, 2}, {1, 0, 0}}, 0, kInfinity, h));
  EXPECT_TRUE(c->intersect(Ray{{-5, 0.9999999, 2}, {1, 0, 0}}, 0, kInfinity, h));
  EXPECT_FALSE(c->intersect(Ray{{-5, 0, 5}, {1, 0, 0}}, 0, kInfinity, h));  // beyond the cap
  EXPECT_FALSE(c->intersect(Ray{{2, 0, -1}, {0, 0, 1}}, 0, kInfinity, h));  // parallel, outside
  if (c->intersect(Ray{{-5, 1, 2}, {1, 0, 0}}, 0, kInfinity, h)) {
    EXPECT_NEAR(h.t, 5.0, 1e-6);
  }
}

TEST(Cylinder, RejectsCoincidentEnds) { EXPECT_THROW(cylinder({1, 1, 1}, {1, 1, 1}, 1), KernelError); }

// ---------------------------------------------------------------- cone

TEST(Cone, SideNormalTiltsWithTheSlope) {
  auto c = cone({0, 0, 0}, 1, {0, 1, 0}, 0);
  SurfaceHit h;
  ASSERT_TRUE(c->intersect(Ray{{-5, 0.5, 0}, {1, 0, 0}}, 0, kInfinity, h));
  EXPECT_NEAR(h.t, 4.5, 1e-14);
  const Vec3 n = unit(h.normal);
  EXPECT_NEAR(n.x, -std::sqrt(0.5), 1e-14);
  EXPECT_NEAR(n.y, std::sqrt(0.5), 1e-14);
  // The mirrored nappe of the squared equation above the apex is not hit.
  EXPECT_FALSE(c->intersect(Ray{{-5, 1.5, 0}, {1, 0, 0}}, 0, kInfinity, h));
}

TEST(Cone, TruncatedWithCapsAndInside) {
  auto c = cone({0, 0, 0}, 2, {0, 2, 0}, 1);
  SurfaceHit h;
  ASSERT_TRUE(c->intersect(Ray{{0, 5, 0}, {0, -1, 0}}, 0, kInfinity, h));
  EXPECT_DOUBLE_EQ(h.t, 3.0);  // the small cap
  ASSERT_TRUE(c->intersect(Ray{{1.9, -3, 0}, {0, 1, 0}}, 0, kInfinity, h));
  EXPECT_DOUBLE_EQ(h.t, 3.0);  // the big cap
  EXPECT_TRUE(c->inside({1.4, 1, 0}));
  EXPECT_FALSE(c->inside({1.6, 1, 0}));
  auto open = cone({0, 0, 0}, 2, {0, 2, 0}, 1, true);
  const Collect all = all_hits(*open, Ray{{0, 5, 0}, {0, -1, 0}});
  EXPECT_TRUE(all.hits.empty());  // straight down the middle of an open cone
}

TEST(Cone, RejectsNegativeRadiusAndTwoZeroRadii) {
  EXPECT_THROW(cone({0, 0, 0}, -1, {0, 1, 0}, 1), KernelError);
  EXPECT_THROW(cone({0, 0, 0}, 0, {0, 1, 0}, 0), KernelError);
}

// ---------------------------------------------------------------- torus

TEST(Torus, FourCrossingsAlongADiameter) {
  auto t = torus(2, 0.5);
  const Collect all = all_hits(*t, Ray{{-5, 0, 0}, {1, 0, 0}});
  ASSERT_EQ(all.hits.size(), 4u);
  const double expected[4] = {2.5, 3.5, 6.5, 7.5};
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(all.hits[i].t, expected[i], 1e-14);
    EXPECT_EQ(all.entering[i], i % 2 == 0);
  }
  EXPECT_NEAR(unit(all.hits[0].normal).x, -1, 1e-14);
  EXPECT_NEAR(unit(all.hits[1].normal).x, 1, 1e-14);
}

TEST(Torus, HoleMissAndInside) {
  auto t = torus(2, 0.5);
  SurfaceHit h;
  EXPECT_FALSE(t->intersect(Ray{{0, 5, 0}, {0, -1, 0}}, 0, kInfinity, h));  // through the hole
  ASSERT_TRUE(t->intersect(Ray{{2, 5, 0}, {0, -1, 0}}, 0, kInfinity, h));
  EXPECT_NEAR(h.t, 4.5, 1e-14);
  EXPECT_NEAR(unit(h.normal).y, 1, 1e-14);
  EXPECT_TRUE(t->inside({2, 0.4, 0}));
  EXPECT_TRUE(t->inside({0, 0.3, -2.2}));
  EXPECT_FALSE(t->inside({0, 0, 0}));
  EXPECT_FALSE(t->inside({2, 0.6, 0}));
}

TEST(Torus, GrazingTheTopStaysSane) {
  auto t = torus(2, 0.5);
  SurfaceHit h;
  if (t->intersect(Ray{{-5, 0.5, 0}, {1, 0, 0}}, 0, kInfinity, h)) {
    EXPECT_NEAR(h.t, 3.0, 1e-4);
    EXPECT_NEAR(h.point.y, 0.5, 1e-7);
  }
  EXPECT_FALSE(t->intersect(Ray{{-5, 0.5000001, 0}, {1, 0, 0}}, 0, kInfinity, h));
  EXPECT_TRUE(t->intersect(Ray{{-5, 0.4999999, 0}, {1, 0, 0}}, 0, kInfinity, h));
}

/// Independent reference: the torus function in long double, sampled
/// densely from the point of the ray nearest the centre (computed in long
/// double), with every sign change bisected to long double precision.
std::vector<long double> torus_reference(double R, double r, const Ray& ray) {
  using L = long double;
  const L ox = ray.origin.x, oy = ray.origin.y, oz = ray.origin.z;
  const L dx = ray.direction.x, dy = ray.direction.y, dz = ray.direction.z;
  const L dd = dx * dx + dy * dy + dz * dz;
  const L shift = -(ox * dx + oy * dy + oz * dz) / dd;
  const L cx = ox + shift * dx, cy = oy + shift * dy, cz = oz + shift * dz;
  auto f = [&](L s) {
    const L x = cx + s * dx, y = cy + s * dy, z = cz + s * dz;
    const L q = x * x + y * y + z * z + L(R) * R - L(r) * r;
    return q * q - 4 * L(R) * R * (x * x + z * z);
  };
  const L half = (R + r) * 1.01L / std::sqrt(dd);
  std::vector<long double> roots;
  const int n = 20000;
  L a = -half, fa = f(a);
  for (int i = 1; i <= n; ++i) {
    L b = -half + 2 * half * i / n, fb = f(b);
    if ((fa < 0) != (fb < 0)) {
      L lo = a, hi = b, flo = fa;
      for (int k = 0; k < 100; ++k) {
        const L m = (lo + hi) / 2, fm = f(m);
        if ((fm < 0) == (flo < 0)) { lo = m; flo = fm; } else hi = m;
      }
      roots.push_back((lo + hi) / 2 + shift);
    }
    a = b;
    fa = fb;
  }
  return roots;
}

TEST(Torus, MatchesALongDoubleReferenceFromNearAndFar) {
  const Sampler s(7);
  int compared = 0;
  for (double distance : {3.0, 1e3, 1e6}) {
    for (uint32_t i = 0; i < 200; ++i) {
      const double R = 1 + s.get_1d(i, 0, 0, 0), r = 0.1 + 0.8 * s.get_1d(i, 0, 0, 1);
      auto t = torus(R, r);
      const Vec3 from = distance * unit(Vec3{s.get_1d(i, 1, 0, 0) - 0.5, s.get_1d(i, 1, 0, 1) - 0.5, s.get_1d(i, 1, 0, 2) - 0.5});
      const Vec3 target = (R + r) * Vec3{s.get_1d(i, 2, 0, 0) - 0.5, s.get_1d(i, 2, 0, 1) - 0.5, s.get_1d(i, 2, 0, 2) - 0.5};
      const Ray ray{from, unit(target - from)};
      const std::vector<long double> ref = torus_reference(R, r, ray);
      const Collect got = all_hits(*t, ray);
      // Near-tangent pairs may merge or split: compare only clean cases.
      if (got.hits.size() != ref.size()) {
        bool close_pair = false;
        for (size_t k = 1; k < ref.size(); ++k) close_pair |= ref[k] - ref[k - 1] < 1e-6L * (R + r);
        EXPECT_TRUE(close_pair || std::abs(static_cast<long>(got.hits.size()) - static_cast<long>(ref.size())) <= 0)
            << "distance " << distance << " ray " << i << ": " << got.hits.size() << " vs " << ref.size();
        continue;
      }
      for (size_t k = 0; k < ref.size(); ++k) {
        // The double ray itself is only known to an ulp of its origin.
        const long double tolerance = 8 * kUnitRoundoff * (distance + R + r) + 1e-13L * (R + r);
        EXPECT_LE(std::abs(static_cast<long double>(got.hits[k].t) - ref[k]), tolerance)
            << "distance " << distance << " ray " << i << " root " << k;
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 300);
}

// ---------------------------------------------------------------- disc

TEST(Disc, HitHoleRimAndInside) {
  auto d = disc({0, 1, 0}, {0, 2, 0}, 2, 0.5);
  SurfaceHit h;
  ASSERT_TRUE(d->intersect(Ray{{1, 5, 0}, {0, -1, 0}}, 0, kInfinity, h));
  EXPECT_DOUBLE_EQ(h.t, 4.0);
  EXPECT_NEAR(unit(h.normal).y, 1, 1e-15);
  EXPECT_FALSE(d->intersect(Ray{{0.25, 5, 0}, {0, -1, 0}}, 0, kInfinity, h));  // the hole
  EXPECT_FALSE(d->intersect(Ray{{2.5, 5, 0}, {0, -1, 0}}, 0, kInfinity, h));   // outside
  EXPECT_FALSE(d->intersect(Ray{{-5, 1, 0}, {1, 0, 0}}, 0, kInfinity, h));     // in its plane
  EXPECT_TRUE(d->inside({0, 0.5, 0}));
  EXPECT_FALSE(d->inside({0, 1.5, 0}));
  EXPECT_TRUE(d->bounds().finite());
}

// ---------------------------------------------------------------- triangles

TEST(Triangle, HitMissAndNoInside) {
  auto t = triangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0});
  SurfaceHit h;
  ASSERT_TRUE(t->intersect(Ray{{0.25, 0.25, -1}, {0, 0, 1}}, 0, kInfinity, h));
  EXPECT_DOUBLE_EQ(h.t, 1.0);
  EXPECT_NEAR(std::abs(unit(h.normal).z), 1, 1e-15);
  EXPECT_FALSE(t->intersect(Ray{{0.75, 0.75, -1}, {0, 0, 1}}, 0, kInfinity, h));
  EXPECT_FALSE(t->inside({0.25, 0.25, 0}));
}

TEST(Triangle, SharedEdgeIsWatertight) {
  // Rays through the diagonal of a quad made of two triangles hit exactly one or both, never neither.
  auto a = triangle({0, 0, 0}, {1, 0, 0}, {1, 1, 0});
  auto b = triangle({0, 0, 0}, {1, 1, 0}, {0, 1, 0});
  const Sampler s(5);
  for (uint32_t i = 0; i < 5000; ++i) {
    const double u = s.get_1d(i, 0, 0, 0);
    const Vec3 target{u, u, 0};
    const Vec3 from = target + Vec3{s.get_1d(i, 1, 0, 0) - 0.5, s.get_1d(i, 1, 0, 1) - 0.5, -1.0} * 3.0;
    SurfaceHit h;
    const Ray ray{from, target - from};
    EXPECT_TRUE(a->intersect(ray, 0, kInfinity, h) || b->intersect(ray, 0, kInfinity, h)) << i;
  }
}

TEST(SmoothTriangle, InterpolatesTheCornerNormals) {
  auto t = make("smooth_triangle", {param("corner1", Vec3{0, 0, 0}), param("normal1", Vec3{0, 0, -1}),
                                    param("corner2", Vec3{1, 0, 0}), param("normal2", Vec3{1, 0, -1}),
                                    param("corner3", Vec3{0, 1, 0}), param("normal3", Vec3{0, 0, -1})});
  SurfaceHit h;
  ASSERT_TRUE(t->intersect(Ray{{0.001, 0.001, -1}, {0, 0, 1}}, 0, kInfinity, h));
  EXPECT_NEAR(unit(h.normal).z, -1, 1e-3);
  ASSERT_TRUE(t->intersect(Ray{{0.998, 0.001, -1}, {0, 0, 1}}, 0, kInfinity, h));
  EXPECT_NEAR(unit(h.normal).x, std::sqrt(0.5), 3e-3);
}

// ---------------------------------------------------------------- quadric

TEST(Quadric, UnitSphereAsAQuadric) {
  auto q = quadric({1, 1, 1}, {0, 0, 0}, {0, 0, 0}, -1);
  EXPECT_FALSE(q->bounds().finite());
  const Collect all = all_hits(*q, Ray{{0, 0, -5}, {0, 0, 1}});
  ASSERT_EQ(all.hits.size(), 2u);
  EXPECT_DOUBLE_EQ(all.hits[0].t, 4.0);
  EXPECT_DOUBLE_EQ(all.hits[1].t, 6.0);
  EXPECT_TRUE(all.entering[0]);
  EXPECT_FALSE(all.entering[1]);
  EXPECT_TRUE(q->inside({0.5, 0, 0}));
  EXPECT_FALSE(q->inside({1.5, 0, 0}));
}

TEST(Quadric, HyperbolicParaboloidWithMixedAndLinearTerms) {
  // z = xy, as the quadric D xy - I z = 0 with D = 1, I = -1.
  auto q = quadric({0, 0, 0}, {1, 0, 0}, {0, 0, -1}, 0);
  SurfaceHit h;
  ASSERT_TRUE(q->intersect(Ray{{2, 3, 10}, {0, 0, -1}}, 0, kInfinity, h));
  EXPECT_NEAR(h.point.z, 6.0, 1e-13);
  const Vec3 n = unit(h.normal);  // gradient (y, x, -1)
  EXPECT_NEAR(n.x / n.z, -3.0, 1e-12);
  EXPECT_NEAR(n.y / n.z, -2.0, 1e-12);
}

// ---------------------------------------------------------------- superellipsoid

TEST(Superellipsoid, OneOneIsTheUnitSphere) {
  auto s = superellipsoid(1, 1);
  SurfaceHit h;
  ASSERT_TRUE(s->intersect(Ray{{0.3, 0.2, -5}, {0, 0, 1}}, 0, kInfinity, h));
  EXPECT_NEAR(h.t, 5 - std::sqrt(1 - 0.13), 1e-12);
  EXPECT_NEAR(glm::dot(unit(h.normal), unit(h.point)), 1.0, 1e-9);
  EXPECT_TRUE(s->inside({0.5, 0.5, 0.5}));
  EXPECT_FALSE(s->inside({0.6, 0.6, 0.6}));
}

TEST(Superellipsoid, SmallExponentsApproachTheCube) {
  auto s = superellipsoid(0.1, 0.1);
  SurfaceHit h;
  ASSERT_TRUE(s->intersect(Ray{{0.5, 0.5, -5}, {0, 0, 1}}, 0, kInfinity, h));
  EXPECT_NEAR(h.point.z, -1.0, 0.01);
  EXPECT_NEAR(unit(h.normal).z, -1.0, 1e-3);
  EXPECT_TRUE(s->inside({0.9, 0.9, 0.9}));
  const Collect all = all_hits(*s, Ray{{0.5, 0.5, -5}, {0, 0, 1}});
  ASSERT_EQ(all.hits.size(), 2u);
  EXPECT_TRUE(all.entering[0]);
  EXPECT_FALSE(all.entering[1]);
  EXPECT_THROW(superellipsoid(0, 1), KernelError);
}

// ---------------------------------------------------------------- error bounds

struct Shape {
  const char* name;
  PluginObject<Primitive> (*make)(double scale, const Sampler& s, uint32_t i, Vec3& centre, double& size);
};

/// The spawned-ray test of primitive_test.cpp, for any shape: rays aimed
/// at random points near its centre; a ray spawned from a hit (both sides)
/// may hit the surface again only well away from where it started.
int spawn_check(const Primitive& prim, const Ray& ray, double scale, uint32_t i) {
  SurfaceHit h;
  if (!prim.intersect(ray, 0, kInfinity, h)) return 0;
  const Sampler s(4321);
  for (int side = 0; side < 2; ++side) {
    Vec3 w = unit(Vec3{s.get_1d(i, 0, side, 0) - 0.5, s.get_1d(i, 0, side, 1) - 0.5, s.get_1d(i, 0, side, 2) - 0.5});
    if ((glm::dot(w, h.normal) > 0) != (side == 0)) w = -w;
    const Vec3 o = offset_ray_origin(h.point, h.point_error, h.normal, w);
    SurfaceHit again;
    if (prim.intersect(Ray{o, w}, 0, kInfinity, again)) {
      EXPECT_GT(again.t, 1e-9 * scale) << "ray " << i << " side " << side;
    }
  }
  return 1;
}

class SpawnedRays : public ::testing::TestWithParam<double> {};

void run_spawn(double scale, const std::function<PluginObject<Primitive>(const Sampler&, uint32_t, Vec3&, double&)>& make_shape,
               int min_hits) {
  const Sampler s(77);
  int hits = 0;
  for (uint32_t i = 0; i < 1000; ++i) {
    Vec3 centre;
    double size;
    auto prim = make_shape(s, i, centre, size);
    const Vec3 o = centre + 4 * size * unit(Vec3{s.get_1d(i, 5, 0, 0) - 0.5, s.get_1d(i, 5, 0, 1) - 0.5, s.get_1d(i, 5, 0, 2) - 0.5});
    const Vec3 target = centre + 0.5 * size * Vec3{s.get_1d(i, 6, 0, 0) - 0.5, s.get_1d(i, 6, 0, 1) - 0.5, s.get_1d(i, 6, 0, 2) - 0.5};
    hits += spawn_check(*prim, Ray{o, target - o}, scale, i);
  }
  EXPECT_GE(hits, min_hits);
}

Vec3 random_centre(double scale, const Sampler& s, uint32_t i) {
  return scale * 10.0 * Vec3{s.get_1d(i, 1, 0, 0), s.get_1d(i, 1, 0, 1), s.get_1d(i, 1, 0, 2)};
}

TEST_P(SpawnedRays, Cylinder) {
  const double scale = GetParam();
  run_spawn(scale, [&](const Sampler& s, uint32_t i, Vec3& c, double& size) {
    c = random_centre(scale, s, i);
    const Vec3 axis = unit(Vec3{s.get_1d(i, 2, 0, 0) - 0.5, s.get_1d(i, 2, 0, 1) - 0.5, s.get_1d(i, 2, 0, 2) - 0.5});
    size = scale;
    return cylinder(c - axis * scale * 0.5, c + axis * scale * 0.5, scale * (0.2 + 0.3 * s.get_1d(i, 2, 0, 3)));
  }, 500);
}

TEST_P(SpawnedRays, Cone) {
  const double scale = GetParam();
  run_spawn(scale, [&](const Sampler& s, uint32_t i, Vec3& c, double& size) {
    c = random_centre(scale, s, i);
    const Vec3 axis = unit(Vec3{s.get_1d(i, 2, 0, 0) - 0.5, s.get_1d(i, 2, 0, 1) - 0.5, s.get_1d(i, 2, 0, 2) - 0.5});
    size = scale;
    return cone(c - axis * scale * 0.5, scale * 0.5, c + axis * scale * 0.5, scale * 0.5 * s.get_1d(i, 2, 0, 3));
  }, 400);
}

TEST_P(SpawnedRays, Torus) {
  const double scale = GetParam();
  run_spawn(scale, [&](const Sampler& s, uint32_t i, Vec3& c, double& size) {
    c = Vec3{0};
    size = scale;
    return torus(scale * (0.5 + 0.5 * s.get_1d(i, 2, 0, 0)), scale * (0.1 + 0.3 * s.get_1d(i, 2, 0, 1)));
  }, 300);
}

TEST_P(SpawnedRays, Disc) {
  const double scale = GetParam();
  run_spawn(scale, [&](const Sampler& s, uint32_t i, Vec3& c, double& size) {
    c = random_centre(scale, s, i);
    size = scale;
    const Vec3 n{s.get_1d(i, 2, 0, 0) - 0.5, s.get_1d(i, 2, 0, 1) - 0.5, s.get_1d(i, 2, 0, 2) - 0.5};
    return disc(c, n, scale);
  }, 500);
}

TEST_P(SpawnedRays, Triangle) {
  const double scale = GetParam();
  run_spawn(scale, [&](const Sampler& s, uint32_t i, Vec3& c, double& size) {
    c = random_centre(scale, s, i);
    size = scale;
    auto corner = [&](int k) {
      return c + scale * Vec3{s.get_1d(i, 3 + k, 0, 0) - 0.5, s.get_1d(i, 3 + k, 0, 1) - 0.5, s.get_1d(i, 3 + k, 0, 2) - 0.5} * 2.0;
    };
    return triangle(corner(0), corner(1), corner(2));
  }, 100);
}

TEST_P(SpawnedRays, Quadric) {
  const double scale = GetParam();
  run_spawn(scale, [&](const Sampler& s, uint32_t i, Vec3& c, double& size) {
    c = Vec3{0};
    size = scale;
    // An ellipsoid x^2/a^2 + y^2/b^2 + z^2/c^2 = 1 of size `scale`.
    const Vec3 r = scale * Vec3{0.5 + s.get_1d(i, 2, 0, 0), 0.5 + s.get_1d(i, 2, 0, 1), 0.5 + s.get_1d(i, 2, 0, 2)};
    return quadric(1.0 / (r * r), {0, 0, 0}, {0, 0, 0}, -1);
  }, 800);
}

TEST_P(SpawnedRays, QuarticTorus) {
  // The torus as a general quartic (poly plugin): coefficients of the
  // expanded (|p|^2 + R^2 - r^2)^2 - 4 R^2 (x^2 + z^2) range over scale^4.
  const double scale = GetParam();
  run_spawn(scale, [&](const Sampler& s, uint32_t i, Vec3& c, double& size) {
    c = Vec3{0};
    size = scale;
    const double R = scale * (0.5 + 0.5 * s.get_1d(i, 2, 0, 0)), r = scale * (0.1 + 0.3 * s.get_1d(i, 2, 0, 1));
    const double k = R * R - r * r;
    // POV-Ray's order for order 4: x^4 is 0, x^2 y^2 4, x^2 z^2 7, x^2 9,
    // y^4 20, y^2 z^2 23, y^2 25, z^4 30, z^2 32, constant 34.
    std::vector<double> q(35, 0.0);
    q[0] = q[20] = q[30] = 1;
    q[4] = q[7] = q[23] = 2;
    q[9] = q[32] = 2 * k - 4 * R * R;
    q[25] = 2 * k;
    q[34] = k * k;
    VectorList list;
    for (double v : q) list.push_back(Vec3{v});
    return test::plugins().create_primitive(call("quartic", {param("coefficients", list)}));
  }, 300);
}

TEST_P(SpawnedRays, Blob) {
  const double scale = GetParam();
  run_spawn(scale, [&](const Sampler& s, uint32_t i, Vec3& c, double& size) {
    c = random_centre(scale, s, i);
    size = scale;
    VectorList spheres;
    for (int k = 0; k < 3; ++k) {
      const Vec3 at = c + scale * 0.6 * Vec3{s.get_1d(i, 3 + k, 0, 0) - 0.5, s.get_1d(i, 3 + k, 0, 1) - 0.5, s.get_1d(i, 3 + k, 0, 2) - 0.5};
      spheres.push_back(Vec3{3});
      spheres.push_back(at);
      spheres.push_back(Vec3{scale * (0.4 + 0.3 * s.get_1d(i, 3 + k, 0, 3))});
      spheres.push_back(Vec3{1});
      for (int m = 0; m < 4; ++m) spheres.push_back(Vec3{m == 0, m == 1, m == 2});
    }
    return test::plugins().create_primitive(call("blob", {param("threshold", 0.5), param("component_sphere", spheres)}));
  }, 300);
}

void run_revolution(const char* keyword, double scale) {
  {
    run_spawn(scale, [&](const Sampler& s, uint32_t i, Vec3& c, double& size) {
      c = Vec3{0, 0.5 * scale, 0};
      size = scale;
      const double a = 0.3 + 0.4 * s.get_1d(i, 2, 0, 0), b = 0.3 + 0.4 * s.get_1d(i, 2, 0, 1);
      VectorList points = std::string(keyword) == "lathe"
                              ? VectorList{Vec3{0, 0, 0}, Vec3{a, 0, 0}, Vec3{b, 0.5, 0}, Vec3{a, 1, 0}, Vec3{0, 1, 0}}
                              : VectorList{Vec3{a, -0.5, 0}, Vec3{a, 0, 0}, Vec3{b, 0.5, 0}, Vec3{a, 1, 0}, Vec3{b, 1.5, 0}};
      VectorList scaled;
      for (const Vec3& q : points) scaled.push_back(q * scale);
      return test::plugins().create_primitive(
          call(keyword, {param("count", static_cast<double>(scaled.size())), param("points", scaled)}));
    }, 300);
  }
}

TEST_P(SpawnedRays, Polygon) {
  const double scale = GetParam();
  run_spawn(scale, [&](const Sampler& s, uint32_t i, Vec3& c, double& size) {
    c = random_centre(scale, s, i);
    size = scale;
    // A tilted square with a square hole, in the plane through c.
    const Vec3 n = unit(Vec3{s.get_1d(i, 2, 0, 0) - 0.5, s.get_1d(i, 2, 0, 1) - 0.5, s.get_1d(i, 2, 0, 2) - 0.5});
    const Vec3 u = unit(glm::cross(n, std::abs(n.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0})), v = glm::cross(n, u);
    VectorList points;
    for (double r : {1.0, 0.3})
      for (int k = 0; k <= 4; ++k) {
        const double a = (k % 4 == 0 || k % 4 == 3) ? -r : r, b = (k % 4 < 2) ? -r : r;
        points.push_back(c + scale * (a * u + b * v));
      }
    return test::plugins().create_primitive(
        call("polygon", {param("count", static_cast<double>(points.size())), param("points", points)}));
  }, 200);  // some rays pass through the hole
}

TEST_P(SpawnedRays, Lathe) { run_revolution("lathe", GetParam()); }
TEST_P(SpawnedRays, Sor) { run_revolution("sor", GetParam()); }

// The superellipsoid has no size of its own (its scale is the object
// transform's), so it is tested at its own size only.
TEST(SpawnedRaysAtUnitScale, Superellipsoid) {
  run_spawn(1.0, [&](const Sampler& s, uint32_t i, Vec3& c, double& size) {
    c = Vec3{0};
    size = 1;
    return superellipsoid(0.2 + 2 * s.get_1d(i, 2, 0, 0), 0.2 + 2 * s.get_1d(i, 2, 0, 1));
  }, 800);
}

INSTANTIATE_TEST_SUITE_P(Scales, SpawnedRays, ::testing::Values(1e-4, 1e-2, 1.0, 1e2, 1e4, 1e6));

}  // namespace
}  // namespace vermeer
