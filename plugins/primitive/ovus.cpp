/// @plugin ovus
/// An egg shape about the y axis (POV-Ray 3.7 documentation, "Ovus"):
/// `ovus { bottom_radius, top_radius }`.
///
/// | parameter     | type  | placement    | default  | meaning                                  |
/// |---------------|-------|--------------|----------|------------------------------------------|
/// | bottom_radius | float | positional 1 | required | radius of the lower sphere, centred at the origin |
/// | top_radius    | float | positional 2 | required | radius of the upper sphere, centred at <0, bottom_radius, 0> |
///
/// POV-Ray's construction (Parse_Ovus): the two spheres are joined by the
/// "lemon" part of a spindle torus, the circle (rho + H)^2 + (y - V)^2 = C^2
/// turned about the y axis, tangent to both spheres, used between the
/// heights Bv and Tv where it touches them; C, H, V, Bv and Tv follow from
/// the radii as in POV-Ray. With top_radius >= 2 bottom_radius the shape
/// is POV-Ray's replacement, the sphere of top_radius at <0, bottom_radius,
/// 0> (with a warning, as POV-Ray gives).
///
/// Spheres are intersected as the sphere plugin's stable quadratic. The
/// lemon is the torus quartic (|p|^2 + H^2 - C^2)^2 = 4 H^2 (x^2 + z^2),
/// whose roots split exactly by the sign of |p|^2 + H^2 - C^2 (negative on
/// the lemon, positive on the "apple" POV-Ray discards with a tolerance);
/// the roots are isolated and polished (support/polynomial.hpp) on a ray
/// moved next to the centre, then refined by a Newton step on the implicit
/// function at the point. Inside: in either sphere, or within the lemon
/// between Bv and Tv (POV-Ray's Ovus::Inside).
#include "support/hit_list.hpp"
#include "support/polynomial.hpp"

#include <vermeer/float_error.hpp>
#include <vermeer/plugin.hpp>

#include <algorithm>
#include <cmath>

namespace {

using namespace vermeer;
using plugin_support::HitList;

class Ovus final : public Primitive {
 public:
  explicit Ovus(const ParameterMap& p) : bottom_(p.get_float("bottom_radius")), top_(p.get_float("top_radius")) {
    if (!(bottom_ >= 0) || !(top_ >= 0) || !std::isfinite(bottom_) || !std::isfinite(top_))
      throw ParameterError("both ovus radii must be positive", p.where("bottom_radius"));
    if (!(bottom_ > 0)) throw ParameterError("the ovus bottom radius must be positive", p.where("bottom_radius"));
    if (top_ < 2.0 * bottom_) {
      if (bottom_ > top_) {
        connecting_ = 2.0 * bottom_;
        vertical_ = 2.0 * top_ - bottom_ - top_ * top_ / (2.0 * bottom_);
        horizontal_ = std::sqrt(bottom_ * bottom_ - vertical_ * vertical_);
        bottom_vertical_ = -vertical_;
        top_vertical_ = (bottom_ - vertical_) * top_ / (connecting_ - top_) + bottom_;
      } else {
        connecting_ = 2.0 * top_;
        vertical_ = -2.0 * top_ + bottom_ + 1.5 * top_ * top_ / bottom_;
        horizontal_ = std::sqrt(top_ * top_ - (vertical_ - bottom_) * (vertical_ - bottom_));
        top_vertical_ = 2.0 * bottom_ - vertical_;
        bottom_vertical_ = -vertical_ * bottom_ / (connecting_ - bottom_);
      }
    } else {
      sphere_only_ = true;
      p.warn("the ovus top radius is at least twice the bottom radius: it is the sphere of the top radius (as POV-Ray "
             "substitutes)",
             p.where("top_radius"));
    }
    const double rho = sphere_only_ ? top_ : std::max({bottom_, top_, connecting_ - horizontal_});
    const double lo = sphere_only_ ? bottom_ - top_ : -bottom_, hi = bottom_ + top_;
    bounds_ = Bounds3{Vec3{-rho, lo, -rho} * (1 + gamma_bound(4)), Vec3{rho, hi, rho} * (1 + gamma_bound(4))};
    if (lo > 0) bounds_.lower.y = lo * (1 - gamma_bound(4));
  }

  Bounds3 bounds() const override { return bounds_; }

  bool intersect(const Ray& ray, double t_min, double t_max, SurfaceHit& hit) const noexcept override {
    HitList<8> hits;
    solve(ray, t_min, t_max, hits);
    return hits.first(hit);
  }
  void all_hits(const Ray& ray, double t_min, double t_max, HitSink& sink) const noexcept override {
    HitList<8> hits;
    solve(ray, t_min, t_max, hits);
    hits.emit(sink);
  }

  bool inside(const Vec3& p) const noexcept override {
    const Vec3 top_centre{0, bottom_, 0};
    if (sphere_only_) return glm::dot(p - top_centre, p - top_centre) < top_ * top_;
    if (glm::dot(p, p) < bottom_ * bottom_) return true;
    if (glm::dot(p - top_centre, p - top_centre) < top_ * top_) return true;
    if (p.y > bottom_vertical_ && p.y < top_vertical_) {
      const double rho = std::sqrt(p.x * p.x + p.z * p.z);
      const double dy = p.y - vertical_;
      if ((rho + horizontal_) * (rho + horizontal_) + dy * dy < connecting_ * connecting_) return true;
    }
    return false;
  }

 private:
  /// A sphere's crossings kept where `keep(y)` holds.
  template <class Keep>
  void sphere_hits(const Ray& ray, const Vec3& centre, double radius, double t_min, double t_max, Keep keep,
                   HitList<8>& out) const noexcept {
    const Vec3& d = ray.direction;
    const double dd = glm::dot(d, d);
    const double shift = glm::dot(centre - ray.origin, d) / dd;
    const Vec3 o = ray.origin + shift * d - centre;  // nearest point to the centre, relative to it
    const double half2 = (radius * radius - glm::dot(o, o)) / dd;
    if (!(half2 >= 0)) return;
    const double half = std::sqrt(half2);
    for (double sign : {-1.0, 1.0}) {
      const double t = shift + sign * half;
      Vec3 v = o + sign * half * d;
      const double l = glm::length(v);
      if (!(l > 0)) continue;
      v *= radius / l;
      SurfaceHit h;
      h.point = centre + v;
      h.point_error = gamma_bound(8) * (glm::abs(centre) + glm::abs(v));
      const double t_error = gamma_bound(8) * (std::abs(shift) + half + glm::length(ray.origin) / std::sqrt(dd));
      if (!(t > t_min + t_error && t < t_max)) continue;
      if (!keep(h.point.y)) continue;
      h.t = t;
      h.normal = v / radius;
      out.insert(h, sign < 0);
    }
  }

  double lemon_implicit(const Vec3& p, double& error) const noexcept {
    const double H2 = horizontal_ * horizontal_, C2 = connecting_ * connecting_;
    const double s = glm::dot(p, p) + H2 - C2, rho2 = p.x * p.x + p.z * p.z;
    const double m = glm::dot(p, p) + H2 + C2;
    error = gamma_bound(12) * (m * m + 4 * H2 * rho2);
    return s * s - 4 * H2 * rho2;
  }
  Vec3 lemon_gradient(const Vec3& p) const noexcept {
    const double s = glm::dot(p, p) + horizontal_ * horizontal_ - connecting_ * connecting_;
    return 4 * s * p - 8 * horizontal_ * horizontal_ * Vec3{p.x, 0, p.z};
  }

  void lemon_hits(const Ray& ray, double t_min, double t_max, HitList<8>& out) const noexcept {
    const Vec3 centre{0, vertical_, 0};
    const Vec3& d = ray.direction;
    const double dd = glm::dot(d, d), dlen = std::sqrt(dd);
    const double shift = glm::dot(centre - ray.origin, d) / dd;
    const Vec3 o = ray.origin + shift * d - centre;
    const double shift_error = gamma_bound(4) * (std::abs(shift) + glm::length(ray.origin) / dlen);
    // The lemon lies within |p|^2 <= C^2 - H^2 of its centre (its sign condition).
    const double outer = std::sqrt(std::max(0.0, connecting_ * connecting_ - horizontal_ * horizontal_)) * (1 + gamma_bound(8));
    const double oo = glm::dot(o, o);
    if (oo > outer * outer) return;
    const double half = std::sqrt((outer * outer - oo) / dd) * (1 + gamma_bound(4));
    const double lo = std::max(-half, t_min - shift - shift_error), hi = std::min(half, t_max - shift);
    if (!(lo <= hi)) return;
    const double R2 = horizontal_ * horizontal_, r2 = connecting_ * connecting_;
    const double alpha = dd, beta = glm::dot(o, d), gamma = oo + R2 - r2;
    const double a2 = d.x * d.x + d.z * d.z, b2 = o.x * d.x + o.z * d.z, c2 = o.x * o.x + o.z * o.z;
    const double c[5] = {gamma * gamma - 4 * R2 * c2, 4 * beta * gamma - 8 * R2 * b2,
                         4 * beta * beta + 2 * alpha * gamma - 4 * R2 * a2, 4 * alpha * beta, alpha * alpha};
    double roots[4];
    const int n = plugin_support::polynomial_roots(c, 4, lo, hi, roots);
    for (int i = 0; i < n; ++i) {
      double tl = roots[i];
      Vec3 p = o + tl * d;
      double f_error;
      double f = lemon_implicit(p, f_error);
      double slope = glm::dot(lemon_gradient(p), d);
      if (slope != 0) {
        const double next = tl - f / slope;
        double next_error;
        const Vec3 pn = o + next * d;
        const double fn = lemon_implicit(pn, next_error);
        if (std::abs(fn) < std::abs(f)) {
          tl = next, p = pn, f = fn, f_error = next_error;
          slope = glm::dot(lemon_gradient(p), d);
        }
      }
      // The lemon, not the apple: |p|^2 + H^2 - C^2 <= 0 there.
      if (glm::dot(p, p) + R2 - r2 > 0) continue;
      const double y = p.y + vertical_;
      if (!(y > bottom_vertical_ && y < top_vertical_)) continue;
      const double t = tl + shift;
      const double t_error =
          (slope != 0 ? (f_error + std::abs(f)) / std::abs(slope) : 0.0) + shift_error + gamma_bound(4) * std::abs(t);
      if (!(t > t_min + t_error && t < t_max)) continue;
      // Onto the circle in its meridian plane: the point and the normal.
      const double rho = std::sqrt(p.x * p.x + p.z * p.z);
      const Vec3 radial = rho > 0 ? Vec3{p.x / rho, 0, p.z / rho} : Vec3{1, 0, 0};
      // The circle's centre is H on the far side of the axis.
      const Vec3 circle_centre = -horizontal_ * radial;
      Vec3 v = p - circle_centre;
      const double l = glm::length(v);
      if (!(l > 0)) continue;
      v *= connecting_ / l;
      SurfaceHit h;
      h.t = t;
      h.point = circle_centre + v + centre;
      h.point_error = gamma_bound(12) * (glm::abs(circle_centre) + glm::abs(v) + glm::abs(centre)) +
                      Vec3{gamma_bound(2) * (slope != 0 ? f_error / std::abs(slope) * dlen : 0.0)};
      h.normal = v / connecting_;
      out.insert(h, glm::dot(h.normal, d) < 0);
    }
  }

  void solve(const Ray& ray, double t_min, double t_max, HitList<8>& out) const noexcept {
    if (!(glm::dot(ray.direction, ray.direction) > 0)) return;
    const Vec3 top_centre{0, bottom_, 0};
    if (sphere_only_) {
      sphere_hits(ray, top_centre, top_, t_min, t_max, [](double) { return true; }, out);
      return;
    }
    sphere_hits(ray, Vec3{0}, bottom_, t_min, t_max, [&](double y) { return y < bottom_vertical_; }, out);
    sphere_hits(ray, top_centre, top_, t_min, t_max, [&](double y) { return y > top_vertical_; }, out);
    lemon_hits(ray, t_min, t_max, out);
  }

  double bottom_, top_;
  double connecting_ = 0, vertical_ = 0, horizontal_ = 0, bottom_vertical_ = 0, top_vertical_ = 0;
  bool sphere_only_ = false;
  Bounds3 bounds_;
};

const vm_param_decl kParams[] = {
    required("bottom_radius", VM_PARAM_FLOAT, "radius of the lower sphere, centred at the origin", Positional),
    required("top_radius", VM_PARAM_FLOAT, "radius of the upper sphere, centred at <0, bottom_radius, 0>", Positional),
};

}  // namespace

VERMEER_PRIMITIVE_PLUGIN(Ovus, "ovus", "an egg shape: two spheres joined by a torus section", kParams)
