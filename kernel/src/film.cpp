// The film: per pixel the sum, the sum of squares and the count of the
// samples (DESIGN-NOTES 6), so a render can estimate its own error.
#include <vermeer/kernel/film.hpp>
#include <vermeer/kernel/error.hpp>

#include <string>

namespace vermeer {

Film::Film(int width, int height) : width_(width), height_(height) {
  if (width <= 0 || height <= 0)
    throw KernelError("film size must be positive, got " + std::to_string(width) + "x" + std::to_string(height));
  pixels_.resize(static_cast<size_t>(width) * static_cast<size_t>(height));
}

void Film::add_sample(int x, int y, const Rgb& color, double alpha) {
  Accumulator& p = pixels_[index(x, y)];
  p.sum += color;
  p.sum_squares += color * color;
  p.alpha_sum += alpha;
  ++p.count;
}

Rgb Film::mean(int x, int y) const {
  const Accumulator& p = pixels_[index(x, y)];
  return p.count ? p.sum / static_cast<double>(p.count) : Rgb{0};
}

double Film::alpha(int x, int y) const {
  const Accumulator& p = pixels_[index(x, y)];
  return p.count ? p.alpha_sum / static_cast<double>(p.count) : 0.0;
}

uint32_t Film::sample_count(int x, int y) const {
  return pixels_[index(x, y)].count;
}

Rgb Film::variance_of_mean(int x, int y) const {
  const Accumulator& p = pixels_[index(x, y)];
  if (p.count < 2) return Rgb{0};
  const double n = static_cast<double>(p.count);
  const Rgb mean = p.sum / n;
  // Unbiased sample variance s^2 = (sum x^2 - n mean^2) / (n - 1); the
  // variance of the mean is s^2 / n. Clamp the rounding below zero.
  const Rgb s2 = glm::max((p.sum_squares - n * mean * mean) / (n - 1.0), Rgb{0});
  return s2 / n;
}

}  // namespace vermeer
