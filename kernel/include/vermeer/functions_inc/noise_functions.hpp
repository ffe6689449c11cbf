#pragma once
// functions.inc's noise functions (POV-Ray 3.7, "Internal functions":
// f_hetero_mf, f_ridge, f_ridged_mf, f_noise3d, f_noise_generator), on
// POV-Ray's own noise (noise.hpp). Operands: common.hpp.

#include <vermeer/math.hpp>
#include <vermeer/noise.hpp>

#include <algorithm>
#include <cmath>

namespace vermeer::functions_inc {

/// The noise generator a noise function's parameter names: fnintern.cpp
/// takes it modulo 4, and Noise() draws 0 as 1 (the original noise).
inline int noise_generator_of(double parameter) noexcept {
  const int g = static_cast<int>(parameter) & 3;
  return g == 0 ? 1 : g;
}

/// Noise mapped to [-1, 1].
inline double signed_noise(const Vec3& p, int generator) { return pov_noise(p, generator) * 2.0 - 1.0; }

/// f_hetero_mf (29): Musgrave's heterogeneous multifractal; P0 = H, P1 the
/// lacunarity, P2 the octaves, P3 the offset, P4 = T, P5 the generator.
/// Octaves of signed noise plus the offset, each scaled by f^-H and by the
/// signal so far raised to T; a fractional octave count adds part of one
/// more.
inline double hetero_mf(const double* a) noexcept {
  const int generator = noise_generator_of(a[8]);
  Vec3 p(a[0], a[1], a[2]);
  double signal = signed_noise(p, generator) + a[6];
  p *= a[4];
  const double step = std::pow(a[4], -a[3]);
  double weight = step;
  for (int i = 1; i < a[5]; ++i) {
    double increment = (signed_noise(p, generator) + a[6]) * weight;
    for (int k = static_cast<int>(a[7]); k > 0; --k) increment *= signal;
    signal += increment;
    p *= a[4];
    weight *= step;
  }
  const double rest = a[5] - static_cast<int>(a[5]);
  if (rest != 0.0) signal += rest * ((signed_noise(p, generator) + a[6]) * weight) * signal;
  return signal;
}

/// f_ridge (58): octaves of |noise - P4| (the ridge), P0 the lacunarity,
/// P1 the octaves (a fraction adds part of one more), P2 the gain, P3 the
/// offset, P5 the generator; normalised by the octaves' total weight.
inline double ridge(const double* a) noexcept {
  const Vec3 p(a[0], a[1], a[2]);
  const int generator = noise_generator_of(a[8]);
  const double lambda = a[3], omega = a[5], offset = a[6], ridge_at = a[7];
  const int octaves = static_cast<int>(a[4]);
  const double ridge_scale = 1.0 / std::max(ridge_at, 1.0 - ridge_at);
  const double scale = 1.0 / std::max(offset, 1.0 - offset);
  const double rest = a[4] - static_cast<double>(octaves);
  auto octave = [&](const Vec3& q) { return std::abs(pov_noise(q, generator) - ridge_at) * ridge_scale; };
  double value = octave(p) - offset;
  double total = 1.0, l = lambda, o = omega;
  for (int i = 2; i <= octaves; ++i) {
    value += o * (octave(p * l) - offset);
    total += o;
    l *= lambda;
    o *= omega;
  }
  if (rest != 0.0) {
    value += o * (octave(p * l) - offset) * rest;
    total += o * rest;
  }
  return value * scale / total;
}

/// f_ridged_mf (59): Musgrave's ridged multifractal; P0 = H, P1 the
/// lacunarity, P2 the octaves, P3 the offset, P4 the gain, P5 the
/// generator. Octaves of (offset - |signed noise|)^2, each weighted by the
/// one before times the gain (kept in [0, 1]) and by f^-H. (POV-Ray works
/// out the weights f^-H once per scene, from the first call's H and
/// lacunarity; here every call uses its own.)
inline double ridged_mf(const double* a) noexcept {
  const int generator = noise_generator_of(a[8]);
  Vec3 p(a[0], a[1], a[2]);
  auto ridged = [&] {
    const double n = std::abs(signed_noise(p, generator));
    return (a[6] - n) * (a[6] - n);
  };
  double signal = ridged();
  double result = signal;
  double frequency = 1.0;
  for (int i = 1; i < a[5]; ++i) {
    frequency *= a[4];
    p *= a[4];
    const double weight = std::min(std::max(signal * a[7], 0.0), 1.0);
    signal = ridged() * weight;
    result += signal * std::pow(frequency, -a[3]);
  }
  return result;
}

/// f_noise3d (76): the scene's noise (global_settings noise_generator).
inline double noise3d(const double* a, int scene_generator) noexcept {
  return pov_noise(Vec3(a[0], a[1], a[2]), scene_generator);
}

/// f_noise_generator (78): P0 names the generator.
inline double noise_generator(const double* a) noexcept {
  return pov_noise(Vec3(a[0], a[1], a[2]), noise_generator_of(a[3]));
}

}  // namespace vermeer::functions_inc
