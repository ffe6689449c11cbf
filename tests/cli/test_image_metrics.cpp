// The comparison metrics on images with known answers.

#include "compare/image_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <random>

using namespace vermeer::compare;

namespace {

RgbImage gradient(int w, int h) {
  RgbImage im{w, h, std::vector<float>(static_cast<size_t>(w) * h * 3)};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      im.at(x, y, 0) = static_cast<float>(x) / (w - 1);
      im.at(x, y, 1) = static_cast<float>(y) / (h - 1);
      im.at(x, y, 2) = 0.5f + 0.4f * std::sin(0.3f * x) * std::cos(0.2f * y);
    }
  return im;
}

}  // namespace

TEST(ImageMetrics, IdenticalImages) {
  const auto a = gradient(64, 48);
  EXPECT_TRUE(std::isinf(psnr(a, a)));
  EXPECT_NEAR(ssim(a, a), 1.0, 1e-12);
  EXPECT_EQ(share_of_pixels_off(a, a, 0.0), 0.0);
}

TEST(ImageMetrics, ConstantOffsetHasTheExpectedPsnr) {
  RgbImage a{8, 8, std::vector<float>(8 * 8 * 3, 0.25f)};
  RgbImage b = a;
  for (auto& v : b.values) v = 0.35f;  // MSE = 0.01 -> PSNR = 20 dB
  EXPECT_NEAR(psnr(a, b), 20.0, 1e-4);
  EXPECT_DOUBLE_EQ(share_of_pixels_off(a, b, 0.05), 1.0);
  EXPECT_DOUBLE_EQ(share_of_pixels_off(a, b, 0.2), 0.0);
}

TEST(ImageMetrics, InvertedImageIsDissimilar) {
  const auto a = gradient(64, 48);
  RgbImage b = a;
  for (auto& v : b.values) v = 1.0f - v;
  EXPECT_LT(ssim(a, b), 0.0);
  EXPECT_LT(psnr(a, b), 10.0);
}

TEST(ImageMetrics, NoiseLowersSimilarityMonotonically) {
  const auto a = gradient(64, 48);
  std::mt19937 rng(1);
  std::normal_distribution<float> noise(0.0f, 1.0f);
  double previous_ssim = 1.0, previous_psnr = INFINITY;
  for (float sigma : {0.01f, 0.05f, 0.2f}) {
    RgbImage b = a;
    for (auto& v : b.values) v = std::clamp(v + sigma * noise(rng), 0.0f, 1.0f);
    const double s = ssim(a, b), p = psnr(a, b);
    EXPECT_LT(s, previous_ssim);
    EXPECT_LT(p, previous_psnr);
    previous_ssim = s;
    previous_psnr = p;
  }
}

TEST(ImageMetrics, ShiftedImageScoresBelowIdentical) {
  const auto a = gradient(64, 48);
  RgbImage b = a;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x)
      for (int c = 0; c < 3; ++c) b.at(x, y, c) = a.at(std::min(x + 2, a.width - 1), y, c);
  EXPECT_LT(ssim(a, b), 0.999);
  EXPECT_GT(ssim(a, b), 0.5);
}

TEST(ImageMetrics, SizeMismatchThrows) {
  EXPECT_THROW(psnr(gradient(8, 8), gradient(8, 9)), std::invalid_argument);
  EXPECT_THROW(ssim(gradient(8, 8), gradient(9, 8)), std::invalid_argument);
}

TEST(ImageMetrics, WriteAndReadBack) {
  const auto a = gradient(16, 12);
  const auto path = std::filesystem::temp_directory_path() / "vermeer-metrics-roundtrip.png";
  write_rgb_image(a, path);
  const auto b = read_rgb_image(path);
  ASSERT_EQ(b.width, 16);
  ASSERT_EQ(b.height, 12);
  // 8-bit quantisation: at most half a step off.
  for (size_t i = 0; i < a.values.size(); ++i) EXPECT_NEAR(a.values[i], b.values[i], 0.5 / 255 + 1e-6);
  std::filesystem::remove(path);
  EXPECT_THROW(read_rgb_image("/nonexistent/none.png"), std::runtime_error);
}
