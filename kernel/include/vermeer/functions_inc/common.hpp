#pragma once
// What many of functions.inc's internal functions share (POV-Ray 3.7,
// "Internal functions" of functions.inc; the formulas are fnintern.cpp's).
// Every internal function reads its operands as a[0..2] = x, y, z and
// a[3 + i] = the i-th extra parameter, in functions.inc's order.

#include <algorithm>
#include <cmath>

namespace vermeer::functions_inc {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kTwoPi = 6.28318530717958647692;
inline constexpr double kRadiansPerDegree = 0.01745329251994329576;  // POV-Ray's M_PI_180

/// An algebraic surface's "field strength" P0 times its polynomial, kept
/// within [-10, 10] as POV-Ray does so that the isosurface's gradient
/// stays finite far from the surface.
inline double field(double strength, double r) { return std::min(10.0, std::max(strength * r, -10.0)); }

/// A point of a 2-D curve's plane (x, y), optionally made a surface of
/// revolution: the "_2d" functions' last three parameters ("SOR switch,
/// offset, angle"). With the switch > 0 the curve is swept about the y
/// axis: x becomes the distance from it less the offset, and (x, y) is
/// turned by the angle (degrees).
struct PlanePoint {
  double x, y;    ///< the point, swept and turned
  double x2, y2;  ///< their squares
};

inline PlanePoint sor(double x, double y, double z, double on, double offset, double angle_degrees) {
  PlanePoint p{x, y, x * x, y * y};
  if (on > 0) {
    const double r = std::sqrt(p.x2 + z * z) - offset;
    const double th = angle_degrees * kRadiansPerDegree;
    if (th != 0) {
      p.x = r * std::cos(th) - y * std::sin(th);
      p.y = r * std::sin(th) + y * std::cos(th);
    } else {
      p.x = r;
    }
    p.x2 = p.x * p.x;
    p.y2 = p.y * p.y;
  }
  return p;
}

/// The superquadric norm (|u|^(2/e) + |v|^(2/e))^(e/2) of a tube's cross
/// section (f_helix1, f_helix2: "cross section type" e; 1 a circle,
/// 2 a diamond, 0 a square).
inline double cross_section(double u, double v, double e) {
  if (e == 0) return std::max(std::abs(u), std::abs(v));
  const double power = 2.0 / e;
  return std::pow(std::pow(std::abs(u), power) + std::pow(std::abs(v), power), e * 0.5);
}

}  // namespace vermeer::functions_inc
