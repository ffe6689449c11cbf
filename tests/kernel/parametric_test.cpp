// The parametric plugin (POV-Ray 3.7 "Parametric Object"): a flat patch
// gives exact hits, uv and normals; a parametric torus agrees with the
// torus primitive ray by ray; misses, grazing rays, the container's cut,
// precompute (which changes no hit), spawned rays, and bad parameters.
#include "primitive_test_support.hpp"

#include <vermeer/function.hpp>
#include <vermeer/kernel/error.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace vermeer {
namespace {

using test::CollectHits;
using test::param;
using test::primitive;
using C = FunctionOpCode;

FunctionRef program(std::vector<FunctionOp> code, std::vector<double> constants = {},
                    std::vector<std::string> parameters = {"x", "y", "z"}) {
  auto f = std::make_shared<Function>();
  f->parameters = std::move(parameters);
  f->code = std::move(code);
  f->constants = std::move(constants);
  return f;
}

/// X = u, Y = v, Z = 0.25 over [-0.5, 0.5]^2.
PluginObject<Primitive> flat_patch(std::vector<Parameter> more = {}) {
  std::vector<Parameter> ps{param("function_x", program({{C::Argument, 0}})),
                            param("function_y", program({{C::Argument, 1}})),
                            param("function_z", program({{C::Constant, 0}}, {0.25})),
                            param("uv_min", Vec3{-0.5, -0.5, 0}),
                            param("uv_max", Vec3{0.5, 0.5, 0})};
  for (auto& p : more) ps.push_back(std::move(p));
  return primitive("parametric", std::move(ps));
}

constexpr double kMajor = 1.0, kMinor = 0.4;

/// <cos u (R + r cos v), r sin v, sin u (R + r cos v)> over [0, 2 pi]^2:
/// POV-Ray's torus { R, r }.
PluginObject<Primitive> parametric_torus(std::vector<Parameter> more = {}, bool box = true) {
  const std::vector<double> k{kMajor, kMinor};
  auto ring = [&](C around) {
    return program({{C::Argument, 0}, {around, 0}, {C::Constant, 0}, {C::Constant, 1}, {C::Argument, 1}, {C::Cos, 0},
                    {C::Multiply, 0}, {C::Add, 0}, {C::Multiply, 0}},
                   k);
  };
  std::vector<Parameter> ps{
      param("function_x", ring(C::Cos)),
      param("function_y", program({{C::Constant, 1}, {C::Argument, 1}, {C::Sin, 0}, {C::Multiply, 0}}, k)),
      param("function_z", ring(C::Sin)),
      param("uv_min", Vec3{0, 0, 0}),
      param("uv_max", Vec3{2 * M_PI, 2 * M_PI, 0}),
      param("max_gradient", 2.0)};
  if (box) ps.push_back(param("contained_by_box", VectorList{Vec3{-1.5, -0.5, -1.5}, Vec3{1.5, 0.5, 1.5}}));
  for (auto& p : more) ps.push_back(std::move(p));
  return primitive("parametric", std::move(ps));
}

/// POV-Ray bounds S(u, v) - accuracy while it subdivides (it passes the
/// accuracy as a threshold), so the surface it renders, and the plugin's,
/// lies shifted by -accuracy on every axis (0.001 by default).
constexpr double kShift = 0.001;

/// Zero on the torus as rendered (shifted back first).
double torus_equation(const Vec3& shifted) {
  const Vec3 p = shifted + Vec3{kShift};
  const double q = std::sqrt(p.x * p.x + p.z * p.z) - kMajor;
  return std::sqrt(q * q + p.y * p.y) - kMinor;
}

TEST(Parametric, FlatPatchHitsExactlyWithItsUvAndNormal) {
  auto patch = flat_patch();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> in(-0.45, 0.45);
  for (int k = 0; k < 50; ++k) {
    const Vec3 target{in(rng), in(rng), 0.25 - kShift};
    const Vec3 origin{in(rng), in(rng), -2};
    const double length = k % 3 == 0 ? 0.25 : k % 3 == 1 ? 1.0 : 8.0;  // t is in the ray's own parameter
    const Vec3 dir = length * glm::normalize(target - origin);
    SurfaceHit h;
    ASSERT_TRUE(patch->intersect(Ray{origin, dir}, 0, kInfinity, h)) << k;
    EXPECT_NEAR(h.t * length, glm::length(target - origin), 1e-12) << k;
    EXPECT_NEAR(glm::length(h.point - target), 0.0, 1e-12) << k;
    EXPECT_LE(std::abs(h.point.z - target.z), h.point_error.z + 1e-15);
    EXPECT_NEAR(h.uv.x, target.x + kShift, 1e-12);
    EXPECT_NEAR(h.uv.y, target.y + kShift, 1e-12);
    // cross(dS/du, dS/dv) = +z, whichever side the ray comes from.
    EXPECT_NEAR(glm::normalize(h.normal).z, 1.0, 1e-12);
    CollectHits c;
    patch->all_hits(Ray{origin, dir}, 0, kInfinity, c);
    ASSERT_EQ(c.hits.size(), 1u);  // POV-Ray gives the first crossing only
    EXPECT_FALSE(c.entering[0]);   // the ray runs along the normal
  }
  SurfaceHit h;
  ASSERT_TRUE(patch->intersect(Ray{Vec3{0.1, 0.2, 2}, Vec3{0, 0, -1}}, 0, kInfinity, h));
  EXPECT_NEAR(h.t, 1.75 + kShift, 1e-12);
  EXPECT_NEAR(glm::normalize(h.normal).z, 1.0, 1e-12);
}

TEST(Parametric, MissesBesideTheRectangleOutsideTheContainerAndBeyondTheInterval) {
  auto patch = flat_patch();
  SurfaceHit h;
  EXPECT_FALSE(patch->intersect(Ray{Vec3{0.7, 0, -2}, Vec3{0, 0, 1}}, 0, kInfinity, h));   // u beyond 0.5
  EXPECT_FALSE(patch->intersect(Ray{Vec3{0, -0.6, -2}, Vec3{0, 0, 1}}, 0, kInfinity, h));  // v below -0.5
  EXPECT_FALSE(patch->intersect(Ray{Vec3{0, 3, -2}, Vec3{0, 0, 1}}, 0, kInfinity, h));     // misses the box
  EXPECT_FALSE(patch->intersect(Ray{Vec3{0, 0, -2}, Vec3{0, 0, -1}}, 0, kInfinity, h));    // away from it
  EXPECT_FALSE(patch->intersect(Ray{Vec3{0, 0, -2}, Vec3{0, 0, 1}}, 0, 2.2, h));           // t_max before 2.25
  EXPECT_FALSE(patch->intersect(Ray{Vec3{0, 0, -2}, Vec3{0, 0, 1}}, 2.3, kInfinity, h));   // t_min after it
  // The patch sticks out of a container that ends below it: cut away.
  auto cut = flat_patch({param("contained_by_box", VectorList{Vec3{-1, -1, -1}, Vec3{1, 1, 0.2}})});
  EXPECT_FALSE(cut->intersect(Ray{Vec3{0, 0, -2}, Vec3{0, 0, 1}}, 0, kInfinity, h));
  EXPECT_FALSE(patch->inside(Vec3{0, 0, 0.25}));
}

TEST(Parametric, TorusAgreesWithTheTorusPrimitive) {
  auto par = parametric_torus();
  auto exact = primitive("torus", {param("major", kMajor), param("minor", kMinor)});
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(-1, 1);
  int hits = 0, grazing = 0;
  for (int k = 0; k < 300; ++k) {
    const Vec3 origin = 3.0 * glm::normalize(Vec3{unit(rng), unit(rng), unit(rng)});
    const Vec3 target = Vec3{1.3 * unit(rng), 0.45 * unit(rng), 1.3 * unit(rng)};
    const Ray ray{origin, target - origin};
    SurfaceHit e, p;
    const bool exact_hit = exact->intersect(Ray{ray.origin + Vec3{kShift}, ray.direction}, 0, kInfinity, e);
    // Rays within a few degrees of the silhouette are the grazing test's.
    if (exact_hit && std::abs(glm::dot(glm::normalize(e.normal), glm::normalize(ray.direction))) < 0.1) continue;
    const bool par_hit = par->intersect(ray, 0, kInfinity, p);
    if (par_hit && !exact_hit) {
      // A ray that passes the silhouette closer than the subdivision's boxes
      // (max_gradient * accuracy) hits as in POV-Ray, at the box.
      EXPECT_LT(std::abs(torus_equation(p.point)), 2 * 2.0 * 0.001) << k;
      ++grazing;
      continue;
    }
    ASSERT_EQ(par_hit, exact_hit) << k;
    if (!exact_hit) continue;
    ++hits;
    EXPECT_NEAR(p.t, e.t, 1e-9) << k;
    EXPECT_NEAR(torus_equation(p.point), 0.0, 1e-10) << k;
    // POV-Ray's normal: forward differences with step accuracy.
    const double c = glm::dot(glm::normalize(p.normal), glm::normalize(e.normal));
    EXPECT_GT(std::abs(c), 0.999) << k;
    EXPECT_FALSE(par->inside(p.point - 0.01 * glm::normalize(e.normal)));  // never inside (POV-Ray)
  }
  EXPECT_GT(hits, 100);
  EXPECT_LT(grazing, 5);
}

TEST(Parametric, GrazingRaysOverTheTopOfTheTube) {
  // Along x over the torus' top circle (y = r), touching it at x = +-R.
  auto par = parametric_torus();
  SurfaceHit h;
  EXPECT_FALSE(par->intersect(Ray{Vec3{-3, kMinor + 0.02, 0}, Vec3{1, 0, 0}}, 0, kInfinity, h));
  ASSERT_TRUE(par->intersect(Ray{Vec3{-3, kMinor - 0.02, 0}, Vec3{1, 0, 0}}, 0, kInfinity, h));
  EXPECT_NEAR(torus_equation(h.point), 0.0, 1e-10);
  EXPECT_LT(h.point.x, -kMajor + 0.2);
  // Exactly tangent: a hit, if any, is POV-Ray's, within the subdivision's
  // boxes (max_gradient * accuracy) of the tangent point.
  if (par->intersect(Ray{Vec3{-3, kMinor, 0}, Vec3{1, 0, 0}}, 0, kInfinity, h)) {
    EXPECT_LT(std::abs(torus_equation(h.point)), 0.01);
    EXPECT_LT(glm::length(h.point - Vec3{-kMajor, kMinor, 0}), 0.1);
  }
  // Tangent at the outer equator from above, along -y: as close as 0.01 outside misses.
  EXPECT_FALSE(par->intersect(Ray{Vec3{kMajor + kMinor + 0.01, 2, 0}, Vec3{0, -1, 0}}, 0, kInfinity, h));
  ASSERT_TRUE(par->intersect(Ray{Vec3{kMajor + kMinor - 0.01, 2, 0}, Vec3{0, -1, 0}}, 0, kInfinity, h));
  EXPECT_NEAR(torus_equation(h.point), 0.0, 1e-10);
}

TEST(Parametric, PrecomputeChangesNoHit) {
  auto plain = parametric_torus();
  auto cached = parametric_torus({param("precompute", VectorList{Vec3{10}, Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}})});
  auto some = parametric_torus({param("precompute", VectorList{Vec3{6}, Vec3{0, 1, 0}})});
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> unit(-1, 1);
  for (int k = 0; k < 100; ++k) {
    const Vec3 origin = 3.0 * glm::normalize(Vec3{unit(rng), unit(rng), unit(rng)});
    const Ray ray{origin, Vec3{1.2 * unit(rng), 0.4 * unit(rng), 1.2 * unit(rng)} - origin};
    SurfaceHit a, b, c;
    const bool ha = plain->intersect(ray, 0, kInfinity, a);
    ASSERT_EQ(cached->intersect(ray, 0, kInfinity, b), ha) << k;
    ASSERT_EQ(some->intersect(ray, 0, kInfinity, c), ha) << k;
    if (!ha) continue;
    EXPECT_NEAR(b.t, a.t, 1e-12) << k;
    EXPECT_NEAR(c.t, a.t, 1e-12) << k;
  }
}

TEST(Parametric, ASphereContainerCutsTheSurface) {
  // Radius 1.2: the tube's outer half (up to 1.4 from the centre) is cut away.
  auto par = parametric_torus({param("contained_by_sphere", VectorList{Vec3{0}, Vec3{1.2}})}, false);
  SurfaceHit h;
  EXPECT_FALSE(par->intersect(Ray{Vec3{1.3, 2, 0}, Vec3{0, -1, 0}}, 0, kInfinity, h));
  ASSERT_TRUE(par->intersect(Ray{Vec3{1.0, 2, 0}, Vec3{0, -1, 0}}, 0, kInfinity, h));
  EXPECT_NEAR(torus_equation(h.point), 0.0, 1e-10);
  EXPECT_NEAR(h.t, 2 - kMinor, 2e-3);
  // From outside along x: the outer tube is gone, the inner side remains.
  ASSERT_TRUE(par->intersect(Ray{Vec3{3, 0, 0}, Vec3{-1, 0, 0}}, 0, kInfinity, h));
  EXPECT_NEAR(torus_equation(h.point), 0.0, 1e-10);
  EXPECT_NEAR(h.point.x, kMajor - kMinor, 2e-3);
}

TEST(Parametric, InASphereContainerARayLeavingTheSurfaceFindsNothing) {
  // POV-Ray keeps the nearest hit past the sphere's entry, which lies behind
  // a ray that starts inside it: the point the ray left is that hit, and it
  // is dropped with all behind it (a sphere-contained parametric casts no
  // shadow on itself). A box container starts at the ray.
  auto in_sphere = parametric_torus({param("contained_by_sphere", VectorList{Vec3{0}, Vec3{1.5}})}, false);
  auto in_box = parametric_torus();
  for (const auto* p : {&in_sphere, &in_box}) {
    SurfaceHit h;
    // Into the tube's outer side at x = 1.4 along -x.
    ASSERT_TRUE((*p)->intersect(Ray{Vec3{3, 0, 0}, Vec3{-1, 0, 0}}, 0, kInfinity, h));
    EXPECT_NEAR(torus_equation(h.point), 0.0, 1e-10);
    EXPECT_NEAR(h.point.x, kMajor + kMinor, 2e-3);
  }
  // From just outside the inner side of the tube at x = 0.6, across the hole
  // towards the far tube at x = -0.6.
  const Ray across{Vec3{kMajor - kMinor - 1e-6, 0, 0}, Vec3{-1, 0, 0}};
  SurfaceHit h;
  ASSERT_TRUE(in_box->intersect(across, 0, kInfinity, h));
  EXPECT_NEAR(torus_equation(h.point), 0.0, 1e-10);
  EXPECT_NEAR(h.point.x, -(kMajor - kMinor), 2e-3);
  EXPECT_TRUE(in_box->occluded(across, 0, kInfinity));
  EXPECT_FALSE(in_sphere->intersect(across, 0, kInfinity, h));
  EXPECT_FALSE(in_sphere->occluded(across, 0, kInfinity));
  // Any start in the sphere with the surface behind it (in the sphere) is
  // the same; with nothing behind it, the hit ahead counts.
  const Ray from_hole{Vec3{0.3, 0, 0}, Vec3{-1, 0, 0}};
  EXPECT_FALSE(in_sphere->intersect(from_hole, 0, kInfinity, h));
  const Ray up_from_below{Vec3{kMajor, -0.45, 0}, Vec3{0, 1, 0}};
  ASSERT_TRUE(in_sphere->intersect(up_from_below, 0, kInfinity, h));
  EXPECT_NEAR(torus_equation(h.point), 0.0, 1e-10);
  EXPECT_NEAR(h.point.y, -kMinor, 2e-3);
}

TEST(Parametric, SpawnedRaysLeaveTheSurface) {
  auto par = parametric_torus();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(-1, 1);
  int tested = 0;
  for (int k = 0; k < 200; ++k) {
    const Vec3 origin = 3.0 * glm::normalize(Vec3{unit(rng), unit(rng), unit(rng)});
    SurfaceHit h;
    if (!par->intersect(Ray{origin, Vec3{1.2 * unit(rng), 0.4 * unit(rng), 1.2 * unit(rng)} - origin}, 0, kInfinity, h))
      continue;
    // The outward side: the normal's sign as the torus' gradient gives it.
    Vec3 n = glm::normalize(h.normal);
    const Vec3 p = h.point + Vec3{kShift};
    const Vec3 ring = kMajor * glm::normalize(Vec3{p.x, 0, p.z});
    if (glm::dot(n, p - ring) < 0) n = -n;
    const Vec3 out = glm::normalize(n + 0.5 * Vec3{unit(rng), unit(rng), unit(rng)});
    if (glm::dot(out, n) < 0.1) continue;
    ++tested;
    const Vec3 start = h.point + 2.0 * glm::length(h.point_error) * n;
    SurfaceHit again;
    // Another part of the torus may lie ahead, but never the point just left.
    if (par->intersect(Ray{start, out}, 0, kInfinity, again)) {
      EXPECT_GT(glm::length(again.point - h.point), 0.05) << k;
    }
  }
  EXPECT_GT(tested, 30);
}

TEST(Parametric, BadParametersAreErrors) {
  EXPECT_THROW(flat_patch({param("accuracy", 0.0)}), KernelError);
  EXPECT_THROW(flat_patch({param("max_gradient", -1.0)}), KernelError);
  EXPECT_THROW(flat_patch({param("precompute", VectorList{Vec3{0}, Vec3{1, 0, 0}})}), KernelError);
  EXPECT_THROW(flat_patch({param("precompute", VectorList{Vec3{21}, Vec3{1, 0, 0}})}), KernelError);
  EXPECT_THROW(flat_patch({param("precompute", VectorList{Vec3{5}, Vec3{1, 1, 0}})}), KernelError);
  EXPECT_THROW(flat_patch({param("contained_by_sphere", VectorList{Vec3{0}, Vec3{1}}),
                           param("contained_by_box", VectorList{Vec3{-1}, Vec3{1}})}),
               KernelError);  // one container
  EXPECT_THROW(primitive("parametric", {param("function_x", program({{C::Argument, 0}}, {}, {"x"})),
                                        param("function_y", program({{C::Argument, 0}})),
                                        param("function_z", program({{C::Argument, 0}})),
                                        param("uv_min", Vec3{0}), param("uv_max", Vec3{1})}),
               KernelError);  // a function of one parameter
  EXPECT_NO_THROW(flat_patch({param("precompute", VectorList{Vec3{4}})}));  // `precompute 4`: nothing named
}

}  // namespace
}  // namespace vermeer
