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
    const int u = (c.axis + 1) % 3, v = (c.axis + 2) % 3;
    const Vec3 size = upper_ - lower_;
    hit.uv = Vec2{size[u] > 0 ? (p[u] - lower_[u]) / size[u] : 0.0, size[v] > 0 ? (p[v] - lower_[v]) / size[v] : 0.0};
    return true;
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
