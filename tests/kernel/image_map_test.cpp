// image_map lookups on a small synthetic image, against POV-Ray 3.7's
// documented mapping ("Image Map", "The map_type Option", "The
// interpolate Option"): the image's bottom-left corner at the origin, one
// unit across; rows stored from the top.
#include "image_map.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace vermeer {
namespace {

using description::ImageMap;

/// 2 x 2: top row red, green; bottom row blue, white (alpha 0.5).
ImageMapImage four_pixels() {
  return ImageMapImage(2, 2, {1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, 0, 1, 1, 1, 0, 0.5f});
}

TEST(ImageMap, PlanarPutsTheBottomLeftPixelAtTheOrigin) {
  const ImageMapImage img = four_pixels();
  const ImageMap m;
  EXPECT_EQ(image_map_color(m, img, {0.25, 0.75, 0}), (Color5{1, 0, 0, 0, 0}));   // top left
  EXPECT_EQ(image_map_color(m, img, {0.75, 0.75, 0}), (Color5{0, 1, 0, 0, 0}));   // top right
  EXPECT_EQ(image_map_color(m, img, {0.25, 0.25, 0}), (Color5{0, 0, 1, 0, 0}));   // bottom left
  EXPECT_EQ(image_map_color(m, img, {0.75, 0.25, 5}).transmit, 0.5);              // z does not matter
  // Repeats in x and y, including below zero.
  EXPECT_EQ(image_map_color(m, img, {-0.75, 1.75, 0}), (Color5{1, 0, 0, 0, 0}));
}

TEST(ImageMap, OnceIsClearOutsideTheUnitSquare) {
  const ImageMapImage img = four_pixels();
  ImageMap m;
  m.once = true;
  const Color5 clear{1, 1, 1, 0, 1};
  EXPECT_EQ(image_map_color(m, img, {1.5, 0.5, 0}), clear);
  EXPECT_EQ(image_map_color(m, img, {0.5, -0.1, 0}), clear);
  EXPECT_EQ(image_map_color(m, img, {0.25, 0.75, 0}), (Color5{1, 0, 0, 0, 0}));
}

TEST(ImageMap, RepeatShrinksTheImageAndOffsetMovesItByAFractionOfOne) {
  // imageutil.cpp: the mapper scales by iwidth * repeat, the offset moves
  // by -offset * iwidth pixels, and once keeps only the first copy.
  const ImageMapImage img = four_pixels();
  ImageMap m;
  m.repeat = Vec2(2.0, 1.0);
  EXPECT_EQ(image_map_color(m, img, {0.125, 0.75, 0}), (Color5{1, 0, 0, 0, 0}));  // first copy, top left
  EXPECT_EQ(image_map_color(m, img, {0.375, 0.75, 0}), (Color5{0, 1, 0, 0, 0}));  // ... its top right
  EXPECT_EQ(image_map_color(m, img, {0.625, 0.75, 0}), (Color5{1, 0, 0, 0, 0}));  // second copy
  m.once = true;
  EXPECT_EQ(image_map_color(m, img, {0.625, 0.75, 0}), (Color5{1, 1, 1, 0, 1}));  // beyond the first: clear
  ImageMap o;
  o.offset = Vec2(0.5, 0.0);  // half an image: x - 0.5
  EXPECT_EQ(image_map_color(o, img, {0.75, 0.75, 0}), (Color5{1, 0, 0, 0, 0}));
  EXPECT_EQ(image_map_color(o, img, {0.25, 0.75, 0}), (Color5{0, 1, 0, 0, 0}));
}

TEST(ImageMap, FilterAndTransmitAllAddToEveryPixel) {
  const ImageMapImage img = four_pixels();
  ImageMap m;
  m.filter_all = 0.25;
  m.transmit_all = 0.125;
  const Color5 c = image_map_color(m, img, {0.75, 0.25, 0});
  EXPECT_DOUBLE_EQ(c.filter, 0.25);
  EXPECT_DOUBLE_EQ(c.transmit, 0.625);
}

TEST(ImageMap, BilinearBlendsTheFourNearestPixelCentres) {
  const ImageMapImage img = four_pixels();
  ImageMap m;
  m.interpolate = 2;
  // Half way between the pixel centres, the four blend equally.
  const Color5 mid = image_map_color(m, img, {0.5, 0.5, 0});
  EXPECT_NEAR(mid.red, 0.5, 1e-6);
  EXPECT_NEAR(mid.green, 0.5, 1e-6);
  EXPECT_NEAR(mid.blue, 0.5, 1e-6);
  EXPECT_NEAR(mid.transmit, 0.125, 1e-6);
  // Normalised distance (4) also weighs them equally there.
  m.interpolate = 4;
  EXPECT_NEAR(image_map_color(m, img, {0.5, 0.5, 0}).red, 0.5, 1e-6);
  // Bicubic weights sum to one: a grey image stays grey.
  const ImageMapImage grey(2, 2, std::vector<float>(20, 0.4f));
  m.interpolate = 3;
  EXPECT_NEAR(image_map_color(m, grey, {0.3, 0.6, 0}).red, 0.4, 1e-6);
}

TEST(ImageMap, SphericalMapsLongitudeFromPlusXAndLatitudeFromBelow) {
  // 4 x 2: columns by longitude quarter; top row and bottom row differ.
  std::vector<float> px;
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 4; ++x) px.insert(px.end(), {static_cast<float>(x) / 4, static_cast<float>(y), 0, 0, 0});
  const ImageMapImage img(4, 2, px);
  ImageMap m;
  m.map_type = 1;
  // +x is longitude 0 (column 0); +z a quarter turn on (column 1).
  EXPECT_FLOAT_EQ(static_cast<float>(image_map_color(m, img, {1, 0.3, 0.01}).red), 0.0f);
  EXPECT_FLOAT_EQ(static_cast<float>(image_map_color(m, img, {-0.01, 0.3, 1}).red), 0.25f);
  EXPECT_FLOAT_EQ(static_cast<float>(image_map_color(m, img, {-1, 0.3, -0.01}).red), 0.5f);
  // Upper half: the top row (green 0); lower half: the bottom row (green 1).
  EXPECT_EQ(image_map_color(m, img, {1, 0.5, 0.1}).green, 0.0);
  EXPECT_EQ(image_map_color(m, img, {1, -0.5, 0.1}).green, 1.0);
}

TEST(ImageMap, CylindricalRepeatsUpTheAxisAndTorusGoesAroundTheTube) {
  std::vector<float> px;
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 4; ++x) px.insert(px.end(), {static_cast<float>(x) / 4, static_cast<float>(y), 0, 0, 0});
  const ImageMapImage img(4, 2, px);
  ImageMap m;
  m.map_type = 2;
  EXPECT_EQ(image_map_color(m, img, {0.01, 0.75, 1}).green, 0.0);
  EXPECT_EQ(image_map_color(m, img, {0.01, 1.75, 1}).green, 0.0);
  EXPECT_EQ(image_map_color(m, img, {0.01, 0.25, 1}).green, 1.0);
  m.once = true;
  EXPECT_EQ(image_map_color(m, img, {0.01, 1.75, 1}).transmit, 1.0);
  // Torus (major radius 1): u about y as the sphere's, v around the tube
  // from its inner edge (v 0), under the tube to the outer edge (v 1/2):
  // just below the outer edge reads the image's lower half, just above it the upper.
  m = ImageMap{};
  m.map_type = 5;
  EXPECT_FLOAT_EQ(static_cast<float>(image_map_color(m, img, {-0.01, 0.1, 1.2}).red), 0.25f);
  EXPECT_EQ(image_map_color(m, img, {-0.01, -0.1, 1.2}).green, 1.0);
  EXPECT_EQ(image_map_color(m, img, {-0.01, 0.1, 1.2}).green, 0.0);
}

}  // namespace
}  // namespace vermeer
