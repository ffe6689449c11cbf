// Whole renders of hand-built scene descriptions, checked against POV-Ray
// 3.7's lighting formulas evaluated by hand.
#include "kernel_test_support.hpp"

#include <vermeer/kernel/renderer.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace vermeer {
namespace {

using test::camera;
using test::plugins;
using test::point_light;
using test::rgb;
using test::sphere;

// Camera at -z looking at a unit sphere; light at the camera. With an odd
// image size the centre pixel's ray goes straight down the axis and hits
// the sphere head-on, so N.L = 1.
description::Scene head_on_scene() {
  description::Scene s;
  s.camera = camera({0, 0, -5}, {0, 0, 0});
  s.lights.push_back(point_light({0, 0, -5}, rgb(1, 1, 1)));
  s.objects.push_back(sphere({0, 0, 0}, 1, rgb(1, 0.5, 0.25)));
  s.background = rgb(0.1, 0.2, 0.3);
  return s;
}

Film render(const description::Scene& s, RenderOptions o, RenderStatistics* out = nullptr) {
  auto scene = build_scene(s, plugins(), o);
  RenderStatistics stats;
  Film f = scene->render(o, stats);
  if (out) *out = stats;
  return f;
}

TEST(Render, DiffuseSphereCentreIsAmbientPlusDiffuse) {
  RenderOptions o;
  o.width = 33;
  o.height = 33;
  const Film f = render(head_on_scene(), o);
  const Rgb c = f.mean(16, 16);
  // ambient 0.1 * ambient_light 1 + diffuse 0.6 * (N.L = 1)^1, times pigment.
  const double k = 0.1 + 0.6;
  EXPECT_NEAR(c.x, 1.0 * k, 1e-6);
  EXPECT_NEAR(c.y, 0.5 * k, 1e-6);
  EXPECT_NEAR(c.z, 0.25 * k, 1e-6);
  EXPECT_EQ(f.sample_count(16, 16), 1u);
  EXPECT_DOUBLE_EQ(f.alpha(16, 16), 1.0);
}

TEST(Render, CornerSeesBackground) {
  RenderOptions o;
  o.width = 33;
  o.height = 33;
  const Film f = render(head_on_scene(), o);
  const Rgb c = f.mean(0, 0);
  EXPECT_DOUBLE_EQ(c.x, 0.1);
  EXPECT_DOUBLE_EQ(c.y, 0.2);
  EXPECT_DOUBLE_EQ(c.z, 0.3);
}

TEST(Render, PhongAndSpecularHighlightsAddLightColour) {
  description::Scene s = head_on_scene();
  s.objects[0].texture.edit().finish.phong = 0.5;
  s.objects[0].texture.edit().finish.specular = 0.25;
  RenderOptions o;
  o.width = 33;
  o.height = 33;
  const Film f = render(s, o);
  const Rgb c = f.mean(16, 16);
  // Head on: R.L = 1 and N.H = 1, so both highlights give their full amount
  // of the (white) light colour, independent of the pigment.
  EXPECT_NEAR(c.x, 0.7 * 1.0 + 0.5 + 0.25, 1e-6);
  EXPECT_NEAR(c.y, 0.7 * 0.5 + 0.5 + 0.25, 1e-6);
  EXPECT_NEAR(c.z, 0.7 * 0.25 + 0.5 + 0.25, 1e-6);
}

TEST(Render, OffCentrePixelFollowsLambertCosine) {
  // Light from the camera position: a pixel off the axis sees a point whose
  // N.L is computable from the ray geometry.
  description::Scene s = head_on_scene();
  RenderOptions o;
  o.width = 33;
  o.height = 33;
  const Film f = render(s, o);
  const int x = 20, y = 16;
  // The camera ray for pixel (x, y): direction + u right + v up, with
  // look_at along +z the POV-Ray defaults are kept (right 1.33, up 1).
  const double u = (x + 0.5) / 33 - 0.5, v = 0.5 - (y + 0.5) / 33;
  const Vec3 d = glm::normalize(Vec3{1.33 * u, v, 1.0});
  const Vec3 o_ = {0, 0, -5};
  const double b = glm::dot(o_, d), c = glm::dot(o_, o_) - 1.0;
  const double t = -b - std::sqrt(b * b - c);
  const Vec3 p = o_ + t * d;
  const Vec3 n = glm::normalize(p);
  const Vec3 l = glm::normalize(o_ - p);
  const double expected = 0.1 + 0.6 * glm::dot(n, l);
  EXPECT_NEAR(f.mean(x, y).x, expected, 1e-9);
}

TEST(Render, ShadowOfASphereOnAnotherIsAmbientOnly) {
  // A small sphere between the light and a big one: the big sphere's point
  // behind it gets ambient only.
  description::Scene s;
  s.camera = camera({0, 0, -5}, {0, 0, 0});
  s.lights.push_back(point_light({0, 0, -20}, rgb(1, 1, 1)));
  s.objects.push_back(sphere({0, 0, 0}, 1, rgb(1, 1, 1)));
  s.objects.push_back(sphere({0, 0, -10}, 0.5, rgb(1, 1, 1)));
  RenderOptions o;
  o.width = 33;
  o.height = 33;
  RenderStatistics stats;
  // The small sphere is behind the camera (z = -10 < -5) so it does not
  // cover the view, only the light.
  const Film f = render(s, o, &stats);
  EXPECT_NEAR(f.mean(16, 16).x, 0.1, 1e-9);
  EXPECT_GT(stats.rays.shadow, 0u);
}

TEST(Render, ReflectionAddsTracedColour) {
  // A mirror-ish sphere reflecting the background straight back:
  // the centre ray reflects into -z where the background is.
  description::Scene s = head_on_scene();
  s.objects[0].texture.edit().finish.reflection_min = s.objects[0].texture.edit().finish.reflection_max = Rgb{0.5};
  RenderOptions o;
  o.width = 33;
  o.height = 33;
  RenderStatistics stats;
  const Film f = render(s, o, &stats);
  const Rgb c = f.mean(16, 16);
  EXPECT_NEAR(c.x, 0.7 * 1.0 + 0.5 * 0.1, 1e-6);
  EXPECT_NEAR(c.y, 0.7 * 0.5 + 0.5 * 0.2, 1e-6);
  EXPECT_NEAR(c.z, 0.7 * 0.25 + 0.5 * 0.3, 1e-6);
  EXPECT_GT(stats.rays.reflection, 0u);
}

TEST(Render, TransmitShowsBackgroundThrough) {
  // transmit 0.4: opacity 0.6 scales ambient and diffuse; the straight-on
  // ray passes through both surfaces of the sphere, each letting 0.4 of
  // the light behind it through: the back surface sees the background.
  description::Scene s = head_on_scene();
  s.lights.clear();
  s.objects[0].texture.edit().pigment.color = Color5{1, 1, 1, 0, 0.4};
  s.objects[0].texture.edit().finish.ambient = Rgb{1.0};
  RenderOptions o;
  o.width = 33;
  o.height = 33;
  RenderStatistics stats;
  const Film f = render(s, o, &stats);
  // front: 0.6 * 1 + 0.4 * (back: 0.6 + 0.4 * background)
  const double expected = 0.6 + 0.4 * (0.6 + 0.4 * 0.1);
  EXPECT_NEAR(f.mean(16, 16).x, expected, 1e-9);
  EXPECT_GT(stats.rays.refraction, 0u);
}

TEST(Render, AdcBailoutCutsWeakRays) {
  // With adc_bailout above the reflection weight no reflection is traced.
  description::Scene s = head_on_scene();
  s.objects[0].texture.edit().finish.reflection_min = s.objects[0].texture.edit().finish.reflection_max = Rgb{0.1};
  s.globals.adc_bailout = 0.2;
  RenderOptions o;
  o.width = 9;
  o.height = 9;
  RenderStatistics stats;
  const Film f = render(s, o, &stats);
  EXPECT_EQ(stats.rays.reflection, 0u);
  EXPECT_GT(stats.rays.bailed_out, 0u);
  EXPECT_NEAR(f.mean(4, 4).x, 0.7, 1e-6);
}

TEST(Render, MaxTraceLevelLimitsDepth) {
  // Two facing mirrors would bounce forever: max_trace_level stops it.
  description::Scene s = head_on_scene();
  s.objects[0].texture.edit().finish.reflection_min = s.objects[0].texture.edit().finish.reflection_max = Rgb{1.0};
  s.objects.push_back(sphere({0, 0, -8}, 2, rgb(1, 1, 1)));
  s.objects[1].texture.edit().finish.reflection_min = s.objects[1].texture.edit().finish.reflection_max = Rgb{1.0};
  s.globals.max_trace_level = 3;
  RenderOptions o;
  o.width = 9;
  o.height = 9;
  RenderStatistics stats;
  render(s, o, &stats);
  EXPECT_GT(stats.rays.depth_limited, 0u);
}

TEST(Render, ShadowlessLightGivesDiffuseButNoHighlight) {
  // POV-Ray's shadowless lights are fill lights: no phong, no specular.
  description::Scene s = head_on_scene();
  s.lights[0] = point_light({0, 0, -5}, rgb(1, 1, 1), true);
  s.objects[0].texture.edit().finish.phong = 0.5;
  s.objects[0].texture.edit().finish.specular = 0.25;
  RenderOptions o;
  o.width = 33;
  o.height = 33;
  const Film f = render(s, o);
  EXPECT_NEAR(f.mean(16, 16).x, 0.7, 1e-6);
}

// The same scene scaled about a far-away point must give the same image:
// shading has no distance falloff, and precision is spent near the camera
// (float bounds relative to it, double everywhere else).
description::Scene scaled(double k, Vec3 shift) {
  description::Scene s;
  s.camera = camera(shift + k * Vec3{0, 2, -6}, shift + k * Vec3{0, 0.5, 0});
  s.lights.push_back(point_light(shift + k * Vec3{5, 8, -6}, rgb(1, 1, 1)));
  s.objects.push_back(sphere(shift + k * Vec3{0, 1, 0}, k * 1.0, rgb(1, 0.4, 0.2)));
  s.objects.push_back(sphere(shift + k * Vec3{-0.8, 0.4, -1.5}, k * 0.4, rgb(0.9, 0.9, 0.9)));
  s.objects[1].texture.edit().finish.reflection_min = s.objects[1].texture.edit().finish.reflection_max = Rgb{0.5};
  description::Object floor;
  floor.shape = test::call("plane", {test::param("normal", Vec3{0, 1, 0}), test::param("distance", shift.y)});
  floor.texture.edit().pigment.color = rgb(0.8, 0.8, 0.8);
  s.objects.push_back(floor);
  return s;
}

TEST(Render, ImageIsTheSameFromMicroToLandscapeScale) {
  RenderOptions o;
  o.width = 64;
  o.height = 48;
  const Film reference = render(scaled(1.0, Vec3{0}), o);
  for (const auto& [k, shift] : {std::pair{1e-4, Vec3{0.3, 0.1, -0.2}}, std::pair{1e5, Vec3{3e6, 0, 2e6}}}) {
    const Film f = render(scaled(k, shift), o);
    int differing = 0;
    for (int y = 0; y < o.height; ++y)
      for (int x = 0; x < o.width; ++x) differing += glm::length(f.mean(x, y) - reference.mean(x, y)) > 1e-6;
    // Silhouette pixels may flip; the interior must agree.
    EXPECT_LE(differing, 3) << "scale " << k;
  }
}

TEST(Render, CancelledRenderReportsIt) {
  std::atomic<bool> cancel{true};
  RenderOptions o;
  o.width = 64;
  o.height = 64;
  o.cancel = &cancel;
  RenderStatistics stats;
  render(head_on_scene(), o, &stats);
  EXPECT_TRUE(stats.cancelled);
  EXPECT_EQ(stats.rays.camera, 0u);
}

TEST(Render, ProgressReachesOne) {
  RenderOptions o;
  o.width = 40;
  o.height = 40;
  std::atomic<int> calls{0};
  std::atomic<bool> reached_one{false};
  o.progress = [&](double f) {
    ++calls;
    if (f >= 1.0) reached_one = true;
  };
  render(head_on_scene(), o);
  EXPECT_GT(calls.load(), 0);
  EXPECT_TRUE(reached_one.load());
}

}  // namespace
}  // namespace vermeer
