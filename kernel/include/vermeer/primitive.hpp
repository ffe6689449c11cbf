#pragma once
// The interface a primitive plugin implements. A primitive lives in its
// own object space: the kernel applies the object's transform, texture
// and modifiers, so the plugin sees only its own parameters.

#include <vermeer/math.hpp>
#include <vermeer/ray.hpp>

namespace vermeer {

struct SurfaceHit {
  double t = kInfinity;
  Vec3 point{0};        ///< object-space hit point, as accurately as the primitive can compute it
  Vec3 point_error{0};  ///< per-axis bound on |computed point - exact point|
  Vec3 normal{0};       ///< object-space geometric normal pointing out of the solid; need not be unit
  Vec2 uv{0};
};

class Primitive {
 public:
  virtual ~Primitive() = default;

  /// Object-space bounds; Bounds3::infinite() for unbounded primitives.
  virtual Bounds3 bounds() const = 0;

  /// The closest hit with t in (t_min, t_max); fills hit and returns true.
  virtual bool intersect(const Ray& ray, double t_min, double t_max, SurfaceHit& hit) const noexcept = 0;

  /// Whether any hit exists in (t_min, t_max): the shadow-ray query.
  virtual bool occluded(const Ray& ray, double t_min, double t_max) const noexcept {
    SurfaceHit hit;
    return intersect(ray, t_min, t_max, hit);
  }

  /// Whether an object-space point is inside the solid (POV-Ray's
  /// inside/outside rules; for a plane, the side opposite the normal).
  virtual bool inside(const Vec3& point) const noexcept = 0;
};

}  // namespace vermeer
