#pragma once
// The kernel's own scene: the description's objects, lights and camera
// built into plugin objects, each with its double-precision placement.

#include "pigment.hpp"
#include "transform.hpp"

#include <vermeer/description/scene.hpp>
#include <vermeer/kernel/plugin_registry.hpp>

#include <optional>
#include <vector>

namespace vermeer {

/// A pigment and finish reduced to what shading reads.
struct Material {
  Color5 pigment;  ///< a plain pigment's colour
  std::optional<PatternedPigment> pattern;  ///< a pattern, evaluated per shading point
  description::Finish finish;
  description::Interior interior;
  /// Neither filter nor transmit: a shadow ray that hits it is blocked.
  bool opaque = true;

  /// The pigment's colour at a point in the object's space.
  Color5 pigment_at(const Vec3& object_point) const { return pattern ? pattern->at(object_point) : pigment; }
};

struct SceneObject {
  PluginObject<Primitive> primitive;
  Transform transform;
  Material material;
  bool no_shadow = false;
  bool inverse = false;
  bool bounded = true;     ///< false for planes and the like: kept out of the BVH
  Bounds3 world_bounds;    ///< meaningful when bounded
  SourceLocation where;
};

struct SceneLight {
  PluginObject<Light> light;
  Transform transform;
  bool casts_shadows = true;
  SourceLocation where;
};

struct SceneCamera {
  PluginObject<Camera> camera;
  Transform transform;
  Vec3 position{0};  ///< world position of the centre ray's origin: the Embree reference point
};

struct BuiltScene {
  std::vector<SceneObject> objects;
  std::vector<SceneLight> lights;
  SceneCamera camera;
  Color5 background;
  description::GlobalSettings globals;
};

/// Creates every plugin object through the registry. Throws KernelError
/// (with the scene position) when a plugin refuses its parameters.
BuiltScene build_kernel_scene(const description::Scene& scene, const PluginRegistry& plugins);

/// World-space bounds of object-space bounds under a transform (the eight
/// corners, widened by their rounding).
Bounds3 transform_bounds(const Bounds3& bounds, const Transform& transform);

}  // namespace vermeer
