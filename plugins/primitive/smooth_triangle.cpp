/// @plugin smooth_triangle
/// A triangle with a normal at each corner, interpolated across it (POV-Ray
/// 3.7 documentation, "Smooth Triangle"):
/// `smooth_triangle { <corner1>, <normal1>, <corner2>, <normal2>, <corner3>, <normal3> }`.
///
/// | parameter | type   | placement    | default  | meaning            |
/// |-----------|--------|--------------|----------|--------------------|
/// | corner1   | vector | positional 1 | required | first corner       |
/// | normal1   | vector | positional 2 | required | normal there       |
/// | corner2   | vector | positional 3 | required | second corner      |
/// | normal2   | vector | positional 4 | required | normal there       |
/// | corner3   | vector | positional 5 | required | third corner       |
/// | normal3   | vector | positional 6 | required | normal there       |
///
/// Watertight intersection as the triangle; the reported normal is the
/// barycentric interpolation of the unit corner normals (POV-Ray's
/// Smooth_Triangle_Normal interpolates in a coordinate plane, which is the
/// same affine weighting); the geometric normal where they cancel. Shadow
/// rays leave from the curved surface the normals describe (Hanika 2021,
/// support/terminator_lift.hpp), not from the flat facet. No inside, as for
/// triangles.
#include "support/terminator_lift.hpp"
#include "support/triangle_math.hpp"

#include <vermeer/plugin.hpp>

namespace {

using namespace vermeer;
using namespace vermeer::plugin_support;

Vec3 unit_or_zero(const Vec3& v) {
  const double l = glm::length(v);
  return l > 0 && std::isfinite(l) ? v / l : Vec3{0};
}

class SmoothTriangle final : public Primitive {
 public:
  explicit SmoothTriangle(const ParameterMap& p)
      : p0_(p.get_vector("corner1")), p1_(p.get_vector("corner2")), p2_(p.get_vector("corner3")),
        n0_(unit_or_zero(p.get_vector("normal1"))), n1_(unit_or_zero(p.get_vector("normal2"))),
        n2_(unit_or_zero(p.get_vector("normal3"))) {
    geometric_ = glm::cross(p1_ - p0_, p2_ - p0_);
    if (!(glm::length(geometric_) > 0))
      p.warn("the corners are collinear: the triangle has no area and is never seen", p.owner());
  }
  Bounds3 bounds() const override { return triangle_bounds(p0_, p1_, p2_); }
  bool intersect(const Ray& ray, double t_min, double t_max, SurfaceHit& hit) const noexcept override {
    TriangleHit h;
    if (!watertight_triangle_hit(ray, t_min, t_max, p0_, p1_, p2_, h)) return false;
    hit.t = h.t;
    hit.point = triangle_point(h, p0_, p1_, p2_, hit.point_error);
    Vec3 n = h.b0 * n0_ + h.b1 * n1_ + h.b2 * n2_;
    if (!(glm::length(n) > 0)) n = geometric_;
    hit.normal = n;
    hit.uv = Vec2{h.b1, h.b2};
    set_terminator_lifts(hit, {p0_, p1_, p2_}, {n0_, n1_, n2_}, {h.b0, h.b1, h.b2});
    return true;
  }
  bool occluded(const Ray& ray, double t_min, double t_max) const noexcept override {
    TriangleHit h;
    return watertight_triangle_hit(ray, t_min, t_max, p0_, p1_, p2_, h);
  }
  bool inside(const Vec3&) const noexcept override { return false; }

 private:
  Vec3 p0_, p1_, p2_, n0_, n1_, n2_, geometric_;
};

const vm_param_decl kParams[] = {
    required("corner1", VM_PARAM_VECTOR, "first corner", Positional),
    required("normal1", VM_PARAM_VECTOR, "normal at the first corner", Positional),
    required("corner2", VM_PARAM_VECTOR, "second corner", Positional),
    required("normal2", VM_PARAM_VECTOR, "normal at the second corner", Positional),
    required("corner3", VM_PARAM_VECTOR, "third corner", Positional),
    required("normal3", VM_PARAM_VECTOR, "normal at the third corner", Positional),
};

}  // namespace

VERMEER_PRIMITIVE_PLUGIN(SmoothTriangle, "smooth_triangle", "a triangle with interpolated normals", kParams)
