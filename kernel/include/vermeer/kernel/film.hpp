#pragma once
// The film: per pixel the linear sum of samples, the sum of their squares
// and their count (DESIGN-NOTES 6), so every render can estimate its own
// error. Linear RGB plus alpha (coverage), in double.

#include <vermeer/kernel/large_buffer.hpp>
#include <vermeer/math.hpp>

#include <cstdint>
#include <vector>

namespace vermeer {

class Film {
 public:
  Film() = default;
  Film(int width, int height);

  int width() const { return width_; }
  int height() const { return height_; }

  /// Adds one sample to pixel (x, y); (0,0) is the top-left pixel.
  void add_sample(int x, int y, const Rgb& color, double alpha = 1.0);

  Rgb mean(int x, int y) const;
  double alpha(int x, int y) const;
  uint32_t sample_count(int x, int y) const;
  /// Sample variance of the pixel's mean per channel (0 with < 2 samples).
  Rgb variance_of_mean(int x, int y) const;

  /// One pixel's sums as they are kept, so a checkpoint can save and
  /// restore them exactly (a resumed render then ends bit-identical).
  struct Accumulator {
    Rgb sum{0};
    Rgb sum_squares{0};
    double alpha_sum = 0;
    uint32_t count = 0;
  };
  const Accumulator& accumulator(int x, int y) const { return pixels_[index(x, y)]; }
  Accumulator& accumulator(int x, int y) { return pixels_[index(x, y)]; }

 private:
  size_t index(int x, int y) const {
    return static_cast<size_t>(y) * static_cast<size_t>(width_) + static_cast<size_t>(x);
  }
  int width_ = 0, height_ = 0;
  LargeBuffer<Accumulator> pixels_;  ///< huge pages: a big film is not a page fault per 4 KiB
};

}  // namespace vermeer
