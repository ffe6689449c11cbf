// Normal perturbation and compiled textures against values worked out from
// POV-Ray 3.7's definitions ("Normal", "Slope Maps", "Normal Maps",
// "Layered Textures", "Texture Maps").
#include "compiled_texture.hpp"
#include "image_map.hpp"
#include "noise.hpp"
#include "normal.hpp"

#include <vermeer/kernel/image_io.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include <unistd.h>

namespace vermeer {
namespace {

using description::Pattern;

description::Normal with(Pattern p, double amount) {
  description::Normal n;
  n.pattern.pattern = p;
  n.amount = amount;
  return n;
}

TEST(Normal, BumpsAddScaledVectorNoise) {
  const CompiledNormal n(with(Pattern::Bumps, 0.5), Mat4(1.0), 2, 10);
  const Vec3 p{0.3, 1.7, -2.2};
  const Vec3 expected = glm::normalize(Vec3(0, 1, 0) + 0.5 * pov_dnoise(p));
  const Vec3 got = n.perturb({0, 1, 0}, p);
  EXPECT_NEAR(got.x, expected.x, 1e-12);
  EXPECT_NEAR(got.y, expected.y, 1e-12);
  EXPECT_NEAR(got.z, expected.z, 1e-12);
  EXPECT_NEAR(glm::length(got), 1.0, 1e-12);
  // Zero bump size leaves the normal alone.
  const CompiledNormal flat(with(Pattern::Bumps, 0.0), Mat4(1.0), 2, 10);
  EXPECT_NEAR(flat.perturb({0, 1, 0}, p).y, 1.0, 1e-15);
}

TEST(Normal, PatternScaleMovesTheBumpsWithIt) {
  // A pattern scaled by 2 reads the noise at half the coordinates.
  const CompiledNormal scaled(with(Pattern::Bumps, 0.5), Mat4(2.0, 0, 0, 0, 0, 2.0, 0, 0, 0, 0, 2.0, 0, 0, 0, 0, 1.0), 2, 10);
  const CompiledNormal plain(with(Pattern::Bumps, 0.5), Mat4(1.0), 2, 10);
  const Vec3 a = scaled.perturb({0, 0, 1}, {1.0, 2.0, 3.0});
  const Vec3 b = plain.perturb({0, 0, 1}, {0.5, 1.0, 1.5});
  EXPECT_NEAR(glm::length(a - b), 0.0, 1e-12);
}

TEST(Normal, GradientSlopeTiltsAgainstTheGradient) {
  // A ramp rising along x: the four-point slope (fudge factor -5) tilts the
  // normal towards -x, by the same amount wherever the ramp is linear.
  description::Normal g = with(Pattern::Gradient, 1.0);
  g.pattern.gradient = {1, 0, 0};
  const CompiledNormal n(g, Mat4(1.0), 2, 10);
  const Vec3 a = n.perturb({0, 1, 0}, {0.3, 0, 0});
  const Vec3 b = n.perturb({0, 1, 0}, {0.6, 0, 0});
  EXPECT_LT(a.x, -0.1);
  EXPECT_NEAR(glm::length(a - b), 0.0, 1e-7);  // Pyramid_Vect has nine digits
  // The sum over the tetrahedron of (x . d) d is 4/3 x; times -5 * 0.02.
  const Vec3 expected = glm::normalize(Vec3(-5.0 * 0.02 * 4.0 / 3.0 * 1.0 / 0.02 * 0.02, 1, 0));
  EXPECT_NEAR(a.x, expected.x, 1e-6);
  // A slope map flattening the ramp to a constant height removes the tilt.
  g.slope_map = {{0, 0.5, 0}, {1, 0.5, 0}};
  const CompiledNormal flat(g, Mat4(1.0), 2, 10);
  EXPECT_NEAR(flat.perturb({0, 1, 0}, {0.3, 0, 0}).x, 0.0, 1e-7);
}

TEST(Normal, NormalMapBlendsItsEntries) {
  description::Normal m = with(Pattern::Gradient, 0.5);
  m.pattern.gradient = {1, 0, 0};
  m.normal_map = {{0.0, with(Pattern::Bumps, 0.0)}, {1.0, with(Pattern::Bumps, 2.0)}};
  const CompiledNormal n(m, Mat4(1.0), 2, 10);
  const Vec3 p{0.25, 0.4, 0.7};
  const Vec3 flat{0, 1, 0};
  const Vec3 bumpy = glm::normalize(flat + 2.0 * pov_dnoise(p));
  const Vec3 expected = glm::normalize(0.75 * flat + 0.25 * bumpy);
  const Vec3 got = n.perturb(flat, p);
  EXPECT_NEAR(glm::length(got - expected), 0.0, 1e-12);
}

TEST(Normal, WaveSourcesAreUnitAndDeterministic) {
  const WaveSources& w = wave_sources(10);
  ASSERT_EQ(w.centres.size(), 10u);
  for (size_t i = 0; i < 10; ++i) {
    EXPECT_NEAR(glm::length(w.centres[i]), 1.0, 1e-12);
    EXPECT_GE(w.frequencies[i], 0.01);
    EXPECT_LT(w.frequencies[i], 1.02);
  }
  EXPECT_EQ(&wave_sources(10), &w);  // cached
  EXPECT_NE(w.frequencies[0], w.frequencies[1]);
}

TEST(CompiledTexture, LayersFilterTheShadowAndMapsBlendIt) {
  description::Texture top;
  top.pigment.color = {1, 0.5, 0, 0.5, 0.25};  // filter 0.5, transmit 0.25
  description::Texture below;
  below.pigment.color = {0, 0, 1, 0, 1};  // fully transmitting
  top.layers.push_back(below);
  const description::GlobalSettings g;
  const CompiledTexture t = compile_texture(top, Mat4(1.0), Mat4(1.0), g);
  ASSERT_EQ(t.layers.size(), 2u);
  const Rgb f = t.shadow_filter({0, 0, 0});
  EXPECT_DOUBLE_EQ(f.x, 1 * 0.5 + 0.25);
  EXPECT_DOUBLE_EQ(f.z, 0.25);
  EXPECT_FALSE(t.opaque());

  description::Texture map;
  map.map_pattern.pattern = Pattern::Gradient;
  map.map_pattern.gradient = {1, 0, 0};
  description::Texture clear, solid;
  clear.pigment.color = {1, 1, 1, 0, 1};
  solid.pigment.color = {1, 1, 1, 0, 0};
  map.texture_map = {{0.0, clear}, {1.0, solid}};
  const CompiledTexture m = compile_texture(map, Mat4(1.0), Mat4(1.0), g);
  EXPECT_TRUE(m.patterned());
  EXPECT_NEAR(m.shadow_filter({0.25, 0, 0}).x, 0.75, 1e-4);
  EXPECT_FALSE(m.opaque());
  map.texture_map[0].texture = solid;
  EXPECT_TRUE(compile_texture(map, Mat4(1.0), Mat4(1.0), g).opaque());
}

TEST(CompiledTexture, SearchFindsTheEntriesEitherSide) {
  CompiledTexture::Entry a{0.2, nullptr}, b{0.6, nullptr};
  const std::vector<CompiledTexture::Entry> map{a, b};
  size_t prev, cur;
  double w;
  search_texture_map(map, 0.4, prev, cur, w);
  EXPECT_EQ(prev, 0u);
  EXPECT_EQ(cur, 1u);
  EXPECT_NEAR(w, 0.5, 1e-12);
  search_texture_map(map, 0.1, prev, cur, w);
  EXPECT_EQ(prev, cur);
  EXPECT_EQ(cur, 0u);
  search_texture_map(map, 0.9, prev, cur, w);
  EXPECT_EQ(cur, 1u);
  EXPECT_EQ(prev, cur);
}

/// An 8 x 8 grey PNG whose value is `value(column)`, written for the test.
std::string grey_png(const std::string& name, double (*value)(int)) {
  FloatImage img;
  img.width = img.height = 8;
  img.channels = 3;
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x)
      for (int c = 0; c < 3; ++c) img.pixels.push_back(static_cast<float>(value(x)));
  const auto path = std::filesystem::temp_directory_path() / (name + "-" + std::to_string(::getpid()) + ".png");
  write_image_file(path, img);
  return path.string();
}

description::Normal bump_map(const std::string& file, double amount) {
  description::Normal n = with(Pattern::ImageMap, amount);
  n.pattern.image.file = file;
  n.pattern.image.data = true;
  n.pattern.frequency = 0.0;
  return n;
}

TEST(Normal, BumpMapTiltsAwayFromRisingHeights) {
  // The image lies in the x-y plane (planar map); seen from -z, heights
  // rising with x tilt the normal toward -x, more with a larger bump_size;
  // a flat image leaves it as it is.
  const std::string flat = grey_png("vermeer-bump-flat", [](int) { return 0.5; });
  const std::string ramp = grey_png("vermeer-bump-ramp", [](int x) { return x / 8.0; });
  const Vec3 n(0, 0, -1);
  const Vec3 p(0.45, 0.5, 0);
  const CompiledNormal level(bump_map(flat, 5.0), Mat4(1.0), 2, 10);
  const Vec3 a = level.perturb(n, p);
  EXPECT_NEAR(a.x, 0.0, 1e-12);
  EXPECT_NEAR(a.y, 0.0, 1e-12);
  EXPECT_NEAR(a.z, -1.0, 1e-12);
  const CompiledNormal gentle(bump_map(ramp, 1.0), Mat4(1.0), 2, 10);
  const CompiledNormal steep(bump_map(ramp, 8.0), Mat4(1.0), 2, 10);
  const Vec3 g = gentle.perturb(n, p), s = steep.perturb(n, p);
  EXPECT_LT(g.x, 0.0);
  EXPECT_LT(s.x, g.x);
  EXPECT_NEAR(g.y, 0.0, 1e-6);  // nothing changes along y (but the stored floats)
  EXPECT_NEAR(glm::length(s), 1.0, 1e-12);
  // `once`: outside the unit square the normal is left alone.
  description::Normal once = bump_map(ramp, 8.0);
  once.pattern.image.once = true;
  const Vec3 outside = CompiledNormal(once, Mat4(1.0), 2, 10).perturb(n, {1.5, 0.5, 0});
  EXPECT_NEAR(outside.z, -1.0, 1e-12);
  std::filesystem::remove(flat);
  std::filesystem::remove(ramp);
}

TEST(Normal, UvMappedNormalsReadThePatternAtTheSurfacesUv) {
  // The same bumps read at (u, v, 0) whatever the point; two points with
  // one uv tilt alike.
  description::Normal uv = with(Pattern::Bumps, 0.8);
  uv.pattern.uv_mapping = true;
  const CompiledNormal n(uv, Mat4(1.0), 2, 10);
  const Vec3 up(0, 1, 0);
  const Vec3 a = n.perturb(up, {5, 0, 7}, {0.3, 0.6});
  const Vec3 b = n.perturb(up, {-2, 1, 3}, {0.3, 0.6});
  EXPECT_EQ(a, b);
  const CompiledNormal plain(with(Pattern::Bumps, 0.8), Mat4(1.0), 2, 10);
  EXPECT_EQ(a, plain.perturb(up, {0.3, 0.6, 0}));
}

TEST(Normal, PngPaletteReadsAnIndexedFilesColours) {
  // test.png is a 4-bit indexed PNG: up to 16 entries; an RGB file has none.
  const auto palette = png_palette("/usr/share/povray-3.7/include/test.png");
  EXPECT_GE(palette.size(), 2u);
  EXPECT_LE(palette.size(), 16u);
  const std::string ramp = grey_png("vermeer-palette-rgb", [](int x) { return x / 8.0; });
  EXPECT_TRUE(png_palette(ramp).empty());
  EXPECT_TRUE(png_palette("/no/such/file.png").empty());
  std::filesystem::remove(ramp);
}

}  // namespace
}  // namespace vermeer
