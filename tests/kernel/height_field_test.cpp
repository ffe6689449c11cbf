// The height_field plugin (POV-Ray 3.7 "Height Field") and the image
// parameter behind it (VM_PARAM_IMAGE: the kernel reads the file): heights
// of grey, colour and palette images as POV-Ray takes them, hits on
// vertices and across cells, the grid walk against every triangle, the
// inside rule, smooth normals, the water level, unreadable files, and
// height fields sampled from a function (`function W, H { ... }`).
#include "primitive_test_support.hpp"

#include <vermeer/function.hpp>
#include <vermeer/kernel/error.hpp>
#include <vermeer/kernel/image_io.hpp>

#include <gtest/gtest.h>
#include <png.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <vector>

namespace vermeer {
namespace {

namespace fs = std::filesystem;
using test::call;
using test::param;
using Collect = test::CollectHits;
using test::plugins;

fs::path temp_file(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "vermeer-height-field-test";
  fs::create_directories(dir);
  return dir / name;
}

/// An 8-bit image with `channels` channels, values v(x, y) / 255 (y from the top).
template <class F>
fs::path write_image(const std::string& name, int w, int h, int channels, F value) {
  FloatImage image;
  image.width = w;
  image.height = h;
  image.channels = channels;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < channels; ++c) image.pixels.push_back(value(x, y, c) / 255.0f);
  const fs::path path = temp_file(name);
  write_image_file(path, image);
  return path;
}

/// A palette PNG (colour type 3) whose palette maps index i to grey 255 - i,
/// so that its colours and its indices give different heights.
fs::path write_palette_png(const std::string& name, int w, int h, const std::vector<unsigned char>& indices) {
  const fs::path path = temp_file(name);
  std::FILE* file = std::fopen(path.c_str(), "wb");
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(file);
    return {};
  }
  png_init_io(png, file);
  png_set_IHDR(png, info, w, h, 8, PNG_COLOR_TYPE_PALETTE, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  std::vector<png_color> palette(256);
  for (int i = 0; i < 256; ++i) palette[i].red = palette[i].green = palette[i].blue = static_cast<png_byte>(255 - i);
  png_set_PLTE(png, info, palette.data(), 256);
  png_write_info(png, info);
  for (int y = 0; y < h; ++y) png_write_row(png, const_cast<png_bytep>(&indices[static_cast<std::size_t>(y) * w]));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  std::fclose(file);
  return path;
}

PluginObject<Primitive> height_field(const fs::path& file, std::vector<Parameter> more = {}) {
  std::vector<Parameter> ps{param("file", file.string())};
  for (auto& p : more) ps.push_back(std::move(p));
  return plugins().create_primitive(call("height_field", std::move(ps)));
}

/// Where a ray straight down at (x, z) meets the surface.
double height_at(const Primitive& hf, double x, double z) {
  SurfaceHit h;
  if (!hf.intersect(Ray{Vec3{x, 2, z}, Vec3{0, -1, 0}}, 0, kInfinity, h)) return -1;
  return 2 - h.t;
}

TEST(HeightField, GreyImageHeightsAtTheVertices) {
  // 3 x 3, values by pixel; z = 0 is the image's bottom row (y = 2).
  const int v[3][3] = {{0, 64, 128}, {255, 32, 16}, {200, 100, 50}};
  const fs::path path = write_image("grey.png", 3, 3, 1, [&](int x, int y, int) { return float(v[y][x]); });
  auto hf = height_field(path);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 3; ++x) {
      const double expected = std::floor(float(v[y][x] / 255.0f) * 65535.0f) / 65536.0;
      // Just inside the image at its edges (x, z = 1 is outside POV-Ray's inside rule, not its surface).
      const double px = std::min(x * 0.5, 1.0), pz = std::min((2 - y) * 0.5, 1.0);
      EXPECT_NEAR(height_at(*hf, px, pz), expected, 1e-12) << x << ", " << y;
    }
  // Between vertices: on the lower triangle's plane.
  const double h00 = std::floor(float(200 / 255.0f) * 65535.0f) / 65536.0;
  const double h10 = std::floor(float(100 / 255.0f) * 65535.0f) / 65536.0;
  EXPECT_NEAR(height_at(*hf, 0.25, 0), 0.5 * (h00 + h10), 1e-12);
  // Outside the image's x and z: no surface.
  EXPECT_LT(height_at(*hf, 1.2, 0.5), 0);
  EXPECT_LT(height_at(*hf, 0.5, -0.1), 0);
}

TEST(HeightField, ColourAndPaletteImagesAsPovRayReadsThem) {
  // 8-bit colour: red is the high byte, green the low.
  const fs::path rgb = write_image("rgb.png", 2, 2, 3, [](int x, int y, int c) {
    return c == 0 ? float(10 + 100 * x) : c == 1 ? float(7 * (y + 1)) : 255.0f;
  });
  auto colour = height_field(rgb, {param("png", true)});
  EXPECT_NEAR(height_at(*colour, 0, 0), (10 * 256 + 14) / 65536.0, 1e-9);   // bottom row: y = 1
  EXPECT_NEAR(height_at(*colour, 1, 1), (110 * 256 + 7) / 65536.0, 1e-9);
  // A palette image: the index, times 256 (not the palette's grey).
  const fs::path pal = write_palette_png("palette.png", 2, 2, {10, 20, 30, 250});
  ASSERT_FALSE(pal.empty());
  const FloatImage read = read_image_file(pal);
  ASSERT_EQ(read.palette_indices.size(), 4u);
  EXPECT_EQ(read.palette_indices[3], 250);
  auto indexed = height_field(pal);
  EXPECT_NEAR(height_at(*indexed, 0, 0), 30 * 256 / 65536.0, 1e-12);  // bottom-left pixel
  EXPECT_NEAR(height_at(*indexed, 1, 0), 250 * 256 / 65536.0, 1e-12);
  EXPECT_NEAR(height_at(*indexed, 0, 1), 10 * 256 / 65536.0, 1e-12);
}

fs::path bumpy_image() {
  return write_image("bumpy.png", 24, 17, 1, [](int x, int y, int) {
    return float(127.5 + 120 * std::sin(0.7 * x) * std::cos(0.9 * y));
  });
}

TEST(HeightField, TheGridWalkFindsWhatEveryTriangleFinds) {
  auto hf = height_field(bumpy_image());
  TriangleArrays tris;
  ASSERT_TRUE(hf->triangles(tris));
  EXPECT_EQ(tris.triangle_count, 2u * 23 * 16);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(0, 1);
  int hits = 0;
  for (int r = 0; r < 400; ++r) {
    const Vec3 target{unit(rng), unit(rng), unit(rng)};
    const Vec3 dir = glm::normalize(Vec3{unit(rng) - 0.5, -unit(rng), unit(rng) - 0.5});
    const Ray ray{target - 3.0 * dir, dir};
    SurfaceHit walked, best;
    best.t = kInfinity;
    const bool found = hf->intersect(ray, 0, kInfinity, walked);
    for (std::size_t i = 0; i < tris.triangle_count; ++i) {
      SurfaceHit h;
      if (hf->intersect_triangle(ray, i, 0, best.t, h)) best = h;
    }
    ASSERT_EQ(found, best.t < kInfinity) << "ray " << r;
    if (found) {
      EXPECT_DOUBLE_EQ(walked.t, best.t) << "ray " << r;
      ++hits;
    }
  }
  EXPECT_GT(hits, 150);
}

TEST(HeightField, CrossingsAgreeWithTheInsideRule) {
  auto hf = height_field(bumpy_image());
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(0, 1);
  int checked = 0;
  for (int r = 0; r < 300; ++r) {
    // Grazing rays from above, so they cross the bumps several times.
    const Vec3 dir = glm::normalize(Vec3{unit(rng) - 0.5, -0.15 * unit(rng), unit(rng) - 0.5});
    const Vec3 target{0.2 + 0.6 * unit(rng), 0.5, 0.2 + 0.6 * unit(rng)};
    const Ray ray{target - 0.5 * dir, dir};
    Collect c;
    hf->all_hits(ray, 0, kInfinity, c);
    for (std::size_t i = 0; i + 1 < c.hits.size(); ++i) {
      EXPECT_NE(c.entering[i], c.entering[i + 1]) << "ray " << r;
      const Vec3 mid = ray.origin + 0.5 * (c.hits[i].t + c.hits[i + 1].t) * dir;
      if (mid.x < 0 || mid.x >= 1 || mid.z < 0 || mid.z >= 1) continue;
      EXPECT_EQ(hf->inside(mid), c.entering[i]) << "ray " << r << " crossing " << i;
      ++checked;
    }
    const Vec3& o = ray.origin;
    if (!c.hits.empty() && o.x >= 0 && o.x < 1 && o.z >= 0 && o.z < 1) {
      EXPECT_EQ(c.entering[0], !hf->inside(o));
    }
    for (const SurfaceHit& h : c.hits) EXPECT_GT(h.normal.y, 0);  // the solid is below
  }
  EXPECT_GT(checked, 100);
  EXPECT_TRUE(hf->inside(Vec3{0.5, 0.001, 0.5}));
  EXPECT_FALSE(hf->inside(Vec3{0.5, 0.999, 0.5}));
  EXPECT_FALSE(hf->inside(Vec3{1.0, 0.001, 0.5}));  // POV-Ray: x < 1 only
}

TEST(HeightField, SmoothNormalsOnARampAreTheRampsNormal) {
  const fs::path ramp = write_image("ramp.png", 5, 5, 1, [](int x, int, int) { return float(40 * x); });
  auto flat = height_field(ramp);
  auto smooth = height_field(ramp, {param("smooth", true)});
  for (double x : {0.1, 0.4, 0.77}) {
    SurfaceHit a, b;
    const Ray ray{Vec3{x, 2, 0.3}, Vec3{0, -1, 0}};
    ASSERT_TRUE(flat->intersect(ray, 0, kInfinity, a));
    ASSERT_TRUE(smooth->intersect(ray, 0, kInfinity, b));
    EXPECT_NEAR(a.t, b.t, 1e-15);
    // POV-Ray keeps smooth normals to 1/32767 in grid units (a pixel across,
    // 1/65536 up), where a steep ramp's normal is nearly level: its small
    // y component keeps few digits.
    EXPECT_GT(glm::dot(glm::normalize(a.normal), glm::normalize(b.normal)), 0.999) << x;
  }
  // On bumps they differ from the facets'.
  auto bumpy_flat = height_field(bumpy_image());
  auto bumpy_smooth = height_field(bumpy_image(), {param("smooth", true)});
  SurfaceHit a, b;
  const Ray ray{Vec3{0.33, 2, 0.41}, Vec3{0, -1, 0}};
  ASSERT_TRUE(bumpy_flat->intersect(ray, 0, kInfinity, a));
  ASSERT_TRUE(bumpy_smooth->intersect(ray, 0, kInfinity, b));
  EXPECT_LT(glm::dot(glm::normalize(a.normal), glm::normalize(b.normal)), 0.9999);
}

TEST(HeightField, WaterLevelCutsTheSurface) {
  const fs::path ramp = write_image("ramp2.png", 5, 5, 1, [](int x, int, int) { return float(60 * x); });
  auto hf = height_field(ramp, {param("water_level", 0.5)});
  TriangleArrays tris;
  EXPECT_FALSE(hf->triangles(tris));  // cut triangles are walked, not native
  EXPECT_LT(height_at(*hf, 0.25, 0.5), 0);  // below the water: gone
  EXPECT_NEAR(height_at(*hf, 0.9, 0.5), std::floor(float(180 / 255.0f) * 65535.0f) / 65536.0 * 0.4 +
                                            std::floor(float(240 / 255.0f) * 65535.0f) / 65536.0 * 0.6,
              1e-9);
  EXPECT_TRUE(hf->inside(Vec3{0.25, 0.45, 0.5}));
}

TEST(HeightField, UnreadableImagesAreErrorsAtTheName) {
  const fs::path bogus = temp_file("not-an-image.png");
  std::FILE* f = std::fopen(bogus.c_str(), "w");
  std::fputs("hello", f);
  std::fclose(f);
  try {
    height_field(bogus);
    FAIL() << "no error";
  } catch (const KernelError& e) {
    EXPECT_NE(std::string(e.what()).find("not-an-image.png"), std::string::npos) << e.what();
    EXPECT_EQ(e.where().line, 1);
  }
  const fs::path tiny = write_image("tiny.png", 1, 4, 1, [](int, int, int) { return 9.0f; });
  EXPECT_THROW(height_field(tiny), KernelError);
}

/// a * x + b * y + c as a compiled function.
FunctionRef linear(double a, double b, double c) {
  using C = FunctionOpCode;
  auto f = std::make_shared<Function>();
  f->parameters = {"x", "y", "z"};
  f->constants = {a, b, c};
  f->code = {{C::Constant, 0}, {C::Argument, 0}, {C::Multiply, 0}, {C::Constant, 1}, {C::Argument, 1},
             {C::Multiply, 0}, {C::Add, 0},      {C::Constant, 2}, {C::Add, 0}};
  return f;
}

PluginObject<Primitive> function_field(FunctionRef f, Vec3 resolution, std::vector<Parameter> more = {}) {
  std::vector<Parameter> ps{param("function", std::move(f)), param("function_resolution", resolution)};
  for (auto& p : more) ps.push_back(std::move(p));
  return plugins().create_primitive(call("height_field", std::move(ps)));
}

TEST(HeightField, AFunctionIsSampledOnItsGridAsPovRaysFunctionImage) {
  // F = 0.2 x + 0.7 y on 5 x 4 samples: column j at x = j / 4, image row i
  // (from the top) at y = i / 3, and the field's row z is the image's row
  // 3 - z, so z = 0 is y = 1. Stored as F * 65535 truncated to 16 bits.
  auto hf = function_field(linear(0.2, 0.7, 0), Vec3{5, 4, 0});
  for (int z = 0; z < 4; ++z)
    for (int j = 0; j < 5; ++j) {
      const double f = 0.2 * (j / 4.0) + 0.7 * ((3 - z) / 3.0);
      const double expected = std::floor(float(f) * 65535.0f) / 65536.0;
      const double px = std::min(j / 4.0, 1.0 - 1e-12), pz = std::min(z / 3.0, 1.0 - 1e-12);
      EXPECT_NEAR(height_at(*hf, px, pz), expected, 1e-9) << j << ", " << z;
    }
  // A resolution is rounded to the nearest whole number (POV-Ray's int(W + 0.5)).
  auto rounded = function_field(linear(0.2, 0.7, 0), Vec3{4.6, 3.5, 0});
  EXPECT_NEAR(height_at(*rounded, 0.25, 0), height_at(*hf, 0.25, 0), 1e-12);
  // The field hands its triangles to the kernel as an image's does (its
  // lowest height is 0, which the default water level 0 does not cut).
  TriangleArrays tris;
  ASSERT_TRUE(hf->triangles(tris));
  EXPECT_EQ(tris.triangle_count, 2u * 4 * 3);
}

TEST(HeightField, FunctionHeightsAgreeWithPovRaysTrace) {
  // Figures from POV-Ray 3.7.0.10's trace() straight down at (x, z) on the
  // same height fields (`height_field { function 5, 5 { ... } }`).
  struct Probe {
    FunctionRef f;
    double x, z, povray_y;
  };
  const Probe probes[] = {
      {linear(0, 1, 0), 0.01, 0.01, 0.989985},    {linear(0, 1, 0), 0.01, 0.5, 0.499985},
      {linear(0, 1, 0), 0.5, 0.99, 0.009999},     {linear(1.25, 0, 0), 0.5, 0.5, 0.624985},
      {linear(1.25, 0, 0), 0.74, 0.5, 0.924985},  // 1.25 x wraps past 1: 0.25 at x = 1
      {linear(1.25, 0, 0), 0.99, 0.5, 0.277470},  {linear(0, 0, -0.25), 0.3, 0.3, 0.750015},  // -0.25 wraps to 0.75
  };
  for (const Probe& p : probes) {
    auto hf = function_field(p.f, Vec3{5, 5, 0});
    EXPECT_NEAR(height_at(*hf, p.x, p.z), p.povray_y, 2e-6) << p.x << ", " << p.z;
  }
}

TEST(HeightField, AFunctionNeedsItsResolutionAndExcludesAFile) {
  EXPECT_THROW(plugins().create_primitive(call("height_field", {})), KernelError);
  EXPECT_THROW(plugins().create_primitive(call("height_field", {param("function", linear(0, 1, 0))})), KernelError);
  EXPECT_THROW(function_field(linear(0, 1, 0), Vec3{1, 5, 0}), KernelError);
  EXPECT_THROW(function_field(linear(0, 1, 0), Vec3{1e6, 1e6, 0}), KernelError);
  const fs::path ramp = write_image("ramp3.png", 3, 3, 1, [](int x, int, int) { return float(60 * x); });
  EXPECT_THROW(function_field(linear(0, 1, 0), Vec3{5, 5, 0}, {param("file", ramp.string())}), KernelError);
}

}  // namespace
}  // namespace vermeer
