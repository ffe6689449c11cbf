#pragma once
// Glossy reflection and refraction (a Vermeer extension): the mirrored or
// refracted direction spread over a Phong lobe, p(w) = (n + 1) / (2 pi)
// cos^n a, a the angle from the lobe's axis (Lafortune and Willems, "Using
// the modified Phong reflectance model for physically based rendering",
// 1994, for sampling it: cos a = u1^(1/(n+1)), azimuth 2 pi u2). The
// exponent comes from the blur b, the lobe's angular spread, through the
// usual match of a Phong lobe to a roughness (Walter et al., "Microfacet
// models for refraction through rough surfaces", EGSR 2007, eq. 33 with
// alpha = b): n = 2 / b^2 - 2, so b = 1 is the cosine-free hemisphere.
//
// A surface averages the rays it samples with importance weights f / p:
// the lobe cut off at the surface, over the lobe itself, is 1 for a
// direction on the right side and 0 for one that would cross the surface;
// the weighted mean (self-normalised) keeps a uniform surrounding's light
// exactly, so glossiness only moves energy about, never adds or loses it.

#include <vermeer/math.hpp>

#include <cmath>

namespace vermeer {

/// The Phong exponent for a blur in (0, 1].
inline double glossy_exponent(double blur) { return std::max(0.0, 2.0 / (blur * blur) - 2.0); }

/// Two unit vectors that make a right-handed frame with the unit vector n
/// (Duff et al., "Building an orthonormal basis, revisited", JCGT 2017).
inline void orthonormal_basis(const Vec3& n, Vec3& b1, Vec3& b2) {
  const double sign = std::copysign(1.0, n.z);
  const double a = -1.0 / (sign + n.z);
  const double b = n.x * n.y * a;
  b1 = Vec3(1.0 + sign * n.x * n.x * a, sign * b, -sign * n.x);
  b2 = Vec3(b, sign + n.y * n.y * a, -n.y);
}

/// A unit direction of the lobe about the unit `axis` for u in [0, 1)^2.
inline Vec3 sample_phong_lobe(const Vec3& axis, double exponent, const Vec2& u) {
  const double cos_a = std::pow(1.0 - u.x, 1.0 / (exponent + 1.0));  // 1 - u: u = 0 is the axis
  const double sin_a = std::sqrt(std::max(0.0, 1.0 - cos_a * cos_a));
  const double phi = 2.0 * kPi * u.y;
  Vec3 b1, b2;
  orthonormal_basis(axis, b1, b2);
  return glm::normalize(axis * cos_a + (b1 * std::cos(phi) + b2 * std::sin(phi)) * sin_a);
}

}  // namespace vermeer
