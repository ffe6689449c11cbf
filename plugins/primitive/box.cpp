/// @plugin box
/// An axis-aligned box (POV-Ray 3.7 documentation, "Box").
///
/// | parameter | type   | placement    | default  | meaning         |
/// |-----------|--------|--------------|----------|-----------------|
/// | corner1   | vector | positional 1 | required | one corner      |
/// | corner2   | vector | positional 2 | required | opposite corner |
///
/// The corners may be given in any order: as POV-Ray does, each axis is
/// sorted so corner1 is the minimum. Intersection by slabs (Kay and Kajiya,
/// "Ray tracing complex scenes", SIGGRAPH 1986) in double. The coordinate
/// of the face hit is set exactly to the face; the other coordinates carry
/// the rounding of o + t d. Inside: strictly between the corners.
#include <vermeer/float_error.hpp>
#include <vermeer/plugin.hpp>

#include <cmath>
#include <utility>

namespace {

using namespace vermeer;

class Box final : public Primitive {
 public:
  explicit Box(const ParameterMap& p) {
    const Vec3 a = p.get_vector("corner1"), b = p.get_vector("corner2");
    lower_ = glm::min(a, b);
    upper_ = glm::max(a, b);
    // A flat box still shows its faces (POV-Ray renders one); one flat in
    // two axes is a line or a point.
    const Vec3 size = upper_ - lower_;
    if ((size.x == 0) + (size.y == 0) + (size.z == 0) >= 2)
      p.warn("the box is a line or a point and is never seen", p.owner());
  }

  Bounds3 bounds() const override { return {lower_, upper_}; }

  bool intersect(const Ray& ray, double t_min, double t_max, SurfaceHit& hit) const noexcept override {
    Candidate c;
    if (!solve(ray, t_min, t_max, c)) return false;
    Vec3 p = ray.origin + c.t * ray.direction;
    Vec3 error = gamma_bound(4) * (glm::abs(ray.origin) + glm::abs(c.t * ray.direction));
    p[c.axis] = c.upper_face ? upper_[c.axis] : lower_[c.axis];
    // Exact on the face, widened by one rounding to stay conservative
    // once the kernel transforms it.
    error[c.axis] = gamma_bound(1) * std::abs(p[c.axis]);
    p = glm::clamp(p, lower_, upper_);
    hit.t = c.t;
    hit.point = p;
    hit.point_error = error;
    hit.normal = Vec3{0};
    hit.normal[c.axis] = c.upper_face ? 1.0 : -1.0;
    hit.uv = cube_map_uv(p, c.axis, c.upper_face);
    return true;
  }

  /// POV-Ray's Box::UVCoord: the faces unfolded into a cross, a quarter
  /// of the width and a third of the height each, none mirrored when seen
  /// from outside.
  Vec2 cube_map_uv(const Vec3& point, int axis, bool upper) const noexcept {
    const Vec3 size = upper_ - lower_;
    Vec3 q = point - lower_;
    for (int i = 0; i < 3; ++i) q[i] = size[i] > 0 ? q[i] / size[i] : 0.0;
    switch (axis * 2 + (upper ? 1 : 0)) {
      case 0: return {q.z / 4.0, 1.0 / 3.0 + q.y / 3.0};
      case 1: return {3.0 / 4.0 - q.z / 4.0, 1.0 / 3.0 + q.y / 3.0};
      case 2: return {1.0 / 4.0 + q.x / 4.0, q.z / 3.0};
      case 3: return {1.0 / 4.0 + q.x / 4.0, 1.0 - q.z / 3.0};
      case 4: return {1.0 - q.x / 4.0, 1.0 / 3.0 + q.y / 3.0};
      default: return {1.0 / 4.0 + q.x / 4.0, 1.0 / 3.0 + q.y / 3.0};
    }
  }

  bool occluded(const Ray& ray, double t_min, double t_max) const noexcept override {
    Candidate c;
    return solve(ray, t_min, t_max, c);
  }

  bool inside(const Vec3& p) const noexcept override {
    return p.x > lower_.x && p.x < upper_.x && p.y > lower_.y && p.y < upper_.y && p.z > lower_.z && p.z < upper_.z;
  }

 private:
  struct Candidate {
    double t;
    int axis;
    bool upper_face;
  };

  /// Slab test: the entry and exit parameters with the face each is on.
  bool solve(const Ray& ray, double t_min, double t_max, Candidate& out) const noexcept {
    double t_near = -kInfinity, t_far = kInfinity;
    int near_axis = -1, far_axis = -1;
    bool near_upper = false, far_upper = false;
    for (int i = 0; i < 3; ++i) {
      const double d = ray.direction[i];
      if (d == 0.0) {
        if (ray.origin[i] < lower_[i] || ray.origin[i] > upper_[i]) return false;
        continue;
      }
      double t0 = (lower_[i] - ray.origin[i]) / d, t1 = (upper_[i] - ray.origin[i]) / d;
      bool upper0 = false, upper1 = true;
      if (t0 > t1) {
        std::swap(t0, t1);
        std::swap(upper0, upper1);
      }
      if (t0 > t_near) { t_near = t0; near_axis = i; near_upper = upper0; }
      if (t1 < t_far) { t_far = t1; far_axis = i; far_upper = upper1; }
      if (t_near > t_far) return false;
    }
    // A root is accepted only beyond its rounding: |face - o| carries an
    // ulp of the larger of the two, divided by the slope.
    auto accept = [&](double t, int axis) {
      if (axis < 0) return false;
      const double err = gamma_bound(2) * (std::abs(ray.origin[axis]) +
                                           std::max(std::abs(lower_[axis]), std::abs(upper_[axis]))) /
                             std::abs(ray.direction[axis]) +
                         gamma_bound(2) * std::abs(t);
      return t > t_min + err && t < t_max;
    };
    if (accept(t_near, near_axis)) {
      out = {t_near, near_axis, near_upper};
      return true;
    }
    if (accept(t_far, far_axis)) {
      out = {t_far, far_axis, far_upper};
      return true;
    }
    return false;
  }

  Vec3 lower_, upper_;
};

const vm_param_decl kParams[] = {
    required("corner1", VM_PARAM_VECTOR, "one corner of the box", Positional),
    required("corner2", VM_PARAM_VECTOR, "the opposite corner", Positional),
};

}  // namespace

VERMEER_PRIMITIVE_PLUGIN(Box, "box", "an axis-aligned box between two corners", kParams)
