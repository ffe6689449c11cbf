#pragma once
// Shared helpers for kernel tests: the build tree's plugins and a hand-made
// scene description.
#include <vermeer/description/scene.hpp>
#include <vermeer/kernel/plugin_registry.hpp>

#include <string>
#include <utility>
#include <vector>

namespace vermeer::test {

/// The registry with every plugin of the build tree loaded (once).
inline const PluginRegistry& plugins() {
  static PluginRegistry* registry = [] {
    auto* r = new PluginRegistry();
    r->load_directory(VERMEER_PLUGIN_BUILD_DIR);
    return r;
  }();
  return *registry;
}

inline Parameter param(const std::string& name, ParameterValue value) {
  Parameter p;
  p.name = name;
  p.value = std::move(value);
  p.where = SourceLocation{"test.pov", 1, 1};
  p.given = true;
  return p;
}

inline description::PluginCall call(const std::string& keyword, std::vector<Parameter> parameters) {
  description::PluginCall c;
  c.keyword = keyword;
  c.where = SourceLocation{"test.pov", 1, 1};
  c.parameters = std::move(parameters);
  return c;
}

inline Color5 rgb(double r, double g, double b) { return Color5{r, g, b, 0, 0}; }

inline description::Object sphere(Vec3 center, double radius, Color5 color) {
  description::Object o;
  o.shape = call("sphere", {param("center", center), param("radius", radius)});
  o.texture.edit().pigment.color = color;
  o.texture.edit().pigment.where = SourceLocation{"test.pov", 2, 1};
  o.texture.edit().finish.where = SourceLocation{"test.pov", 3, 1};
  return o;
}

inline description::Light point_light(Vec3 location, Color5 color, bool shadowless = false) {
  description::Light l;
  std::vector<Parameter> ps{param("location", location), param("color", color)};
  if (shadowless) ps.push_back(param("shadowless", true));
  l.emitter = call("point", std::move(ps));
  return l;
}

/// Camera at `location` looking at `look_at`, POV-Ray defaults otherwise.
inline description::Camera camera(Vec3 location, Vec3 look_at) {
  description::Camera c;
  c.projection = call("perspective", {param("location", location), param("look_at", look_at)});
  return c;
}

}  // namespace vermeer::test
