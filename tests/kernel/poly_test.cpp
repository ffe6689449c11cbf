// The poly, cubic and quartic plugins (POV-Ray 3.7 "Poly, Cubic and
// Quartic"): POV-Ray's coefficient order, hits and misses, normals, the
// inside rule against every crossing, grazing rays, distant rays, and every
// root against a reference found in long double by sign changes and
// bisection of the polynomial summed term by term (no Horner, no solver in
// common with the plugin).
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

/// Coefficients in POV-Ray's order, each term's exponents alongside.
struct Terms {
  int order;
  std::vector<double> c;
  std::vector<std::array<int, 3>> powers;
};

Terms zero_terms(int order) {
  Terms t{order, {}, {}};
  for (int i = order; i >= 0; --i)
    for (int j = order - i; j >= 0; --j)
      for (int k = order - i - j; k >= 0; --k) {
        t.c.push_back(0);
        t.powers.push_back({i, j, k});
      }
  return t;
}
void set(Terms& t, int i, int j, int k, double value) {
  for (std::size_t n = 0; n < t.powers.size(); ++n)
    if (t.powers[n] == std::array<int, 3>{i, j, k}) t.c[n] = value;
}

VectorList list_of(const Terms& t) {
  VectorList l;
  for (double v : t.c) l.push_back(Vec3{v});
  return l;
}

PluginObject<Primitive> poly(const Terms& t) {
  if (t.order == 4) return plugins().create_primitive(call("quartic", {param("coefficients", list_of(t))}));
  if (t.order == 3) return plugins().create_primitive(call("cubic", {param("coefficients", list_of(t))}));
  return plugins().create_primitive(
      call("poly", {param("order", static_cast<double>(t.order)), param("coefficients", list_of(t))}));
}

/// The unit sphere x^2 + y^2 + z^2 - 1 at `order` (the higher terms zero).
Terms unit_sphere(int order) {
  Terms t = zero_terms(order);
  set(t, 2, 0, 0, 1);
  set(t, 0, 2, 0, 1);
  set(t, 0, 0, 2, 1);
  set(t, 0, 0, 0, -1);
  return t;
}

/// The torus (x^2+y^2+z^2+R^2-r^2)^2 - 4R^2(x^2+z^2) about y, expanded.
Terms torus(double R, double r) {
  Terms t = zero_terms(4);
  const double k = R * R - r * r;
  set(t, 4, 0, 0, 1); set(t, 0, 4, 0, 1); set(t, 0, 0, 4, 1);
  set(t, 2, 2, 0, 2); set(t, 2, 0, 2, 2); set(t, 0, 2, 2, 2);
  set(t, 2, 0, 0, 2 * k - 4 * R * R); set(t, 0, 2, 0, 2 * k); set(t, 0, 0, 2, 2 * k - 4 * R * R);
  set(t, 0, 0, 0, k * k);
  return t;
}

long double value_ld(const Terms& t, long double x, long double y, long double z) {
  long double sum = 0;
  for (std::size_t n = 0; n < t.c.size(); ++n) {
    long double term = t.c[n];
    for (int a = 0; a < t.powers[n][0]; ++a) term *= x;
    for (int a = 0; a < t.powers[n][1]; ++a) term *= y;
    for (int a = 0; a < t.powers[n][2]; ++a) term *= z;
    sum += term;
  }
  return sum;
}

/// The sign changes of P along the ray in [t0, t1], bisected in long double.
std::vector<long double> reference_roots(const Terms& t, const Ray& ray, long double t0, long double t1, int samples) {
  auto f = [&](long double s) {
    return value_ld(t, ray.origin.x + s * static_cast<long double>(ray.direction.x),
                    ray.origin.y + s * static_cast<long double>(ray.direction.y),
                    ray.origin.z + s * static_cast<long double>(ray.direction.z));
  };
  std::vector<long double> roots;
  long double a = t0, fa = f(a);
  for (int i = 1; i <= samples; ++i) {
    const long double b = t0 + (t1 - t0) * i / samples, fb = f(b);
    if ((fa < 0) != (fb < 0)) {
      long double lo = a, hi = b, flo = fa;
      for (int it = 0; it < 200; ++it) {
        const long double mid = (lo + hi) / 2, fm = f(mid);
        if (mid == lo || mid == hi) break;
        if ((fm < 0) == (flo < 0)) { lo = mid; flo = fm; } else hi = mid;
      }
      roots.push_back((lo + hi) / 2);
    }
    a = b;
    fa = fb;
  }
  return roots;
}

TEST(Poly, SphereAtEveryOrderHitsWithOutwardNormals) {
  for (int order : {2, 3, 4, 5, 7}) {
    auto s = poly(unit_sphere(order));
    SurfaceHit h;
    ASSERT_TRUE(s->intersect(Ray{Vec3{0, 0, -5}, Vec3{0, 0, 1}}, 0, kInfinity, h)) << order;
    EXPECT_NEAR(h.t, 4.0, 1e-14) << order;
    EXPECT_NEAR(glm::normalize(h.normal).z, -1.0, 1e-14) << order;
    // From inside the exit, normal along the ray.
    ASSERT_TRUE(s->intersect(Ray{Vec3{0.3, 0, 0}, Vec3{2, 0, 0}}, 0, kInfinity, h)) << order;
    EXPECT_NEAR(h.t, 0.35, 1e-14) << order;
    EXPECT_NEAR(glm::normalize(h.normal).x, 1.0, 1e-14) << order;
    EXPECT_TRUE(s->inside(Vec3{0.5, 0.5, 0.5}));
    EXPECT_FALSE(s->inside(Vec3{0.6, 0.6, 0.6}));
    // Misses: beside the sphere, behind the origin, short of it.
    EXPECT_FALSE(s->intersect(Ray{Vec3{0, 1.01, -5}, Vec3{0, 0, 1}}, 0, kInfinity, h)) << order;
    EXPECT_FALSE(s->intersect(Ray{Vec3{0, 0, -5}, Vec3{0, 0, -1}}, 0, kInfinity, h)) << order;
    EXPECT_FALSE(s->intersect(Ray{Vec3{0, 0, -5}, Vec3{0, 0, 1}}, 0, 3.9, h)) << order;
  }
}

TEST(Poly, CoefficientOrderIsPovRays) {
  // quartic's index 3 is x^3, 12 is x y^2, 33 is z (the monkey saddle of
  // POV-Ray's objects/quartic/monkey.pov: z = x^3 - 3 x y^2).
  Terms t = zero_terms(4);
  EXPECT_EQ(t.powers[3], (std::array<int, 3>{3, 0, 0}));
  EXPECT_EQ(t.powers[12], (std::array<int, 3>{1, 2, 0}));
  EXPECT_EQ(t.powers[33], (std::array<int, 3>{0, 0, 1}));
  t.c[3] = 1;
  t.c[12] = -3;
  t.c[33] = -1;
  auto saddle = poly(t);
  // Along z at (x, y) = (0.5, 0.25): the surface is at z = 0.125 - 0.09375.
  SurfaceHit h;
  ASSERT_TRUE(saddle->intersect(Ray{Vec3{0.5, 0.25, -3}, Vec3{0, 0, 1}}, 0, kInfinity, h));
  EXPECT_NEAR(h.point.z, 0.125 - 0.09375, 1e-15);
  EXPECT_TRUE(saddle->inside(Vec3{0.5, 0.25, 1}));  // P = x^3 - 3xy^2 - z < 0 above the surface
}

TEST(Poly, TorusRootsMatchTheLongDoubleReference) {
  const Terms t = torus(1.0, 0.3);
  auto q = poly(t);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(-1, 1);
  int compared = 0;
  for (int r = 0; r < 400; ++r) {
    const Vec3 dir = glm::normalize(Vec3{unit(rng), unit(rng), unit(rng)});
    const Vec3 target{1.2 * unit(rng), 0.35 * unit(rng), 1.2 * unit(rng)};
    const Ray ray{target - 4.0 * dir, dir};
    Collect c;
    q->all_hits(ray, 0, kInfinity, c);
    const auto ref = reference_roots(t, ray, 0, 8, 4000);
    ASSERT_EQ(c.hits.size(), ref.size()) << "ray " << r;
    for (std::size_t i = 0; i < ref.size(); ++i) {
      EXPECT_NEAR(c.hits[i].t, static_cast<double>(ref[i]), 1e-12) << "ray " << r;
      EXPECT_EQ(c.entering[i], i % 2 == 0) << "ray " << r;
      ++compared;
    }
  }
  EXPECT_GT(compared, 300);
}

/// The product of two polynomials given as terms (orders add).
Terms product(const Terms& a, const Terms& b) {
  Terms out = zero_terms(a.order + b.order);
  for (std::size_t m = 0; m < a.c.size(); ++m)
    for (std::size_t n = 0; n < b.c.size(); ++n) {
      if (a.c[m] == 0 || b.c[n] == 0) continue;
      const std::array<int, 3> p{a.powers[m][0] + b.powers[n][0], a.powers[m][1] + b.powers[n][1],
                                 a.powers[m][2] + b.powers[n][2]};
      for (std::size_t k = 0; k < out.powers.size(); ++k)
        if (out.powers[k] == p) out.c[k] += a.c[m] * b.c[n];
    }
  return out;
}

TEST(Poly, HighOrderRootsMatchTheReference) {
  // Two concentric spheres and a plane, (s - 1)(s - 4)(x - 0.5) with
  // s = x^2 + y^2 + z^2: order 5, five crossings on many rays.
  Terms big = unit_sphere(2);
  set(big, 0, 0, 0, -4);
  Terms plane = zero_terms(1);
  set(plane, 1, 0, 0, 1);
  set(plane, 0, 0, 0, -0.5);
  const Terms t = product(product(unit_sphere(2), big), plane);
  ASSERT_EQ(t.order, 5);
  auto q = poly(t);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> unit(-1, 1);
  int five = 0, unresolved = 0;
  for (int r = 0; r < 300; ++r) {
    const Vec3 dir = glm::normalize(Vec3{1, 0.3 * unit(rng), 0.3 * unit(rng)});
    const Ray ray{Vec3{-3, 0.8 * unit(rng), 0.8 * unit(rng)}, dir};
    Collect c;
    q->all_hits(ray, 0, kInfinity, c);
    const auto ref = reference_roots(t, ray, 0, 8, 8000);
    if (c.hits.size() == ref.size() + 2) {
      // Two crossings closer than the reference's sampling (a near-tangent
      // ray): it cannot see them; they must be that close.
      double closest = kInfinity;
      for (std::size_t i = 0; i + 1 < c.hits.size(); ++i) closest = std::min(closest, c.hits[i + 1].t - c.hits[i].t);
      EXPECT_LT(closest, 2 * 8.0 / 8000) << "ray " << r;
      ++unresolved;
      continue;
    }
    ASSERT_EQ(c.hits.size(), ref.size()) << "ray " << r;
    for (std::size_t i = 0; i < ref.size(); ++i) EXPECT_NEAR(c.hits[i].t, static_cast<double>(ref[i]), 1e-12);
    if (ref.size() == 5) ++five;
  }
  EXPECT_GT(five, 50);
  EXPECT_LT(unresolved, 5);
}

TEST(Poly, DistantRaysFindTheSameSurface) {
  const Terms t = torus(1.0, 0.3);
  auto q = poly(t);
  for (double distance : {10.0, 1e3, 1e5, 1e7}) {
    const Vec3 dir = glm::normalize(Vec3{0.2, -0.1, 1});
    const Vec3 target{1.0, 0.1, 0};
    const Ray ray{target - distance * dir, dir};
    SurfaceHit h;
    ASSERT_TRUE(q->intersect(ray, 0, kInfinity, h)) << distance;
    const auto ref = reference_roots(t, Ray{target - 2.0 * dir, dir}, 0, 4, 4000);
    ASSERT_FALSE(ref.empty());
    // The same crossing, to the precision the ray's own origin allows.
    EXPECT_NEAR(h.t - (distance - 2.0), static_cast<double>(ref[0]), 1e-14 * distance + 1e-12) << distance;
    const Vec3 n = glm::normalize(h.normal);
    EXPECT_LT(glm::dot(n, dir), 0) << distance;
  }
}

TEST(Poly, GrazingRaysComeInEnteringLeavingPairs) {
  auto s = poly(unit_sphere(4));
  for (double offset : {1e-3, 1e-6, 1e-9}) {
    Collect c;
    s->all_hits(Ray{Vec3{-3, 1 - offset, 0}, Vec3{1, 0, 0}}, 0, kInfinity, c);
    ASSERT_EQ(c.hits.size(), 2u) << offset;
    EXPECT_TRUE(c.entering[0]);
    EXPECT_FALSE(c.entering[1]);
    EXPECT_LT(c.hits[0].t, c.hits[1].t);
  }
  // Just outside: nothing.
  Collect out;
  s->all_hits(Ray{Vec3{-3, 1 + 1e-9, 0}, Vec3{1, 0, 0}}, 0, kInfinity, out);
  EXPECT_TRUE(out.hits.empty());
}

TEST(Poly, EveryCrossingAgreesWithTheInsideRule) {
  auto q = poly(torus(1.0, 0.4));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(-1, 1);
  int checked = 0;
  for (int r = 0; r < 300; ++r) {
    const Vec3 dir = glm::normalize(Vec3{unit(rng), unit(rng), unit(rng)});
    const Ray ray{Vec3{1.5 * unit(rng), 0.5 * unit(rng), 1.5 * unit(rng)} - 5.0 * dir, dir};
    Collect c;
    q->all_hits(ray, 0, kInfinity, c);
    ASSERT_EQ(c.hits.size() % 2, 0u);
    for (std::size_t i = 0; i + 1 < c.hits.size(); ++i) {
      const Vec3 mid = ray.origin + 0.5 * (c.hits[i].t + c.hits[i + 1].t) * ray.direction;
      EXPECT_EQ(q->inside(mid), c.entering[i]);
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);
}

TEST(Poly, SpawnedRaysDoNotFindTheSurfaceTheyLeave) {
  auto q = poly(torus(1.0, 0.3));
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(-1, 1);
  int spawned = 0;
  for (int r = 0; r < 300; ++r) {
    const Vec3 dir = glm::normalize(Vec3{unit(rng), unit(rng), unit(rng)});
    const Ray ray{Vec3{1.2 * unit(rng), 0.3 * unit(rng), 1.2 * unit(rng)} - 4.0 * dir, dir};
    SurfaceHit h;
    if (!q->intersect(ray, 0, kInfinity, h)) continue;
    // Offset by the error bound along the normal, to the outside, and leave.
    const Vec3 n = glm::normalize(h.normal);
    const Vec3 from = h.point + glm::dot(h.point_error, glm::abs(n)) * n * (1 + 1e-9);
    const Vec3 out = glm::reflect(dir, n);
    SurfaceHit again;
    if (q->intersect(Ray{from, out}, 0, kInfinity, again)) {
      EXPECT_GT(again.t, 1e-6) << "ray " << r;
    }
    ++spawned;
  }
  EXPECT_GT(spawned, 100);
}

TEST(Poly, BadOrderAndCoefficientCountAreErrors) {
  Terms t = unit_sphere(4);
  t.c.pop_back();
  EXPECT_THROW(poly(t), KernelError);
  EXPECT_THROW(plugins().create_primitive(call("poly", {param("order", 1.0), param("coefficients", VectorList{Vec3{1}})})),
               KernelError);
  EXPECT_THROW(plugins().create_primitive(call("poly", {param("order", 36.0), param("coefficients", VectorList{Vec3{1}})})),
               KernelError);
}

}  // namespace
}  // namespace vermeer
