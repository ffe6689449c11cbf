// The one translation unit that includes CGAL (keeps the suite's compile
// time low): exact hit/miss of a ray and a triangle with
// Exact_predicates_exact_constructions_kernel, and the exact sheared edge
// functions that say how close the case is to the boundary.
#include "exact_referee.hpp"

#include <vermeer/float_error.hpp>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <cmath>

namespace vermeer::robustness {
namespace {

using K = CGAL::Exact_predicates_exact_constructions_kernel;
using FT = K::FT;

K::Point_3 point(const Vec3& p) { return K::Point_3(p.x, p.y, p.z); }

int max_dimension(const Vec3& v) { return (v.x > v.y) ? (v.x > v.z ? 0 : 2) : (v.y > v.z ? 1 : 2); }

}  // namespace

double edge_function_bound(double max_x, double max_y, double max_z) {
  // Each sheared coordinate x' = (p.x - o.x) + s (p.z - o.z), |s| <= 1, is
  // off by at most gamma(5) (|x'| + 2 |z|) (one subtraction per input, the
  // division that makes s, one product, one sum). An edge function
  // x'_b y'_c - y'_b x'_c then errs by its own rounding, gamma(2) of the
  // two products, plus what the inputs' errors propagate.
  const double dx = gamma_bound(5) * (max_x + 2 * max_z), dy = gamma_bound(5) * (max_y + 2 * max_z);
  return 2 * (gamma_bound(2) * max_x * max_y + dx * max_y + dy * max_x + 2 * dx * dy);
}

ExactVerdict exact_ray_triangle(const Ray& ray, const Triangle3& tri) {
  ExactVerdict verdict;
  const K::Point_3 o = point(ray.origin);
  const K::Vector_3 d(ray.direction.x, ray.direction.y, ray.direction.z);
  const K::Triangle_3 triangle(point(tri.p0), point(tri.p1), point(tri.p2));
  verdict.hit = CGAL::do_intersect(K::Ray_3(o, d), triangle);

  // The sheared frame of the watertight test: z along the ray's dominant
  // axis, x and y sheared so the ray runs along z through the origin.
  const int kz = max_dimension(glm::abs(ray.direction));
  const int kx = (kz + 1) % 3, ky = (kx + 1) % 3;
  const FT sx = -FT(ray.direction[kx]) / FT(ray.direction[kz]);
  const FT sy = -FT(ray.direction[ky]) / FT(ray.direction[kz]);
  FT x[3], y[3];
  double max_x = 0, max_y = 0, max_z = 0;
  const Vec3* corners[3] = {&tri.p0, &tri.p1, &tri.p2};
  for (int i = 0; i < 3; ++i) {
    const Vec3& p = *corners[i];
    const FT az = FT(p[kz]) - FT(ray.origin[kz]);
    x[i] = FT(p[kx]) - FT(ray.origin[kx]) + sx * az;
    y[i] = FT(p[ky]) - FT(ray.origin[ky]) + sy * az;
    max_x = std::max(max_x, std::abs(CGAL::to_double(x[i])));
    max_y = std::max(max_y, std::abs(CGAL::to_double(y[i])));
    max_z = std::max(max_z, std::abs(CGAL::to_double(az)));
  }
  // to_double is within an ulp; widen the magnitudes by a few more.
  const double widen = 1 + 8 * kUnitRoundoff;
  const double bound = edge_function_bound(max_x * widen, max_y * widen, max_z * widen);
  const FT e[3] = {x[1] * y[2] - y[1] * x[2], x[2] * y[0] - y[2] * x[0], x[0] * y[1] - y[0] * x[1]};
  double smallest = kInfinity;
  for (const FT& ei : e) {
    const FT magnitude = CGAL::abs(ei);
    if (magnitude <= FT(bound)) verdict.within_bound = true;
    smallest = std::min(smallest, bound > 0 ? CGAL::to_double(magnitude) / bound : kInfinity);
  }
  verdict.min_edge_distance = smallest;

  // The ray in the triangle's plane: seen edge on, either answer.
  const K::Vector_3 n = CGAL::cross_product(triangle.vertex(1) - triangle.vertex(0), triangle.vertex(2) - triangle.vertex(0));
  const FT denominator = n * d;
  if (CGAL::is_zero(denominator)) {
    verdict.within_bound = true;
    return verdict;
  }
  // A crossing with |t| no larger than the test's conservative bound on t
  // (PBRT 4th ed. 6.8.4, doubled) may be refused as a self-intersection.
  const FT t = (n * (triangle.vertex(0) - o)) / denominator;
  const double max_e = std::max({std::abs(CGAL::to_double(e[0])), std::abs(CGAL::to_double(e[1])),
                                 std::abs(CGAL::to_double(e[2]))});
  const double det = std::abs(CGAL::to_double(e[0] + e[1] + e[2]));
  const double max_zs = max_z / std::abs(ray.direction[kz]) * widen;
  const double dz = gamma_bound(3) * max_zs;
  const double dx = gamma_bound(5) * (max_x + max_zs), dy = gamma_bound(5) * (max_y + max_zs);
  const double de = 2 * (gamma_bound(2) * max_x * max_y + dy * max_x + dx * max_y);
  const double dt = 3 * (gamma_bound(3) * max_e * max_zs + de * max_zs + dz * max_e) / det;
  if (!(CGAL::abs(t) > FT(2 * dt))) verdict.within_bound = true;
  return verdict;
}

bool exact_ray_hits_any(const Ray& ray, const std::vector<Triangle3>& triangles) {
  const K::Ray_3 r(point(ray.origin), K::Vector_3(ray.direction.x, ray.direction.y, ray.direction.z));
  for (const Triangle3& t : triangles)
    if (CGAL::do_intersect(r, K::Triangle_3(point(t.p0), point(t.p1), point(t.p2)))) return true;
  return false;
}

}  // namespace vermeer::robustness
