/// @plugin disc
/// A flat disc, optionally with a hole (POV-Ray 3.7 documentation, "Disc"):
/// `disc { <center>, <normal>, radius [, hole_radius] }`.
///
/// | parameter   | type   | placement    | default  | meaning                         |
/// |-------------|--------|--------------|----------|---------------------------------|
/// | center      | vector | positional 1 | required | centre                          |
/// | normal      | vector | positional 2 | required | normal (need not be unit)       |
/// | radius      | float  | positional 3 | required | outer radius                    |
/// | hole_radius | float  | positional 4 | 0        | radius of the hole              |
///
/// Hit where the plane through the centre is crossed at a distance from
/// the centre between hole_radius and radius (inclusive, as POV-Ray's
/// Intersect_Disc). The point is projected onto the plane; its error bound
/// is the plane's (see plane.cpp). Inside (POV-Ray's Inside_Disc): the
/// half-space opposite the normal, as for a plane.
#include <vermeer/float_error.hpp>
#include <vermeer/plugin.hpp>

#include <cmath>

namespace {

using namespace vermeer;

class Disc final : public Primitive {
 public:
  explicit Disc(const ParameterMap& p) : centre_(p.get_vector("center")) {
    const Vec3 n = p.get_vector("normal");
    const double len = glm::length(n);
    if (!(len > 0) || !std::isfinite(len)) throw ParameterError("disc normal must not be the zero vector", p.where("normal"));
    normal_ = n / len;
    const double r = p.get_float("radius"), hole = p.get_float("hole_radius");
    outer2_ = r * r;
    inner2_ = hole * hole;
    radius_ = std::abs(r);
    if (!(outer2_ > inner2_)) p.warn("the disc has no area (radius not above hole_radius) and is never seen", p.where("radius"));
  }

  Bounds3 bounds() const override {
    const Vec3 extent = radius_ * glm::sqrt(glm::max(Vec3{0}, Vec3{1} - normal_ * normal_));
    const Vec3 pad = gamma_bound(4) * (glm::abs(centre_) + extent) + Vec3{gamma_bound(4) * radius_};
    return {centre_ - extent - pad, centre_ + extent + pad};
  }

  bool intersect(const Ray& ray, double t_min, double t_max, SurfaceHit& hit) const noexcept override {
    double t;
    Vec3 p;
    if (!solve(ray, t_min, t_max, t, p)) return false;
    hit.t = t;
    hit.point = p;
    hit.point_error = gamma_bound(6) * (glm::abs(p) + glm::abs(centre_));
    hit.normal = normal_;
    const Vec3 q = p - centre_;
    hit.uv = Vec2{q.x, q.z};
    return true;
  }

  bool occluded(const Ray& ray, double t_min, double t_max) const noexcept override {
    double t;
    Vec3 p;
    return solve(ray, t_min, t_max, t, p);
  }

  bool inside(const Vec3& p) const noexcept override { return glm::dot(normal_, p - centre_) < 0; }

 private:
  bool solve(const Ray& ray, double t_min, double t_max, double& t, Vec3& p) const noexcept {
    const double denom = glm::dot(normal_, ray.direction);
    if (denom == 0.0) return false;
    const Vec3 oc = centre_ - ray.origin;
    const double height = glm::dot(normal_, oc);
    t = height / denom;
    const double height_error = gamma_bound(5) * glm::dot(glm::abs(normal_), glm::abs(centre_) + glm::abs(ray.origin));
    const double t_error = height_error / std::abs(denom) + gamma_bound(2) * std::abs(t);
    if (!(t > t_min + t_error && t < t_max)) return false;
    p = ray.origin + t * ray.direction;
    p -= glm::dot(normal_, p - centre_) * normal_;
    const Vec3 q = p - centre_;
    const double r2 = glm::dot(q, q);
    return r2 >= inner2_ && r2 <= outer2_;
  }

  Vec3 centre_, normal_;
  double outer2_, inner2_, radius_;
};

const vm_param_decl kParams[] = {
    required("center", VM_PARAM_VECTOR, "centre of the disc", Positional),
    required("normal", VM_PARAM_VECTOR, "normal of the disc's plane", Positional),
    required("radius", VM_PARAM_FLOAT, "outer radius", Positional),
    with_default("hole_radius", 0.0, "radius of the hole in the middle", VM_PARAM_FLOAT, Positional),
};

}  // namespace

VERMEER_PRIMITIVE_PLUGIN(Disc, "disc", "a flat disc, optionally with a hole", kParams)
