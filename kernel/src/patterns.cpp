// The value of each pigment pattern at a point in pattern space, as POV-Ray
// 3.7 computes it (documentation "Patterns"; pattern.cpp). Constants that
// decide which side of an edge a point falls on (POV-Ray's EPSILON, the
// brick mortar's fudge, the hexagon grid's factors) are POV-Ray's, so
// edges land where they land there.
#include "cell_patterns.hpp"
#include "noise.hpp"
#include "surface_context.hpp"
#include "pigment.hpp"
#include "tiling.hpp"
#include "warps.hpp"

#include <algorithm>
#include <cmath>

namespace vermeer {
namespace {

constexpr double kEpsilon = 1.0e-10;  // POV-Ray's EPSILON

using description::Pattern;

/// CLIP_DENSITY: 1 at the centre falling to 0 at distance 1, 0 beyond.
double density(double r) {
  if (r < 0.0) return 1.0;
  if (r > 1.0) return 0.0;
  return 1.0 - r;
}

/// The fractional part as POV-Ray's brick takes it: truncation toward
/// zero, then wrapped into [0, 1).
double brick_fraction(double v) {
  double f = v - static_cast<double>(static_cast<long long>(v));
  if (f < 0.0) f += 1.0;
  return f;
}

double checker(const Vec3& p) {
  const long long sum = static_cast<long long>(std::floor(p.x + kEpsilon) + std::floor(p.y + kEpsilon) +
                                               std::floor(p.z + kEpsilon));
  return (sum & 1) ? 1.0 : 0.0;
}

double gradient(const description::Pigment& pg, const Vec3& p) {
  const double r = glm::dot(p, pg.gradient);
  return r > 1.0 ? std::fmod(r, 1.0) : r;
}

/// Three colours tiling the x-z plane in hexagons of unit side, one centred
/// at the origin ("Hexagon"). POV-Ray works in a grid of half-triangles
/// six by six, where the colour of most cells depends only on the cell and
/// the rest are split on their diagonal.
double hexagon(const Vec3& p) {
  constexpr double xfactor = 0.5, zfactor = 0.866025404;  // half a side; the triangle's height
  const double x = std::abs(p.x);
  const double z = p.z < 0.0 ? 5.196152424 - std::abs(p.z) : p.z;  // no mirroring across the x axis
  double xs = x / xfactor, zs = z / zfactor;
  xs -= std::floor(xs / 6.0) * 6.0;
  zs -= std::floor(zs / 6.0) * 6.0;
  const int xm = static_cast<int>(std::floor(xs)) % 6;
  const int zm = static_cast<int>(std::floor(zs)) % 6;
  static constexpr int edge_cells[6] = {0, 1, 1, 2, 2, 0};    // xm 0 or 5, by zm
  static constexpr int middle_cells[6] = {2, 2, 0, 0, 1, 1};  // xm 2 or 3
  static constexpr int below_diagonal[6] = {0, 2, 1, 0, 2, 1};
  static constexpr int above_diagonal[6] = {2, 1, 0, 2, 1, 0};
  switch (xm) {
    case 0: case 5: return edge_cells[zm];
    case 2: case 3: return middle_cells[zm];
    default: {
      double xl = xs - xm;
      const double zl = zs - zm;
      if ((xm + zm) % 2 == 1) xl = 1.0 - xl;  // cells sloping the other way
      if (xl == 0.0) xl = 0.0001;             // POV-Ray's guard
      return (zl / xl) < 1.0 ? below_diagonal[zm] : above_diagonal[zm];
    }
  }
}

/// Bricks of brick_size with mortar between, every other course offset by
/// half a brick in x and z ("Brick"): 0 in the mortar, 1 in a brick.
double brick(const description::Pigment& pg, const Vec3& p) {
  // As POV-Ray's parser stores it: less 2 EPSILON, in single precision (its
  // TPATTERN's Brick.Mortar is an SNGL), so 0.5 stays exactly 0.5 and a face
  // lying on a mortar plane (a box side at a multiple of the brick size less
  // the mortar) falls in the mortar as in POV-Ray.
  const double mortar = static_cast<double>(static_cast<float>(pg.mortar - 2.0 * kEpsilon));
  const double fudge = kEpsilon + mortar;
  const double x = p.x + fudge, y = p.y + fudge, z = p.z + fudge;
  const Vec3& size = pg.brick_size;
  if (brick_fraction(y / size.y) <= mortar / size.y) return 0.0;  // between courses
  const bool odd_course = brick_fraction(y / size.y * 0.5) <= 0.5;
  if (brick_fraction(x / size.x + (odd_course ? 0.0 : 0.5)) <= mortar / size.x) return 0.0;  // ends
  if (brick_fraction(z / size.z + (odd_course ? 0.5 : 0.0)) <= mortar / size.z) return 0.0;  // faces
  return 1.0;
}

double radial(const Vec3& p) {
  if (std::abs(p.x) < 0.001 && std::abs(p.z) < 0.001) return 0.25;
  return 0.25 + (std::atan2(p.x, p.z) + kPi) / (2.0 * kPi);
}

double leopard(const Vec3& p) {
  const double s = (std::sin(p.x) + std::sin(p.y) + std::sin(p.z)) / 3.0;
  return s * s;
}

/// "Quilted": each unit cube's offset from its centre, scaled by a cubic
/// in its length with control points control0 and control1.
double quilted(const description::Pigment& pg, const Vec3& p) {
  Vec3 v = p - glm::floor(p) - Vec3(0.5);
  const double t = glm::length(v);
  const double it = 1.0 - t;
  const double q = (t * t * t + 3.0 * t * it * it * pg.control0 + 3.0 * t * t * it * pg.control1) * 1.154700538;
  v *= q;
  return (std::abs(v.x) + std::abs(v.y) + std::abs(v.z)) / 3.0;
}

double cycloidal(double v) {
  if (v >= 0.0) return std::sin((v - std::floor(v)) * 2.0 * kPi);
  return -std::sin((-(v + std::floor(-v))) * 2.0 * kPi);
}

double turbulence(const description::Pigment& pg, const Vec3& p) {
  return pov_turbulence(p, pg.octaves, pg.omega, pg.lambda, pg.noise_generator);
}

/// The value outside the set (fractal_exterior_color).
double fractal_exterior(const description::Pigment& pg, int i, double a, double b) {
  const double f = pg.exterior_factor;
  const int n = pg.iterations;
  switch (pg.exterior_type) {
    case 0: return f;
    case 1: return static_cast<double>(i) / n;
    case 2: return a * f;
    case 3: return b * f;
    case 4: return a * a * f;
    case 5: return b * b * f;
    case 6: return std::sqrt(a * a + b * b) * f;
    case 7: return static_cast<double>(static_cast<unsigned>(i) % static_cast<unsigned>(f)) / f;
    case 8: return static_cast<double>(static_cast<unsigned>(i) % static_cast<unsigned>(1 + f)) / f;
    default: return 0.0;
  }
}

/// The value inside the set (fractal_interior_color).
double fractal_interior(const description::Pigment& pg, double a, double b, double mindist2) {
  const double f = pg.interior_factor;
  switch (pg.interior_type) {
    case 0: return f;
    case 1: return std::sqrt(mindist2) * f;
    case 2: return a * f;
    case 3: return b * f;
    case 4: return a * a * f;
    case 5: return b * b * f;
    case 6: return a * a + b * b * f;  // sic: POV-Ray scales only b^2
    default: return 0.0;
  }
}

/// (a + bi)^n by the binomial theorem, the signs of i^k folded into the
/// coefficients (juliax_pattern, InitializeBinomialCoefficients).
void complex_power(double a, double b, int n, double& re, double& im) {
  double coeff = 1.0;  // C(n, k), built up as k grows
  re = std::pow(a, n);
  im = 0.0;
  for (int k = 1; k <= n; ++k) {
    coeff = coeff * (n - k + 1) / k;
    const double sign = (k & 2) ? -1.0 : 1.0;
    const double term = sign * coeff * std::pow(a, n - k) * std::pow(b, k);
    if (k % 2 == 0) re += term;
    else im += term;
  }
}

/// "Mandel", "Julia" with `exponent` 2 to 33 (mandel_pattern, mandel3,
/// mandel4, mandelx and the julia forms): z -> z^n + c from z = the point,
/// c the point (mandel) or julia's constant; escaping past |z| = 2.
double fractal(const description::Pigment& pg, const Vec3& p, bool julia) {
  const double x = julia ? pg.julia_c.x : p.x, y = julia ? pg.julia_c.y : p.y;
  double a = p.x, b = p.y, a2 = a * a, b2 = b * b;
  double mindist2 = a2 + b2;
  const int n = pg.iterations;
  const int e = pg.fractal_exponent;
  for (int i = 0; i < n; ++i) {
    if (e == 2) {
      b = 2.0 * a * b + y;
      a = a2 - b2 + x;
    } else if (e == 3) {
      b = 3.0 * a2 * b - b2 * b + y;
      a = a2 * a - 3.0 * a * b2 + x;
    } else if (e == 4) {
      b = 4.0 * (a2 * a * b - a * b2 * b) + y;
      a = a2 * a2 - 6.0 * a2 * b2 + b2 * b2 + x;
    } else {
      double re, im;
      complex_power(a, b, e, re, im);
      a = re + x;
      b = im + y;
    }
    a2 = a * a;
    b2 = b * b;
    const double d2 = a2 + b2;
    if (d2 < mindist2) mindist2 = d2;
    if (d2 > 4.0) return fractal_exterior(pg, i, a, b);
  }
  return fractal_interior(pg, a, b, mindist2);
}

/// "Magnet" 1 and 2, mandel and julia forms (magnet1m_pattern ... magnet2j):
/// Newton-like iterations of the magnetic-model maps, z -> ((z^2 + c - 1) /
/// (2z + c - 2))^2 for type 1 and its cubic counterpart for type 2; the
/// mandel forms start at 0 with c the point, the julia forms at the point.
double magnet(const description::Pigment& pg, const Vec3& p, bool julia) {
  const double cr = julia ? pg.julia_c.x : p.x, ci = julia ? pg.julia_c.y : p.y;
  double a = julia ? p.x : 0.0, b = julia ? p.y : 0.0;
  double a2 = a * a, b2 = b * b;
  double mindist2 = julia ? a2 + b2 : 10000.0;
  const double c1r = cr - 1.0, c2r = cr - 2.0;
  const double c1c2r = c1r * c2r - ci * ci, c1c2i = (c1r + c2r) * ci;
  const int n = pg.iterations;
  for (int i = 0; i < n; ++i) {
    double t1r, t1i, t2r, t2i;
    if (pg.magnet == 1) {
      t1r = a2 - b2 + cr - 1.0;
      t1i = 2.0 * a * b + ci;
      t2r = 2.0 * a + cr - 2.0;
      t2i = 2.0 * b + ci;
    } else {
      t1r = a2 * a - 3.0 * a * b2 + 3.0 * (a * c1r - b * ci) + c1c2r;
      t1i = 3.0 * a2 * b - b2 * b + 3.0 * (a * ci + b * c1r) + c1c2i;
      t2r = 3.0 * (a2 - b2) + 3.0 * (a * c2r - b * ci) + c1c2r + 1.0;
      t2i = 6.0 * a * b + 3.0 * (a * ci + b * c2r) + c1c2i;
    }
    const double t = t2r * t2r + t2i * t2i;
    a = (t1r * t2r + t1i * t2i) / t;
    b = (t1i * t2r - t1r * t2i) / t;
    b2 = b * b;
    b = 2.0 * a * b;
    a = a * a - b2;
    a2 = a * a;
    b2 = b * b;
    const double d2 = a2 + b2;
    if (d2 < mindist2) mindist2 = d2;
    const double am1 = a - 1.0;
    if (d2 > 10000.0 || am1 * am1 + b2 < 1.0 / 10000.0) return fractal_exterior(pg, i, a, b);
  }
  return fractal_interior(pg, a, b, mindist2);
}

/// POV-Ray's Triangle_Wave(): 0 -> 1 -> 0 over each unit.
double triangle_wave(double v) {
  const double offset = v >= 0.0 ? v - std::floor(v) : v + 1.0 + std::floor(std::abs(v));
  return offset >= 0.5 ? 2.0 * (1.0 - offset) : 2.0 * offset;
}

/// "Spiral1" before its wave: the distance from the z axis, z, and the
/// angle about z times the arms over a turn, plus the classic turbulence's
/// x amount of turbulence (pattern.cpp's spiral1_pattern).
double spiral(const description::Pigment& pg, const Vec3& p, bool second) {
  const double turb = pg.turbulent ? pg.turbulence.x * turbulence(pg, p) : 0.0;
  const double rad = std::sqrt(p.x * p.x + p.y * p.y);
  double phi = 0.0;
  if (rad != 0.0) phi = p.x < 0.0 ? 1.5 * kPi - std::asin(p.y / rad) : 0.5 * kPi + std::asin(p.y / rad);
  const double v = p.z + rad + pg.arms * phi / (2.0 * kPi) + turb;
  // "Spiral2": two spirals turning opposite ways.
  return second ? triangle_wave(rad) + triangle_wave(v) : v;
}

/// "Granite": six octaves of folded noise at 4 times the scale.
double granite(const description::Pigment& pg, const Vec3& p) {
  double value = 0.0, freq = 1.0;
  for (int i = 0; i < 6; ++i, freq *= 2.0) {
    const double n = pov_noise(p * 4.0 * freq, pg.noise_generator);
    const double t = pg.noise_generator == 1 ? std::abs(0.5 - n) : std::min(0.5, std::abs(1.0 - 2.0 * n));
    value += t / freq;
  }
  return value;
}

/// "Marble": x, plus turbulence (scaled by its x amount) when given.
double marble(const description::Pigment& pg, const Vec3& p) {
  return p.x + (pg.turbulent ? pg.turbulence.x * turbulence(pg, p) : 0.0);
}

/// "Wood": rings about the z axis, their x and y bent by turbulence.
double wood(const description::Pigment& pg, const Vec3& p) {
  double x = 0.0, y = 0.0;
  if (pg.turbulent) {
    const Vec3 d = pov_dturbulence(p, pg.octaves, pg.omega, pg.lambda);
    x = cycloidal((p.x + d.x) * pg.turbulence.x);
    y = cycloidal((p.y + d.y) * pg.turbulence.y);
  }
  x += p.x;
  y += p.y;
  return std::sqrt(x * x + y * y);
}

/// "Agate": a sine of turbulence (always on, scaled by agate_turb) and z.
double agate(const description::Pigment& pg, const Vec3& p) {
  const double t = pg.agate_turb * turbulence(pg, p);
  const double n = 0.5 * (cycloidal(1.3 * t + 1.1 * p.z) + 1.0);
  if (n < 0.0) return 0.0;
  return std::pow(std::min(1.0, n), 0.77);
}

/// "Wrinkles" as a value: ten octaves of noise, each twice as fine and
/// half as strong; generator 2's noise is widened and clipped first
/// (pattern.cpp's wrinkles_pattern).
double wrinkles(const description::Pigment& pg, const Vec3& p) {
  auto octave = [&](const Vec3& q) {
    const double n = pov_noise(q, pg.noise_generator);
    return pg.noise_generator > 1 ? std::clamp(n * 2.0 - 0.5, 0.0, 1.0) : n;
  };
  double value = octave(p), lambda = 2.0, omega = 0.5;
  for (int i = 1; i < 10; ++i, lambda *= 2.0, omega *= 0.5) value += omega * octave(p * lambda);
  return value / 2.0;
}

/// "Ripples" as a value: concentric sines about each wave source. The
/// pattern applies frequency and phase itself, and Evaluate_TPat once more.
double ripples(const description::Pigment& pg, const Vec3& p) {
  const WaveSources& w = wave_sources(pg.number_of_waves);
  double sum = 0.0;
  for (const Vec3& c : w.centres) {
    double length = glm::length(p - c);
    if (length == 0.0) length = 1.0;
    sum += cycloidal(length * pg.frequency + pg.phase);
  }
  return 0.5 * (1.0 + sum / static_cast<double>(w.centres.size()));
}

/// "Waves": as ripples, each source with its own frequency and weight.
double waves(const description::Pigment& pg, const Vec3& p) {
  const WaveSources& w = wave_sources(pg.number_of_waves);
  double sum = 0.0;
  for (size_t i = 0; i < w.centres.size(); ++i) {
    double length = glm::length(p - w.centres[i]);
    if (length == 0.0) length = 1.0;
    sum += cycloidal(length * pg.frequency * w.frequencies[i] + pg.phase) / w.frequencies[i];
  }
  return 0.2 * (2.5 + sum / static_cast<double>(w.centres.size()));
}

}  // namespace

Vec3 warp_pattern_point(const description::Pigment& pg, const Vec3& pattern_point) {
  // Warp blocks first, the last written first (Warp_EPoint walks them from
  // the newest); the classic turbulence, always innermost, then displaces
  // the point in pattern space. Marble and wood apply theirs themselves.
  const Vec3 point = pg.warps.empty() ? pattern_point : apply_warps(pg.warps, pattern_point);
  if (pg.turbulent && pg.pattern != Pattern::Marble && pg.pattern != Pattern::Wood &&
      (pg.turbulence.x != 0.0 || pg.turbulence.y != 0.0 || pg.turbulence.z != 0.0))
    return point + pov_dturbulence(point, pg.octaves, pg.omega, pg.lambda) * pg.turbulence;
  return point;
}

/// POV-Ray's slope_pattern: the shading normal's angle to the direction
/// (asin of their dot product, mapped from -90..90 degrees to 0..1), or to
/// the way towards a point, rescaled to its low..high range; mixed by
/// weight with the altitude, the point's height along the altitude
/// direction rescaled to its range; wrapped into [0, 1), an exact 1 kept
/// just below 1 (so it does not wrap to the map's start). The normal is
/// the world-space one, which the pattern's transforms do not turn; the
/// altitude is measured in pattern space.
static double slope(const description::SlopePattern& s, const Vec3& p) {
  const SurfaceContext& surface = surface_context();
  if (!surface.present) return 0.0;
  double along;
  if (s.point_at) {
    const Vec3 towards = s.direction - surface.point;
    const double len = glm::length(towards);
    along = len > 0.0 ? glm::dot(surface.normal, towards / len) : 0.0;
  } else {
    along = glm::dot(surface.normal, s.direction);
  }
  double value = (std::asin(std::clamp(along, -1.0, 1.0)) / kPi * 2.0 + 1.0) * 0.5;
  if (s.width != 0.0) value = (value - s.low) / s.width;
  if (s.altitude_weight == 0.0) {
    if (value == 1.0) return 1.0 - kEpsilon;
    return value < 0.0 ? 1.0 + std::fmod(value, 1.0) : std::fmod(value, 1.0);
  }
  double height = glm::dot(p, s.altitude);
  if (s.altitude_width != 0.0) height = (height - s.altitude_low) / s.altitude_width;
  const double v = s.slope_weight * value + s.altitude_weight * height;
  if (v - 1.0 < kEpsilon && v >= 1.0) return v - kEpsilon;
  return v < 0.0 ? 1.0 + std::fmod(v, 1.0) : std::fmod(v, 1.0);
}

double pattern_value(const description::Pigment& pg, const Vec3& point) {
  return warped_pattern_value(pg, warp_pattern_point(pg, point));
}

double warped_pattern_value(const description::Pigment& pg, const Vec3& p) {
  switch (pg.pattern) {
    case Pattern::Plain: return 0.0;
    case Pattern::Checker: return checker(p);
    case Pattern::Gradient: return gradient(pg, p);
    case Pattern::Hexagon: return hexagon(p);
    case Pattern::Brick: return brick(pg, p);
    case Pattern::Radial: return radial(p);
    case Pattern::Onion: return std::fmod(glm::length(p), 1.0);
    case Pattern::Spherical: return density(glm::length(p));
    case Pattern::Cylindrical: return density(std::sqrt(p.x * p.x + p.z * p.z));
    case Pattern::Planar: return density(std::abs(p.y));
    case Pattern::Boxed: return density(std::max(std::abs(p.x), std::max(std::abs(p.y), std::abs(p.z))));
    case Pattern::Leopard: return leopard(p);
    case Pattern::Quilted: return quilted(pg, p);
    case Pattern::Bozo: case Pattern::Spotted: case Pattern::Bumps: return pov_noise(p, pg.noise_generator);
    case Pattern::Granite: return granite(pg, p);
    case Pattern::Marble: return marble(pg, p);
    case Pattern::Wood: return wood(pg, p);
    case Pattern::Agate: return agate(pg, p);
    case Pattern::Dents: {
      const double n = pov_noise(p, pg.noise_generator);
      return n * n * n;
    }
    case Pattern::Wrinkles: return wrinkles(pg, p);
    case Pattern::Ripples: return ripples(pg, p);
    case Pattern::Waves: return waves(pg, p);
    case Pattern::Crackle: return crackle_value(pg, p);
    case Pattern::Cells: return cells_value(p);
    case Pattern::Spiral1: return spiral(pg, p, false);
    case Pattern::Spiral2: return spiral(pg, p, true);
    case Pattern::ImageMap: return 0.0;
    case Pattern::Function: {
      // function_pattern: values above 1 wrap; below 0 the wave's modulus does.
      const double v = pg.function ? (*pg.function)(p.x, p.y, p.z) : 0.0;
      return v > 1.0 ? std::fmod(v, 1.0) : v;
    }
    case Pattern::Mandel: return pg.magnet ? magnet(pg, p, false) : fractal(pg, p, false);
    case Pattern::Julia: return pg.magnet ? magnet(pg, p, true) : fractal(pg, p, true);
    case Pattern::Average: return 0.0;  // its map's entries are averaged, not picked  // a colour, not a value (PatternedPigment::at)
    case Pattern::Slope: return slope(pg.slope, p);
    case Pattern::Tiling: return tiling_value(pg.tiling, p);
  }
  return 0.0;
}

}  // namespace vermeer
