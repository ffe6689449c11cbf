// LDR-FLIP on images whose answers are known: zero for identical images,
// the colour pipeline's closed form for flat images, and the ordering the
// metric exists for (what a viewer notices counts more).

#include "compare/flip.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace vermeer::compare;

namespace {

RgbImage flat(int w, int h, float r, float g, float b) {
  RgbImage im{w, h, std::vector<float>(static_cast<size_t>(w) * h * 3)};
  for (size_t i = 0; i < im.values.size(); i += 3) {
    im.values[i] = r;
    im.values[i + 1] = g;
    im.values[i + 2] = b;
  }
  return im;
}

RgbImage soft_scene(int w, int h) {
  RgbImage im = flat(w, h, 0, 0, 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double d = std::hypot(x - w / 2.0, y - h / 2.0);
      const float disc = d < h / 4.0 ? 0.8f : 0.2f;  // a disc with a hard edge
      im.at(x, y, 0) = disc;
      im.at(x, y, 1) = 0.3f + 0.4f * x / w;
      im.at(x, y, 2) = 0.5f;
    }
  return im;
}

/// CIELAB lightness of a grey sRGB value, Hunt-adjusted chroma is zero.
double lightness_of_grey(double srgb) {
  const double y = srgb > 0.04045 ? std::pow((srgb + 0.055) / 1.055, 2.4) : srgb / 12.92;
  return y > std::pow(6.0 / 29, 3) ? 116 * std::cbrt(y) - 16 : 116 * (y / (3 * std::pow(6.0 / 29, 2)) + 4.0 / 29) - 16;
}

}  // namespace

TEST(Flip, IdenticalImagesHaveNoError) {
  const RgbImage a = soft_scene(64, 48);
  const FlipMap map = flip(a, a);
  ASSERT_EQ(map.values.size(), 64u * 48u);
  EXPECT_EQ(*std::max_element(map.values.begin(), map.values.end()), 0.0f);
  EXPECT_EQ(map.mean(), 0.0);
}

TEST(Flip, FlatGreysFollowTheColourPipelinesClosedForm) {
  // Flat images have no features and filtering leaves them unchanged, so
  // FLIP is the redistributed HyAB lightness difference to the power 0.7.
  // The largest distance is green against blue in Hunt-adjusted L*a*b*:
  // L 87.74/a -86.18/b 83.18 and L 32.30/a 79.19/b -107.86 (CIE 15).
  auto hunt = [](double L, double a, double b) { return std::array<double, 3>{L, 0.01 * L * a, 0.01 * L * b}; };
  const auto g = hunt(87.7347, -86.1827, 83.1793), bl = hunt(32.2970, 79.1875, -107.8602);
  const double largest = std::pow(std::abs(g[0] - bl[0]) + std::hypot(g[1] - bl[1], g[2] - bl[2]), 0.7);
  for (auto [ga, gb] : {std::pair{0.0f, 1.0f}, std::pair{0.4f, 0.5f}, std::pair{0.2f, 0.25f}}) {
    const double distance = std::pow(std::abs(lightness_of_grey(ga) - lightness_of_grey(gb)), 0.7);
    const double expected =
        distance < 0.4 * largest ? 0.95 / (0.4 * largest) * distance : 0.95 + (distance - 0.4 * largest) / (0.6 * largest) * 0.05;
    const FlipMap map = flip(flat(24, 16, ga, ga, ga), flat(24, 16, gb, gb, gb));
    EXPECT_NEAR(map.mean(), expected, 2e-3) << ga << " against " << gb;
  }
}

TEST(Flip, IsSymmetricAndBounded) {
  const RgbImage a = soft_scene(48, 40);
  RgbImage b = a;
  std::mt19937 rng(3);
  std::normal_distribution<float> noise(0.0f, 0.1f);
  for (auto& v : b.values) v = std::clamp(v + noise(rng), 0.0f, 1.0f);
  const FlipMap ab = flip(a, b), ba = flip(b, a);
  for (size_t i = 0; i < ab.values.size(); ++i) {
    ASSERT_NEAR(ab.values[i], ba.values[i], 1e-6);
    ASSERT_GE(ab.values[i], 0.0f);
    ASSERT_LE(ab.values[i], 1.0f);
  }
}

TEST(Flip, MoreNoiseIsMoreError) {
  const RgbImage a = soft_scene(64, 48);
  double previous = 0;
  for (float sigma : {0.01f, 0.05f, 0.2f}) {
    RgbImage b = a;
    std::mt19937 rng(5);
    std::normal_distribution<float> noise(0.0f, sigma);
    for (auto& v : b.values) v = std::clamp(v + noise(rng), 0.0f, 1.0f);
    const double e = flip(a, b).mean();
    EXPECT_GT(e, previous) << "sigma " << sigma;
    previous = e;
  }
}

TEST(Flip, FineNoiseMattersLessToAFarViewer) {
  // The contrast-sensitivity filters blur what a distant viewer cannot
  // resolve: pixel noise counts less at fewer pixels per degree.
  const RgbImage a = flat(64, 64, 0.5f, 0.5f, 0.5f);
  RgbImage b = a;
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> noise(-0.2f, 0.2f);
  for (size_t i = 0; i < b.values.size(); i += 3) {
    const float n = noise(rng);
    for (int c = 0; c < 3; ++c) b.values[i + c] = 0.5f + n;
  }
  EXPECT_LT(flip(a, b, 120).mean(), flip(a, b, 20).mean());
}

TEST(Flip, AMovedEdgeStandsOutMoreThanAnEqualEnergyTint) {
  // Same squared error, but one moves a hard edge (a feature a viewer sees
  // when flipping) and the other spreads a faint tint over the image: the
  // edge's pixels must stand out more than any tinted pixel does (PSNR
  // cannot tell the two apart).
  const int w = 64, h = 48;
  RgbImage a = flat(w, h, 0.2f, 0.2f, 0.2f);
  for (int y = 0; y < h; ++y)
    for (int x = w / 2; x < w; ++x)
      for (int c = 0; c < 3; ++c) a.at(x, y, c) = 0.8f;
  RgbImage moved = a;
  for (int y = 0; y < h; ++y)
    for (int c = 0; c < 3; ++c) moved.at(w / 2 - 1, y, c) = 0.8f;  // the edge one pixel left
  double energy = 0;
  for (size_t i = 0; i < a.values.size(); ++i) energy += std::pow(moved.values[i] - a.values[i], 2);
  const float tint = static_cast<float>(std::sqrt(energy / a.values.size()));
  RgbImage tinted = a;
  for (auto& v : tinted.values) v += tint;
  const FlipMap edge = flip(a, moved), spread = flip(a, tinted);
  const float edge_peak = *std::max_element(edge.values.begin(), edge.values.end());
  const float tint_peak = *std::max_element(spread.values.begin(), spread.values.end());
  EXPECT_GT(edge_peak, 1.5f * tint_peak);
}

TEST(Flip, RejectsImagesOfDifferentSizes) {
  EXPECT_THROW(flip(flat(4, 4, 0, 0, 0), flat(4, 5, 0, 0, 0)), std::invalid_argument);
}

TEST(Flip, HeatMapRisesInLightness) {
  FlipMap map{5, 1, {0.0f, 0.25f, 0.5f, 0.75f, 1.0f}};
  const RgbImage im = flip_heat_map(map);
  double previous = -1;
  for (int x = 0; x < 5; ++x) {
    const double luma = 0.2126 * im.at(x, 0, 0) + 0.7152 * im.at(x, 0, 1) + 0.0722 * im.at(x, 0, 2);
    EXPECT_GT(luma, previous);
    previous = luma;
  }
}
