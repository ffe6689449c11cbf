#pragma once
// functions.inc's distance-like shapes and blob fields (POV-Ray 3.7,
// "Internal functions": f_blob, f_helix1, f_mesh1, f_rounded_box, f_spiral,
// f_torus, ...): negative inside, as isosurfaces want, in fnintern.cpp's
// order of operations so that values agree with POV-Ray's. Operands:
// common.hpp.

#include <vermeer/functions_inc/common.hpp>

#include <cmath>

namespace vermeer::functions_inc {

/// f_blob (6): two blob components P0 apart on the x axis, each of
/// strength P1 (P3) and inverse radius P2 (P4).
inline double blob(const double* a) {
  const double x = a[0], y2 = a[1] * a[1], z2 = a[2] * a[2];
  const double half = a[3] * 0.5;
  const double d1 = std::min(((x + half) * (x + half) + y2 + z2) * a[5] * a[5], 1.0);
  const double d2 = std::min(((x - half) * (x - half) + y2 + z2) * a[7] * a[7], 1.0);
  return -(a[4] * (1.0 - d1) * (1.0 - d1) + a[6] * (1.0 - d2) * (1.0 - d2));
}

/// f_blob2 (7): two Gaussian components P0 apart on x; P1 the inverse
/// size, P2 the strength, P3 the threshold.
inline double blob2(const double* a) {
  const double x = a[0], x2 = x * x, y2 = a[1] * a[1], z2 = a[2] * a[2];
  const double r = std::exp(-(x2 + y2 + z2) * a[4]) + std::exp(-((x - a[3]) * (x - a[3]) + y2 + z2) * a[4]);
  return a[6] - r * a[5];
}

/// f_comma (9): P0 the scale.
inline double comma(const double* a) {
  double x = a[0];
  const double y = a[1], z = a[2], s = a[3];
  if (x == 0 && z == 0) x = 0.0001;
  const double th = std::atan2(z, x);
  const double r = std::sqrt((x + s * 0.25) * (x + s * 0.25) + z * z);
  double tail = std::cos(th * 0.5) * s * 0.5 - std::sqrt((r - s * 0.75) * (r - s * 0.75) + y * y);
  tail = std::min(z, tail);
  const double head = s * 0.5 - std::sqrt((x - s * 0.5) * (x - s * 0.5) + z * z + y * y);
  return -std::max(tail, head);
}

/// The three Gaussian ellipsoids along x, y and z of f_cross_ellipsoids,
/// f_flange_cover, f_isect_ellipsoids and f_spikes: P0 the eccentricity,
/// P1 the inverse size.
struct ThreeEllipsoids {
  double ex, ey, ez;  ///< the fields of the ellipsoids long in z, y and x (fnintern.cpp's order)
};
inline ThreeEllipsoids three_ellipsoids(const double* a) {
  const double x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2], e = a[3], k = a[4];
  return {std::exp(-(x2 * e + y2 * e + z2) * k), std::exp(-(x2 * e + y2 + z2 * e) * k),
          std::exp(-(x2 + y2 * e + z2 * e) * k)};
}

/// f_cross_ellipsoids (10): their union; P2 the diameter, P3 the threshold.
inline double cross_ellipsoids(const double* a) {
  const ThreeEllipsoids t = three_ellipsoids(a);
  return a[6] - std::max(std::max(t.ex, t.ey), t.ez) * a[5];
}

/// f_flange_cover (19): their sum; P2 the flange, P3 the threshold.
inline double flange_cover(const double* a) {
  const ThreeEllipsoids t = three_ellipsoids(a);
  return a[6] - (t.ex + t.ey + t.ez) * a[5];
}

/// f_isect_ellipsoids (32): their intersection; P2, P3 as above.
inline double isect_ellipsoids(const double* a) {
  const ThreeEllipsoids t = three_ellipsoids(a);
  return a[6] - std::min(std::min(t.ex, t.ey), t.ez) * a[5];
}

/// f_spikes (62): a sphere of field P4 and inverse size P3 less the three
/// ellipsoids, times P2.
inline double spikes(const double* a) {
  const double x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2];
  const ThreeEllipsoids t = three_ellipsoids(a);
  const double r = std::exp(-(x2 + y2 + z2) * a[6]) * a[7] - t.ex - t.ey - t.ez;
  return -r * a[5];
}

/// f_spikes_2d (63): a height field y = P0 cos(P1 x) cos(P2 z) e^(-P3 (x^2 + z^2)).
inline double spikes_2d(const double* a) {
  const double x = a[0], z = a[2];
  return -(a[3] * std::cos(a[4] * x) * std::cos(a[5] * z) * std::exp(-a[6] * (x * x + z * z)) - a[1]);
}

/// f_ellipsoid (17): the length of <x P0, y P1, z P2>.
inline double ellipsoid(const double* a) {
  return std::sqrt(a[0] * a[0] * a[3] * a[3] + a[1] * a[1] * a[4] * a[4] + a[2] * a[2] * a[5] * a[5]);
}

/// f_helical_torus (24): a torus of major radius P0 wound with P1 loops
/// (the ten parameters are functions.inc's).
inline double helical_torus(const double* a) {
  double x = a[0];
  const double y = a[1], z = a[2];
  double rho = std::sqrt(x * x + z * z);
  if (x == 0 && z == 0) x = 0.000001;
  const double around = std::atan2(x, z);
  const double tilt = std::atan2(rho - a[3], y);
  const double r = std::sqrt((rho - a[3]) * (rho - a[3]) + y * y);
  double th = std::fmod(around * a[4] + tilt * a[5], kTwoPi);
  if (th < 0) th += kTwoPi;
  double groove = std::atan2((th - kPi) * a[11], r - a[8]);
  groove = std::cos(groove * a[10] + around * a[12]) * a[6] + a[7];
  rho = a[7] + a[8] - a[3] - rho;
  th = th - kPi;
  groove = groove - std::min(std::sqrt((r - a[8]) * (r - a[8]) + th * th * a[9]), r + a[8]);
  return -std::max(rho, groove);
}

/// f_helix1 (25): P0 helices of period P1 around the y axis, tubes of
/// minor radius P2 at major radius P3; P4 stretches them in y; P5 the
/// cross section (common.hpp's cross_section), turned by P6 degrees.
inline double helix1(const double* a) {
  double x = a[0];
  const double y = a[1], z = a[2];
  const double r = std::sqrt(x * x + z * z);
  if (x == 0 && z == 0) x = 0.000001;
  double th = std::atan2(z, x);
  th = std::fmod(th * a[3] + y * a[4] * a[3], kTwoPi);
  if (th < 0) th += kTwoPi;
  double v = (th - kPi) / a[7] / (a[4] * a[3]);
  double u = r - a[6];
  double d;
  if (a[8] == 1) {
    d = std::sqrt(u * u + v * v);
  } else {
    if (a[9] != 0) {
      const double c = std::cos(a[9] * kRadiansPerDegree), s = std::sin(a[9] * kRadiansPerDegree);
      const double turned = u * c - v * s;
      v = u * s + v * c;
      u = turned;
    }
    d = cross_section(u, v, a[8]);
  }
  return -a[5] + std::min(a[6] + r, d);
}

/// f_helix2 (26): one helical tube of period P1, minor radius P2 about a
/// circle of radius P3 (for minor radii above the major); P5 the cross
/// section. P0, P4 and P6 are unused.
inline double helix2(const double* a) {
  const double angle = a[1] * a[4];
  const double c = std::cos(angle), s = std::sin(angle);
  const double dx = a[0] - a[6] * c, dz = a[2] - a[6] * s;
  const double u = dx * c + dz * s, v = -dx * s + dz * c;
  if (a[8] == 1) return std::sqrt(u * u + v * v) - a[5];
  return cross_section(u, v, a[8]) - a[5];
}

/// f_hex_x (27) and f_hex_y (28): the distance-like coordinates of a
/// hexagonal tiling of the xy plane (P0 unused).
struct HexCell {
  double u, v;    ///< the point in its cell's corner frame
  bool near_axis;  ///< within 30 degrees of u
};
inline HexCell hex_cell(const double* a) {
  const double r3 = std::sqrt(3.0);
  double u = std::abs(std::fmod(std::abs(a[0]), r3) - r3 / 2);
  double v = std::abs(std::fmod(std::abs(a[1]), 3) - 1.5);
  const double u2 = r3 / 2 - u, v2 = 1.5 - v;
  if (u * u + v * v > u2 * u2 + v2 * v2) {
    u = u2;
    v = v2;
  }
  return {u, v, std::atan2(v, u) < kPi / 6};
}
inline double hex_x(const double* a) {
  const HexCell h = hex_cell(a);
  return h.near_axis ? h.u : std::cos(kPi / 3) * h.u + std::sin(kPi / 3) * h.v;
}
inline double hex_y(const double* a) {
  const HexCell h = hex_cell(a);
  return h.near_axis ? h.v : std::abs(-std::sin(kPi / 3) * h.u + std::cos(kPi / 3) * h.v);
}

/// f_mesh1 (40): woven threads P0 apart along x and P1 along z, of
/// relative thickness P2 (P4 in y), waving with amplitude P3.
inline double mesh1(const double* a) {
  const double x = a[0], y = a[1], z = a[2];
  const double sx = a[3], sz = a[4], thick = a[5], wave = a[6], thick_y = a[7];
  const double kx = kPi / sx, kz = kPi / sz;
  // One family of threads: the distance across the period `s` at `along`,
  // and the thread's height shifted by the weave.
  auto thread = [&](double along, double s, double height) {
    double r = std::fmod(along, s * 2);
    if (r < 0) r += s * 2;
    r = std::abs(r - s) * thick;
    const double h = height * thick_y;
    return -std::sqrt(h * h + r * r);
  };
  double d = thread(x, sx, y - std::cos(z * kz) * wave);
  d = std::max(thread(x - sx, sx, y + std::cos(z * kz) * wave), d);
  d = std::max(thread(z, sz, y + std::cos(x * kx) * wave), d);
  return -std::max(thread(z - sz, sz, y - std::cos(x * kx) * wave), d);
}

/// f_ph (47): the angle from the y axis.
inline double ph(const double* a) { return std::atan2(std::sqrt(a[0] * a[0] + a[2] * a[2]), a[1]); }

/// f_poly4 (51): a solid of revolution about y whose radius is the
/// quartic P0 + P1 y + ... + P4 y^4 (no less than -5).
inline double poly4(const double* a) {
  const double y = a[1], y2 = y * y;
  const double radius = std::max(a[3] + a[4] * y + a[5] * y2 + a[6] * y2 * y + a[7] * y2 * y2, -5.0);
  return -radius + std::sqrt(a[0] * a[0] + a[2] * a[2]);
}

/// f_polytubes (52): P0 tubes about the y axis, each at the distance the
/// quartic P1 + P2 y + ... + P5 y^4 gives (the tubes have no thickness of
/// their own: the isosurface's threshold gives it).
inline double polytubes(const double* a) {
  const double y = a[1], y2 = y * y;
  const double offset = a[4] + a[5] * y + a[6] * y2 + a[7] * y2 * y + a[8] * y2 * y2;
  double r = -10000;
  for (int i = 0; i < static_cast<int>(a[3]); ++i) {
    const double dx = a[0] - offset * std::sin(2 * kPi / a[3] * i);
    const double dz = a[2] - offset * std::cos(2 * kPi / a[3] * i);
    r = std::max(r, -std::sqrt(dx * dx + dz * dz));
  }
  return -r;
}

/// f_quantum (53): a hydrogen orbital's density, as a field (P0 unused).
inline double quantum(const double* a) {
  double x = a[0];
  const double y = a[1], z = a[2];
  if (x == 0 && z == 0) x = 1e-6;
  double r = std::sqrt(x * x + z * z);
  const double c = std::cos(std::atan2(r, y));
  r = std::sqrt(r * r + y * y) * 2.;
  const double psi = r * r * std::exp(-r * 0.33333333) * (3. * c * c - 1);
  return (psi * psi - 12.0) * (-0.1);
}

/// f_r (57): the distance from the origin.
inline double r(const double* a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }

/// f_rounded_box (60): P0 the radius of the edges, P1..P3 the half
/// sizes; the distance to the box shrunk by P0, less P0 (and 1e-6, as
/// POV-Ray has it).
inline double rounded_box(const double* a) {
  auto outside = [&](double v, double half) {
    const double inner = half - a[3];
    const double above = v < inner ? 0 : v - inner;
    const double below = v > -inner ? 0 : -inner - v;
    return std::max(below, above);
  };
  const double dx = outside(a[0], a[4]), dy = outside(a[1], a[5]), dz = outside(a[2], a[6]);
  return -a[3] + std::sqrt(dx * dx + dy * dy + dz * dz) - 1e-6;
}

/// f_sphere (61): P0 the radius.
inline double sphere(const double* a) { return -a[3] + std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }

/// f_spiral (64): a flat spiral of turns P0 apart and thickness P1 within
/// the radius P2; P5 the cross section (as f_helix1's, P3 and P4 unused).
inline double spiral(const double* a) {
  double x = a[0];
  const double y = a[1], z = a[2];
  double r = std::sqrt(x * x + z * z);
  if (x == 0 && z == 0) x = 0.000001;
  const double th = std::atan2(z, x);
  r = r + a[3] * th / kTwoPi;
  double d = std::fmod(r, a[3]) - a[3] * 0.5;
  if (a[8] == 1) {
    d = std::sqrt(d * d + y * y);
  } else if (a[8] != 0) {
    const double power = 2 / a[8];
    d = std::pow(std::pow(std::abs(d), power) + std::pow(std::abs(y), power), 1. / power);
  } else {
    d = std::max(std::abs(d), std::abs(y));
  }
  r = std::sqrt(x * x + y * y + z * z);
  return -std::min(a[5] - r, a[4] - std::min(d, r));
}

/// f_superellipsoid (68): P0 the east-west exponent e, P1 the north-south
/// one n; positive inside.
inline double superellipsoid(const double* a) {
  const double p = 2 / a[3], n = 1 / a[4];
  return 1 - std::pow(std::pow(std::pow(std::abs(a[0]), p) + std::pow(std::abs(a[1]), p), a[3] * n) +
                          std::pow(std::abs(a[2]), 2 * n),
                      a[4] * .5);
}

/// f_th (69): the angle about the y axis.
inline double th(const double* a) { return std::atan2(a[0], a[2]); }

/// f_torus (70): P0 the major radius, P1 the minor one.
inline double torus(const double* a) {
  const double rho = std::sqrt(a[0] * a[0] + a[2] * a[2]) - a[3];
  return -a[4] + std::sqrt(rho * rho + a[1] * a[1]);
}

}  // namespace vermeer::functions_inc
