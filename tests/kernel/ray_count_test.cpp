// Ray counts by kind that follow exactly from a scene's geometry: what the
// effect plan promises (an effect nothing calls for costs no ray) and what
// adc_bailout and max_trace_level cut off (counted, not silently dropped).
#include "kernel_test_support.hpp"

#include <vermeer/kernel/renderer.hpp>

#include <gtest/gtest.h>

namespace vermeer {
namespace {

using test::call;
using test::camera;
using test::param;
using test::plugins;
using test::point_light;
using test::rgb;
using test::sphere;

constexpr int kW = 20, kH = 15;
constexpr uint64_t kPixels = kW * kH;

description::Object plane(Vec3 normal, double distance, Color5 colour) {
  description::Object o;
  o.shape = call("plane", {param("normal", normal), param("distance", distance)});
  o.texture.edit().pigment.color = colour;
  return o;
}

void mirror(description::Object& o, double reflection) {
  o.texture.edit().finish.reflection_min = o.texture.edit().finish.reflection_max = Rgb{reflection};
}

RenderStatistics render(const description::Scene& s, EffectPlan* plan = nullptr) {
  RenderOptions o;
  o.width = kW;
  o.height = kH;
  o.threads = 2;
  auto scene = build_scene(s, plugins(), o);
  if (plan) *plan = scene->plan();
  RenderStatistics stats;
  scene->render(o, stats);
  return stats;
}

// The camera between two parallel mirrors at z = +1 and z = -1, facing
// each other: every camera ray hits the first, and every reflected ray the
// other, for ever - the light at the camera lights each hit from in front.
description::Scene hall_of_mirrors(double reflection) {
  description::Scene s;
  s.camera = camera({0, 0, 0}, {0, 0, 1});
  s.lights.push_back(point_light({0, 0, 0}, rgb(1, 1, 1)));
  s.objects.push_back(plane({0, 0, -1}, -1, rgb(0.5, 0.5, 0.5)));  // z = 1, facing -z
  s.objects.push_back(plane({0, 0, 1}, -1, rgb(0.5, 0.5, 0.5)));   // z = -1, facing +z
  mirror(s.objects[0], reflection);
  mirror(s.objects[1], reflection);
  return s;
}

TEST(RayCounts, APointLightCostsExactlyOneShadowRayPerShadingPoint) {
  // A plane filling the view: every camera ray shades one point.
  description::Scene s;
  s.camera = camera({0, 0, -5}, {0, 0, 0});
  s.lights.push_back(point_light({1, 2, -6}, rgb(1, 1, 1)));
  s.objects.push_back(plane({0, 0, -1}, 0, rgb(1, 1, 1)));
  const RenderStatistics one = render(s);
  EXPECT_EQ(one.rays.camera, kPixels);
  EXPECT_EQ(one.rays.shadow, kPixels);
  EXPECT_EQ(one.rays.area_shadow, 0u);
  s.lights.push_back(point_light({-1, 0, -3}, rgb(1, 1, 1)));
  EXPECT_EQ(render(s).rays.shadow, 2 * kPixels);
  // A light behind the surface (and no diffuse_back) costs none.
  s.lights.push_back(point_light({0, 0, 4}, rgb(1, 1, 1)));
  EXPECT_EQ(render(s).rays.shadow, 2 * kPixels);
  // Every reflected hit is a shading point too: at max_trace_level L each
  // camera ray shades L points between the mirrors.
  description::Scene h = hall_of_mirrors(1.0);
  h.globals.max_trace_level = 4;
  const RenderStatistics mirrors = render(h);
  EXPECT_EQ(mirrors.rays.shadow, 4 * kPixels);
}

TEST(RayCounts, DepthLimitedRaysAreCountedOncePerPath) {
  for (int level : {1, 3, 6}) {
    description::Scene s = hall_of_mirrors(1.0);  // weight never falls: only depth stops it
    s.globals.max_trace_level = level;
    const RenderStatistics stats = render(s);
    EXPECT_EQ(stats.rays.camera, kPixels);
    EXPECT_EQ(stats.rays.reflection, static_cast<uint64_t>(level - 1) * kPixels) << level;
    EXPECT_EQ(stats.rays.depth_limited, kPixels) << level;
    EXPECT_EQ(stats.rays.bailed_out, 0u) << level;
  }
}

TEST(RayCounts, BailedOutRaysAreCountedWhereTheirWeightFallsBelowAdcBailout) {
  // Reflection 0.5: weights 0.5, 0.25, 0.125, ... With adc_bailout 0.2
  // two bounces are traced and the third is cut; with 0.1 three.
  for (const auto& [bailout, traced] : {std::pair{0.2, 2u}, std::pair{0.1, 3u}}) {
    description::Scene s = hall_of_mirrors(0.5);
    s.globals.max_trace_level = 10;
    s.globals.adc_bailout = bailout;
    const RenderStatistics stats = render(s);
    EXPECT_EQ(stats.rays.reflection, traced * kPixels) << bailout;
    EXPECT_EQ(stats.rays.bailed_out, kPixels) << bailout;
    EXPECT_EQ(stats.rays.depth_limited, 0u) << bailout;
  }
}

TEST(RayCounts, NoTransparentObjectMeansNoRefractionRaysWhateverTheInterior) {
  // Mirrors with a glass interior (ior 1.5) but opaque pigments: light
  // cannot enter them, so nothing refracts.
  description::Scene s = hall_of_mirrors(0.5);
  for (auto& o : s.objects) o.interior.ior = 1.5;
  s.globals.max_trace_level = 3;
  EffectPlan plan;
  const RenderStatistics stats = render(s, &plan);
  EXPECT_FALSE(plan.enabled(Effect::Refraction));
  EXPECT_TRUE(plan.enabled(Effect::Reflection));
  EXPECT_EQ(stats.rays.refraction, 0u);
  EXPECT_EQ(stats.rays.reflection, 2 * kPixels);
  // One object's filter lets light through: now it refracts.
  s.objects[0].texture.edit().pigment.color.filter = 0.5;
  const RenderStatistics glass = render(s, &plan);
  EXPECT_TRUE(plan.enabled(Effect::Refraction));
  EXPECT_GT(glass.rays.refraction, 0u);
}

TEST(RayCounts, OnlyADispersiveInteriorSplitsRaysIntoSpectralBands) {
  // A glass half-space filling the view: every camera ray refracts into it
  // once and leaves the scene.
  description::Scene s;
  s.camera = camera({0, 0, -5}, {0, 0, 0});
  s.objects.push_back(plane({0, 0, -1}, 0, Color5{1, 1, 1, 1, 0}));
  s.objects[0].interior.ior = 1.5;
  EffectPlan plan;
  const RenderStatistics rgb_glass = render(s, &plan);
  EXPECT_TRUE(plan.enabled(Effect::Refraction));
  EXPECT_FALSE(plan.enabled(Effect::Dispersion)) << "dispersion 1 is the default: no spectral sampling";
  EXPECT_EQ(rgb_glass.rays.refraction, kPixels);
  EXPECT_EQ(rgb_glass.rays.spectral, 0u);
  // Dispersion splits each refracted ray into dispersion_samples bands.
  for (int bands : {2, 7, 12}) {
    s.objects[0].interior.dispersion = 1.1;
    s.objects[0].interior.dispersion_samples = bands;
    const RenderStatistics split = render(s, &plan);
    EXPECT_TRUE(plan.enabled(Effect::Dispersion));
    EXPECT_EQ(split.rays.spectral, static_cast<uint64_t>(bands) * kPixels) << bands;
    EXPECT_EQ(split.rays.refraction, static_cast<uint64_t>(bands) * kPixels) << bands;
    EXPECT_EQ(split.rays.camera, kPixels);
  }
  // A dispersive interior behind an opaque pigment refracts nothing.
  s.objects[0].texture.edit().pigment.color.filter = 0;
  const RenderStatistics opaque = render(s, &plan);
  EXPECT_FALSE(plan.enabled(Effect::Dispersion));
  EXPECT_EQ(opaque.rays.spectral, 0u);
  EXPECT_EQ(opaque.rays.refraction, 0u);
}

TEST(RayCounts, ARayOfOneBandIsNotSplitAgain) {
  // Two dispersive slabs one behind the other: a camera ray is split at
  // the first surface; each band refracts at the other three with its own
  // index, as one ray (POV-Ray's monochromatic rays).
  description::Scene s;
  s.camera = camera({0, 0, -5}, {0, 0, 0});
  for (double z : {0.0, 2.0}) {
    description::Object o;
    o.shape = call("box", {param("corner1", Vec3{-100, -100, z}), param("corner2", Vec3{100, 100, z + 1})});
    o.texture.edit().pigment.color = Color5{1, 1, 1, 1, 0};
    o.interior.ior = 1.5;
    o.interior.dispersion = 1.2;
    o.interior.dispersion_samples = 5;
    s.objects.push_back(o);
  }
  s.globals.max_trace_level = 10;
  EffectPlan plan;
  const RenderStatistics stats = render(s, &plan);
  EXPECT_TRUE(plan.enabled(Effect::Dispersion));
  EXPECT_EQ(stats.rays.spectral, 5 * kPixels);
  EXPECT_EQ(stats.rays.refraction, 4 * 5 * kPixels) << "four surfaces, five bands";
}

}  // namespace
}  // namespace vermeer
