#pragma once
// What a pattern may need of the surface besides its point: the `slope`
// pattern reads the shading normal and, with point_at, the hit point in
// world space (POV-Ray 3.7 passes the Intersection to every pattern,
// pattern.cpp's slope_pattern reads its PNormal and IPoint). Patterns are
// functions of a point everywhere else, so rather than widen every pattern
// call, the integrator states the surface being shaded here, per thread,
// for the time its textures are read; a pattern read with no surface (a
// sky sphere's) sees none, and slope gives 0 there as POV-Ray's does.

#include <vermeer/math.hpp>

namespace vermeer {

struct SurfaceContext {
  Vec3 normal{0.0};  ///< unit, world space, facing the ray (POV-Ray's PNormal)
  Vec3 point{0.0};   ///< world space
  bool present = false;
};

/// This thread's surface being shaded.
inline SurfaceContext& surface_context() {
  thread_local SurfaceContext context;
  return context;
}

/// States a surface (or none) for a scope and restores the one before it,
/// so shading a reflected ray's hit, or a shadow ray's, leaves the first
/// hit's surface in place when it returns.
class ScopedSurface {
 public:
  ScopedSurface(const Vec3& normal, const Vec3& point) : saved_(surface_context()) {
    surface_context() = {normal, point, true};
  }
  ScopedSurface() : saved_(surface_context()) { surface_context().present = false; }
  ~ScopedSurface() { surface_context() = saved_; }
  ScopedSurface(const ScopedSurface&) = delete;
  ScopedSurface& operator=(const ScopedSurface&) = delete;

 private:
  SurfaceContext saved_;
};

}  // namespace vermeer
