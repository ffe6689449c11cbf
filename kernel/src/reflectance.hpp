#pragma once
// POV-Ray 3.7's angle-dependent reflection and refraction formulas
// (POV-Ray 3.7 documentation, "Reflection", "Metallic Highlights",
// "Interior"; the formulas as trace.cpp evaluates them:
// ComputeReflectivity, ComputePhongColour's metallic term,
// TraceRefractionRay).

#include <vermeer/description/texture.hpp>
#include <vermeer/math.hpp>

#include <algorithm>
#include <cmath>

namespace vermeer {

/// POV-Ray's EPSILON (configbackend.h): its test for "equal" reals.
inline constexpr double kPovEpsilon = 1e-10;

inline double max3(const Rgb& c) { return std::max({c.x, c.y, c.z}); }

/// Fresnel reflectance of unpolarised light for the cosine of the angle of
/// incidence and the relative index of refraction n1/n2 ... as POV-Ray
/// writes it: R = 1/2 (g-c)^2/(g+c)^2 (1 + (c(g+c)-1)^2/(c(g-c)+1)^2),
/// g = sqrt(ior^2 + c^2 - 1), clamped to [0,1]. Without a real g (total
/// internal reflection) the reflectance is 1.
inline double fresnel_reflectance(double cos_incidence, double relative_ior) {
  const double c = cos_incidence;
  const double sqx = relative_ior * relative_ior + c * c - 1.0;
  if (!(sqx > 0.0)) return 1.0;
  const double g = std::sqrt(sqx);
  const double a = (g - c) / (g + c);
  const double b = (c * (g + c) - 1.0) / (c * (g - c) + 1.0);
  return std::clamp(0.5 * a * a * (1.0 + b * b), 0.0, 1.0);
}

/// Schlick's approximation of the same reflectance (C. Schlick, "An
/// Inexpensive BRDF Model for Physically-based Rendering", Computer Graphics
/// Forum 13(3), 1994): R0 + (1 - R0)(1 - c)^5 with R0 = ((n - 1)/(n + 1))^2;
/// leaving a denser medium (n < 1) it takes the cosine of the transmitted
/// angle, and is 1 past the critical angle, as the exact equations are.
inline double schlick_reflectance(double cos_incidence, double relative_ior) {
  double c = cos_incidence;
  if (relative_ior < 1.0) {
    const double sin2_t = (1.0 - c * c) / (relative_ior * relative_ior);
    if (!(sin2_t < 1.0)) return 1.0;
    c = std::sqrt(1.0 - sin2_t);
  }
  const double r0 = (relative_ior - 1.0) / (relative_ior + 1.0);
  const double m = std::clamp(1.0 - c, 0.0, 1.0);
  return std::clamp(r0 * r0 + (1.0 - r0 * r0) * m * m * m * m * m, 0.0, 1.0);
}

/// How much a finish reflects at this angle, and the weight its reflected
/// ray carries (`weight` in, multiplied on the way out). `relative_ior`
/// matters only for fresnel; `schlick` picks Schlick's approximation.
inline Rgb reflectivity(const description::Finish& f, double cos_incidence, double relative_ior, double& weight,
                        bool schlick = false) {
  if (f.reflection_fresnel) {
    const double r = schlick ? schlick_reflectance(cos_incidence, relative_ior)
                             : fresnel_reflectance(cos_incidence, relative_ior);
    const Rgb out = r * f.reflection_max + (1.0 - r) * f.reflection_min;
    weight *= max3(out);
    return out;
  }
  weight *= std::max(max3(f.reflection_max), max3(f.reflection_min));
  const double frac = std::abs(f.reflection_falloff - 1.0) > kPovEpsilon
                          ? std::pow(1.0 - cos_incidence, f.reflection_falloff)
                          : 1.0 - cos_incidence;
  if (std::abs(frac) < kPovEpsilon) return f.reflection_min;
  if (std::abs(frac - 1.0) < kPovEpsilon) return f.reflection_max;
  return frac * f.reflection_max + (1.0 - frac) * f.reflection_min;
}

/// POV-Ray's empirical Fresnel curve for metallic surfaces, of the angle
/// whose cosine is given: F = 0.014567225/(x-1.12)^2 - 0.011612903 with
/// x = angle/(pi/2), clamped to [0,1] (0 facing, ~1 grazing).
inline double metallic_fresnel(double cos_angle) {
  const double x = std::abs(std::acos(std::clamp(cos_angle, -1.0, 1.0))) / (kPi / 2);
  const double F = 0.014567225 / ((x - 1.12) * (x - 1.12)) - 0.011612903;
  return std::clamp(F, 0.0, 1.0);
}

/// A colour c tinted towards `surface` by `metallic`, less so at grazing
/// angles: c (1 + m (1 - F) (surface - 1)).
inline Rgb metallic_tint(const Rgb& c, const Rgb& surface, double metallic, double fresnel) {
  return c * (Rgb(1.0) + (metallic * (1.0 - fresnel)) * (surface - Rgb(1.0)));
}

/// Heckbert's refraction: `direction` unit, `normal` unit and facing
/// against it, `ior` = n1/n2. False on total internal reflection.
inline bool refract(const Vec3& direction, const Vec3& normal, double ior, Vec3& out) {
  double n = glm::dot(direction, normal);
  Vec3 local = normal;
  if (n <= 0.0) n = -n;
  else local = -normal;
  const double t = 1.0 + ior * ior * (n * n - 1.0);
  if (t < 0.0) return false;
  out = ior * direction + (ior * n - std::sqrt(t)) * local;
  return true;
}

}  // namespace vermeer
