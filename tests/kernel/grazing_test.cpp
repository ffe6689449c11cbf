// Rays that graze a silhouette, for the primitives whose own tests have no
// such case (issue #5's "Done when"): from 1e-3 inside the silhouette a
// ray hits where the circle of the cross-section says, from 1e-6 outside
// it misses, and the exactly tangent ray either touches the tangent point
// or misses, never anything else.
#include "primitive_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace vermeer {
namespace {

using test::param;
using test::primitive;

/// A primitive whose cross-section through `tangent`, in the plane of
/// `outward` and the ray direction +z, is a circle of radius `radius`
/// around tangent - radius * outward, with `tolerance` on hit points.
struct Case {
  std::string name;
  std::function<PluginObject<Primitive>()> make;
  Vec3 tangent, outward;
  double radius, tolerance;
  /// The least dot product of the hit's unit normal with `outward` (a
  /// cone's normal tilts with its slope).
  double outward_at_least = 0.99;
};

std::vector<Case> cases() {
  return {
      {"julia_fractal (c = 0: the unit ball)",
       [] { return primitive("julia_fractal", {param("parameter", Color5{0, 0, 0, 0, 0})}); }, Vec3{0, 1, 0},
       Vec3{0, 1, 0}, 1.0, 1e-5},
      {"sphere_sweep (a capsule of radius 0.5 along x)",
       [] {
         return primitive("sphere_sweep", {param("count", 2.0),
                                            param("spheres", VectorList{Vec3{-1, 0, 0}, Vec3{0.5}, Vec3{1, 0, 0}, Vec3{0.5}}),
                                            param("linear_spline", true)});
       },
       Vec3{0, 0.5, 0}, Vec3{0, 1, 0}, 0.5, 1e-9},
      {"ovus (the bottom sphere's equator)",
       [] { return primitive("ovus", {param("bottom_radius", 1.0), param("top_radius", 0.5)}); }, Vec3{1, 0, 0},
       Vec3{1, 0, 0}, 1.0, 1e-9},
      {"lathe (a linear tube of radius 1)",
       [] {
         return primitive("lathe", {param("count", 2.0), param("points", VectorList{Vec3{1, 0, 0}, Vec3{1, 1, 0}}),
                                    param("linear_spline", true)});
       },
       Vec3{1, 0.5, 0}, Vec3{1, 0, 0}, 1.0, 1e-9},
      {"sor (radius 1 from y = 0 to 1)",
       [] {
         return primitive("sor", {param("count", 4.0),
                                  param("points", VectorList{Vec3{1, -1, 0}, Vec3{1, 0, 0}, Vec3{1, 1, 0}, Vec3{1, 2, 0}})});
       },
       Vec3{1, 0.5, 0}, Vec3{1, 0, 0}, 1.0, 1e-9},
      {"cone (radius 0.5 halfway up)",
       [] {
         return primitive("cone", {param("base", Vec3{0, 0, 0}), param("base_radius", 1.0), param("cap", Vec3{0, 1, 0}),
                                   param("cap_radius", 0.0)});
       },
       Vec3{0.5, 0.5, 0}, Vec3{1, 0, 0}, 0.5, 1e-9, 0.7},  // cos 45 degrees, less the chord's lean
  };
}

TEST(Grazing, SilhouettesHitInsideMissOutsideAndTouchAtTheTangent) {
  const Vec3 d{0, 0, 1};
  for (const Case& c : cases()) {
    SCOPED_TRACE(c.name);
    auto p = c.make();
    SurfaceHit h;
    // 1e-3 inside: the chord of the cross-section's circle.
    const double delta = 1e-3;
    const Vec3 inner = c.tangent - delta * c.outward;
    ASSERT_TRUE(p->intersect(Ray{inner - 3.0 * d, d}, 0, kInfinity, h));
    const double half_chord = std::sqrt(c.radius * c.radius - (c.radius - delta) * (c.radius - delta));
    EXPECT_NEAR(glm::length(h.point - (inner - half_chord * d)), 0.0, c.tolerance);
    EXPECT_NEAR(h.t, 3.0 - half_chord, c.tolerance);
    // Its normal leans out of the silhouette, and towards the ray.
    const Vec3 n = glm::normalize(h.normal);
    EXPECT_GT(glm::dot(n, c.outward), c.outward_at_least);
    EXPECT_LT(glm::dot(n, d), 0.0);
    // 1e-6 outside: nothing.
    EXPECT_FALSE(p->intersect(Ray{c.tangent + 1e-6 * c.outward - 3.0 * d, d}, 0, kInfinity, h));
    // Exactly tangent: the tangent point or nothing.
    if (p->intersect(Ray{c.tangent - 3.0 * d, d}, 0, kInfinity, h)) {
      EXPECT_LT(glm::length(h.point - c.tangent), 1e-3);
      EXPECT_TRUE(std::isfinite(h.t));
    }
  }
}

}  // namespace
}  // namespace vermeer
