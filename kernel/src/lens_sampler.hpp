#pragma once
// Lens samples for focal blur: where on the lens each one lies and when a
// camera sample has taken enough of them.
//
// Positions: the two-dimensional Sobol sequence, a (0,2)-sequence in base 2
// (Sobol 1967; Kollig and Keller, "Efficient multidimensional sampling",
// Eurographics 2002), randomised by a digital shift (an XOR) drawn per
// camera sample from the deterministic sampler. Every prefix of 2^k points
// has one point in each of the 2^k elementary intervals of any shape, so
// however early the adaptive test stops, the samples taken are stratified.
//
// Stopping: POV-Ray 3.7's confidence test (documentation "Focal Blur";
// TraceRayWithFocalBlur). Samples are taken in batches (7, 6, 6, 4, 4, 4,
// 4, 2 for 37 or more samples, 7, 6, 6 from 19, 7 from 7, then 4 at a time);
// after each batch, once at least the minimum is taken, sampling stops when
// every channel's variance of the mean (red, green, blue, transmit) lies
// below variance * chdtri(n, confidence) / chdtri(max - 1, confidence),
// chdtri being the inverse of the complemented chi-square distribution.

#include <vermeer/camera.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace vermeer {

/// Point i of the Sobol (0,2)-sequence, XOR-shifted by (shift_x, shift_y),
/// in [0,1)^2.
Vec2 sobol_2d(uint32_t i, uint32_t shift_x, uint32_t shift_y);

class FocalBlurSchedule {
 public:
  explicit FocalBlurSchedule(const LensSampling& sampling);

  int min_samples() const { return sampling_.min_samples; }
  int max_samples() const { return sampling_.max_samples; }
  /// Samples in the batch taken after `level` earlier batches.
  int batch(int level) const;
  /// True when n samples with these per-channel sums (red, green, blue,
  /// transmit) and sums of squares are likely good enough.
  bool good_enough(int n, const std::array<double, 4>& sum, const std::array<double, 4>& sum_squares) const;

 private:
  LensSampling sampling_;
  std::vector<double> threshold_;  ///< by n - 1
  std::vector<int> batches_;
};

}  // namespace vermeer
