#pragma once
// Constructive solid geometry over the kernel's primitives (POV-Ray 3.7
// documentation, "Constructive Solid Geometry"; backend/shape/csg.cpp).
// A CSG object is a tree whose leaves are SceneObjects; its surface is
// found exactly from the leaves' all-hits queries and inside tests, the
// way POV-Ray does it: every crossing of a child's surface is kept or
// dropped by whether the point is inside the other children:
//   union         every crossing;
//   merge         a crossing of one child not inside any other child;
//   intersection  a crossing of one child inside every other child;
//   difference    A - B - C: a crossing of A inside none of B, C; a
//                 crossing of B inside A and not inside C (and so on), with
//                 its sense reversed (the surface of B bounds the result
//                 from the other side);
//   clipped_by    a crossing is kept only inside every clip object;
//   bounded_by    a ray that neither starts inside nor crosses a bounding
//                 object skips the node (POV-Ray's manual bounds);
//   inverse       inside and outside swapped; the surface is unchanged.
// Nothing here allocates: the tree is walked with sinks on the stack, so
// the queries can run inside Embree callbacks.

#include "scene_builder.hpp"

#include <vector>

namespace vermeer {

/// One crossing of a CSG node's surface: which leaf, its object-space hit,
/// and whether the ray enters the node's solid there.
struct CsgHit {
  int object = -1;
  SurfaceHit hit;
  bool entering = false;
};

class CsgSink {
 public:
  /// Return false to stop the search.
  virtual bool add(const CsgHit& hit) noexcept = 0;
  /// Hits at or beyond this t are of no interest (the closest so far).
  virtual double limit() const noexcept = 0;

 protected:
  ~CsgSink() = default;
};

/// Every crossing of node `index`'s surface along a world ray in
/// (t_min, t_max), in no particular order across children.
void csg_hits(const BuiltScene& scene, int index, const Ray& ray, double t_min, double t_max, CsgSink& sink) noexcept;

/// Whether a world point is inside node `index` (clip objects included).
bool csg_inside(const BuiltScene& scene, int index, const Vec3& world_point) noexcept;

}  // namespace vermeer
