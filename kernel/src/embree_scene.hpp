#pragma once
// One Embree scene over the bounded solids (BuiltScene::solids: primitives,
// CSG objects, and the parts of split unions). Each solid is Embree user
// geometry whose float bounds are relative to the camera position, so the
// float BVH spends its precision near the viewer (DESIGN-NOTES 2); the
// callbacks intersect the double-precision ray with the plugin in object
// space (or walk the CSG tree, csg.hpp) and keep the exact closest double
// hit. A primitive that hands over triangles (meshes) becomes a native
// Embree triangle geometry instead, with camera-relative float vertices,
// each triangle slightly enlarged so that Embree's float test only
// proposes candidates; the primitive's watertight double test decides each
// (and rejects a spawned ray's re-hit of its own surface). Unbounded
// solids (planes) are never given to Embree: a short list is tested
// directly.

#include "scene_builder.hpp"

#include <embree3/rtcore.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace vermeer {

/// The closest hit: which object (primitive) and its object-space surface hit.
struct HitRecord {
  double t = kInfinity;
  int object = -1;
  SurfaceHit hit;
};

/// A default HitRecord / SurfaceHit made by copying a blank one. GCC
/// zeroes a fresh ~200-byte record with `rep stos`, whose start-up cost
/// was 60% of hit_object's own time, itself 16% of a dispersion.pov render
/// (perf annotate); a copy from memory the compiler cannot see into is a
/// few vector moves. Used where records are made per ray-object test.
inline HitRecord blank_hit_record() noexcept {
  static const HitRecord blank{};
  const HitRecord* p = &blank;
  asm("" : "+r"(p));  // hides the value, so the copy is not turned back into a memset
  return *p;
}
inline SurfaceHit blank_surface_hit() noexcept {
  static const SurfaceHit blank{};
  const SurfaceHit* p = &blank;
  asm("" : "+r"(p));
  return *p;
}

/// The user data of one Embree geometry: the solid's node index and its box.
struct EmbreeGeometryRecord {
  int node;
  RTCBounds bounds;         ///< user geometry only
  bool triangles = false;   ///< native Embree triangles (a primitive's triangles())
  /// A moving solid's bounds at each Embree time step (its motion blur);
  /// empty for a static solid, which has `bounds`.
  std::vector<RTCBounds> step_bounds;
};

class EmbreeScene {
 public:
  /// `scene` must outlive the EmbreeScene; `reference` is the world point
  /// float coordinates are taken relative to.
  EmbreeScene(const BuiltScene& scene, const Vec3& reference);
  ~EmbreeScene();
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  /// Closest hit with t in (t_min, t_max) of a world-space ray. With
  /// shadow_casters_only, objects marked no_shadow are skipped.
  bool intersect(const Ray& ray, double t_min, double t_max, HitRecord& record,
                 bool shadow_casters_only = false) const noexcept;
  /// Whether any shadow-casting object is hit in (t_min, t_max).
  bool occluded(const Ray& ray, double t_min, double t_max) const noexcept;

  /// What a filtered shadow ray meets in (t_min, t_max), found by one
  /// any-hit query: nothing, an opaque shadow caster (the light is
  /// blocked, whatever else lies on the way), or only shadow casters that
  /// are not opaque (then the crossings must be walked in order).
  enum class Blockers { none, opaque, translucent_only };
  Blockers shadow_blockers(const Ray& ray, double t_min, double t_max) const noexcept;

  size_t unbounded_count() const { return unbounded_.size(); }
  /// How many solids are native triangle geometries.
  size_t triangle_geometry_count() const { return triangle_geometries_; }
  /// How many solids are Embree instances of a shared mesh.
  size_t instance_count() const { return instances_; }

 private:
  void set_ray(const Ray& ray, double t_min, double t_max, RTCRay& out) const noexcept;
  /// The occlusion query of occluded (every shadow caster blocks) and of
  /// shadow_blockers (only opaque ones; saw_translucent says whether any
  /// other was met).
  bool any_blocker(const Ray& ray, double t_min, double t_max, bool opaque_only, bool& saw_translucent) const noexcept;
  void add_triangles(EmbreeGeometryRecord& record);
  void add_instance(EmbreeGeometryRecord& record);
  RTCGeometry triangle_geometry(const Primitive& primitive, const Transform* to_world, EmbreeGeometryRecord* record,
                                const SourceLocation& where);

  const BuiltScene& built_;
  Vec3 reference_;
  std::vector<EmbreeGeometryRecord> geometries_;  ///< user data of the Embree geometries (stable addresses)
  std::vector<int> unbounded_;
  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
  size_t triangle_geometries_ = 0;
  size_t instances_ = 0;
  std::map<const Primitive*, int> mesh_users_;
  /// Per shared mesh, how far world distances stretch in its own space (its copies' largest).
  std::map<const Primitive*, double> mesh_stretch_;
  /// The largest coordinate of any bounded solid relative to the reference
  /// point: what the float triangles' candidate margin is measured against.
  double magnitude_ = 0;
  std::map<const Primitive*, RTCScene> prototypes_;  ///< one Embree scene per shared mesh
  std::vector<std::unique_ptr<EmbreeGeometryRecord>> prototype_records_;
  std::vector<int> triangle_nodes_;  ///< node of each native triangle geometry, by geometry ID (-1: not one)
  std::vector<int> instance_nodes_;  ///< node of each instance, by its geometry ID (-1: not an instance)
};

}  // namespace vermeer
