// The effect plan follows from the scene, and an effect that is off casts
// no rays of its kind.
#include "kernel_test_support.hpp"

#include <vermeer/kernel/renderer.hpp>

#include <gtest/gtest.h>

namespace vermeer {
namespace {

using test::camera;
using test::plugins;
using test::point_light;
using test::rgb;
using test::sphere;

description::Scene base() {
  description::Scene s;
  s.camera = camera({0, 0, -5}, {0, 0, 0});
  s.lights.push_back(point_light({3, 3, -5}, rgb(1, 1, 1)));
  s.objects.push_back(sphere({0, 0, 0}, 1, rgb(1, 1, 1)));
  s.objects.push_back(sphere({1.5, 0, 0}, 0.5, rgb(1, 0, 0)));
  return s;
}

RenderStatistics render(const description::Scene& s, EffectPlan* plan = nullptr) {
  RenderOptions o;
  o.width = 24;
  o.height = 24;
  auto scene = build_scene(s, plugins(), o);
  if (plan) *plan = scene->plan();
  RenderStatistics stats;
  scene->render(o, stats);
  return stats;
}

TEST(EffectPlan, NoReflectiveFinishMeansNoReflectionRays) {
  EffectPlan plan;
  const RenderStatistics stats = render(base(), &plan);
  EXPECT_FALSE(plan.enabled(Effect::Reflection));
  EXPECT_FALSE(plan.enabled(Effect::Refraction));
  EXPECT_FALSE(plan.enabled(Effect::Antialiasing));
  EXPECT_TRUE(plan.enabled(Effect::Shadows));
  EXPECT_EQ(stats.rays.reflection, 0u);
  EXPECT_EQ(stats.rays.refraction, 0u);
  EXPECT_GT(stats.rays.shadow, 0u);
  EXPECT_GT(stats.rays.camera, 0u);
}

TEST(EffectPlan, ReflectiveFinishTurnsReflectionOnWithItsPosition) {
  description::Scene s = base();
  s.objects[1].texture.edit().finish.reflection_min = s.objects[1].texture.edit().finish.reflection_max = Rgb{0.3};
  s.objects[1].texture.edit().finish.where = SourceLocation{"mirror.pov", 7, 3};
  EffectPlan plan;
  const RenderStatistics stats = render(s, &plan);
  ASSERT_TRUE(plan.enabled(Effect::Reflection));
  const auto it = std::find_if(plan.decisions.begin(), plan.decisions.end(),
                               [](const EffectDecision& d) { return d.effect == Effect::Reflection; });
  ASSERT_EQ(it->cause.size(), 1u);
  EXPECT_EQ(it->cause[0].line, 7);
  EXPECT_FALSE(it->reason.empty());
  EXPECT_GT(stats.rays.reflection, 0u);
}

TEST(EffectPlan, ShadowlessLightCastsNoShadowRays) {
  description::Scene s = base();
  s.lights[0] = point_light({3, 3, -5}, rgb(1, 1, 1), true);
  EffectPlan plan;
  const RenderStatistics stats = render(s, &plan);
  EXPECT_FALSE(plan.enabled(Effect::Shadows));
  EXPECT_EQ(stats.rays.shadow, 0u);
}

TEST(EffectPlan, EveryObjectNoShadowTurnsShadowsOff) {
  description::Scene s = base();
  for (auto& o : s.objects) o.no_shadow = true;
  EffectPlan plan;
  const RenderStatistics stats = render(s, &plan);
  EXPECT_FALSE(plan.enabled(Effect::Shadows));
  EXPECT_EQ(stats.rays.shadow, 0u);
}

TEST(EffectPlan, TransmitTurnsRefractionOn) {
  description::Scene s = base();
  s.objects[0].texture.edit().pigment.color.transmit = 0.5;
  EffectPlan plan;
  const RenderStatistics stats = render(s, &plan);
  EXPECT_TRUE(plan.enabled(Effect::Refraction));
  EXPECT_GT(stats.rays.refraction, 0u);
}

TEST(EffectPlan, AntialiasingFollowsTheOption) {
  RenderOptions o;
  o.antialias = true;
  auto scene = build_scene(base(), plugins(), o);
  EXPECT_TRUE(scene->plan().enabled(Effect::Antialiasing));
  EXPECT_STREQ(to_string(Effect::Antialiasing), "antialiasing");
}

TEST(EffectPlan, AreaLightsCastAreaShadowRaysInsteadOfShadowRays) {
  // A point light casts one shadow ray per lit point; an area light of
  // 3 x 3 points casts between 4 (the corners agree) and 9 per lit point,
  // counted apart, and turns on the area-shadow path.
  EffectPlan plan;
  const RenderStatistics point = render(base(), &plan);
  EXPECT_FALSE(plan.enabled(Effect::AreaShadows));
  EXPECT_EQ(point.rays.area_shadow, 0u);
  description::Scene s = base();
  s.lights[0].emitter.parameters.push_back(test::param("area_axis1", Vec3{1, 0, 0}));
  s.lights[0].emitter.parameters.push_back(test::param("area_axis2", Vec3{0, 1, 0}));
  s.lights[0].emitter.parameters.push_back(test::param("area_size1", 3.0));
  s.lights[0].emitter.parameters.push_back(test::param("area_size2", 3.0));
  const RenderStatistics area = render(s, &plan);
  EXPECT_TRUE(plan.enabled(Effect::AreaShadows));
  EXPECT_EQ(area.rays.shadow, 0u);
  EXPECT_GE(area.rays.area_shadow, 4 * point.rays.shadow);
  EXPECT_LE(area.rays.area_shadow, 9 * point.rays.shadow);
  EXPECT_GT(area.rays.area_shadow, 4 * point.rays.shadow);  // the sphere's soft edge is refined
  EXPECT_STREQ(to_string(Effect::AreaShadows), "area shadows");
}

}  // namespace
}  // namespace vermeer
