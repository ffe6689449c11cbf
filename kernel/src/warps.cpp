#include "warps.hpp"

#include "cell_patterns.hpp"
#include "noise.hpp"

#include <algorithm>
#include <cmath>

namespace vermeer {
namespace {

using description::Warp;
using description::WarpKind;

constexpr double kEpsilon = 1.0e-10;           // POV-Ray's EPSILON
constexpr double kCoordinateLimit = 1.0e17;    // POV-Ray's COORDINATE_LIMIT

/// The angle about y from +x toward +z over a full turn, in [0, 1).
double turn_about_y(double x, double z, double len) {
  if (z == 0.0) return x > 0 ? 0.0 : 0.5;
  double theta = std::acos(std::clamp(x / len, -1.0, 1.0));
  if (z < 0.0) theta = 2.0 * kPi - theta;
  return theta / (2.0 * kPi);
}

/// The mapped (x, y, z) turned so that z, the distance, lies along the
/// orientation (the warps' shared ending).
Vec3 orient(const Warp& w, double x, double y, double z) {
  const Vec3& o = w.orientation;
  if (o.x == 0.0 && o.y == 0.0 && o.z == 1.0) return {x, y, z};
  return {o.x * z + o.y * x + o.z * x, o.x * y - o.y * z + o.z * y, -o.x * x + o.y * y + o.z * z};
}

Vec3 repeat(const Warp& w, const Vec3& p) {
  Vec3 r = p;
  const int a = w.axis;
  const float block = static_cast<float>(std::floor(p[a] / w.width));  // POV-Ray keeps it in single precision
  r[a] = p[a] - block * w.width;
  if (static_cast<int>(block) & 1) {
    r *= w.flip;
    if (w.flip[a] < 0) r[a] = w.width + r[a];
  }
  return r + static_cast<double>(block) * w.offset;
}

Vec3 black_hole(const Warp& w, const Vec3& p) {
  Vec3 centre = w.center;
  if (w.repeat != Vec3(0.0)) {
    // Holes repeat in blocks; each block's centre may move by a fixed
    // random amount (POV-Ray's WarpRands, the same table as crackle's).
    int b[3] = {0, 0, 0};
    for (int i = 0; i < 3; ++i)
      if (w.repeat[i] >= kEpsilon) b[i] = static_cast<int>(std::floor(p[i] / w.repeat[i]));
    if (w.uncertainty != Vec3(0.0)) {
      const auto seed = static_cast<std::size_t>(pov_hash3d(b[0], b[1], b[2]));
      for (int i = 0; i < 3; ++i) centre[i] += pattern_random(seed + static_cast<std::size_t>(i)) * w.uncertainty[i];
    }
    for (int i = 0; i < 3; ++i) centre[i] += w.repeat[i] * b[i];
  }
  Vec3 delta = p - centre;
  double length = glm::length(delta);
  if (length >= w.radius) return p;
  length = (w.radius - length) / w.radius;  // 1 at the centre, 0 at the rim
  const double strength = std::min(1.0, std::pow(length, w.falloff) * w.strength);
  delta *= w.inverse ? -strength : strength;
  return p + delta;
}

Vec3 cylindrical(const Warp& w, const Vec3& p) {
  const double len = std::sqrt(p.x * p.x + p.z * p.z);
  if (len == 0.0) return p;
  double theta = turn_about_y(p.x, p.z, len);
  if (w.dist_exp == 1.0) theta *= len;
  else if (w.dist_exp != 0.0) theta *= std::pow(len, w.dist_exp);
  return orient(w, theta, p.y, len);
}

Vec3 spherical(const Warp& w, const Vec3& p) {
  const double dist = glm::length(p);
  if (dist == 0.0) return p;
  const Vec3 d = p / dist;
  double phi = 0.5 + std::asin(std::clamp(d.y, -1.0, 1.0)) / kPi;
  const double len = std::sqrt(d.x * d.x + d.z * d.z);
  double theta = len == 0.0 ? 0.0 : turn_about_y(d.x, d.z, len);
  if (w.dist_exp == 1.0) {
    theta *= dist;
    phi *= dist;
  } else if (w.dist_exp != 0.0) {
    theta *= std::pow(dist, w.dist_exp);
    phi *= std::pow(dist, w.dist_exp);
  }
  return orient(w, theta, phi, dist);
}

Vec3 toroidal(const Warp& w, const Vec3& p) {
  double len = std::sqrt(p.x * p.x + p.z * p.z);
  if (len == 0.0) return p;
  // theta: minus the turn about y, divided by minus a full turn.
  double theta = turn_about_y(p.x, p.z, len);
  const double x = len - w.major_radius;
  len = std::sqrt(x * x + p.y * p.y);
  double phi = std::acos(std::clamp(-x / len, -1.0, 1.0));
  if (p.y > 0.0) phi = 2.0 * kPi - phi;
  phi /= 2.0 * kPi;
  if (w.dist_exp == 1.0) {
    theta *= len;
    phi *= len;
  } else if (w.dist_exp != 0.0) {
    theta *= std::pow(len, w.dist_exp);
    phi *= std::pow(len, w.dist_exp);
  }
  return orient(w, theta, phi, len);
}

Vec3 cubic(const Vec3& p) {
  const double x = p.x, y = p.y, z = p.z;
  const double ax = std::abs(x), ay = std::abs(y), az = std::abs(z);
  if (x >= 0 && x >= ay && x >= az) return {0.75 - 0.25 * (z / x + 1.0) / 2.0, 1.0 / 3.0 + (y / x + 1.0) / 6.0, x};
  if (y >= 0 && y >= ax && y >= az) return {0.25 + 0.25 * (x / y + 1.0) / 2.0, 1.0 - (z / y + 1.0) / 6.0, y};
  if (z >= 0 && z >= ax && z >= ay) return {0.25 + 0.25 * (x / z + 1.0) / 2.0, 1.0 / 3.0 + (y / z + 1.0) / 6.0, z};
  if (x < 0 && x <= -ay && x <= -az) return {0.25 * (z / -x + 1.0) / 2.0, 1.0 / 3.0 + (y / -x + 1.0) / 6.0, -x};
  if (y < 0 && y <= -ax && y <= -az) return {0.25 + 0.25 * (x / -y + 1.0) / 2.0, (z / -y + 1.0) / 6.0, -y};
  return {1.0 - 0.25 * (x / -z + 1.0) / 2.0, 1.0 / 3.0 + (y / -z + 1.0) / 6.0, -z};
}

}  // namespace

Vec3 apply_warp(const Warp& w, const Vec3& p) {
  switch (w.kind) {
    case WarpKind::Turbulence: return p + pov_dturbulence(p, w.octaves, w.omega, w.lambda) * w.turbulence;
    case WarpKind::Repeat: return repeat(w, p);
    case WarpKind::BlackHole: return black_hole(w, p);
    case WarpKind::Cylindrical: return cylindrical(w, p);
    case WarpKind::Spherical: return spherical(w, p);
    case WarpKind::Toroidal: return toroidal(w, p);
    case WarpKind::Planar: return orient(w, p.x, p.y, w.plane_offset);
    case WarpKind::Cubic: return cubic(p);
  }
  return p;
}

Vec3 apply_warps(const std::vector<Warp>& warps, Vec3 p) {
  for (auto w = warps.rbegin(); w != warps.rend(); ++w) {
    p = Vec3(w->space * Vec4(p, 1.0));
    p = apply_warp(*w, p);
    p = Vec3(w->space_inverse * Vec4(p, 1.0));
  }
  return glm::clamp(p, Vec3(-kCoordinateLimit), Vec3(kCoordinateLimit));
}

}  // namespace vermeer
