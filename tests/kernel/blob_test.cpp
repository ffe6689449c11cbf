// The blob plugin (POV-Ray 3.7 "Blob"): the field S (1 - d^2/R^2)^2 of
// sphere, cylinder (hemispherical ends) and transformed components, hits
// and normals where the closed form says, the inside rule against every
// crossing, negative components, grazing and distant rays, every root
// against a reference found by sign changes of the field in long double,
// and bad values.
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

/// One `sphere { c, r, s }` entry as the language writes it: its value count, values, transform.
void sphere_entry(VectorList& list, Vec3 c, double r, double s, const Mat4& m = Mat4(1.0)) {
  list.push_back(Vec3{3});
  list.push_back(c);
  list.push_back(Vec3{r});
  list.push_back(Vec3{s});
  for (int k = 0; k < 4; ++k) list.push_back(Vec3{m[k][0], m[k][1], m[k][2]});
}
void cylinder_entry(VectorList& list, Vec3 a, Vec3 b, double r, double s) {
  list.push_back(Vec3{4});
  list.push_back(a);
  list.push_back(b);
  list.push_back(Vec3{r});
  list.push_back(Vec3{s});
  for (int k = 0; k < 4; ++k) list.push_back(Vec3{k == 0, k == 1, k == 2});
}

PluginObject<Primitive> blob(double threshold, const VectorList& spheres, const VectorList& cylinders = {}) {
  std::vector<Parameter> ps{param("threshold", threshold)};
  if (!spheres.empty()) ps.push_back(param("component_sphere", spheres));
  if (!cylinders.empty()) ps.push_back(param("component_cylinder", cylinders));
  return plugins().create_primitive(call("blob", std::move(ps)));
}

/// Where one component's field S (1 - d^2/R^2)^2 equals the threshold.
double surface_distance(double r, double s, double threshold) { return r * std::sqrt(1 - std::sqrt(threshold / s)); }

TEST(Blob, OneSphereIsASphereOfTheClosedFormRadius) {
  VectorList s;
  sphere_entry(s, Vec3{1, 0, 0}, 2.0, 1.5, Mat4(1.0));
  auto b = blob(0.6, s);
  const double rho = surface_distance(2.0, 1.5, 0.6);
  SurfaceHit h;
  ASSERT_TRUE(b->intersect(Ray{Vec3{1, 0, -5}, Vec3{0, 0, 1}}, 0, kInfinity, h));
  EXPECT_NEAR(h.t, 5 - rho, 1e-13);
  EXPECT_NEAR(glm::normalize(h.normal).z, -1, 1e-12);
  EXPECT_TRUE(b->inside(Vec3{1, rho * 0.99, 0}));
  EXPECT_FALSE(b->inside(Vec3{1, rho * 1.01, 0}));
  EXPECT_FALSE(b->intersect(Ray{Vec3{1, rho * 1.01, -5}, Vec3{0, 0, 1}}, 0, kInfinity, h));
  EXPECT_FALSE(b->intersect(Ray{Vec3{1, 0, -5}, Vec3{0, 0, -1}}, 0, kInfinity, h));
  // Bounds hold the component's whole reach.
  EXPECT_LE(b->bounds().lower.x, -1.0);
  EXPECT_GE(b->bounds().upper.y, 2.0);
}

TEST(Blob, CylinderHasHemisphericalEnds) {
  VectorList c;
  cylinder_entry(c, Vec3{-1, 0, 0}, Vec3{1, 0, 0}, 0.5, 1.0);
  auto b = blob(0.5, {}, c);
  const double rho = surface_distance(0.5, 1.0, 0.5);
  SurfaceHit h;
  // Across the middle: the tube.
  ASSERT_TRUE(b->intersect(Ray{Vec3{0.3, 3, 0}, Vec3{0, -1, 0}}, 0, kInfinity, h));
  EXPECT_NEAR(h.t, 3 - rho, 1e-13);
  EXPECT_NEAR(glm::normalize(h.normal).y, 1, 1e-12);
  // Along the axis: the end cap at 1 + rho.
  ASSERT_TRUE(b->intersect(Ray{Vec3{5, 0, 0}, Vec3{-1, 0, 0}}, 0, kInfinity, h));
  EXPECT_NEAR(h.t, 4 - rho, 1e-13);
  EXPECT_NEAR(glm::normalize(h.normal).x, 1, 1e-12);
  // Diagonally into the end hemisphere.
  const Vec3 dir = glm::normalize(Vec3{-1, -1, 0});
  ASSERT_TRUE(b->intersect(Ray{Vec3{1, 0, 0} - 3.0 * dir, dir}, 0, kInfinity, h));
  EXPECT_NEAR(h.t, 3 - rho, 1e-13);
}

TEST(Blob, TransformedComponentIsAnEllipsoid) {
  VectorList s;
  Mat4 m(1.0);
  m[1][1] = 3;  // scale y by 3
  sphere_entry(s, Vec3{0}, 1.0, 1.0, m);
  auto b = blob(0.25, s);
  const double rho = surface_distance(1.0, 1.0, 0.25);
  SurfaceHit h;
  ASSERT_TRUE(b->intersect(Ray{Vec3{0, 10, 0}, Vec3{0, -1, 0}}, 0, kInfinity, h));
  EXPECT_NEAR(h.t, 10 - 3 * rho, 1e-12);
  ASSERT_TRUE(b->intersect(Ray{Vec3{-10, 0, 0}, Vec3{1, 0, 0}}, 0, kInfinity, h));
  EXPECT_NEAR(h.t, 10 - rho, 1e-12);
  EXPECT_GE(b->bounds().upper.y, 3.0);
}

TEST(Blob, ComponentsMergeAndNegativeOnesCarve) {
  VectorList s;
  sphere_entry(s, Vec3{-0.6, 0, 0}, 1.0, 1.0);
  sphere_entry(s, Vec3{0.6, 0, 0}, 1.0, 1.0);
  // Each alone does not reach x = 0 at threshold 0.6 (rho = 0.47), together they do.
  EXPECT_LT(surface_distance(1, 1, 0.6), 0.6);
  auto merged = blob(0.6, s);
  EXPECT_TRUE(merged->inside(Vec3{0, 0, 0}));
  sphere_entry(s, Vec3{0, 0, 0}, 0.5, -2.0);
  auto carved = blob(0.6, s);
  EXPECT_FALSE(carved->inside(Vec3{0, 0, 0}));
  EXPECT_TRUE(carved->inside(Vec3{0.6, 0, 0}));
}

/// The field summed in long double, straight from POV-Ray's definition.
long double field_ld(const std::vector<std::array<double, 5>>& spheres, long double x, long double y, long double z) {
  long double sum = 0;
  for (const auto& s : spheres) {
    const long double dx = x - s[0], dy = y - s[1], dz = z - s[2];
    const long double d2 = dx * dx + dy * dy + dz * dz, r2 = static_cast<long double>(s[3]) * s[3];
    if (d2 < r2) sum += s[4] * (1 - d2 / r2) * (1 - d2 / r2);
  }
  return sum;
}

TEST(Blob, RootsMatchTheLongDoubleReferenceAndTheInsideRule) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> unit(-1, 1);
  std::vector<std::array<double, 5>> parts;
  VectorList s;
  for (int i = 0; i < 8; ++i) {
    const std::array<double, 5> p{unit(rng), unit(rng), unit(rng), 0.6 + 0.3 * unit(rng), i == 7 ? -1.0 : 1.2 + unit(rng) * 0.5};
    parts.push_back(p);
    sphere_entry(s, Vec3{p[0], p[1], p[2]}, p[3], p[4]);
  }
  const double threshold = 0.5;
  auto b = blob(threshold, s);
  int compared = 0, unresolved = 0;
  for (int r = 0; r < 300; ++r) {
    const Vec3 dir = glm::normalize(Vec3{unit(rng), unit(rng), unit(rng)});
    const Ray ray{Vec3{unit(rng), unit(rng), unit(rng)} - 4.0 * dir, dir};
    Collect c;
    b->all_hits(ray, 0, kInfinity, c);
    ASSERT_EQ(c.hits.size() % 2, 0u) << "ray " << r;
    // Reference: sign changes of field - threshold on a fine grid, bisected.
    std::vector<long double> ref;
    auto f = [&](long double t) {
      return field_ld(parts, ray.origin.x + t * dir.x, ray.origin.y + t * dir.y, ray.origin.z + t * dir.z) - threshold;
    };
    const int samples = 8000;
    long double a = 0, fa = f(0);
    for (int i = 1; i <= samples; ++i) {
      const long double t = 8.0L * i / samples, ft = f(t);
      if ((fa > 0) != (ft > 0)) {
        long double lo = a, hi = t, flo = fa;
        for (int it = 0; it < 100; ++it) {
          const long double m = (lo + hi) / 2, fm = f(m);
          if ((fm > 0) == (flo > 0)) { lo = m; flo = fm; } else hi = m;
        }
        ref.push_back((lo + hi) / 2);
      }
      a = t;
      fa = ft;
    }
    if (c.hits.size() != ref.size()) {
      ++unresolved;  // two crossings closer than the grid: a near-tangent ray
      continue;
    }
    for (std::size_t i = 0; i < ref.size(); ++i) {
      EXPECT_NEAR(c.hits[i].t, static_cast<double>(ref[i]), 1e-11) << "ray " << r;
      EXPECT_EQ(c.entering[i], i % 2 == 0) << "ray " << r;
      ++compared;
    }
    for (std::size_t i = 0; i + 1 < c.hits.size(); ++i) {
      const Vec3 mid = ray.origin + 0.5 * (c.hits[i].t + c.hits[i + 1].t) * dir;
      EXPECT_EQ(b->inside(mid), c.entering[i]) << "ray " << r;
    }
  }
  EXPECT_GT(compared, 200);
  EXPECT_LT(unresolved, 6);
}

TEST(Blob, GrazingAndDistantRays) {
  VectorList s;
  sphere_entry(s, Vec3{0}, 1.0, 1.0);
  auto b = blob(0.5, s);
  const double rho = surface_distance(1, 1, 0.5);
  for (double offset : {1e-3, 1e-6}) {
    Collect c;
    b->all_hits(Ray{Vec3{-3, rho - offset, 0}, Vec3{1, 0, 0}}, 0, kInfinity, c);
    ASSERT_EQ(c.hits.size(), 2u) << offset;
    EXPECT_TRUE(c.entering[0]);
    EXPECT_FALSE(c.entering[1]);
  }
  Collect none;
  b->all_hits(Ray{Vec3{-3, rho + 1e-9, 0}, Vec3{1, 0, 0}}, 0, kInfinity, none);
  EXPECT_TRUE(none.hits.empty());
  for (double distance : {1e3, 1e6}) {
    SurfaceHit h;
    ASSERT_TRUE(b->intersect(Ray{Vec3{0, 0, -distance}, Vec3{0, 0, 1}}, 0, kInfinity, h)) << distance;
    EXPECT_NEAR(h.t, distance - rho, 1e-15 * distance + 1e-12) << distance;
  }
}

TEST(Blob, BadValuesAreErrors) {
  VectorList s;
  sphere_entry(s, Vec3{0}, 1.0, 1.0);
  EXPECT_THROW(blob(0.0, s), KernelError);
  VectorList bad;
  sphere_entry(bad, Vec3{0}, 0.0, 1.0);
  EXPECT_THROW(blob(0.5, bad), KernelError);
  EXPECT_THROW(plugins().create_primitive(call("blob", {param("threshold", 0.5)})), KernelError);
  // A sphere written with a value missing.
  VectorList short_entry{Vec3{2}, Vec3{0}, Vec3{1}, Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}, Vec3{0}};
  EXPECT_THROW(blob(0.5, short_entry), KernelError);
}

}  // namespace
}  // namespace vermeer
