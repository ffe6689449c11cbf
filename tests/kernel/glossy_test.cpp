// Glossy reflection and refraction (a Vermeer extension): the Phong lobe
// sampler, and renders - blur 0 is the mirror bit for bit, a uniform
// surrounding keeps its light exactly, a blurred edge keeps the image's
// total, and the glossy rays are counted.
#include "kernel_test_support.hpp"

#include "glossy.hpp"
#include "lens_sampler.hpp"

#include <vermeer/kernel/renderer.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace vermeer {
namespace {

using test::call;
using test::param;
using test::plugins;
using test::point_light;
using test::rgb;
using test::sphere;

TEST(PhongLobe, ExponentFromBlur) {
  EXPECT_EQ(glossy_exponent(1.0), 0.0);
  EXPECT_NEAR(glossy_exponent(0.1), 198.0, 1e-9);
  EXPECT_NEAR(glossy_exponent(0.5), 6.0, 1e-12);
}

TEST(PhongLobe, SamplesHaveTheLobesMeanCosineAndPointAlongItsAxis) {
  // E[cos a] = (n + 1) / (n + 2) for p ~ cos^n a; the stratified points
  // get it to well within the Monte Carlo error of 4096 random ones.
  const Vec3 axis = glm::normalize(Vec3{0.3, -0.8, 0.52});
  for (double blur : {1.0, 0.5, 0.2, 0.05}) {
    const double n = glossy_exponent(blur);
    double mean_cos = 0;
    Vec3 mean{0};
    constexpr int kCount = 4096;
    for (int i = 0; i < kCount; ++i) {
      const Vec3 w = sample_phong_lobe(axis, n, sobol_2d(static_cast<uint32_t>(i), 0x12345678u, 0x9abcdef0u));
      ASSERT_NEAR(glm::length(w), 1.0, 1e-12);
      ASSERT_GE(glm::dot(w, axis), -1e-12) << "a Phong lobe stays in the axis' hemisphere";
      mean_cos += glm::dot(w, axis) / kCount;
      mean += w / double(kCount);
    }
    EXPECT_NEAR(mean_cos, (n + 1) / (n + 2), 2e-3) << "blur " << blur;
    EXPECT_NEAR(glm::length(mean - axis * glm::dot(mean, axis)), 0.0, 2e-3) << "blur " << blur << ": no sideways drift";
  }
}

TEST(PhongLobe, BasisIsOrthonormal) {
  for (const Vec3 n : {Vec3{0, 0, 1}, Vec3{0, 0, -1}, glm::normalize(Vec3{1, 2, -3}), Vec3{1, 0, 0}}) {
    Vec3 a, b;
    orthonormal_basis(n, a, b);
    EXPECT_NEAR(glm::dot(a, b), 0.0, 1e-15);
    EXPECT_NEAR(glm::dot(a, n), 0.0, 1e-15);
    EXPECT_NEAR(glm::length(a), 1.0, 1e-15);
    EXPECT_NEAR(glm::length(glm::cross(a, b) - n), 0.0, 1e-15);
  }
}

// ---------------------------------------------------------------- renders

constexpr int kWidth = 40, kHeight = 30;

struct Rendered {
  Film film{1, 1};
  RenderStatistics stats;
  EffectPlan plan;
};

Rendered render(const description::Scene& s, int spp = 0, int threads = 0) {
  RenderOptions o;
  o.width = kWidth;
  o.height = kHeight;
  o.samples_per_pixel = spp;
  o.threads = threads;
  auto k = build_scene(s, plugins(), o);
  Rendered r;
  r.plan = k->plan();
  r.film = k->render(o, r.stats);
  return r;
}

/// A mirror floor with a sphere on it, under a light, in front of a wall.
description::Scene mirror_scene(double blur, int samples = 8) {
  description::Scene s;
  s.camera = test::camera({0, 2, -6}, {0, 0.5, 0});
  s.lights.push_back(point_light({3, 6, -5}, rgb(1, 1, 1)));
  s.background = rgb(0.5, 0.6, 0.8);
  description::Object floor;
  floor.shape = call("plane", {param("normal", Vec3{0, 1, 0}), param("distance", 0.0)});
  floor.texture.edit().pigment.color = rgb(0.2, 0.2, 0.2);
  floor.texture.edit().finish.reflection_min = floor.texture.edit().finish.reflection_max = Rgb(0.7);
  floor.texture.edit().finish.reflection_blur = blur;
  floor.texture.edit().finish.reflection_samples = samples;
  s.objects.push_back(floor);
  s.objects.push_back(sphere({0, 1, 1}, 1, rgb(1, 0.3, 0.2)));
  description::Object wall;
  wall.shape = call("box", {param("corner1", Vec3{-5, 0, 3}), param("corner2", Vec3{5, 3, 3.5})});
  wall.texture.edit().pigment.color = rgb(0.2, 0.8, 0.3);
  s.objects.push_back(wall);
  return s;
}

TEST(Glossy, BlurZeroIsTheMirrorBitForBit) {
  const Rendered mirror = render(mirror_scene(0.0));
  const Rendered zero = render(mirror_scene(0.0, 64));  // the sample count alone changes nothing
  EXPECT_FALSE(zero.plan.enabled(Effect::Glossy));
  EXPECT_EQ(zero.stats.rays.glossy, 0u);
  EXPECT_EQ(zero.stats.rays.reflection, mirror.stats.rays.reflection);
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) ASSERT_EQ(zero.film.mean(x, y), mirror.film.mean(x, y)) << x << "," << y;
  const Rendered glossy = render(mirror_scene(0.1));
  EXPECT_TRUE(glossy.plan.enabled(Effect::Glossy));
  double changed = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) changed += glm::length(glossy.film.mean(x, y) - mirror.film.mean(x, y));
  EXPECT_GT(changed, 1.0) << "a blur changes the reflections";
}

/// Only a glossy floor under a uniform sky: every reflected ray sees the
/// same colour.
description::Scene uniform_scene(double blur) {
  description::Scene s;
  s.camera = test::camera({0, 3, -4}, {0, 0, 0});
  s.background = rgb(0.5, 0.6, 0.8);
  description::Object floor;
  floor.shape = call("plane", {param("normal", Vec3{0, 1, 0}), param("distance", 0.0)});
  floor.texture.edit().pigment.color = rgb(0.2, 0.2, 0.2);
  floor.texture.edit().finish.ambient = Rgb(0);
  floor.texture.edit().finish.diffuse = 0;
  floor.texture.edit().finish.reflection_min = floor.texture.edit().finish.reflection_max = Rgb(0.7);
  floor.texture.edit().finish.reflection_blur = blur;
  s.objects.push_back(floor);
  return s;
}

TEST(Glossy, AUniformSurroundingKeepsItsLightExactly) {
  const Rendered mirror = render(uniform_scene(0.0));
  for (double blur : {0.05, 0.3, 1.0}) {
    const Rendered glossy = render(uniform_scene(blur));
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x)
        for (int k = 0; k < 3; ++k)
          ASSERT_NEAR(glossy.film.mean(x, y)[k], mirror.film.mean(x, y)[k], 1e-12) << blur << " " << x << "," << y;
    // Every reflected ray is a glossy one; at most 8 per floor pixel, fewer
    // only where a wide lobe at a grazing angle loses some below the floor.
    EXPECT_EQ(glossy.stats.rays.glossy, glossy.stats.rays.reflection);
    EXPECT_LE(glossy.stats.rays.glossy, 8 * mirror.stats.rays.reflection);
    EXPECT_GE(glossy.stats.rays.glossy, (blur < 0.5 ? 7 : 4) * mirror.stats.rays.reflection) << blur;
  }
}

/// A mirror seen from straight above, reflecting a black sky with a white
/// half-plane: a sharp edge the blur spreads, moving light across it.
description::Scene edge_scene(double blur) {
  description::Scene s;
  s.camera = test::camera({0, 5, 0}, {0, 0, 0});
  for (auto& p : s.camera.projection.parameters)
    if (p.name == "look_at") p.value = Vec3{0, 0, 0};
  s.camera.projection.parameters.push_back(param("sky", Vec3{0, 0, 1}));
  s.background = rgb(0, 0, 0);
  description::Object floor;
  floor.shape = call("plane", {param("normal", Vec3{0, 1, 0}), param("distance", 0.0)});
  floor.texture.edit().pigment.color = rgb(0, 0, 0);
  floor.texture.edit().finish.ambient = Rgb(0);
  floor.texture.edit().finish.diffuse = 0;
  floor.texture.edit().finish.reflection_min = floor.texture.edit().finish.reflection_max = Rgb(1.0);
  floor.texture.edit().finish.reflection_blur = blur;
  floor.texture.edit().finish.reflection_samples = 16;
  s.objects.push_back(floor);
  description::Object ceiling;  // above the camera: only its reflection is seen
  ceiling.shape = call("box", {param("corner1", Vec3{0, 8, -100}), param("corner2", Vec3{100, 8.1, 100})});
  ceiling.texture.edit().pigment.color = rgb(1, 1, 1);
  ceiling.texture.edit().finish.ambient = Rgb(1);
  ceiling.texture.edit().finish.diffuse = 0;
  s.objects.push_back(ceiling);
  return s;
}

TEST(Glossy, ABlurredEdgeKeepsTheImagesTotal) {
  const Rendered mirror = render(edge_scene(0.0), 16);
  const Rendered glossy = render(edge_scene(0.1), 16);
  double sharp = 0, blurred = 0, grey = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      sharp += mirror.film.mean(x, y).x;
      const double g = glossy.film.mean(x, y).x;
      blurred += g;
      if (g > 0.05 && g < 0.95) grey += 1;
    }
  EXPECT_NEAR(sharp, kWidth * kHeight / 2.0, kHeight) << "half the image is white, to within its middle column";
  EXPECT_NEAR(blurred / sharp, 1.0, 0.002);  // measured 1.00005
  EXPECT_GT(grey, 4 * kHeight) << "the edge has spread over several columns (measured 133 pixels)";
}

/// A sea of clear glass that lets everything through (transmit 1) below a
/// uniform sky: whichever way a ray refracts into it, it goes on to the sky.
/// (A closed glass solid would not do: a blurred ray can meet its far side
/// beyond the critical angle and stay trapped until max_trace_level, as
/// light in a real block of glass can.)
description::Scene slab_scene(double blur) {
  description::Scene s;
  s.camera = test::camera({0, 3, -4}, {0, 0, 0});
  s.background = rgb(0.5, 0.6, 0.8);
  description::Object slab;
  slab.shape = call("plane", {param("normal", Vec3{0, 1, 0}), param("distance", 0.0)});
  slab.texture.edit().pigment.color = Color5{1, 1, 1, 0, 1};
  slab.interior.ior = 1.5;
  slab.interior.blur = blur;
  slab.interior.where = SourceLocation{"test.pov", 4, 1};
  s.objects.push_back(slab);
  return s;
}

TEST(Glossy, BlurredRefractionLosesNoLight) {
  const Rendered clear = render(slab_scene(0.0));
  const Rendered frosted = render(slab_scene(0.2));
  EXPECT_FALSE(clear.plan.enabled(Effect::Glossy));
  EXPECT_TRUE(frosted.plan.enabled(Effect::Glossy));
  EXPECT_EQ(clear.stats.rays.glossy, 0u);
  EXPECT_GT(frosted.stats.rays.glossy, 7u * 600u) << "8 rays where the camera meets the glass";
  EXPECT_LE(frosted.stats.rays.glossy, frosted.stats.rays.refraction + frosted.stats.rays.reflection);
  EXPECT_EQ(frosted.stats.rays.depth_limited, 0u);
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x)
      for (int k = 0; k < 3; ++k) ASSERT_NEAR(frosted.film.mean(x, y)[k], clear.film.mean(x, y)[k], 1e-12) << x << "," << y;
}

TEST(Glossy, SameImageWhateverTheThreadCount) {
  const Rendered a = render(mirror_scene(0.2), 4, 1), b = render(mirror_scene(0.2), 4, 2);
  EXPECT_EQ(a.stats.rays.glossy, b.stats.rays.glossy);
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) ASSERT_EQ(a.film.mean(x, y), b.film.mean(x, y)) << x << "," << y;
}

}  // namespace
}  // namespace vermeer
