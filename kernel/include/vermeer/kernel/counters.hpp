#pragma once
#include <cstdint>

namespace vermeer {

/// Rays and samples by kind. Each render thread keeps its own and the
/// totals are summed at the end (DESIGN-NOTES 7), so counting costs an
/// increment of a thread-local integer.
struct RayCounters {
  uint64_t camera = 0;
  uint64_t shadow = 0;
  uint64_t area_shadow = 0;    ///< shadow rays to the points of area lights (not in `shadow`)
  uint64_t reflection = 0;
  uint64_t refraction = 0;
  uint64_t bailed_out = 0;     ///< secondary rays not traced: weight below adc_bailout
  uint64_t depth_limited = 0;  ///< secondary rays not traced: max_trace_level reached
  uint64_t samples = 0;        ///< film samples (camera rays that reached the film)
  uint64_t non_finite = 0;     ///< samples that came out NaN/inf and were dropped
  uint64_t lens = 0;           ///< camera rays through a lens sample (focal blur)
  uint64_t timed = 0;          ///< camera rays at a sampled shutter time (motion blur)
  uint64_t glossy = 0;         ///< reflected and refracted rays sampled from a glossy lobe (also in `reflection`, `refraction`)
  uint64_t spectral = 0;       ///< refracted rays of one spectral band, where dispersion splits a ray (also in `refraction`)

  RayCounters& operator+=(const RayCounters& o) {
    camera += o.camera; shadow += o.shadow; area_shadow += o.area_shadow; reflection += o.reflection; refraction += o.refraction;
    bailed_out += o.bailed_out; depth_limited += o.depth_limited; samples += o.samples;
    non_finite += o.non_finite;
    lens += o.lens;
    timed += o.timed;
    glossy += o.glossy;
    spectral += o.spectral;
    return *this;
  }
};

}  // namespace vermeer
