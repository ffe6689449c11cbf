#pragma once
// Random and adversarial rays for the exact referee: triangles placed from
// 1e-6 to 1e7 with sizes down to 1e-9 of their distance from the origin,
// and rays through their vertices, through and along their edges, nearly
// parallel to their face, from far away. Deterministic (fixed seeds).

#include "exact_referee.hpp"

#include <vermeer/math.hpp>
#include <vermeer/ray.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

namespace vermeer::robustness {

/// How many rays a check fires: `fallback` unless VERMEER_ROBUSTNESS_RAYS
/// asks for more (or fewer) - CI keeps the default small; a long local run
/// sets e.g. VERMEER_ROBUSTNESS_RAYS=2000000.
inline std::size_t ray_count(std::size_t fallback) {
  if (const char* v = std::getenv("VERMEER_ROBUSTNESS_RAYS")) {
    const long long n = std::atoll(v);
    if (n > 0) return static_cast<std::size_t>(n);
  }
  return fallback;
}

class CaseRandom {
 public:
  explicit CaseRandom(std::uint64_t seed) : engine_(seed) {}
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(engine_); }
  /// 10^U(lo, hi).
  double magnitude(double lo_exponent, double hi_exponent) { return std::pow(10.0, uniform(lo_exponent, hi_exponent)); }
  Vec3 unit() {
    for (;;) {
      const Vec3 v{uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)};
      const double l = glm::length(v);
      if (l > 1e-3 && l <= 1) return v / l;
    }
  }
  int below(int n) { return std::uniform_int_distribution<int>(0, n - 1)(engine_); }

 private:
  std::mt19937_64 engine_;
};

struct RayCase {
  Ray ray;
  Triangle3 triangle;
  const char* kind;
};

/// A non-degenerate triangle somewhere in [1e-6, 1e7], of size at least
/// 1e-9 of its distance from the origin; returns its size.
inline double random_triangle(CaseRandom& r, Triangle3& t) {
  const double distance = r.below(8) == 0 ? 0.0 : r.magnitude(-6, 7);
  const Vec3 centre = r.unit() * distance;
  const double lowest = distance > 0 ? std::max(-6.0, std::log10(distance) - 9) : -6.0;
  const double size = r.magnitude(lowest, 7);
  for (;;) {
    t = {centre + size * r.unit(), centre + size * r.unit(), centre + size * r.unit()};
    const double area = glm::length(glm::cross(t.p1 - t.p0, t.p2 - t.p0));
    if (area > 1e-3 * size * size) return size;
  }
}

inline Vec3 barycentric_point(const Triangle3& t, double b1, double b2) {
  return (1 - b1 - b2) * t.p0 + b1 * t.p1 + b2 * t.p2;
}

inline Vec3 corner(const Triangle3& t, int i) { return i == 0 ? t.p0 : i == 1 ? t.p1 : t.p2; }

/// `count` cases, cycling through the kinds.
inline std::vector<RayCase> triangle_cases(std::size_t count, std::uint64_t seed) {
  CaseRandom r(seed);
  std::vector<RayCase> cases;
  cases.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    RayCase c;
    const double size = random_triangle(r, c.triangle);
    const Triangle3& t = c.triangle;
    const Vec3 n = glm::normalize(glm::cross(t.p1 - t.p0, t.p2 - t.p0));
    const int a = r.below(3), b = (a + 1 + r.below(2)) % 3;
    Vec3 target, origin;
    switch (i % 6) {
      case 0:  // anywhere near the triangle, from anywhere around it
        c.kind = "random";
        target = barycentric_point(t, r.uniform(-0.25, 1.25), r.uniform(-0.25, 1.25));
        origin = target + r.unit() * size * r.magnitude(-1, 2);
        break;
      case 1:  // through a corner
        c.kind = "vertex";
        target = corner(t, a);
        origin = target + r.unit() * size * r.magnitude(-1, 2);
        break;
      case 2:  // through a point of an edge
        c.kind = "edge";
        target = corner(t, a) + r.uniform(0, 1) * (corner(t, b) - corner(t, a));
        origin = target + r.unit() * size * r.magnitude(-1, 2);
        break;
      case 3: {  // along an edge, in the plane or just off it
        c.kind = "along edge";
        const Vec3 e = corner(t, b) - corner(t, a);
        origin = corner(t, a) - r.uniform(0.1, 2) * e;
        if (r.below(2)) origin += n * size * r.magnitude(-16, -6) * (r.below(2) ? 1.0 : -1.0);
        c.ray = Ray{origin, e};
        cases.push_back(c);
        continue;
      }
      case 4: {  // nearly parallel to the face
        c.kind = "nearly parallel";
        target = barycentric_point(t, r.uniform(-0.1, 1.1), r.uniform(-0.1, 1.1));
        const Vec3 in_plane = glm::normalize(glm::cross(n, r.unit()));
        const double tilt = r.magnitude(-12, -1) * (r.below(2) ? 1.0 : -1.0);
        origin = target - (in_plane + tilt * n) * size * r.magnitude(-1, 1);
        break;
      }
      default:  // from far away
        c.kind = "far";
        target = barycentric_point(t, r.uniform(-0.1, 1.1), r.uniform(-0.1, 1.1));
        origin = r.unit() * r.magnitude(5, 7);
        break;
    }
    c.ray = Ray{origin, target - origin};
    cases.push_back(c);
  }
  return cases;
}

}  // namespace vermeer::robustness
