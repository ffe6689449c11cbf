#pragma once
// The watertight ray/triangle test (S. Woop, C. Benthin, I. Wald,
// "Watertight Ray/Triangle Intersection", JCGT 2(1), 2013), in double with
// a long double recomputation of edge functions that come out exactly 0,
// and the conservative bound on t and on the hit point of Pharr, Jakob,
// Humphreys, "Physically Based Rendering", 4th ed., section 6.8.4 (the
// point as a barycentric combination of the vertices, its error gamma(7)
// of the terms). Shared by triangle and smooth_triangle.

#include <vermeer/float_error.hpp>
#include <vermeer/math.hpp>
#include <vermeer/ray.hpp>

#include <algorithm>
#include <cmath>

namespace vermeer::plugin_support {

struct TriangleHit {
  double t;
  double b0, b1, b2;  ///< barycentric weights of p0, p1, p2
};

inline int max_dimension(const Vec3& v) { return (v.x > v.y) ? (v.x > v.z ? 0 : 2) : (v.y > v.z ? 1 : 2); }

inline bool watertight_triangle_hit(const Ray& ray, double t_min, double t_max, const Vec3& p0, const Vec3& p1,
                               const Vec3& p2, TriangleHit& out) noexcept {
  Vec3 a = p0 - ray.origin, b = p1 - ray.origin, c = p2 - ray.origin;
  const int kz = max_dimension(glm::abs(ray.direction));
  if (ray.direction[kz] == 0) return false;
  const int kx = (kz + 1) % 3, ky = (kx + 1) % 3;
  const Vec3 d{ray.direction[kx], ray.direction[ky], ray.direction[kz]};
  a = Vec3{a[kx], a[ky], a[kz]};
  b = Vec3{b[kx], b[ky], b[kz]};
  c = Vec3{c[kx], c[ky], c[kz]};
  const double sx = -d.x / d.z, sy = -d.y / d.z, sz = 1 / d.z;
  a.x += sx * a.z; a.y += sy * a.z;
  b.x += sx * b.z; b.y += sy * b.z;
  c.x += sx * c.z; c.y += sy * c.z;
  double e0 = b.x * c.y - b.y * c.x;
  double e1 = c.x * a.y - c.y * a.x;
  double e2 = a.x * b.y - a.y * b.x;
  if (e0 == 0 || e1 == 0 || e2 == 0) {
    // On an edge in double: decide it in higher precision, as Woop et al.
    // fall back from float to double.
    using L = long double;
    e0 = static_cast<double>(static_cast<L>(b.x) * c.y - static_cast<L>(b.y) * c.x);
    e1 = static_cast<double>(static_cast<L>(c.x) * a.y - static_cast<L>(c.y) * a.x);
    e2 = static_cast<double>(static_cast<L>(a.x) * b.y - static_cast<L>(a.y) * b.x);
  }
  if ((e0 < 0 || e1 < 0 || e2 < 0) && (e0 > 0 || e1 > 0 || e2 > 0)) return false;
  const double det = e0 + e1 + e2;
  if (det == 0) return false;
  a.z *= sz;
  b.z *= sz;
  c.z *= sz;
  const double t_scaled = e0 * a.z + e1 * b.z + e2 * c.z;
  if (det < 0 && (t_scaled >= 0 || (std::isfinite(t_max) && t_scaled < t_max * det))) return false;
  if (det > 0 && (t_scaled <= 0 || (std::isfinite(t_max) && t_scaled > t_max * det))) return false;
  const double inv_det = 1 / det;
  const double t = t_scaled * inv_det;
  // PBRT 4th ed. 6.8.4: t is certainly positive only beyond delta_t.
  const double max_z = std::max({std::abs(a.z), std::abs(b.z), std::abs(c.z)});
  const double max_x = std::max({std::abs(a.x), std::abs(b.x), std::abs(c.x)});
  const double max_y = std::max({std::abs(a.y), std::abs(b.y), std::abs(c.y)});
  const double delta_z = gamma_bound(3) * max_z;
  const double delta_x = gamma_bound(5) * (max_x + max_z), delta_y = gamma_bound(5) * (max_y + max_z);
  const double delta_e = 2 * (gamma_bound(2) * max_x * max_y + delta_y * max_x + delta_x * max_y);
  const double max_e = std::max({std::abs(e0), std::abs(e1), std::abs(e2)});
  const double delta_t =
      3 * (gamma_bound(3) * max_e * max_z + delta_e * max_z + delta_z * max_e) * std::abs(inv_det);
  if (!(t > t_min + delta_t && t < t_max)) return false;
  out = {t, e0 * inv_det, e1 * inv_det, e2 * inv_det};
  return true;
}

inline Vec3 triangle_point(const TriangleHit& h, const Vec3& p0, const Vec3& p1, const Vec3& p2, Vec3& error) {
  const Vec3 point = h.b0 * p0 + h.b1 * p1 + h.b2 * p2;
  error = gamma_bound(7) * (glm::abs(h.b0 * p0) + glm::abs(h.b1 * p1) + glm::abs(h.b2 * p2));
  return point;
}

inline Bounds3 triangle_bounds(const Vec3& p0, const Vec3& p1, const Vec3& p2) {
  Bounds3 b;
  b.extend(p0);
  b.extend(p1);
  b.extend(p2);
  return b;
}

}  // namespace vermeer::plugin_support
