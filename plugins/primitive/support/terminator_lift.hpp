#pragma once
// Where shadow rays leave a triangle with interpolated corner normals.
//
// A coarse mesh shaded with interpolated normals is lit where its smooth
// normal faces the light, but the flat facet under the shading point may
// face away: a shadow ray from the facet then hits the mesh itself and the
// facets show as a jagged shadow terminator (the "shadow terminator
// problem"). J. Hanika, "Hacking the Shadow Terminator", Ray Tracing Gems
// II, chapter 4 (2021): move the shadow ray's origin from the flat facet to
// a curved surface the corner normals describe. For each corner, the point
// is projected onto that corner's tangent plane when it lies below it (only
// ever outwards, so a concave corner leaves it alone); the barycentric
// blend of the three projections is the lifted point. The displacement is
// 0 at the corners and along edges whose tangent planes hold the facet,
// and continuous across shared edges, so no seam appears.

#include <vermeer/math.hpp>
#include <vermeer/primitive.hpp>

#include <algorithm>
#include <cmath>

namespace vermeer::plugin_support {

/// The displacement from `point` (on the facet p0 p1 p2 at barycentric
/// weights b0 b1 b2) to the lifted point, on the side the corner normals
/// point to (`toward_normals`) or on the other. Corner normals need not be
/// unit; a zero one contributes nothing.
inline Vec3 terminator_lift(const Vec3& point, const Vec3 (&corners)[3], const Vec3 (&normals)[3],
                            const double (&weights)[3], bool toward_normals) noexcept {
  Vec3 lift{0};
  for (int i = 0; i < 3; ++i) {
    const double length = glm::length(normals[i]);
    if (!(length > 0) || !std::isfinite(length)) continue;
    const Vec3 n = normals[i] / length;
    const double height = glm::dot(point - corners[i], n);  // above (+) or below (-) corner i's tangent plane
    const double below = toward_normals ? std::min(0.0, height) : std::max(0.0, height);
    lift -= weights[i] * below * n;
  }
  return lift;
}

/// Fills hit.lift_front and hit.lift_back (both sides, as the kernel only
/// learns later which side the ray sees).
inline void set_terminator_lifts(SurfaceHit& hit, const Vec3 (&corners)[3], const Vec3 (&normals)[3],
                                 const double (&weights)[3]) noexcept {
  hit.lift_front = terminator_lift(hit.point, corners, normals, weights, true);
  hit.lift_back = terminator_lift(hit.point, corners, normals, weights, false);
}

}  // namespace vermeer::plugin_support
