#pragma once
// Where in a pixel its samples lie: a k x k grid of strata, each sample
// jittered within its own cell (Cook, "Stochastic sampling in computer
// graphics", ACM TOG 5(1), 1986). Jitter 1 spreads a sample over its whole
// cell, 0 puts it at the cell's centre (POV-Ray's -J).

#include "sampler.hpp"

#include <vermeer/kernel/error.hpp>

#include <cmath>
#include <string>

namespace vermeer {

/// Offset within pixel (x, y), in [0,1)^2 from its top-left corner, of the
/// sample in column i and row j of a k x k grid; `index` picks the
/// sampler's values (dimensions 0 and 1).
inline Vec2 stratified_offset(const Sampler& sampler, int x, int y, uint32_t index, int i, int j, int k,
                              double jitter) {
  const Vec2 u = sampler.get_2d(static_cast<uint32_t>(x), static_cast<uint32_t>(y), index, 0);
  const double step = 1.0 / k;
  return Vec2{(i + 0.5 + jitter * (u.x - 0.5)) * step, (j + 0.5 + jitter * (u.y - 0.5)) * step};
}

/// The side k of the k x k grid for `samples` per pixel; a count that is
/// not a square (1, 4, 9, 16, ...) is an error.
inline int stratified_grid_side(int samples) {
  const int k = static_cast<int>(std::lround(std::sqrt(static_cast<double>(samples))));
  if (samples < 1 || k * k != samples)
    throw KernelError("samples per pixel must be a square number (1, 4, 9, 16, ...), got " + std::to_string(samples));
  return k;
}

}  // namespace vermeer
