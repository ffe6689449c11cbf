// The sphere_sweep plugin (POV-Ray 3.7 "Sphere Sweep"): a linear sweep of
// one radius is a capsule (exact hits, normals, inside); every spline's
// first hit agrees with a dense union of its balls; crossings agree with
// the inside rule; distant rays keep their precision; bad input fails.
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

struct Ball {
  Vec3 c;
  double r;
};

PluginObject<Primitive> sweep(const char* spline, const std::vector<Ball>& balls, std::vector<Parameter> more = {}) {
  VectorList values;
  for (const Ball& b : balls) {
    values.push_back(b.c);
    values.push_back(Vec3{b.r});
  }
  std::vector<Parameter> ps{param("count", double(balls.size())), param("spheres", values), param(spline, true)};
  for (auto& p : more) ps.push_back(std::move(p));
  return plugins().create_primitive(call("sphere_sweep", std::move(ps)));
}

TEST(SphereSweep, OneRadiusIsACapsule) {
  auto capsule = sweep("linear_spline", {{Vec3{-1, 0, 0}, 0.5}, {Vec3{1, 0, 0}, 0.5}});
  SurfaceHit h;
  // Across the tube, and into an end cap along the axis.
  ASSERT_TRUE(capsule->intersect(Ray{Vec3{0.3, 3, 0}, Vec3{0, -1, 0}}, 0, kInfinity, h));
  EXPECT_NEAR(h.t, 2.5, 1e-13);
  EXPECT_NEAR(glm::normalize(h.normal).y, 1.0, 1e-12);
  ASSERT_TRUE(capsule->intersect(Ray{Vec3{-4, 0.1, 0}, Vec3{2, 0, 0}}, 0, kInfinity, h));
  EXPECT_NEAR(h.t, (4 - 1 - std::sqrt(0.25 - 0.01)) / 2, 1e-13);
  Collect c;
  capsule->all_hits(Ray{Vec3{-4, 0.1, 0}, Vec3{1, 0, 0}}, 0, kInfinity, c);
  ASSERT_EQ(c.hits.size(), 2u);  // no inner surface where the end spheres meet the tube
  EXPECT_TRUE(c.entering[0]);
  EXPECT_FALSE(c.entering[1]);
  EXPECT_NEAR(c.hits[1].t, 4 + 1 + std::sqrt(0.25 - 0.01), 1e-12);
  EXPECT_TRUE(capsule->inside(Vec3{0.9, 0.3, 0.3}));
  EXPECT_TRUE(capsule->inside(Vec3{1.4, 0, 0}));
  EXPECT_FALSE(capsule->inside(Vec3{1.6, 0, 0}));
  EXPECT_FALSE(capsule->inside(Vec3{0, 0.51, 0}));
  EXPECT_FALSE(capsule->intersect(Ray{Vec3{0, 0.6, -3}, Vec3{0, 0, 1}}, 0, kInfinity, h));
}

/// The first t where the ray meets any of many balls along the sweep.
double dense_first_hit(const std::vector<Ball>& pts, const char* spline, const Ray& ray) {
  // The segment polynomials, as POV-Ray builds them.
  static const double cr[4][4] = {{0, 1, 0, 0}, {-0.5, 0, 0.5, 0}, {1, -2.5, 2, -0.5}, {-0.5, 1.5, -1.5, 0.5}};
  static const double bs[4][4] = {{1.0 / 6, 4.0 / 6, 1.0 / 6, 0}, {-0.5, 0, 0.5, 0}, {0.5, -1, 0.5, 0},
                                  {-1.0 / 6, 0.5, -0.5, 1.0 / 6}};
  const bool linear = std::string(spline) == "linear_spline";
  double best = kInfinity;
  const int segments = linear ? int(pts.size()) - 1 : int(pts.size()) - 3;
  for (int s = 0; s < segments; ++s)
    for (int i = 0; i <= 4000; ++i) {
      const double u = i / 4000.0;
      Vec3 c{0};
      double r = 0;
      if (linear) {
        c = pts[s].c + u * (pts[s + 1].c - pts[s].c);
        r = pts[s].r + u * (pts[s + 1].r - pts[s].r);
      } else {
        const auto& m = std::string(spline) == "cubic_spline" ? cr : bs;
        for (int k = 0; k < 4; ++k)
          for (int j = 0; j < 4; ++j) {
            c += std::pow(u, k) * m[k][j] * pts[s + j].c;
            r += std::pow(u, k) * m[k][j] * pts[s + j].r;
          }
      }
      const Vec3 o = ray.origin - c;
      const double b = glm::dot(o, ray.direction), q = glm::dot(o, o) - r * r, disc = b * b - q;
      if (disc >= 0) best = std::min(best, -b - std::sqrt(disc));
    }
  return best;
}

TEST(SphereSweep, FirstHitsAgreeWithADenseUnionOfBalls) {
  const std::vector<Ball> pts{{Vec3{-1, -0.5, 0}, 0.2}, {Vec3{-0.8, 0.5, -0.5}, 0.3}, {Vec3{0, 1.5, 0}, 0.45},
                              {Vec3{0.8, 0.5, 0.5}, 0.2}, {Vec3{1.2, 1.2, 1.5}, 0.35}, {Vec3{0.5, 2, 2}, 0.3}};
  for (const char* spline : {"linear_spline", "b_spline", "cubic_spline"}) {
    auto s = sweep(spline, pts);
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> unit(-1, 1);
    int hits = 0;
    for (int r = 0; r < 150; ++r) {
      const Vec3 dir = glm::normalize(Vec3{unit(rng), unit(rng), unit(rng)});
      const Vec3 target{unit(rng), 0.8 + unit(rng), 0.8 + unit(rng)};
      const Ray ray{target - 6.0 * dir, dir};
      const double dense = dense_first_hit(pts, spline, ray);
      SurfaceHit h;
      const bool found = s->intersect(ray, 0, kInfinity, h);
      if (!found) {
        EXPECT_EQ(dense, kInfinity) << spline << " ray " << r;
        continue;
      }
      ++hits;
      // The dense sampling can only be later (it may step over the touching ball).
      EXPECT_LE(h.t, dense + 1e-9) << spline << " ray " << r;
      EXPECT_GT(h.t, dense - 2e-4) << spline << " ray " << r;
    }
    EXPECT_GT(hits, 30) << spline;
  }
}

TEST(SphereSweep, CrossingsAgreeWithTheInsideRule) {
  const std::vector<Ball> pts{{Vec3{-1, 0, 0}, 0.3}, {Vec3{0, 1, 0}, 0.6}, {Vec3{1, 0, 0.5}, 0.2},
                              {Vec3{0.5, -0.5, 1.5}, 0.5}, {Vec3{-0.5, 0.5, 1.5}, 0.25}};
  for (const char* spline : {"linear_spline", "b_spline", "cubic_spline"}) {
    auto s = sweep(spline, pts);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> unit(-1, 1);
    int checked = 0;
    for (int r = 0; r < 300; ++r) {
      const Vec3 dir = glm::normalize(Vec3{unit(rng), unit(rng), unit(rng)});
      const Ray ray{Vec3{0, 0.3, 0.7} + 0.8 * Vec3{unit(rng), unit(rng), unit(rng)} - 5.0 * dir, dir};
      Collect c;
      s->all_hits(ray, 0, kInfinity, c);
      ASSERT_EQ(c.hits.size() % 2, 0u) << spline << " ray " << r;
      for (std::size_t i = 0; i + 1 < c.hits.size(); ++i) {
        EXPECT_NE(c.entering[i], c.entering[i + 1]);
        if (c.hits[i + 1].t - c.hits[i].t < 1e-7) continue;
        const Vec3 mid = ray.origin + 0.5 * (c.hits[i].t + c.hits[i + 1].t) * dir;
        EXPECT_EQ(s->inside(mid), c.entering[i]) << spline << " ray " << r << " crossing " << i;
        ++checked;
      }
      for (std::size_t i = 0; i < c.hits.size(); ++i)
        EXPECT_EQ(glm::dot(c.hits[i].normal, dir) < 0, bool(c.entering[i])) << spline << " ray " << r;
    }
    EXPECT_GT(checked, 60) << spline;
  }
}

TEST(SphereSweep, DistantRaysKeepTheirPrecision) {
  auto capsule = sweep("linear_spline", {{Vec3{-1, 0, 0}, 0.5}, {Vec3{1, 0, 0}, 0.5}});
  for (double distance : {1e2, 1e5, 1e7}) {
    const Vec3 dir = glm::normalize(Vec3{0.01, -1, 0.02});
    const Vec3 at{0.2, 0.5, 0};  // on the top of the tube... nearly: the ray is tilted
    SurfaceHit h;
    ASSERT_TRUE(capsule->intersect(Ray{at - distance * dir, dir}, 0, kInfinity, h)) << distance;
    EXPECT_NEAR(glm::length(Vec3{0, h.point.y, h.point.z}), 0.5, 1e-12) << distance;
    EXPECT_NEAR(h.t, distance, 1e-15 * distance + 1e-3) << distance;
    // A ray spawned from the hit, offset by its error box, does not find it again.
    const Vec3 n = glm::normalize(h.normal);
    const Vec3 origin = h.point + glm::dot(glm::abs(n), h.point_error) * 1.0000001 * n;
    SurfaceHit again;
    EXPECT_FALSE(capsule->intersect(Ray{origin, glm::normalize(n + Vec3{0.3, 0, 0})}, 0, kInfinity, again)) << distance;
  }
}

TEST(SphereSweep, BadInputIsAnError) {
  const std::vector<Ball> three{{Vec3{0}, 1}, {Vec3{1}, 1}, {Vec3{2}, 1}};
  EXPECT_THROW(sweep("b_spline", three), KernelError);      // needs 4
  EXPECT_THROW(sweep("cubic_spline", three), KernelError);  // needs 4
  EXPECT_NO_THROW(sweep("linear_spline", three));
  VectorList odd{Vec3{0}, Vec3{1}, Vec3{1}};
  EXPECT_THROW(plugins().create_primitive(call(
                   "sphere_sweep", {param("count", 2.0), param("spheres", odd), param("linear_spline", true)})),
               KernelError);
  VectorList two{Vec3{0}, Vec3{1}, Vec3{1}, Vec3{1}};
  EXPECT_THROW(plugins().create_primitive(call("sphere_sweep", {param("count", 2.0), param("spheres", two)})),
               KernelError);  // no spline
}

}  // namespace
}  // namespace vermeer
