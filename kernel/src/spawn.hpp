#pragma once
// Origins of spawned rays: the hit point pushed just past its own
// rounding-error box, on the side the new ray leaves towards, so the new
// ray cannot re-hit the surface it starts on and no tuned epsilon is
// needed at any scale (Pharr, Jakob, Humphreys, "Physically Based
// Rendering", 4th ed., section 6.8.6, OffsetRayOrigin; DESIGN-NOTES 3).

#include <vermeer/float_error.hpp>
#include <vermeer/math.hpp>

#include <cmath>

namespace vermeer {

/// `normal` is the geometric normal (any length, either orientation);
/// `direction` the direction the spawned ray travels.
inline Vec3 offset_ray_origin(const Vec3& point, const Vec3& error, const Vec3& normal, const Vec3& direction) {
  const double length = glm::length(normal);
  const Vec3 n = length > 0 ? normal / length : Vec3{0};
  // Distance along n to the face of the error box that n points through.
  const double d = glm::dot(glm::abs(n), error);
  Vec3 offset = d * n;
  if (glm::dot(direction, n) < 0) offset = -offset;
  Vec3 origin = point + offset;
  // The addition rounds; step each coordinate one ulp further out so the
  // origin ends up at least `offset` away.
  for (int i = 0; i < 3; ++i) {
    if (offset[i] > 0) origin[i] = next_up(origin[i]);
    else if (offset[i] < 0) origin[i] = next_down(origin[i]);
  }
  return origin;
}

}  // namespace vermeer
