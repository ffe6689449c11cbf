// What the kernel benchmarks share: the build tree's plugins, a given
// parameter, and the scene of n x n spheres on a plane they time.
#pragma once

#include <vermeer/kernel/plugin_registry.hpp>
#include <vermeer/description/scene.hpp>

#include <memory>
#include <string>
#include <utility>

namespace vermeer::bench {

/// The plugins of the build tree, loaded once.
inline const PluginRegistry& registry() {
  static const auto plugins = [] {
    auto r = std::make_unique<PluginRegistry>();
    r->load_directory(VERMEER_PLUGIN_BUILD_DIR);
    return r;
  }();
  return *plugins;
}

/// A parameter as a scene gives it.
inline Parameter given(const std::string& name, ParameterValue value) {
  Parameter p;
  p.name = name;
  p.value = std::move(value);
  p.given = true;
  return p;
}

/// A red phong sphere with `reflection` of its own.
inline description::Object phong_sphere(Vec3 centre, double radius, double reflection = 0.0) {
  description::Object sphere;
  sphere.shape.keyword = "sphere";
  sphere.shape.parameters = {given("center", centre), given("radius", radius)};
  sphere.texture.edit().pigment.color = Color5{0.8, 0.3, 0.2, 0, 0};
  sphere.texture.edit().finish.phong = 0.5;
  sphere.texture.edit().finish.reflection_min = sphere.texture.edit().finish.reflection_max = Rgb(reflection);
  return sphere;
}

/// n x n phong spheres (with `reflection` of their own) on a grey plane,
/// one point light, a perspective camera looking down at them.
inline description::Scene sphere_grid(int n, double reflection = 0.0) {
  description::Scene scene;
  scene.camera.projection.keyword = "perspective";
  scene.camera.projection.parameters = {given("location", Vec3{0, n * 0.8, -n * 1.5}),
                                        given("look_at", Vec3{0, 0, 0})};
  description::Light light;
  light.emitter.keyword = "point";
  light.emitter.parameters = {given("location", Vec3{n, 3.0 * n, -n}), given("color", Color5{1, 1, 1, 0, 0})};
  scene.lights.push_back(light);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) scene.objects.push_back(phong_sphere({i - n / 2.0, 0.4, j - n / 2.0}, 0.4, reflection));
  description::Object floor;
  floor.shape.keyword = "plane";
  floor.shape.parameters = {given("normal", Vec3{0, 1, 0}), given("distance", 0.0)};
  floor.texture.edit().pigment.color = Color5{0.7, 0.7, 0.7, 0, 0};
  scene.objects.push_back(floor);
  return scene;
}

}  // namespace vermeer::bench
