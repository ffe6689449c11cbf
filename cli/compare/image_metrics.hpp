#pragma once
// Image comparison metrics for checking renders against POV-Ray's.
//
// PSNR: 10 log10(1 / MSE) over all RGB values in [0,1].
// SSIM: Wang, Bovik, Sheikh, Simoncelli, "Image Quality Assessment: From
// Error Visibility to Structural Similarity", IEEE TIP 13(4), 2004 — with
// its standard constants (K1 = 0.01, K2 = 0.03, an 11x11 Gaussian window of
// sigma 1.5), computed per channel and averaged.

#include <filesystem>
#include <string>
#include <vector>

namespace vermeer::compare {

/// An RGB image with channel values in [0,1], row-major from the top row.
struct RgbImage {
  int width = 0, height = 0;
  std::vector<float> values;  ///< width * height * 3

  float at(int x, int y, int c) const { return values[(static_cast<size_t>(y) * width + x) * 3 + c]; }
  float& at(int x, int y, int c) { return values[(static_cast<size_t>(y) * width + x) * 3 + c]; }
};

/// Reads any image OpenImageIO reads, keeping the first three channels
/// (a grey image is repeated into all three). Throws std::runtime_error.
RgbImage read_rgb_image(const std::filesystem::path& path);
void write_rgb_image(const RgbImage& image, const std::filesystem::path& path);

/// Infinity for identical images. Throws std::invalid_argument on a size mismatch.
double psnr(const RgbImage& a, const RgbImage& b);
/// 1 for identical images; lower is less similar.
double ssim(const RgbImage& a, const RgbImage& b);
/// The share of pixels whose largest channel difference exceeds `threshold`.
double share_of_pixels_off(const RgbImage& a, const RgbImage& b, double threshold);
/// |a - b| per channel, multiplied by `gain` and clamped, for looking at.
RgbImage difference_image(const RgbImage& a, const RgbImage& b, double gain = 4.0);
/// The largest channel difference per pixel as a heat map: black where the
/// images agree, through blue and red to yellow at `full_scale` or more.
RgbImage difference_heat_map(const RgbImage& a, const RgbImage& b, double full_scale = 0.25);

}  // namespace vermeer::compare
