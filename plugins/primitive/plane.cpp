/// @plugin plane
/// An infinite plane (POV-Ray 3.7 documentation, "Plane").
///
/// | parameter | type   | placement    | default  | meaning                                  |
/// |-----------|--------|--------------|----------|------------------------------------------|
/// | normal    | vector | positional 1 | required | surface normal (need not be unit length) |
/// | distance  | float  | positional 2 | required | offset along the normal                  |
///
/// The plane is the set of points p with n.p = distance, n the normal
/// made unit length: as in POV-Ray, the distance is divided by the length
/// of the given normal too, so `plane { <0,2,0>, 1 }` is y = 0.5. Inside
/// is the half-space opposite the normal (n.p < distance).
///
/// Unbounded: bounds() is infinite, so the kernel keeps it out of the BVH.
/// The hit point is projected onto the plane along the normal; its error
/// bound covers the evaluation of n.p - distance (gamma(4) of its terms,
/// Higham, "Accuracy and Stability of Numerical Algorithms", lemma 3.1).
#include <vermeer/float_error.hpp>
#include <vermeer/plugin.hpp>

#include <cmath>

namespace {

using namespace vermeer;

class Plane final : public Primitive {
 public:
  explicit Plane(const ParameterMap& p) {
    const Vec3 n = p.get_vector("normal");
    const double d = p.get_float("distance");
    const double len = glm::length(n);
    if (!(len > 0.0) || !std::isfinite(len))
      throw ParameterError("plane normal must not be the zero vector", p.where("normal"));
    normal_ = n / len;
    distance_ = d / len;
  }

  Bounds3 bounds() const override { return Bounds3::infinite(); }

  bool intersect(const Ray& ray, double t_min, double t_max, SurfaceHit& hit) const noexcept override {
    double t;
    if (!solve(ray, t_min, t_max, t)) return false;
    Vec3 p = ray.origin + t * ray.direction;
    // Project onto the plane to remove the error along the normal that
    // the t computation left.
    p -= (glm::dot(normal_, p) - distance_) * normal_;
    hit.t = t;
    hit.point = p;
    hit.point_error = gamma_bound(6) * (glm::abs(p) + Vec3{std::abs(distance_)});
    hit.normal = normal_;
    hit.uv = Vec2{p.x, p.z};
    return true;
  }

  bool occluded(const Ray& ray, double t_min, double t_max) const noexcept override {
    double t;
    return solve(ray, t_min, t_max, t);
  }

  bool inside(const Vec3& p) const noexcept override { return glm::dot(normal_, p) < distance_; }

 private:
  bool solve(const Ray& ray, double t_min, double t_max, double& t) const noexcept {
    const double denom = glm::dot(normal_, ray.direction);
    if (denom == 0.0) return false;  // parallel: no hit (a ray within the plane sees nothing)
    const double height = distance_ - glm::dot(normal_, ray.origin);
    t = height / denom;
    // The height's rounding error divided by the slope bounds t's error.
    const double height_error =
        gamma_bound(4) * (std::abs(distance_) + glm::dot(glm::abs(normal_), glm::abs(ray.origin)));
    const double t_error = height_error / std::abs(denom) + gamma_bound(2) * std::abs(t);
    return t > t_min + t_error && t < t_max;
  }

  Vec3 normal_;
  double distance_;
};

const vm_param_decl kParams[] = {
    required("normal", VM_PARAM_VECTOR, "surface normal; the solid lies opposite it", Positional),
    required("distance", VM_PARAM_FLOAT, "offset along the normal, in units of its length", Positional),
};

}  // namespace

VERMEER_PRIMITIVE_PLUGIN(Plane, "plane", "an infinite plane n.p = distance", kParams)
