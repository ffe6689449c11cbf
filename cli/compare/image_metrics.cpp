#include "image_metrics.hpp"

#include <vermeer/kernel/error.hpp>
#include <vermeer/kernel/image_io.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

namespace vermeer::compare {
namespace {

void require_same_size(const RgbImage& a, const RgbImage& b) {
  if (a.width != b.width || a.height != b.height)
    throw std::invalid_argument("images differ in size: " + std::to_string(a.width) + "x" + std::to_string(a.height) +
                                " and " + std::to_string(b.width) + "x" + std::to_string(b.height));
}

/// Separable Gaussian blur with clamped edges (the SSIM window).
std::vector<double> gaussian_blur(const std::vector<double>& in, int width, int height) {
  constexpr int kRadius = 5;
  constexpr double kSigma = 1.5;
  double kernel[2 * kRadius + 1];
  double total = 0;
  for (int i = -kRadius; i <= kRadius; ++i) total += kernel[i + kRadius] = std::exp(-(i * i) / (2 * kSigma * kSigma));
  for (double& k : kernel) k /= total;

  std::vector<double> tmp(in.size()), out(in.size());
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      double s = 0;
      for (int i = -kRadius; i <= kRadius; ++i) s += kernel[i + kRadius] * in[y * width + std::clamp(x + i, 0, width - 1)];
      tmp[y * width + x] = s;
    }
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      double s = 0;
      for (int i = -kRadius; i <= kRadius; ++i) s += kernel[i + kRadius] * tmp[std::clamp(y + i, 0, height - 1) * width + x];
      out[y * width + x] = s;
    }
  return out;
}

double ssim_channel(const RgbImage& a, const RgbImage& b, int c) {
  const int w = a.width, h = a.height;
  const size_t n = static_cast<size_t>(w) * h;
  std::vector<double> x(n), y(n), xx(n), yy(n), xy(n);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const size_t k = static_cast<size_t>(j) * w + i;
      x[k] = a.at(i, j, c);
      y[k] = b.at(i, j, c);
      xx[k] = x[k] * x[k];
      yy[k] = y[k] * y[k];
      xy[k] = x[k] * y[k];
    }
  const auto mx = gaussian_blur(x, w, h), my = gaussian_blur(y, w, h);
  const auto sxx = gaussian_blur(xx, w, h), syy = gaussian_blur(yy, w, h), sxy = gaussian_blur(xy, w, h);
  constexpr double C1 = 0.01 * 0.01, C2 = 0.03 * 0.03;  // (K L)^2 with dynamic range L = 1
  double sum = 0;
  for (size_t k = 0; k < n; ++k) {
    const double vx = sxx[k] - mx[k] * mx[k], vy = syy[k] - my[k] * my[k], cxy = sxy[k] - mx[k] * my[k];
    sum += ((2 * mx[k] * my[k] + C1) * (2 * cxy + C2)) / ((mx[k] * mx[k] + my[k] * my[k] + C1) * (vx + vy + C2));
  }
  return sum / static_cast<double>(n);
}

}  // namespace

RgbImage read_rgb_image(const std::filesystem::path& path) {
  FloatImage file;
  try {
    file = read_image_file(path);
  } catch (const KernelError& e) {
    throw std::runtime_error(e.what());
  }
  RgbImage image;
  image.width = file.width;
  image.height = file.height;
  image.values.resize(static_cast<size_t>(file.width) * file.height * 3);
  const int nc = file.channels;
  for (size_t p = 0; p < static_cast<size_t>(file.width) * file.height; ++p)
    for (int c = 0; c < 3; ++c) image.values[p * 3 + c] = file.pixels[p * nc + std::min(c, nc - 1)];
  return image;
}

void write_rgb_image(const RgbImage& image, const std::filesystem::path& path) {
  try {
    write_image_file(path, FloatImage{image.width, image.height, 3, image.values});
  } catch (const KernelError& e) {
    throw std::runtime_error(e.what());
  }
}

double psnr(const RgbImage& a, const RgbImage& b) {
  require_same_size(a, b);
  double sum = 0;
  for (size_t i = 0; i < a.values.size(); ++i) {
    const double d = static_cast<double>(a.values[i]) - b.values[i];
    sum += d * d;
  }
  const double mse = sum / static_cast<double>(a.values.size());
  if (mse == 0) return std::numeric_limits<double>::infinity();
  return 10.0 * std::log10(1.0 / mse);
}

double ssim(const RgbImage& a, const RgbImage& b) {
  require_same_size(a, b);
  return (ssim_channel(a, b, 0) + ssim_channel(a, b, 1) + ssim_channel(a, b, 2)) / 3.0;
}

double share_of_pixels_off(const RgbImage& a, const RgbImage& b, double threshold) {
  require_same_size(a, b);
  size_t off = 0;
  const size_t pixels = static_cast<size_t>(a.width) * a.height;
  for (size_t p = 0; p < pixels; ++p) {
    double worst = 0;
    for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(static_cast<double>(a.values[p * 3 + c]) - b.values[p * 3 + c]));
    if (worst > threshold) ++off;
  }
  return pixels ? static_cast<double>(off) / static_cast<double>(pixels) : 0.0;
}

RgbImage difference_image(const RgbImage& a, const RgbImage& b, double gain) {
  require_same_size(a, b);
  RgbImage d = a;
  for (size_t i = 0; i < d.values.size(); ++i)
    d.values[i] = static_cast<float>(std::min(1.0, gain * std::abs(static_cast<double>(a.values[i]) - b.values[i])));
  return d;
}

RgbImage difference_heat_map(const RgbImage& a, const RgbImage& b, double full_scale) {
  require_same_size(a, b);
  RgbImage map = a;
  // Piecewise-linear ramp black -> blue -> red -> yellow: monotone in
  // brightness, so small differences stay dark and large ones stand out.
  static constexpr float kStops[4][3] = {{0, 0, 0}, {0.1f, 0.2f, 1}, {1, 0.1f, 0.1f}, {1, 1, 0.2f}};
  const size_t pixels = static_cast<size_t>(a.width) * a.height;
  for (size_t p = 0; p < pixels; ++p) {
    double worst = 0;
    for (int c = 0; c < 3; ++c)
      worst = std::max(worst, std::abs(static_cast<double>(a.values[p * 3 + c]) - b.values[p * 3 + c]));
    const double s = std::clamp(worst / full_scale, 0.0, 1.0) * 3.0;
    const int i = std::min(static_cast<int>(s), 2);
    const float f = static_cast<float>(s - i);
    for (int c = 0; c < 3; ++c) map.values[p * 3 + c] = kStops[i][c] + f * (kStops[i + 1][c] - kStops[i][c]);
  }
  return map;
}

}  // namespace vermeer::compare
