// The exact referee (issue 8): CGAL's exact kernel decides hit or miss for
// random and adversarial rays against triangles placed from 1e-6 to 1e7;
// our watertight test may differ only where the exact answer lies within
// its stated rounding bound, and a closed mesh - intersected the way the
// renderer does it, by the plugin's double test and by the kernel's
// Embree scene with double refinement - is never missed. The last tests
// show the checks catching deliberately weakened intersectors, so they
// can fail.
//
// VERMEER_ROBUSTNESS_RAYS=N fires N rays per check instead of the default.
#include "referee.hpp"

#include "embree_scene.hpp"
#include "kernel_test_support.hpp"
#include "scene_builder.hpp"
#include "spawn.hpp"

#include "../../plugins/primitive/support/triangle_math.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <string>

namespace vermeer::robustness {
namespace {

bool watertight(const Ray& ray, const Triangle3& t) {
  plugin_support::TriangleHit h;
  return plugin_support::watertight_triangle_hit(ray, 0.0, kInfinity, t.p0, t.p1, t.p2, h);
}

void print(const char* what, const RefereeReport& r) {
  std::printf("[referee] %s: %zu rays, %zu exact hits, %zu disagreements within the bound, %zu violations\n", what,
              r.rays, r.exact_hits, r.disagreements_within_bound, r.violations);
}

TEST(ExactReferee, WatertightTriangleAgreesWithCgalOutsideItsErrorBound) {
  const auto cases = triangle_cases(ray_count(60000), 1);
  const RefereeReport r = referee_triangles(watertight, cases);
  print("watertight triangle", r);
  EXPECT_EQ(r.violations, 0u) << r.first_violation;
  // The cases must exercise both answers, and the adversarial kinds put
  // many rays within the bound of an edge or vertex.
  EXPECT_GT(r.exact_hits, r.rays / 5);
  EXPECT_LT(r.exact_hits, r.rays - r.rays / 5);
}

TEST(ExactReferee, TheBoundExcusesOnlyCasesAtTheBoundary) {
  // The adversarial kinds aim at edges and vertices, so many of them are
  // within the bound by construction; rays aimed anywhere near the
  // triangle almost never are: the bound is not so loose that it excuses
  // wrong answers wholesale.
  const auto cases = triangle_cases(ray_count(60000) / 4, 2);
  std::map<std::string, std::pair<std::size_t, std::size_t>> by_kind;  // within, all
  for (const RayCase& c : cases) {
    auto& k = by_kind[c.kind];
    if (exact_ray_triangle(c.ray, c.triangle).within_bound) ++k.first;
    ++k.second;
  }
  for (const auto& [kind, k] : by_kind)
    std::printf("[referee] %s: %zu of %zu within the bound of the boundary\n", kind.c_str(), k.first, k.second);
  for (const char* kind : {"random", "far"}) EXPECT_LT(by_kind[kind].first * 100, by_kind[kind].second) << kind;
  EXPECT_GT(by_kind["vertex"].first * 2, by_kind["vertex"].second);
}

// A ray spawned from a hit (reflected or transmitted, any direction away
// from the surface) starts past the hit point's error box and never finds
// the triangle it left (pbrt-v4's Triangle.Reintersect, from 1e-6 to 1e7).
TEST(ExactReferee, SpawnedRaysNeverReHitTheirOwnTriangle) {
  const auto cases = triangle_cases(ray_count(60000) / 2, 6);
  CaseRandom r(7);
  std::size_t spawned = 0, rehits = 0;
  std::string first;
  for (const RayCase& c : cases) {
    plugin_support::TriangleHit h;
    if (!plugin_support::watertight_triangle_hit(c.ray, 0.0, kInfinity, c.triangle.p0, c.triangle.p1, c.triangle.p2, h))
      continue;
    Vec3 error;
    const Vec3 p = plugin_support::triangle_point(h, c.triangle.p0, c.triangle.p1, c.triangle.p2, error);
    const Vec3 n = glm::cross(c.triangle.p1 - c.triangle.p0, c.triangle.p2 - c.triangle.p0);
    for (int k = 0; k < 4; ++k) {
      Vec3 d = r.unit();
      // Half the rays leave nearly along the surface.
      if (k % 2) d = glm::normalize(glm::cross(n, d)) + r.magnitude(-9, -3) * glm::normalize(n) * (r.below(2) ? 1.0 : -1.0);
      const Ray spawned_ray{offset_ray_origin(p, error, n, d), d};
      ++spawned;
      if (watertight(spawned_ray, c.triangle) && rehits++ == 0) first = describe(spawned_ray, c.triangle);
    }
  }
  std::printf("[referee] %zu spawned rays, %zu re-hit the triangle they left\n", spawned, rehits);
  EXPECT_GT(spawned, 10000u);
  EXPECT_EQ(rehits, 0u) << first;
}

struct MeshCase {
  const char* name;
  Vec3 centre;
  double radius;
};

const MeshCase kMeshes[] = {
    {"unit", {0, 0, 0}, 1},
    {"tiny", {1e-6, -2e-6, 3e-6}, 1e-6},
    {"huge", {0, 0, 0}, 1e7},
    {"small far from the origin", {1e7, -3e6, 5e6}, 0.01},
    {"off-centre", {123.456, -7.89, 1e3}, 3.5},
};

// The rays every closed-mesh check fires: through vertices, edges and faces.
std::vector<Ray> mesh_rays(const ClosedMesh& mesh, std::uint64_t seed) {
  return leaving_rays(mesh, ray_count(60000) / 20, seed);
}

TEST(ExactReferee, ClosedMeshIsNeverMissedByThePluginTest) {
  for (const MeshCase& m : kMeshes) {
    const ClosedMesh mesh = icosphere(m.centre, m.radius, 2);
    const std::vector<Triangle3> triangles = mesh.triangles();
    auto ours = [&](const Ray& ray) {
      for (const Triangle3& t : triangles)
        if (watertight(ray, t)) return true;
      return false;
    };
    const ClosedMeshReport r = referee_closed_mesh(ours, mesh, mesh_rays(mesh, 3), true);
    std::printf("[referee] closed mesh %s: %zu rays, %zu missed\n", m.name, r.rays, r.missed);
    EXPECT_EQ(r.exact_misses, 0u) << m.name;
    EXPECT_EQ(r.missed, 0u) << m.name << ": " << r.first_miss;
  }
}

// The renderer's own path: mesh2 becomes a native Embree triangle geometry
// (float, robust mode, relative to the camera) whose hits are redone in
// double by the plugin.
description::Object mesh2_object(const ClosedMesh& mesh) {
  VectorList vertices(std::vector<Vec3>(mesh.vertices.begin(), mesh.vertices.end())), faces;
  for (const auto& f : mesh.faces) faces.push_back(Vec3(f[0], f[1], f[2]));
  description::Object o;
  o.shape = test::call("mesh2", {test::param("vertex_vectors", vertices), test::param("face_indices", faces)});
  return o;
}

TEST(ExactReferee, ClosedMeshIsNeverMissedByTheKernel) {
  for (const MeshCase& m : kMeshes) {
    const ClosedMesh mesh = icosphere(m.centre, m.radius, 2);
    description::Scene s;
    // The camera (the float reference point) a few radii away.
    s.camera = test::camera(m.centre + Vec3(0, 0, -std::max(4 * m.radius, 1.0)), m.centre);
    s.objects.push_back(mesh2_object(mesh));
    const BuiltScene built = build_kernel_scene(s, test::plugins());
    const EmbreeScene accel(built, built.camera.position);
    ASSERT_EQ(accel.triangle_geometry_count(), 1u);
    auto ours = [&](const Ray& ray) {
      HitRecord record;
      return accel.intersect(ray, 0.0, kInfinity, record);
    };
    // The referee already vouched for these rays in the previous test.
    const ClosedMeshReport r = referee_closed_mesh(ours, mesh, mesh_rays(mesh, 3), false);
    std::printf("[referee] kernel closed mesh %s: %zu rays, %zu missed\n", m.name, r.rays, r.missed);
    EXPECT_EQ(r.missed, 0u) << m.name << ": " << r.first_miss;
  }
}

// A mesh used twice is one Embree scene instanced per copy, its float
// vertices in the mesh's own space: the candidate margin must cover every
// copy's placement (here one copy scaled down and moved far away).
TEST(ExactReferee, InstancedClosedMeshIsNeverMissedByTheKernel) {
  const ClosedMesh mesh = icosphere({0, 0, 0}, 1, 2);
  description::Scene s;
  s.camera = test::camera({0, 0, -4}, {0, 0, 0});
  const Mat4 placements[] = {Mat4(1.0),
                             glm::scale(glm::translate(Mat4(1.0), Vec3(3e3, -1e3, 2e3)), Vec3(0.01, 0.02, 0.01))};
  for (const Mat4& m : placements) {
    description::Object o = mesh2_object(mesh);
    o.transform = m;
    s.objects.push_back(o);
  }
  const BuiltScene built = build_kernel_scene(s, test::plugins());
  const EmbreeScene accel(built, built.camera.position);
  ASSERT_EQ(accel.instance_count(), 2u);
  for (const Mat4& m : placements) {
    std::size_t missed = 0, rays = 0;
    for (const Ray& local : mesh_rays(mesh, 8)) {
      const Ray ray{Vec3(m * Vec4(local.origin, 1.0)), Vec3(m * Vec4(local.direction, 0.0))};
      HitRecord record;
      ++rays;
      if (!accel.intersect(ray, 0.0, kInfinity, record)) ++missed;
    }
    std::printf("[referee] instanced closed mesh at <%g, %g, %g>: %zu rays, %zu missed\n", m[3][0], m[3][1], m[3][2],
                rays, missed);
    EXPECT_EQ(missed, 0u);
  }
}

// --- The checks can fail: weakened intersectors. ---------------------------

// The classic epsilon fix: a triangle shrunk by a tuned tolerance on its
// barycentrics (as renderers with a hand-set epsilon do).
bool shrunk_by_epsilon(const Ray& ray, const Triangle3& t) {
  plugin_support::TriangleHit h;
  if (!plugin_support::watertight_triangle_hit(ray, 0.0, kInfinity, t.p0, t.p1, t.p2, h)) return false;
  const double eps = 1e-9;
  return h.b0 > eps && h.b1 > eps && h.b2 > eps;
}

// Moeller and Trumbore's test (JGT 1997) in float, as a GPU or SIMD
// tracer would run it: each triangle decides its own edges, so a ray
// through a shared edge can slip between two.
bool moeller_trumbore(const Ray& ray, const Triangle3& t) {
  using F = glm::vec3;
  const F p0(t.p0), o(ray.origin), d(ray.direction);
  const F e1 = F(t.p1) - p0, e2 = F(t.p2) - p0;
  const F p = glm::cross(d, e2);
  const float det = glm::dot(e1, p);
  if (det == 0) return false;
  const float inv = 1 / det;
  const F s = o - p0;
  const float u = glm::dot(s, p) * inv;
  if (u < 0 || u > 1) return false;
  const F q = glm::cross(s, e1);
  const float v = glm::dot(d, q) * inv;
  if (v < 0 || u + v > 1) return false;
  return glm::dot(e2, q) * inv > 0;
}

TEST(ExactRefereeChecker, CatchesATriangleShrunkByATunedEpsilon) {
  const auto cases = triangle_cases(3000, 4);
  const RefereeReport r = referee_triangles(shrunk_by_epsilon, cases);
  print("epsilon-shrunk triangle (must fail)", r);
  EXPECT_GT(r.violations, 0u);
}

TEST(ExactRefereeChecker, CatchesANonWatertightTestOnAClosedMesh) {
  const ClosedMesh mesh = icosphere({0.3, -0.1, 0.2}, 1, 2);
  const std::vector<Triangle3> triangles = mesh.triangles();
  auto weak = [&](const Ray& ray) {
    for (const Triangle3& t : triangles)
      if (moeller_trumbore(ray, t)) return true;
    return false;
  };
  // Through vertices and edges only: where cracks open.
  std::vector<Ray> rays;
  for (const Ray& ray : leaving_rays(mesh, 6000, 5)) rays.push_back(ray);
  const ClosedMeshReport r = referee_closed_mesh(weak, mesh, rays, false);
  std::printf("[referee] Moeller-Trumbore closed mesh (must fail): %zu rays, %zu missed\n", r.rays, r.missed);
  EXPECT_GT(r.missed, 0u);
}

}  // namespace
}  // namespace vermeer::robustness
