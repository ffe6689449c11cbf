#pragma once
// One Embree scene over the bounded objects. Each object is Embree user
// geometry whose float bounds are relative to the camera position, so the
// float BVH spends its precision near the viewer (DESIGN-NOTES 2); the
// callbacks intersect the double-precision ray with the plugin in object
// space and keep the exact closest double hit. Unbounded objects (planes)
// are never given to Embree: a short list is tested directly.

#include "scene_builder.hpp"

#include <embree3/rtcore.h>

#include <string>
#include <vector>

namespace vermeer {

/// The closest hit: which object and its object-space surface hit.
struct HitRecord {
  double t = kInfinity;
  int object = -1;
  SurfaceHit hit;
};

/// The user data of one Embree geometry: the object index and its box.
struct EmbreeGeometryRecord {
  int object;
  RTCBounds bounds;
};

class EmbreeScene {
 public:
  /// `objects` must outlive the EmbreeScene; `reference` is the world point
  /// float coordinates are taken relative to.
  EmbreeScene(const std::vector<SceneObject>& objects, const Vec3& reference);
  ~EmbreeScene();
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  /// Closest hit with t in (t_min, t_max) of a world-space ray. With
  /// shadow_casters_only, objects marked no_shadow are skipped.
  bool intersect(const Ray& ray, double t_min, double t_max, HitRecord& record,
                 bool shadow_casters_only = false) const noexcept;
  /// Whether any shadow-casting object is hit in (t_min, t_max).
  bool occluded(const Ray& ray, double t_min, double t_max) const noexcept;

  size_t unbounded_count() const { return unbounded_.size(); }

 private:
  void set_ray(const Ray& ray, double t_min, double t_max, RTCRay& out) const noexcept;

  const std::vector<SceneObject>& objects_;
  Vec3 reference_;
  std::vector<EmbreeGeometryRecord> geometries_;  ///< user data of the Embree geometries (stable addresses)
  std::vector<int> unbounded_;
  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
};

}  // namespace vermeer
