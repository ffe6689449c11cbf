#pragma once
// POV-Ray 3.7's lattice noise ("Noise Generators"; texture.cpp: Noise,
// DNoise, Turbulence, DTurbulence; generator 3 is solid_noise.hpp's),
// header-only so that everything that evaluates noise shares one
// implementation: the kernel's patterns, warps
// and fog, a plugin's compiled function (functions.inc's f_noise3d), and
// the language's vturbulence() while a scene is parsed.
//
// Each lattice point hashes, through a 4096-entry permutation, to one of
// 256 records of a table of random values; the noise interpolates the
// records' linear functions with the s-curve 3t^2 - 2t^3. Matching
// POV-Ray's pictures needs its permutation, which we rebuild with its
// generator (a linear congruential shuffle), and its random values, which
// are data (RTable in texture.cpp: its 267 numbers are listed below; the
// values between them are half the one before, as POV-Ray's
// Initialize_Noise sets).

#include <vermeer/math.hpp>
#include <vermeer/solid_noise.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace vermeer {

/// Scalar noise in [0, 1]; generator 1 is POV-Ray's original range,
/// 3 its Perlin-style gradient noise (solid_noise.hpp), any other (2,
/// 3.7's default) its range-corrected lattice noise.
inline double pov_noise(const Vec3& p, int generator);

/// POV-Ray's Hash3d: the noise table's hash of three integers (each taken
/// modulo 4096), a value in [0, 4096).
inline int pov_hash3d(int a, int b, int c);

/// Vector-valued noise (POV-Ray's DNoise), components roughly in [-1, 1].
inline Vec3 pov_dnoise(const Vec3& p);

/// Octaves of scalar noise, each `lambda` times finer and `omega` times
/// weaker (POV-Ray's Turbulence).
inline double pov_turbulence(const Vec3& p, int octaves, double omega, double lambda, int generator);

/// Octaves of vector noise (POV-Ray's DTurbulence): the displacement of
/// the turbulence warp, and vturbulence().
inline Vec3 pov_dturbulence(const Vec3& p, int octaves, double omega, double lambda);

// ---------------------------------------------------------------- implementation

namespace noise_detail {

inline constexpr double kEpsilon = 1.0e-10;  // POV-Ray's EPSILON
inline constexpr int kMin = -10000;          // POV-Ray's MINX: keeps lattice indices positive

inline constexpr double kRandomValues[267] = {
    -1, 0.604974, -0.937102, 0.414115, 0.576226, -0.0161593, 0.432334, 0.103685,
    0.590539, 0.0286412, 0.46981, -0.84622, -0.0734112, -0.304097, -0.40206, -0.210132,
    -0.919127, 0.652033, -0.83151, -0.183948, -0.671107, 0.852476, 0.043595, -0.404532,
    0.75494, -0.335653, 0.618433, 0.605707, 0.708583, -0.477195, 0.899474, 0.490623,
    0.221729, -0.400381, -0.853727, -0.932586, 0.659113, 0.961303, 0.325948, -0.750851,
    0.842466, 0.734401, -0.649866, 0.394491, -0.466056, -0.434073, 0.109026, 0.0847028,
    -0.738857, 0.241505, 0.16228, -0.71426, -0.883665, -0.150408, -0.90396, -0.686549,
    -0.785214, 0.488548, 0.0246433, 0.142473, -0.602136, 0.375845, -0.00779736, 0.498955,
    -0.268147, 0.856382, -0.386007, -0.596094, -0.867735, -0.570977, -0.914366, 0.28896,
    0.672206, -0.233783, 0.94815, 0.895262, 0.343252, -0.173388, -0.767971, -0.314748,
    0.824308, -0.342092, 0.721431, -0.24004, -0.63653, 0.553277, 0.376272, 0.158984,
    -0.452659, 0.396323, -0.420676, -0.454154, 0.122179, 0.295857, 0.0664225, -0.202075,
    -0.724788, 0.453513, 0.224567, -0.908812, 0.176349, -0.320516, -0.697139, 0.742702,
    -0.900786, 0.471489, -0.133532, 0.119127, -0.889769, -0.23183, -0.669673, -0.046891,
    -0.803433, -0.966735, 0.475578, -0.652644, 0.0112459, -0.730007, 0.128283, 0.145647,
    -0.619318, 0.272023, 0.392966, 0.646418, -0.0207675, -0.315908, 0.480797, 0.535668,
    -0.250172, -0.83093, -0.653773, -0.443809, 0.119982, -0.897642, 0.89453, 0.165789,
    0.633875, -0.886839, 0.930877, -0.537194, 0.587732, 0.722011, -0.209461, -0.0424659,
    -0.814267, -0.919432, 0.280262, -0.66302, -0.558099, -0.537469, -0.598779, 0.929656,
    -0.170794, -0.537163, 0.312581, 0.959442, 0.722652, 0.499931, 0.175616, -0.534874,
    -0.685115, 0.444999, 0.17171, 0.108202, -0.768704, -0.463828, 0.254231, 0.546014,
    0.869474, 0.875212, -0.944427, 0.130724, -0.110185, 0.312184, -0.33138, -0.629206,
    0.0606546, 0.722866, -0.0979477, 0.821561, 0.0931258, -0.972808, 0.0318151, -0.867033,
    -0.387228, 0.280995, -0.218189, -0.539178, -0.427359, -0.602075, 0.311971, 0.277974,
    0.773159, 0.592493, -0.0331884, -0.630854, -0.269947, 0.339132, 0.581079, 0.209461,
    -0.317433, -0.284993, 0.181323, 0.341634, 0.804959, -0.229572, -0.758907, -0.336721,
    0.605463, -0.991272, -0.0188754, -0.300191, 0.368307, -0.176135, -0.3832, -0.749569,
    0.62356, -0.573938, 0.278309, -0.971313, 0.839994, -0.830686, 0.439078, 0.66128,
    0.694514, 0.0565042, 0.54342, -0.438804, -0.0228428, -0.687068, 0.857267, 0.301991,
    -0.494255, -0.941039, 0.775509, 0.410575, -0.362081, -0.671534, -0.348379, 0.932433,
    0.886442, 0.868681, -0.225666, -0.062211, -0.0976425, -0.641444, -0.848112, 0.724697,
    0.473503, 0.998749, 0.174701, 0.559625, -0.029099, -0.337392, -0.958129, -0.659785,
    0.236042, -0.246937, 0.659449, -0.027512, 0.821897, -0.226215, 0.0181735, 0.500481,
    -0.420127, -0.427878, 0.566186,
};

struct Tables {
  std::array<std::uint16_t, 8192> hash{};
  std::array<double, 534> r{};
  Tables() {
    // InitTextureTable: shuffle 0..4095 with POV-Ray's generator
    // x' = x * 1812433253 + 12345 (32-bit), index (x >> 16) & 0x7FFF mod 4096.
    for (int i = 0; i < 4096; ++i) hash[static_cast<std::size_t>(i)] = static_cast<std::uint16_t>(i);
    std::uint32_t next = 0;
    for (int i = 4095; i >= 0; --i) {
      next = next * 1812433253u + 12345u;
      const int j = static_cast<int>((static_cast<std::int32_t>(next) >> 16) & 0x7FFF) % 4096;
      std::swap(hash[static_cast<std::size_t>(i)], hash[static_cast<std::size_t>(j)]);
    }
    for (int i = 0; i < 4096; ++i) hash[static_cast<std::size_t>(4096 + i)] = hash[static_cast<std::size_t>(i)];
    for (int i = 0; i < 267; ++i) {
      r[static_cast<std::size_t>(2 * i)] = kRandomValues[i];
      r[static_cast<std::size_t>(2 * i + 1)] = kRandomValues[i] * 0.5;
    }
  }
};

/// Built once (thread-safe), on first use.
inline const Tables& tables() {
  static const Tables t;
  return t;
}

/// The lattice cell of one coordinate (POV-Ray's "JB fix for the range
/// problem"): the index into the tables and the offset within the cell.
inline void cell(double v, int& index, double& offset) {
  const int tmp = v >= 0 ? static_cast<int>(v) : static_cast<int>(v - (1 - kEpsilon));
  index = (tmp - kMin) & 0xFFF;
  offset = v - tmp;
}

inline double scurve(double t) { return t * t * (3.0 - 2.0 * t); }

struct Lattice {
  double fx, fy, fz;          ///< offsets in the cell
  double sx, sy, sz;          ///< their s-curves
  int h00, h10, h01, h11;     ///< hashes of the cell's four (x, y) columns
  int iz;
  explicit Lattice(const Vec3& p) {
    int ix, iy;
    cell(p.x, ix, fx);
    cell(p.y, iy, fy);
    cell(p.z, iz, fz);
    sx = scurve(fx); sy = scurve(fy); sz = scurve(fz);
    const auto& h = tables().hash;
    auto hash2 = [&](int a, int b) {
      return static_cast<int>(h[static_cast<std::size_t>(h[static_cast<std::size_t>(a)] ^ b)]);
    };
    h00 = hash2(ix, iy);
    h10 = hash2(ix + 1, iy);
    h01 = hash2(ix, iy + 1);
    h11 = hash2(ix + 1, iy + 1);
  }
  /// The record of the table for a column hash and a z index.
  const double* record(int column, int z) const {
    return &tables().r[static_cast<std::size_t>((tables().hash[static_cast<std::size_t>(column ^ z)] & 0xFF) * 2)];
  }
};

/// One corner's weighted linear function (POV-Ray's INCRSUMP).
inline double corner(const double* m, double weight, double x, double y, double z) {
  return weight * (m[1] + m[2] * x + m[4] * y + m[6] * z);
}

}  // namespace noise_detail

inline int pov_hash3d(int a, int b, int c) {
  const auto& h = noise_detail::tables().hash;
  return h[static_cast<std::size_t>(
      h[static_cast<std::size_t>(h[static_cast<std::size_t>(a & 0xFFF)] ^ (b & 0xFFF))] ^ (c & 0xFFF))];
}

inline double pov_noise(const Vec3& p, int generator) {
  if (generator == 3) return pov_solid_noise(p);
  using noise_detail::corner;
  const noise_detail::Lattice l(p);
  const double tx = 1 - l.sx, ty = 1 - l.sy, tz = 1 - l.sz;
  const double gx = l.fx - 1, gy = l.fy - 1, gz = l.fz - 1;
  double sum = corner(l.record(l.h00, l.iz), tx * ty * tz, l.fx, l.fy, l.fz);
  sum += corner(l.record(l.h10, l.iz), l.sx * ty * tz, gx, l.fy, l.fz);
  sum += corner(l.record(l.h01, l.iz), tx * l.sy * tz, l.fx, gy, l.fz);
  sum += corner(l.record(l.h11, l.iz), l.sx * l.sy * tz, gx, gy, l.fz);
  sum += corner(l.record(l.h00, l.iz + 1), tx * ty * l.sz, l.fx, l.fy, gz);
  sum += corner(l.record(l.h10, l.iz + 1), l.sx * ty * l.sz, gx, l.fy, gz);
  sum += corner(l.record(l.h01, l.iz + 1), tx * l.sy * l.sz, l.fx, gy, gz);
  sum += corner(l.record(l.h11, l.iz + 1), l.sx * l.sy * l.sz, gx, gy, gz);
  if (generator != 1) {
    // The raw range is about [-1.05242, 0.988997]; POV-Ray maps it onto [0, 1].
    sum = (sum + 1.05242) * 0.48985582;
  } else {
    sum += 0.5;
  }
  return std::min(1.0, std::max(0.0, sum));
}

inline Vec3 pov_dnoise(const Vec3& p) {
  using noise_detail::corner;
  const noise_detail::Lattice l(p);
  const double tx = 1 - l.sx, ty = 1 - l.sy, tz = 1 - l.sz;
  const double gx = l.fx - 1, gy = l.fy - 1, gz = l.fz - 1;
  Vec3 out{0.0};
  // Three consecutive records per corner, one per component.
  auto add = [&](const double* m, double w, double x, double y, double z) {
    out.x += corner(m, w, x, y, z);
    out.y += corner(m + 8, w, x, y, z);
    out.z += corner(m + 16, w, x, y, z);
  };
  add(l.record(l.h00, l.iz), tx * ty * tz, l.fx, l.fy, l.fz);
  add(l.record(l.h10, l.iz), l.sx * ty * tz, gx, l.fy, l.fz);
  add(l.record(l.h11, l.iz), l.sx * l.sy * tz, gx, gy, l.fz);
  add(l.record(l.h01, l.iz), tx * l.sy * tz, l.fx, gy, l.fz);
  add(l.record(l.h01, l.iz + 1), tx * l.sy * l.sz, l.fx, gy, gz);
  add(l.record(l.h11, l.iz + 1), l.sx * l.sy * l.sz, gx, gy, gz);
  add(l.record(l.h10, l.iz + 1), l.sx * ty * l.sz, gx, l.fy, gz);
  add(l.record(l.h00, l.iz + 1), tx * ty * l.sz, l.fx, l.fy, gz);
  return out;
}

inline double pov_turbulence(const Vec3& p, int octaves, double omega, double lambda, int generator) {
  // Generators other than 1 spread each octave to 2n - 0.5, the first clipped.
  auto octave = [&](const Vec3& q) {
    const double n = pov_noise(q, generator);
    return generator != 1 ? 2.0 * n - 0.5 : n;
  };
  double value = octave(p);
  if (generator != 1) value = std::min(std::max(value, 0.0), 1.0);
  double l = lambda, o = omega;
  for (int i = 2; i <= octaves; ++i) {
    value += o * octave(p * l);
    if (i < octaves) {
      l *= lambda;
      o *= omega;
    }
  }
  return value;
}

inline Vec3 pov_dturbulence(const Vec3& p, int octaves, double omega, double lambda) {
  Vec3 result = pov_dnoise(p);
  double l = lambda, o = omega;
  for (int i = 2; i <= octaves; ++i) {
    result += o * pov_dnoise(p * l);
    if (i < octaves) {
      l *= lambda;
      o *= omega;
    }
  }
  return result;
}

}  // namespace vermeer
