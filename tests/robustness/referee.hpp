#pragma once
// The checks the exact referee runs, written against any intersector so
// that a unit test can show them catching a deliberately weakened one.

#include "exact_referee.hpp"
#include "ray_cases.hpp"

#include <array>
#include <cstddef>
#include <map>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

namespace vermeer::robustness {

/// Whether the ray hits the triangle with t in (0, inf).
using TriangleTest = std::function<bool(const Ray&, const Triangle3&)>;

struct RefereeReport {
  std::size_t rays = 0;
  std::size_t exact_hits = 0;
  std::size_t disagreements_within_bound = 0;  ///< allowed: the exact answer is within our error bound
  std::size_t violations = 0;                  ///< not allowed: we differ where the answer is clear
  std::string first_violation;
};

inline std::string describe(const Ray& ray, const Triangle3& t) {
  std::ostringstream s;
  s.precision(17);
  auto v = [&](const Vec3& p) { s << "<" << p.x << ", " << p.y << ", " << p.z << ">"; };
  s << "ray ";
  v(ray.origin);
  s << " + t ";
  v(ray.direction);
  s << ", triangle ";
  v(t.p0);
  s << " ";
  v(t.p1);
  s << " ";
  v(t.p2);
  return s.str();
}

inline RefereeReport referee_triangles(const TriangleTest& test, const std::vector<RayCase>& cases) {
  RefereeReport report;
  for (const RayCase& c : cases) {
    ++report.rays;
    const ExactVerdict exact = exact_ray_triangle(c.ray, c.triangle);
    if (exact.hit) ++report.exact_hits;
    const bool ours = test(c.ray, c.triangle);
    if (ours == exact.hit) continue;
    if (exact.within_bound) {
      ++report.disagreements_within_bound;
      continue;
    }
    if (report.violations++ == 0)
      report.first_violation = std::string(c.kind) + ": exact " + (exact.hit ? "hit" : "miss") + ", ours " +
                               (ours ? "hit" : "miss") + ", " + describe(c.ray, c.triangle) +
                               " (nearest edge at " + std::to_string(exact.min_edge_distance) + " x the bound)";
  }
  return report;
}

/// A closed convex mesh (an icosahedron subdivided `levels` times, its
/// vertices on the sphere of `radius` about `centre`), as triangles and as
/// indexed arrays.
struct ClosedMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> faces;
  Vec3 centre{0};
  double radius = 1;
  std::vector<Triangle3> triangles() const {
    std::vector<Triangle3> out;
    for (const auto& f : faces) out.push_back({vertices[f[0]], vertices[f[1]], vertices[f[2]]});
    return out;
  }
};

inline ClosedMesh icosphere(const Vec3& centre, double radius, int levels) {
  const double g = (1 + std::sqrt(5.0)) / 2;
  std::vector<Vec3> unit = {{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0}, {0, -1, g}, {0, 1, g},
                            {0, -1, -g}, {0, 1, -g}, {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
  for (auto& v : unit) v = glm::normalize(v);
  std::vector<std::array<int, 3>> faces = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                           {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                           {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                           {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int level = 0; level < levels; ++level) {
    std::vector<std::array<int, 3>> finer;
    std::map<std::pair<int, int>, int> middle;
    auto mid = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      auto it = middle.find(key);
      if (it != middle.end()) return it->second;
      unit.push_back(glm::normalize(unit[a] + unit[b]));
      return middle[key] = static_cast<int>(unit.size()) - 1;
    };
    for (const auto& f : faces) {
      const int ab = mid(f[0], f[1]), bc = mid(f[1], f[2]), ca = mid(f[2], f[0]);
      finer.push_back({f[0], ab, ca});
      finer.push_back({f[1], bc, ab});
      finer.push_back({f[2], ca, bc});
      finer.push_back({ab, bc, ca});
    }
    faces = finer;
  }
  ClosedMesh mesh;
  mesh.centre = centre;
  mesh.radius = radius;
  for (const Vec3& u : unit) mesh.vertices.push_back(centre + radius * u);
  mesh.faces = faces;
  return mesh;
}

/// Rays from a point well inside a closed convex mesh through a point of
/// its surface (a vertex, a point of an edge, a point of a face): each
/// crosses the surface exactly once, so a ray that finds no triangle has
/// slipped through a crack (light leaking into a closed room, or, seen
/// from outside, a hole showing the far side).
inline std::vector<Ray> leaving_rays(const ClosedMesh& mesh, std::size_t count, std::uint64_t seed) {
  CaseRandom r(seed);
  std::vector<Ray> rays;
  for (std::size_t i = 0; i < count; ++i) {
    const auto& f = mesh.faces[static_cast<std::size_t>(r.below(static_cast<int>(mesh.faces.size())))];
    const Vec3 a = mesh.vertices[f[0]], b = mesh.vertices[f[1]], c = mesh.vertices[f[2]];
    Vec3 surface;
    switch (i % 3) {
      case 0: surface = a; break;
      case 1: surface = a + r.uniform(0, 1) * (b - a); break;
      default: {
        const double u = r.uniform(0, 1), v = r.uniform(0, 1 - u);
        surface = (1 - u - v) * a + u * b + v * c;
      }
    }
    const Vec3 inner = mesh.centre + 0.5 * mesh.radius * r.uniform(0, 1) * r.unit();
    rays.push_back(Ray{inner, (surface - inner) * r.magnitude(-3, 3)});
  }
  return rays;
}

/// Whether the ray hits the closed mesh (any triangle, t in (0, inf)).
using MeshTest = std::function<bool(const Ray&)>;

struct ClosedMeshReport {
  std::size_t rays = 0;
  std::size_t exact_misses = 0;  ///< rays the referee says miss: the case generator is wrong, must be 0
  std::size_t missed = 0;        ///< rays ours let through: must be 0
  std::string first_miss;
};

inline ClosedMeshReport referee_closed_mesh(const MeshTest& test, const ClosedMesh& mesh, const std::vector<Ray>& rays,
                                            bool ask_referee) {
  ClosedMeshReport report;
  const std::vector<Triangle3> triangles = mesh.triangles();
  for (const Ray& ray : rays) {
    ++report.rays;
    if (ask_referee && !exact_ray_hits_any(ray, triangles)) ++report.exact_misses;
    if (!test(ray) && report.missed++ == 0) report.first_miss = describe(ray, triangles.front());
  }
  return report;
}

}  // namespace vermeer::robustness
