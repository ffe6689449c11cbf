#pragma once
// POV-Ray 3.7's lattice noise (texture.cpp: Noise, DNoise, Turbulence,
// DTurbulence), so that noise patterns land where POV-Ray's do.

#include <vermeer/math.hpp>

#include <vector>

namespace vermeer {

/// Scalar noise in [0, 1]; generator 1 is POV-Ray's original range,
/// any other (2, 3.7's default) its range-corrected one.
double pov_noise(const Vec3& p, int generator);

/// POV-Ray's Hash3d: the noise table's hash of three integers (each taken
/// modulo 4096), a value in [0, 4096).
int pov_hash3d(int a, int b, int c);

/// Vector-valued noise (POV-Ray's DNoise), components roughly in [-1, 1].
Vec3 pov_dnoise(const Vec3& p);

/// Octaves of scalar noise, each `lambda` times finer and `omega` times
/// weaker (POV-Ray's Turbulence).
double pov_turbulence(const Vec3& p, int octaves, double omega, double lambda, int generator);

/// Octaves of vector noise (POV-Ray's DTurbulence): the displacement of
/// the turbulence warp.
Vec3 pov_dturbulence(const Vec3& p, int octaves, double omega, double lambda);

/// The wave sources of ripples and waves: POV-Ray's Initialize_Waves makes
/// `count` centres from its vector noise at (i, 0, 0) and a frequency for
/// each from a fixed linear congruential sequence.
struct WaveSources {
  std::vector<Vec3> centres;
  std::vector<double> frequencies;
};
/// Computed once per count and kept (thread-safe).
const WaveSources& wave_sources(int count);

}  // namespace vermeer
