#pragma once
// POV-Ray 3.7's noise_generator 3 ("Noise Generators": "3 = Perlin noise
// ... uses the original Perlin noise algorithm"; texture.cpp's
// SolidNoise): Perlin's 1985 gradient noise (K. Perlin, "An Image
// Synthesizer", SIGGRAPH 1985) on a 2048-entry lattice. Each lattice point
// hashes, through a permutation, to a unit gradient; the noise blends the
// eight corners' linear ramps with the s-curve 3t^2 - 2t^3.
//
// Matching POV-Ray's pictures needs its tables, which we rebuild with its
// generator (the same linear congruential generator the lattice noise
// uses, seeded with 1): the gradients are drawn uniformly in the unit ball
// and normalised, then the permutation is shuffled from the generator's
// next values, in POV-Ray's order, including its quirk of starting the
// shuffle at the entry just past the table (which holds 0 then).

#include <vermeer/math.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace vermeer {

/// POV-Ray's noise_generator 3: gradient noise mapped to [0, 1]
/// (0.5 (1.59 n + 0.985), which POV-Ray chose to centre its range).
inline double pov_solid_noise(const Vec3& p);

// ---------------------------------------------------------------- implementation

namespace solid_noise_detail {

inline constexpr int kEntries = 2048;  // a power of two: lattice indices are masked
inline constexpr double kRollover = 10000000.023157213;  // shifts coordinates positive, as POV-Ray does

struct Tables {
  std::array<Vec3, 2 * (kEntries + 1)> gradient{};
  std::array<int, 2 * (kEntries + 1)> permutation{};
  Tables() {
    std::uint32_t state = 1;
    auto next = [&] {
      state = state * 1812433253u + 12345u;
      return static_cast<int>((state >> 16) & 0x7FFF);
    };
    for (int i = 0; i < kEntries; ++i) {
      double v[3];
      double length2;
      do {
        for (double& c : v) c = static_cast<double>(next() % (kEntries << 1) - kEntries) / kEntries;
        length2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
      } while (length2 > 1.0 || length2 < 1.0e-5);
      const double inverse = 1.0 / std::sqrt(length2);
      gradient[static_cast<std::size_t>(i)] = Vec3(v[0] * inverse, v[1] * inverse, v[2] * inverse);
    }
    for (int i = 0; i < kEntries; ++i) permutation[static_cast<std::size_t>(i)] = i;
    for (int i = kEntries; i > 0; i -= 2) {
      const int j = next() % kEntries;
      std::swap(permutation[static_cast<std::size_t>(i)], permutation[static_cast<std::size_t>(j)]);
    }
    // Repeated past the end, so that a sum of two indices needs no modulus.
    for (int i = 0; i < kEntries + 2; ++i) {
      permutation[static_cast<std::size_t>(kEntries + i)] = permutation[static_cast<std::size_t>(i)];
      gradient[static_cast<std::size_t>(kEntries + i)] = gradient[static_cast<std::size_t>(i)];
    }
  }
};

/// Built once (thread-safe), on first use.
inline const Tables& tables() {
  static const Tables t;
  return t;
}

/// One coordinate's lattice cell: the two indices and the offsets from them.
struct Axis {
  int b0, b1;
  double r0, r1;
  explicit Axis(double v) {
    const double t = v + kRollover;
    const double cell = std::floor(t);
    // Far beyond POV-Ray's range its int conversion is undefined; ours wraps.
    const auto index = static_cast<std::int64_t>(std::clamp(cell, -9.0e18, 9.0e18));
    b0 = static_cast<int>(index & (kEntries - 1));
    b1 = (b0 + 1) & (kEntries - 1);
    r0 = t - static_cast<double>(index);
    r1 = r0 - 1.0;
  }
};

inline double ramp(const Vec3& g, double x, double y, double z) { return x * g.x + y * g.y + z * g.z; }
inline double lerp(double t, double a, double b) { return a + t * (b - a); }
inline double scurve(double t) { return t * t * (3.0 - 2.0 * t); }

}  // namespace solid_noise_detail

inline double pov_solid_noise(const Vec3& p) {
  using namespace solid_noise_detail;
  const Tables& k = tables();
  const Axis ax(p.x), ay(p.y), az(p.z);
  auto perm = [&](int i) { return k.permutation[static_cast<std::size_t>(i)]; };
  const int i = perm(ax.b0), j = perm(ax.b1);
  const int b00 = perm(i + ay.b0), b10 = perm(j + ay.b0), b01 = perm(i + ay.b1), b11 = perm(j + ay.b1);
  const double sx = scurve(ax.r0), sy = scurve(ay.r0), sz = scurve(az.r0);
  auto g = [&](int b, int z) -> const Vec3& { return k.gradient[static_cast<std::size_t>(b + z)]; };
  auto layer = [&](int bz, double rz) {
    const double a = lerp(sx, ramp(g(b00, bz), ax.r0, ay.r0, rz), ramp(g(b10, bz), ax.r1, ay.r0, rz));
    const double b = lerp(sx, ramp(g(b01, bz), ax.r0, ay.r1, rz), ramp(g(b11, bz), ax.r1, ay.r1, rz));
    return lerp(sy, a, b);
  };
  const double n = lerp(sz, layer(az.b0, az.r0), layer(az.b1, az.r1));
  const double v = 0.5 * (1.59 * n + 0.985);
  return std::min(1.0, std::max(0.0, v));
}

}  // namespace vermeer
