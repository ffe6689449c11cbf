/// @plugin triangle
/// A flat triangle (POV-Ray 3.7 documentation, "Triangle"):
/// `triangle { <corner1>, <corner2>, <corner3> }`.
///
/// | parameter | type   | placement    | default  | meaning       |
/// |-----------|--------|--------------|----------|---------------|
/// | corner1   | vector | positional 1 | required | first corner  |
/// | corner2   | vector | positional 2 | required | second corner |
/// | corner3   | vector | positional 3 | required | third corner  |
///
/// Watertight intersection (support/triangle_math.hpp). A triangle has no
/// inside (POV-Ray: Inside_Triangle is always false). A degenerate triangle
/// (collinear corners), which POV-Ray drops with a warning, is never hit
/// and is warned about.
#include "support/triangle_math.hpp"

#include <vermeer/plugin.hpp>

namespace {

using namespace vermeer;
using namespace vermeer::plugin_support;

class Triangle final : public Primitive {
 public:
  explicit Triangle(const ParameterMap& p)
      : p0_(p.get_vector("corner1")), p1_(p.get_vector("corner2")), p2_(p.get_vector("corner3")) {
    normal_ = glm::cross(p1_ - p0_, p2_ - p0_);
    if (!(glm::length(normal_) > 0))
      p.warn("the corners are collinear: the triangle has no area and is never seen", p.owner());
  }
  Bounds3 bounds() const override { return triangle_bounds(p0_, p1_, p2_); }
  bool intersect(const Ray& ray, double t_min, double t_max, SurfaceHit& hit) const noexcept override {
    TriangleHit h;
    if (!watertight_triangle_hit(ray, t_min, t_max, p0_, p1_, p2_, h)) return false;
    hit.t = h.t;
    hit.point = triangle_point(h, p0_, p1_, p2_, hit.point_error);
    hit.normal = normal_;
    hit.uv = Vec2{h.b1, h.b2};
    return true;
  }
  bool occluded(const Ray& ray, double t_min, double t_max) const noexcept override {
    TriangleHit h;
    return watertight_triangle_hit(ray, t_min, t_max, p0_, p1_, p2_, h);
  }
  bool inside(const Vec3&) const noexcept override { return false; }

 private:
  Vec3 p0_, p1_, p2_, normal_;
};

const vm_param_decl kParams[] = {
    required("corner1", VM_PARAM_VECTOR, "first corner", Positional),
    required("corner2", VM_PARAM_VECTOR, "second corner", Positional),
    required("corner3", VM_PARAM_VECTOR, "third corner", Positional),
};

}  // namespace

VERMEER_PRIMITIVE_PLUGIN(Triangle, "triangle", "a flat triangle", kParams)
