#pragma once
// The kernel's noise: POV-Ray 3.7's lattice noise, which lives in the
// header-only SDK (<vermeer/noise.hpp>) so plugins and the language share
// it, and the wave sources built from it.

#include <vermeer/noise.hpp>

#include <vector>

namespace vermeer {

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
