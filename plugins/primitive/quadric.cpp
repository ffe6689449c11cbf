/// @plugin quadric
/// A general quadric surface (POV-Ray 3.7 documentation, "Quadric"):
/// `quadric { <A,B,C>, <D,E,F>, <G,H,I>, J }` is
/// A x^2 + B y^2 + C z^2 + D xy + E xz + F yz + G x + H y + I z + J = 0.
///
/// | parameter | type   | placement    | default  | meaning               |
/// |-----------|--------|--------------|----------|-----------------------|
/// | square    | vector | positional 1 | required | A, B, C               |
/// | mixed     | vector | positional 2 | required | D, E, F (xy, xz, yz)  |
/// | linear    | vector | positional 3 | required | G, H, I               |
/// | constant  | float  | positional 4 | required | J                     |
///
/// Unbounded, as POV-Ray treats a general quadric (use clipped_by or CSG to
/// bound it). Along a ray the function is a quadratic in t, solved without
/// cancellation (Press et al., "Numerical Recipes", 5.6). A root is
/// accepted beyond its error bound: the rounding of evaluating the function
/// at the origin (gamma(10) of the magnitude of its terms) over the slope.
/// Normal: the gradient. Inside (POV-Ray's Inside_Quadric): f(p) < 0.
#include "support/hit_list.hpp"

#include <vermeer/float_error.hpp>
#include <vermeer/plugin.hpp>

#include <cmath>

namespace {

using namespace vermeer;
using plugin_support::HitList;

class Quadric final : public Primitive {
 public:
  explicit Quadric(const ParameterMap& p)
      : square_(p.get_vector("square")), mixed_(p.get_vector("mixed")), linear_(p.get_vector("linear")),
        constant_(p.get_float("constant")) {
    if (square_ == Vec3{0} && mixed_ == Vec3{0} && linear_ == Vec3{0})
      throw ParameterError("quadric has no terms in x, y or z", p.where("square"));
  }

  Bounds3 bounds() const override { return Bounds3::infinite(); }

  bool intersect(const Ray& ray, double t_min, double t_max, SurfaceHit& hit) const noexcept override {
    HitList<2> hits;
    solve(ray, t_min, t_max, hits);
    return hits.first(hit);
  }
  void all_hits(const Ray& ray, double t_min, double t_max, HitSink& sink) const noexcept override {
    HitList<2> hits;
    solve(ray, t_min, t_max, hits);
    hits.emit(sink);
  }
  bool inside(const Vec3& p) const noexcept override { return value(p) < 0; }

 private:
  /// The quadratic part q(u, v) = u^T M v with M the symmetric matrix of the terms.
  double form(const Vec3& u, const Vec3& v) const noexcept {
    return square_.x * u.x * v.x + square_.y * u.y * v.y + square_.z * u.z * v.z +
           0.5 * (mixed_.x * (u.x * v.y + u.y * v.x) + mixed_.y * (u.x * v.z + u.z * v.x) +
                  mixed_.z * (u.y * v.z + u.z * v.y));
  }
  double value(const Vec3& p) const noexcept { return form(p, p) + glm::dot(linear_, p) + constant_; }
  double magnitude(const Vec3& p) const noexcept {
    const Vec3 a = glm::abs(p);
    return glm::dot(glm::abs(square_), a * a) + glm::abs(mixed_.x) * a.x * a.y + std::abs(mixed_.y) * a.x * a.z +
           std::abs(mixed_.z) * a.y * a.z + glm::dot(glm::abs(linear_), a) + std::abs(constant_);
  }
  Vec3 gradient(const Vec3& p) const noexcept {
    return Vec3{2 * square_.x * p.x + mixed_.x * p.y + mixed_.y * p.z + linear_.x,
                2 * square_.y * p.y + mixed_.x * p.x + mixed_.z * p.z + linear_.y,
                2 * square_.z * p.z + mixed_.y * p.x + mixed_.z * p.y + linear_.z};
  }

  void solve(const Ray& ray, double t_min, double t_max, HitList<2>& out) const noexcept {
    const Vec3& o = ray.origin;
    const Vec3& d = ray.direction;
    const double a = form(d, d);
    const double b = form(o, d) + 0.5 * glm::dot(linear_, d);  // half the linear coefficient
    const double c = value(o);
    const double c_error = gamma_bound(10) * magnitude(o);
    double roots[2];
    int n = 0;
    if (a == 0) {
      if (b == 0) return;
      roots[n++] = -c / (2 * b);
    } else {
      const double disc = b * b - a * c;
      if (disc < 0) return;
      const double q = b < 0 ? -b + std::sqrt(disc) : -b - std::sqrt(disc);
      if (q != 0) roots[n++] = c / q;
      roots[n++] = q / a;
    }
    for (int i = 0; i < n; ++i) {
      double t = roots[i];
      Vec3 p = o + t * d;
      Vec3 g = gradient(p);
      // One Newton step on f at the point itself polishes the root past the
      // rounding of the quadratic's coefficients.
      const double s0 = glm::dot(g, d);
      if (s0 != 0) {
        const double t1 = t - value(p) / s0;
        const Vec3 p1 = o + t1 * d;
        if (std::abs(value(p1)) < std::abs(value(p))) {
          t = t1;
          p = p1;
          g = gradient(p);
        }
      }
      const double slope = std::abs(glm::dot(g, d));
      const double t_error = (slope > 0 ? c_error / slope : 0.0) + gamma_bound(6) * std::abs(t);
      if (!(t > t_min + t_error && t < t_max)) continue;
      SurfaceHit h;
      h.t = t;
      h.point = p;
      const double gl = glm::length(g);
      // Distance to the surface: the function's rounding over its gradient,
      // plus the rounding of o + t d.
      const double off = gl > 0 ? (gamma_bound(10) * magnitude(p) + std::abs(value(p))) / gl : 0.0;
      h.point_error = gamma_bound(4) * (glm::abs(o) + glm::abs(t * d)) + Vec3{2 * off};
      h.normal = g;
      h.uv = Vec2{0};
      out.insert(h, glm::dot(g, d) < 0);
    }
  }

  Vec3 square_, mixed_, linear_;
  double constant_;
};

const vm_param_decl kParams[] = {
    required("square", VM_PARAM_VECTOR, "coefficients A, B, C of x^2, y^2, z^2", Positional),
    required("mixed", VM_PARAM_VECTOR, "coefficients D, E, F of xy, xz, yz", Positional),
    required("linear", VM_PARAM_VECTOR, "coefficients G, H, I of x, y, z", Positional),
    required("constant", VM_PARAM_FLOAT, "the constant J", Positional),
};

}  // namespace

VERMEER_PRIMITIVE_PLUGIN(Quadric, "quadric", "a general second-order surface", kParams)
