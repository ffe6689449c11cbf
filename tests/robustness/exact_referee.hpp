#pragma once
// The exact referee: CGAL's Exact_predicates_exact_constructions_kernel
// decides whether a ray hits a triangle, and how near the exact answer is
// to the boundary our double-precision test can resolve. This header names
// no CGAL type, so only exact_referee.cpp pays CGAL's compile time.

#include <vermeer/math.hpp>
#include <vermeer/ray.hpp>

#include <cstddef>
#include <vector>

namespace vermeer::robustness {

struct Triangle3 {
  Vec3 p0, p1, p2;
};

/// The exact answer for a ray (t in (0, inf)) and one triangle.
struct ExactVerdict {
  bool hit = false;  ///< CGAL: the ray meets the closed triangle
  /// The exact answer is within the stated error bound of flipping, so a
  /// double-precision test may answer either way: an exact edge function
  /// (twice the signed area the ray's projection makes with an edge, in the
  /// sheared space of Woop, Benthin and Wald) no larger than its rounding
  /// bound (edge_function_bound), the ray in the triangle's plane, or the
  /// crossing no further from the origin than the bound on t.
  bool within_bound = false;
  double min_edge_distance = 0;  ///< exact |edge function| / its bound, the smallest of the three
};

/// The bound on the rounding error of a sheared edge function computed in
/// double, from the magnitudes of the sheared coordinates (PBRT 4th ed.
/// section 6.8.4 for the form; the x/y terms of the shear include the
/// unscaled z, since the shear multiplies z by |s| <= 1).
double edge_function_bound(double max_x, double max_y, double max_z);

ExactVerdict exact_ray_triangle(const Ray& ray, const Triangle3& triangle);

/// Whether the ray meets any triangle exactly.
bool exact_ray_hits_any(const Ray& ray, const std::vector<Triangle3>& triangles);

}  // namespace vermeer::robustness
