#pragma once
// Deterministic sample values (DESIGN-NOTES 5). Every random number is a
// hash of (pixel x, pixel y, sample index, dimension, seed), never the
// state of a thread's generator, so an image is the same for any thread
// count, tile order, resumed render or process layout.

#include <vermeer/math.hpp>

#include <cstdint>

namespace vermeer {

class Sampler {
 public:
  explicit Sampler(uint64_t seed = 0) : seed_(seed) {}

  /// A value in [0, 1) for one dimension of one sample of one pixel.
  double get_1d(uint32_t x, uint32_t y, uint32_t sample, uint32_t dimension) const;
  /// Two consecutive dimensions (dimension, dimension + 1).
  Vec2 get_2d(uint32_t x, uint32_t y, uint32_t sample, uint32_t dimension) const {
    return {get_1d(x, y, sample, dimension), get_1d(x, y, sample, dimension + 1)};
  }

  /// The 64-bit hash behind get_1d (exposed for tests).
  static uint64_t hash(uint32_t x, uint32_t y, uint32_t sample, uint32_t dimension, uint64_t seed);

 private:
  uint64_t seed_;
};

}  // namespace vermeer
