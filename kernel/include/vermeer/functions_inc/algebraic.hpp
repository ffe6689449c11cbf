#pragma once
// functions.inc's algebraic surfaces (POV-Ray 3.7, "Internal functions":
// f_bicorn ... f_witch_of_agnesi_2d): a polynomial in x, y, z, negated
// where POV-Ray negates it so that the inside is positive, times the
// "field strength" P0 and kept within [-10, 10] (common.hpp's field()).
// The polynomials are fnintern.cpp's, term for term, so that values agree
// with POV-Ray's to the last digits; where POV-Ray's C divides integers
// (f_enneper's 2/3, 1/4, 8/9, 2/9, all 0) the surface it draws has those
// terms dropped, and so does ours. Operands: common.hpp.

#include <vermeer/functions_inc/common.hpp>

#include <cmath>

namespace vermeer::functions_inc {

/// f_algbr_cyl1..4 (0-3): algebraic cylinders over a 2-D curve of (x, y),
/// optionally revolved (P2..P4, sor()), kept within +-P1 instead of 10.
inline double algbr_cyl1(const double* a) {
  PlanePoint p = sor(a[0], a[1], a[2], a[5], a[6], a[7]);
  p.x = std::abs(p.x);
  const double r = -(p.x2 * p.x - p.x2 + p.y2);
  return -std::min(a[4], std::max(a[3] * r, -a[4]));
}
inline double algbr_cyl2(const double* a) {
  const PlanePoint p = sor(a[0], a[1], a[2], a[5], a[6], a[7]);
  const double r = -(2 * p.x2 * p.x2 - 3 * p.x2 * p.y + p.y2 - 2 * p.y2 * p.y + p.y2 * p.y2);
  return std::min(a[4], std::max(a[3] * r, -a[4]));
}
inline double algbr_cyl3(const double* a) {
  const PlanePoint p = sor(a[0], a[1], a[2], a[5], a[6], a[7]);
  const double r = -(p.x2 * p.x2 + p.x2 * p.y2 - 2 * p.x2 * p.y - p.x * p.y2 + p.y2);
  return std::min(a[4], std::max(a[3] * r, -a[4]));
}
inline double algbr_cyl4(const double* a) {
  const PlanePoint p = sor(a[0], a[1], a[2], a[5], a[6], a[7]);
  const double r = -(p.x2 * p.x2 + p.y2 * p.y2 + 2 * p.x2 * p.y2 + 3 * p.x2 * p.y - p.y2 * p.y);
  return std::min(a[4], std::max(a[3] * r, -a[4]));
}

/// f_bicorn (4): P1 the scale.
inline double bicorn(const double* a) {
  const double x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2];
  const double s2 = a[4] * a[4];
  const double q = x2 + z2 + 2 * a[4] * a[1] - s2;
  return field(a[3], y2 * (s2 - (x2 + z2)) - q * q);
}

/// f_bifolia (5): P1 the scale.
inline double bifolia(const double* a) {
  const double x2 = a[0] * a[0], z2 = a[2] * a[2];
  const double s = x2 + a[1] * a[1] + z2;
  return field(a[3], -(s * s - a[4] * (x2 + z2) * a[1]));
}

/// f_boy_surface (8): P1 the scale.
inline double boy_surface(const double* a) {
  const double x = a[0], y = a[1], z = a[2];
  const double x2 = x * x, y2 = y * y, z2 = z * z;
  const double w = 1 - z, rho = x2 + y2;
  const double r2 = std::sqrt(2.0);
  const double r =
      a[4] * (64 * w * w * w * z2 * z - 48 * w * w * z2 * (3 * x2 + 3 * y2 + 2 * z2) +
              12 * w * z * (27 * rho * rho - 24 * z2 * rho + 36 * r2 * y * z * (y2 - 3 * x2) + 4 * z2 * z2) +
              (9 * x2 + 9 * y2 - 2 * z2) * (-81 * rho * rho - 72 * z2 * rho + 108 * r2 * x * z * (x2 - 3 * y2) + 4 * z2 * z2));
  return field(a[3], r);
}

/// f_crossed_trough (11).
inline double crossed_trough(const double* a) { return field(a[3], a[0] * a[0] * a[2] * a[2] - a[1]); }

/// f_cubic_saddle (12).
inline double cubic_saddle(const double* a) {
  return field(a[3], -(a[0] * a[0] * a[0] - a[1] * a[1] * a[1] - a[2]));
}

/// f_cushion (13) and f_odd (43): the same polynomial (functions.inc has
/// both names; fnintern.cpp orders one product differently).
inline double cushion(const double* a) {
  const double x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2], z = a[2];
  return field(a[3], z2 * x2 - z2 * z2 - 2 * z * x2 + 2 * z2 * z + x2 - z2 - (x2 - z) * (x2 - z) - y2 * y2 -
                         2 * x2 * y2 - y2 * z2 + 2 * y2 * z + y2);
}
inline double odd(const double* a) {
  const double x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2], z = a[2];
  return field(a[3], z2 * x2 - z2 * z2 - 2 * z * x2 + 2 * z2 * z + x2 - z2 - (x2 - z) * (x2 - z) - y2 * y2 -
                         2 * y2 * x2 - y2 * z2 + 2 * y2 * z + y2);
}

/// f_devils_curve (14).
inline double devils_curve(const double* a) {
  const double x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2];
  return field(a[3], -(x2 * x2 + 2 * x2 * z2 - 0.36 * x2 - y2 * y2 + 0.25 * y2 + z2 * z2));
}

/// f_devils_curve_2d (15): P1, P2 the x and y factors; P3..P5 sor().
inline double devils_curve_2d(const double* a) {
  const PlanePoint p = sor(a[0], a[1], a[2], a[6], a[7], a[8]);
  return field(a[3], -(p.x2 * (p.x2 - a[4] * a[4]) - p.y2 * (p.y2 - a[5] * a[5])));
}

/// f_dupin_cyclid (16): P1, P2 the torus's radii, P3, P4 its displacement
/// in x and y, P5 the radius of inversion.
inline double dupin_cyclid(const double* a) {
  const double x = a[0], y = a[1], z = a[2];
  const double x2 = x * x, y2 = y * y, z2 = z * z;
  const double major = a[4], minor = a[5], dx = a[6], dy = a[7], inversion = a[8];
  const double k = inversion * inversion;
  const double minor2 = minor * minor, dy2 = dy * dy;
  const double q1 = minor2 - dy2 - (dx + major) * (dx + major);
  const double q2 = minor2 - dy2 - (dx - major) * (dx - major);
  const double dx2 = dx * dx, major2 = major * major;
  const double r =
      -(q1 * q2 * (x2 * x2 + y2 * y2 + z2 * z2) + 2 * (q1 * q2 * (x2 * y2 + x2 * z2 + y2 * z2)) +
        2 * k * ((-dy2 - dx2 + minor2 + major2) * (2 * x * dx + 2 * y * dy - k) - 4 * dy * minor2 * y) *
            (x2 + y2 + z2) +
        4 * k * k * (dx * x + dy * y) * (-k + dy * y + dx * x) + 4 * k * k * major2 * y2 + k * k * k * k);
  return field(a[3], r);
}

/// f_enneper (18): z is taken as 0.2 where |z| < 0.2, after its square.
inline double enneper(const double* a) {
  const double x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2];
  const double z = std::abs(a[2]) < 0.2 ? 0.2 : a[2];
  const double u = (y2 - x2) / (2 * z) + 2 * z2 / 9;
  const double v = (y2 - x2) / (4 * z);
  return field(a[3], -(u * u * u - 6 * v * v));
}

/// f_folium_surface (20): P1 the neck width, P2 the divergence.
inline double folium_surface(const double* a) {
  const double x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2];
  return field(a[3], (y2 + z2) * (1 + (a[5] - 4 * a[4]) * a[0]) + x2 * (1 + a[5]));
}

/// f_folium_surface_2d (21): P1, P2 as f_folium_surface's; P3..P5 sor().
inline double folium_surface_2d(const double* a) {
  const PlanePoint p = sor(a[0], a[1], a[2], a[6], a[7], a[8]);
  return field(a[3], -(p.y2 * (1 + (a[5] - 4 * a[4]) * p.x) + p.x2 * (1 + a[5])));
}

/// f_glob (22).
inline double glob(const double* a) {
  const double x2 = a[0] * a[0];
  return field(a[3], 0.5 * x2 * x2 * a[0] + 0.5 * x2 * x2 - (a[1] * a[1] + a[2] * a[2]));
}

/// f_heart (23).
inline double heart(const double* a) {
  const double x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2], z = a[2];
  const double s = 2 * x2 + y2 + z2 - 1;
  return field(a[3], -(s * s * s - 0.1 * x2 * z2 * z - y2 * z2 * z));
}

/// f_hunt_surface (30).
inline double hunt_surface(const double* a) {
  const double x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2];
  const double s = x2 + y2 + z2 - 13, t = 3 * x2 + y2 - 4 * z2 - 12;
  return field(a[3], -(4 * s * s * s + 27 * t * t));
}

/// f_hyperbolic_torus (31): P1 the major radius, P2 the minor one.
inline double hyperbolic_torus(const double* a) {
  const double x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2];
  const double m = a[4] * a[4], n = a[5] * a[5];
  return field(a[3], -(x2 * x2 + 2 * x2 * y2 - 2 * x2 * z2 - 2 * (m + n) * x2 + y2 * y2 - 2 * y2 * z2 +
                       2 * (m - n) * y2 + z2 * z2 + 2 * (m + n) * z2 + (m - n) * (m - n)));
}

/// f_kampyle_of_eudoxus (33): P1 the dimple, P2 the closeness.
inline double kampyle_of_eudoxus(const double* a) {
  const double x2 = a[0] * a[0];
  return field(a[3], -((a[1] * a[1] + a[2] * a[2]) - a[5] * a[5] * x2 * x2 + a[5] * a[5] * a[4] * a[4] * x2));
}

/// f_kampyle_of_eudoxus_2d (34): as f_kampyle_of_eudoxus; POV-Ray's last
/// term has P1 * P2 where the 3-D one has P1^2, kept.
inline double kampyle_of_eudoxus_2d(const double* a) {
  const PlanePoint p = sor(a[0], a[1], a[2], a[6], a[7], a[8]);
  return field(a[3], -(p.y2 - a[5] * a[5] * p.x2 * p.x2 + a[5] * a[5] * a[4] * a[5] * p.x2));
}

/// f_klein_bottle (35).
inline double klein_bottle(const double* a) {
  const double x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2], y = a[1];
  const double minus = x2 + y2 + z2 - 2 * y - 1;
  return field(a[3], -((x2 + y2 + z2 + 2 * y - 1) * (minus * minus - 8 * z2) + 16 * a[0] * a[2] * minus));
}

/// f_kummer_surface_v1 (36).
inline double kummer_surface_v1(const double* a) {
  const double x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2];
  return field(a[3], -(x2 * x2 + y2 * y2 + z2 * z2 - x2 - y2 - z2 - x2 * y2 - x2 * z2 - y2 * z2 + 1));
}

/// f_kummer_surface_v2 (37): P1 the rod width, P2 the divergence, P3 the
/// rods' length.
inline double kummer_surface_v2(const double* a) {
  const double x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2];
  return field(a[3], -(x2 * x2 + y2 * y2 + z2 * z2 + a[4] * (x2 + y2 + z2) + a[5] * (x2 * y2 + x2 * z2 + y2 * z2) +
                       a[6] * a[0] * a[1] * a[2] - 1));
}

/// f_lemniscate_of_gerono (38).
inline double lemniscate_of_gerono(const double* a) {
  const double x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2];
  return field(a[3], -(x2 * x2 - x2 + y2 + z2));
}

/// f_lemniscate_of_gerono_2d (39): P1 the size, P2 the width; P3..P5 sor().
inline double lemniscate_of_gerono_2d(const double* a) {
  const PlanePoint p = sor(a[0], a[1], a[2], a[6], a[7], a[8]);
  return field(a[3], -(p.y2 - a[5] * a[5] * a[4] * a[4] * p.x2 + a[5] * a[5] * p.x2 * p.x2));
}

/// f_mitre (41).
inline double mitre(const double* a) {
  const double x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2];
  return field(a[3], -(4 * x2 * (x2 + y2 + z2) - y2 * (1 - y2 - z2)));
}

/// f_nodal_cubic (42).
inline double nodal_cubic(const double* a) {
  const double y = a[1], z = a[2];
  return field(a[3], -(y * y * y + z * z * z - 6 * y * z));
}

/// f_ovals_of_cassini (44): P1 the major radius, P2 the filling, P3 the
/// thickness.
inline double ovals_of_cassini(const double* a) {
  const double x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2];
  const double s = x2 + y2 + z2 + a[4] * a[4];
  return field(a[3], -(s * s - a[6] * a[4] * a[4] * (x2 + z2) - a[5] * a[5]));
}

/// f_paraboloid (45).
inline double paraboloid(const double* a) { return field(a[3], -(a[0] * a[0] - a[1] + a[2] * a[2])); }

/// f_parabolic_torus (46): P1 the major radius, P2 the minor one.
inline double parabolic_torus(const double* a) {
  const double x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2], z = a[2];
  const double m = a[4] * a[4], n = a[5] * a[5];
  return field(a[3], -(x2 * x2 + 2 * x2 * y2 - 2 * x2 * z - (m + n) * x2 + y2 * y2 - 2 * y2 * z + (m - n) * y2 + z2 +
                       (m + n) * z + (m - n) * (m - n)));
}

/// f_pillow (48).
inline double pillow(const double* a) {
  const double x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2];
  return field(a[3], x2 * x2 + y2 * y2 + z2 * z2 - (x2 + y2 + z2));
}

/// f_piriform (49): POV-Ray negates the clamped value once more.
inline double piriform(const double* a) {
  const double x2 = a[0] * a[0];
  return -field(a[3], -((x2 * x2 - x2 * a[0]) + a[1] * a[1] + a[2] * a[2]));
}

/// f_piriform_2d (50): P1, P2 the cubic and quartic factors, P3 the y
/// scale; P4..P6 sor().
inline double piriform_2d(const double* a) {
  const PlanePoint p = sor(a[0], a[1], a[2], a[7], a[8], a[9]);
  return field(a[3], -(p.y * p.y - a[4] * a[6] * a[6] * p.x2 * p.x - a[5] * a[6] * a[6] * p.x2 * p.x2));
}

/// f_quartic_paraboloid (54).
inline double quartic_paraboloid(const double* a) {
  const double x2 = a[0] * a[0], z2 = a[2] * a[2];
  return field(a[3], -(x2 * x2 + z2 * z2 - a[1]));
}

/// f_quartic_saddle (55).
inline double quartic_saddle(const double* a) {
  const double x2 = a[0] * a[0], z2 = a[2] * a[2];
  return field(a[3], -(x2 * x2 - z2 * z2 - a[1]));
}

/// f_quartic_cylinder (56): P1 the diameter of the potato, P2 the
/// bulge.
inline double quartic_cylinder(const double* a) {
  const double x2 = a[0] * a[0], z2 = a[2] * a[2];
  return field(a[3], -((x2 + z2) * a[1] * a[1] + a[5] * a[5] * (x2 + z2) - a[5] * a[5] * a[4] * a[4]));
}

/// f_steiners_roman (65).
inline double steiners_roman(const double* a) {
  const double x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2];
  return field(a[3], -(x2 * y2 + x2 * z2 + y2 * z2 + a[0] * a[1] * a[2]));
}

/// f_strophoid (66): P1 the size of the bulb, P2 its sharpness, P3 the
/// flatness of the tail.
inline double strophoid(const double* a) {
  const double x2 = a[0] * a[0];
  const double k = a[6] * a[6];
  return field(a[3], -((a[5] - a[0]) * (a[1] * a[1] + a[2] * a[2]) - k * a[4] * x2 - k * x2 * a[0]));
}

/// f_strophoid_2d (67): as f_strophoid; P4..P6 sor().
inline double strophoid_2d(const double* a) {
  const PlanePoint p = sor(a[0], a[1], a[2], a[7], a[8], a[9]);
  const double k = a[6] * a[6];
  return field(a[3], -((a[5] - p.x) * p.y2 - k * a[4] * p.x2 - k * p.x2 * p.x));
}

/// f_torus2 (71): P1 the major radius, P2 the minor one, as a quartic.
inline double torus2(const double* a) {
  const double x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2];
  const double m = a[4] * a[4], n = a[5] * a[5];
  return field(a[3], -(x2 * x2 + y2 * y2 + z2 * z2 + 2 * x2 * y2 + 2 * x2 * z2 + 2 * y2 * z2 - 2 * (m + n) * x2 +
                       2 * (m - n) * y2 - 2 * (m + n) * z2 + (m - n) * (m - n)));
}

/// f_torus_gumdrop (72).
inline double torus_gumdrop(const double* a) {
  const double x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2];
  return field(a[3], -(4 * (x2 * x2 + (y2 + z2) * (y2 + z2)) + 17 * x2 * (y2 + z2) - 20 * (x2 + y2 + z2) + 17));
}

/// f_umbrella (73).
inline double umbrella(const double* a) { return field(a[3], -(a[0] * a[0] - a[1] * a[2] * a[2])); }

/// f_witch_of_agnesi (74): P1 the width of the peak.
inline double witch_of_agnesi(const double* a) {
  return field(a[3], -(a[4] * (a[1] - 1) + (a[0] * a[0] + a[2] * a[2]) * a[1]));
}

/// f_witch_of_agnesi_2d (75): P1 the width, P2 the height; P3..P5 sor().
inline double witch_of_agnesi_2d(const double* a) {
  const PlanePoint p = sor(a[0], a[1], a[2], a[6], a[7], a[8]);
  return field(a[3], -(a[4] * a[4] * p.y + p.x2 * p.y - a[5]));
}

}  // namespace vermeer::functions_inc
