// A counter-based generator: the sample coordinates are packed into two
// 64-bit words and mixed with the SplitMix64 finaliser (Steele, Lea,
// Flood, "Fast splittable pseudorandom number generators", OOPSLA 2014),
// a bijection with full avalanche, so neighbouring coordinates give
// unrelated values.
#include "sampler.hpp"

namespace vermeer {
namespace {

constexpr uint64_t mix64(uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

}  // namespace

uint64_t Sampler::hash(uint32_t x, uint32_t y, uint32_t sample, uint32_t dimension, uint64_t seed) {
  const uint64_t pixel = (static_cast<uint64_t>(y) << 32) | x;
  const uint64_t where = (static_cast<uint64_t>(dimension) << 32) | sample;
  // Chain the words through the mixer with distinct odd increments so that
  // swapping fields does not give the same value.
  uint64_t h = mix64(seed + 0x9e3779b97f4a7c15ULL);
  h = mix64(h ^ (pixel + 0x632be59bd9b4e019ULL));
  h = mix64(h ^ (where + 0x85157af5ULL));
  return h;
}

double Sampler::get_1d(uint32_t x, uint32_t y, uint32_t sample, uint32_t dimension) const {
  // The top 53 bits as a double in [0, 1).
  return static_cast<double>(hash(x, y, sample, dimension, seed_) >> 11) * 0x1.0p-53;
}

}  // namespace vermeer
