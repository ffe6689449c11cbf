#pragma once
// Basic geometric types. Scene coordinates, transforms and analytic
// intersections are double precision, as in POV-Ray (DESIGN-NOTES 2).

#include <glm/glm.hpp>

#include <algorithm>
#include <limits>

namespace vermeer {

using Vec2 = glm::dvec2;
using Vec3 = glm::dvec3;
using Vec4 = glm::dvec4;
using Mat3 = glm::dmat3;
using Mat4 = glm::dmat4;

/// Linear RGB radiance or reflectance.
using Rgb = glm::dvec3;

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();
inline constexpr double kPi = 3.14159265358979323846;

/// An axis-aligned box. An empty box has lower > upper; an unbounded
/// primitive (a plane) reports infinite extents.
struct Bounds3 {
  Vec3 lower{kInfinity};
  Vec3 upper{-kInfinity};

  bool empty() const { return lower.x > upper.x || lower.y > upper.y || lower.z > upper.z; }
  bool finite() const {
    return !empty() && std::isfinite(lower.x) && std::isfinite(lower.y) && std::isfinite(lower.z) &&
           std::isfinite(upper.x) && std::isfinite(upper.y) && std::isfinite(upper.z);
  }
  void extend(const Vec3& p) {
    lower = glm::min(lower, p);
    upper = glm::max(upper, p);
  }
  static Bounds3 infinite() { return {Vec3{-kInfinity}, Vec3{kInfinity}}; }
};

}  // namespace vermeer
