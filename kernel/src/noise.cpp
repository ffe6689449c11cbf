// The wave sources of ripples and waves (texture.cpp's Initialize_Waves),
// made from the noise of <vermeer/noise.hpp> and cached per count.
#include "noise.hpp"

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>

namespace vermeer {

const WaveSources& wave_sources(int count) {
  static std::mutex mutex;
  static std::map<int, std::unique_ptr<WaveSources>> cache;
  std::lock_guard<std::mutex> lock(mutex);
  auto& slot = cache[count];
  if (!slot) {
    slot = std::make_unique<WaveSources>();
    // texture.cpp's Initialize_Waves: a 32-bit LCG (Knuth's multiplier)
    // seeded with -560851967; the frequency is its top 15 bits in [0, 1)
    // plus 0.01.
    int32_t next = -560851967;
    for (int i = 0; i < count; ++i) {
      slot->centres.push_back(glm::normalize(pov_dnoise(Vec3(static_cast<double>(i), 0.0, 0.0))));
      next = static_cast<int32_t>(static_cast<uint32_t>(next) * 1812433253u + 12345u);
      slot->frequencies.push_back(static_cast<double>((next >> 16) & 0x7FFF) * 0.000030518509476 + 0.01);
    }
  }
  return *slot;
}

}  // namespace vermeer
