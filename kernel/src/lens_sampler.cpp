#include "lens_sampler.hpp"

#include <boost/math/distributions/chi_squared.hpp>

#include <algorithm>

namespace vermeer {

Vec2 sobol_2d(uint32_t i, uint32_t shift_x, uint32_t shift_y) {
  // First dimension: the van der Corput sequence (bits of i reversed).
  // Second: Sobol's generator matrix for the polynomial x + 1, whose
  // direction numbers are v_k = v_{k-1} ^ (v_{k-1} >> 1), v_0 = 2^31.
  uint32_t x = 0, y = 0;
  uint32_t v = 0x80000000u;
  for (int bit = 0; i != 0; ++bit, i >>= 1, v ^= v >> 1) {
    if (i & 1u) {
      x ^= 0x80000000u >> bit;
      y ^= v;
    }
  }
  x ^= shift_x;
  y ^= shift_y;
  return Vec2{x * 0x1.0p-32, y * 0x1.0p-32};
}

FocalBlurSchedule::FocalBlurSchedule(const LensSampling& sampling) : sampling_(sampling) {
  const int n = std::max(sampling_.max_samples, 1);
  threshold_.assign(static_cast<size_t>(n), 0.0);
  if (n > 1) {
    // chdtri(df, p): the x whose upper chi-square tail probability is p.
    auto chdtri = [&](double df) {
      return boost::math::quantile(boost::math::complement(boost::math::chi_squared(df), sampling_.confidence));
    };
    const double t1 = sampling_.variance / chdtri(n - 1.0);
    for (int i = 0; i < n; ++i) threshold_[static_cast<size_t>(i)] = t1 * chdtri(i + 1.0);
  }
  // POV-Ray chooses its lens grid by the sample count, and the grid its
  // batches (HexGrid2Samples ... HexGrid4Samples).
  if (n >= 37) batches_ = {7, 6, 6, 4, 4, 4, 4, 2};
  else if (n >= 19) batches_ = {7, 6, 6};
  else if (n >= 7) batches_ = {7};
}

int FocalBlurSchedule::batch(int level) const {
  return level < static_cast<int>(batches_.size()) ? batches_[static_cast<size_t>(level)] : 4;
}

bool FocalBlurSchedule::good_enough(int n, const std::array<double, 4>& sum,
                                    const std::array<double, 4>& sum_squares) const {
  if (n < sampling_.min_samples || n < 1) return false;
  const double threshold = threshold_[static_cast<size_t>(std::min(n, max_samples()) - 1)];
  for (int k = 0; k < 4; ++k) {
    const double mean = sum[static_cast<size_t>(k)] / n;
    const double variance_of_mean = (sum_squares[static_cast<size_t>(k)] / n - mean * mean) / n;
    if (!(variance_of_mean < threshold)) return false;
  }
  return true;
}

}  // namespace vermeer
