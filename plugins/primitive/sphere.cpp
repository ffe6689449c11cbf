/// @plugin sphere
/// A sphere (POV-Ray 3.7 documentation, "Sphere").
///
/// | parameter | type   | placement    | default  | meaning               |
/// |-----------|--------|--------------|----------|-----------------------|
/// | center    | vector | positional 1 | required | centre of the sphere  |
/// | radius    | float  | positional 2 | required | radius of the sphere  |
///
/// Intersection: the quadratic |o + t d - c|^2 = r^2 solved without
/// catastrophic cancellation: the discriminant is formed from the vector
/// f = (o - c) - (b/a) d (Hearn and Baker, "Computer Graphics", 1994; as in
/// Pharr, Jakob, Humphreys, "Physically Based Rendering", 4th ed., section
/// 6.8.5), and the roots as q/a and c/q with q = -(b + sign(b) sqrt(disc))
/// (Press et al., "Numerical Recipes", section 5.6). The hit point is
/// reprojected onto the sphere; its error bound is gamma(5) |p - c| plus
/// the rounding of adding the centre back (PBRT 4th ed., 6.8.5). A root is
/// accepted only beyond its own rounding error, so a ray spawned from the
/// surface does not find the surface it left.
///
/// Inside: |p - c| < r (POV-Ray's "inside" rule for spheres).
#include <vermeer/float_error.hpp>
#include <vermeer/plugin.hpp>

#include <algorithm>
#include <cmath>
#include <utility>

namespace {

using namespace vermeer;

class Sphere final : public Primitive {
 public:
  explicit Sphere(const ParameterMap& p) : center_(p.get_vector("center")), radius_(p.get_float("radius")) {
    if (!(radius_ > 0.0) || !std::isfinite(radius_))
      throw ParameterError("sphere radius must be positive", p.where("radius"));
  }

  Bounds3 bounds() const override { return {center_ - Vec3{radius_}, center_ + Vec3{radius_}}; }

  bool intersect(const Ray& ray, double t_min, double t_max, SurfaceHit& hit) const noexcept override {
    double t;
    if (!nearest_root(ray, t_min, t_max, t)) return false;
    // Reproject the point onto the sphere.
    Vec3 local = ray.origin + t * ray.direction - center_;
    const double len = glm::length(local);
    if (!(len > 0)) return false;
    local *= radius_ / len;
    hit.t = t;
    hit.point = center_ + local;
    hit.point_error = gamma_bound(5) * glm::abs(local) + gamma_bound(1) * glm::abs(hit.point);
    hit.normal = local / radius_;
    // POV-Ray's Sphere::UVCoord: u the angle about y from +x toward +z
    // (0 at the poles), v from -y (0) to +y (1).
    const Vec3 d = local / radius_;
    const double around = std::sqrt(d.x * d.x + d.z * d.z);
    double u = 0.0;
    if (around > 1e-10) {
      u = std::acos(std::clamp(d.x / around, -1.0, 1.0));
      if (d.z < 0.0) u = 2 * kPi - u;
      u /= 2 * kPi;
    }
    hit.uv = Vec2{u, 0.5 + std::asin(std::clamp(d.y, -1.0, 1.0)) / kPi};
    return true;
  }

  bool occluded(const Ray& ray, double t_min, double t_max) const noexcept override {
    double t;
    return nearest_root(ray, t_min, t_max, t);
  }

  bool inside(const Vec3& p) const noexcept override {
    const Vec3 d = p - center_;
    return glm::dot(d, d) < radius_ * radius_;
  }

 private:
  bool nearest_root(const Ray& ray, double t_min, double t_max, double& t) const noexcept {
    const Vec3 oc = ray.origin - center_;
    const Vec3& d = ray.direction;
    const double a = glm::dot(d, d);
    if (!(a > 0)) return false;
    const double b = glm::dot(oc, d);  // half the usual b
    const Vec3 f = oc - (b / a) * d;
    const double fl = glm::length(f);
    // b^2 - a c = a (r^2 - |f|^2), factored to avoid cancellation near tangency.
    const double disc = a * (radius_ - fl) * (radius_ + fl);
    if (disc < 0) return false;
    const double root = std::sqrt(disc);
    const double q = b < 0 ? -b + root : -b - root;
    if (q == 0) return false;
    const double oc_len = glm::length(oc);
    const double c = (oc_len - radius_) * (oc_len + radius_);
    double t0 = c / q, t1 = q / a;
    if (t0 > t1) std::swap(t0, t1);
    // Rounding bound on a root: c carries about gamma(4) (|oc| + r)^2 of
    // error (the origin's own rounding relative to the centre included),
    // divided by |q|; the roots themselves a few ulps relative.
    const double c_error = gamma_bound(6) * (oc_len + radius_) * (oc_len + radius_);
    auto error_of = [&](double root_t) { return c_error / std::abs(q) + gamma_bound(6) * std::abs(root_t); };
    if (t0 > t_min + error_of(t0) && t0 < t_max) {
      t = t0;
      return true;
    }
    if (t1 > t_min + error_of(t1) && t1 < t_max) {
      t = t1;
      return true;
    }
    return false;
  }

  Vec3 center_;
  double radius_;
};

const vm_param_decl kParams[] = {
    required("center", VM_PARAM_VECTOR, "centre of the sphere", Positional),
    required("radius", VM_PARAM_FLOAT, "radius of the sphere", Positional),
};

}  // namespace

VERMEER_PRIMITIVE_PLUGIN(Sphere, "sphere", "a sphere given by its centre and radius", kParams)
