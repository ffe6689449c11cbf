#pragma once
// The kernel's own scene: the description's objects, lights and camera
// built into plugin objects, each with its double-precision placement.

#include "compiled_texture.hpp"
#include "motion.hpp"
#include "transform.hpp"

#include <vermeer/description/scene.hpp>
#include <vermeer/kernel/object_query.hpp>
#include <vermeer/kernel/plugin_registry.hpp>

#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <optional>
#include <vector>

namespace vermeer {

/// A texture and interior reduced to what shading reads.
struct Material {
  CompiledTexture texture;
  /// The inner side's texture (`interior_texture`), or null: the one
  /// texture on both sides.
  std::shared_ptr<const CompiledTexture> interior_texture;
  /// The object's texture list (description::Object::texture_list), which
  /// a hit's SurfaceHit::texture indices name; empty for most objects.
  std::vector<CompiledTexture> texture_list;
  description::Interior interior;
  /// Neither filter nor transmit: a shadow ray that hits it is blocked.
  bool opaque = true;
};

/// One primitive: a leaf of the object tree, with its world placement and
/// the material it shades with (its own texture or the one it inherits).
struct SceneObject {
  /// Shared by every SceneObject made from the same plugin call: the copies
  /// of a declared object (`object { Name }`) share one plugin object, and
  /// a shared mesh is one Embree geometry instanced per copy.
  std::shared_ptr<const Primitive> primitive;
  Transform transform;
  Material material;
  bool no_shadow = false;  ///< its own or an ancestor's
  bool hollow = false;     ///< its own or an ancestor's: fog reaches rays inside it
  /// The surface's outward normal points into the solid it bounds: an odd
  /// number of inverses and subtracted (difference) positions above it.
  bool inverse = false;
  bool bounded = true;     ///< false for planes and the like: kept out of the BVH
  Bounds3 world_bounds;    ///< meaningful when bounded (at shutter time 0 when it moves)
  /// The motion of the solid it belongs to (motion.hpp); null when static.
  std::shared_ptr<const MotionPath> motion;
  SourceLocation where;
};

/// The object's placement at shutter time `time`: its own transform, moved
/// by its solid's motion.
inline Transform placement(const SceneObject& object, double time) {
  return object.motion ? Transform(object.motion->at(time) * object.transform.to_world()) : object.transform;
}

/// A node of the object tree (csg.hpp): a leaf names a SceneObject, a CSG
/// node its children; both may carry clip and bounding nodes and inverse.
struct CsgNode {
  enum class Op { Leaf, Union, Merge, Intersection, Difference };
  Op op = Op::Leaf;
  int object = -1;             ///< Leaf: index into BuiltScene::objects
  std::vector<int> children;   ///< indices into BuiltScene::nodes
  std::vector<int> clips;      ///< clipped_by nodes
  std::vector<int> bounded_by; ///< bounded_by nodes
  bool inverse = false;        ///< this node's own `inverse`
  bool bounded = true;         ///< false when some part is unbounded: kept out of the BVH
  Bounds3 world_bounds;        ///< meaningful when bounded; empty: never hit (at time 0 when moving)
  /// Set on the nodes of a moving solid (the same path on all of them): the
  /// accelerator takes rays back to time 0 with it.
  std::shared_ptr<const MotionPath> motion;
  /// A leaf without clip or bounding objects: intersected directly, no CSG walk.
  bool simple() const { return op == Op::Leaf && clips.empty() && bounded_by.empty(); }
};

struct SceneLight {
  PluginObject<Light> light;
  Transform transform;
  bool casts_shadows = true;
  std::optional<AreaLightGrid> area;  ///< an area light's shadow grid (light space)
  /// projected_through: the objects, placed in the world; null without.
  std::shared_ptr<const ObjectQuery> projected_through;
  SourceLocation where;
};

struct SceneCamera {
  PluginObject<Camera> camera;
  Transform transform;
  Vec3 position{0};  ///< world position of the centre ray's origin: the Embree reference point
  /// The camera's normal pattern (description::Camera::normal); null without one.
  std::shared_ptr<const CompiledNormal> normal;
  double shutter_open = 0.0;   ///< the times camera rays take (description::Camera)
  double shutter_close = 1.0;
};

/// The sky sphere's pigments, bottom first, read at a ray's direction
/// taken into sky space as a point (POV-Ray's ComputeSky).
struct BuiltSky {
  std::vector<CompiledPigment> layers;  ///< empty: no sky sphere
  Mat4 world_to_sky{1.0};
  Rgb emission{1.0};
};

struct BuiltScene {
  std::vector<SceneObject> objects;  ///< every primitive, clip and bounding objects included
  std::vector<CsgNode> nodes;
  /// The nodes the accelerator holds: every top-level object, with unions
  /// (not clipped, bounded or inverted) split into their parts, as POV-Ray's
  /// split_union does.
  std::vector<int> solids;
  /// Where the scene's `motion` blocks are (empty: nothing moves).
  std::vector<SourceLocation> motions;
  std::vector<SceneLight> lights;
  SceneCamera camera;
  Color5 background;
  BuiltSky sky;
  std::vector<description::Fog> fogs;  ///< those with a distance
  std::vector<description::Rainbow> rainbows;  ///< those with a colour map, a distance and a width
  description::GlobalSettings globals;
  /// The plugins' warnings, formatted (BuildStatistics::warnings).
  std::vector<std::string> warnings;
};

/// Primitives kept from one build for the next (ObjectQueryCache): each
/// with a copy of its call, by keyword, position and value fingerprint.
struct PrimitiveCache {
  std::map<std::tuple<std::string, std::string, int, int, size_t>,
           std::vector<std::pair<description::PluginCall, std::shared_ptr<const Primitive>>>>
      entries;
  std::size_t size = 0;
};

/// Creates every plugin object through the registry. Throws KernelError
/// (with the scene position) when a plugin refuses its parameters. With
/// `kept`, equal calls reuse the primitives an earlier build made (and this
/// build's are kept); the scenes must share their global settings.
BuiltScene build_kernel_scene(const description::Scene& scene, const PluginRegistry& plugins,
                              PrimitiveCache* kept = nullptr);

/// World-space bounds of object-space bounds under a transform (the eight
/// corners, widened by their rounding).
Bounds3 transform_bounds(const Bounds3& bounds, const Transform& transform);

}  // namespace vermeer
