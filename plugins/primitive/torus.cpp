/// @plugin torus
/// A torus about the y axis (POV-Ray 3.7 documentation, "Torus"):
/// `torus { major, minor [sturm] }`.
///
/// | parameter | type  | placement    | default  | meaning                                  |
/// |-----------|-------|--------------|----------|------------------------------------------|
/// | major     | float | positional 1 | required | radius of the circle the tube follows    |
/// | minor     | float | positional 2 | required | radius of the tube                       |
/// | sturm     | bool  | named        | off      | accepted; the solver is always the exact one |
///
/// The surface is the quartic (|p|^2 + R^2 - r^2)^2 = 4 R^2 (x^2 + z^2).
/// Distant rays are first moved along themselves to the point nearest the
/// centre (POV-Ray does the same in torus.cpp), so the quartic's
/// coefficients are well scaled; its roots are isolated and polished in
/// the bounding sphere's ray interval by support/polynomial.hpp (so
/// `sturm` buys nothing here and is accepted for compatibility), then each
/// root gets one more Newton step on the implicit function evaluated at the
/// point itself, which removes the rounding of the coefficients. A root is
/// accepted only beyond its error bound: the rounding of the implicit
/// function (gamma(12) of the magnitude of its terms) over the slope of
/// f along the ray. The point is reprojected onto the tube.
///
/// Inside (POV-Ray's Inside_Torus): y^2 + (sqrt(x^2+z^2) - R)^2 <= r^2.
#include "support/hit_list.hpp"
#include "support/polynomial.hpp"

#include <vermeer/float_error.hpp>
#include <vermeer/plugin.hpp>

#include <cmath>

namespace {

using namespace vermeer;
using plugin_support::HitList;

class Torus final : public Primitive {
 public:
  explicit Torus(const ParameterMap& p) : major_(p.get_float("major")), minor_(p.get_float("minor")) {
    (void)p.get_bool("sturm");
    if (!(major_ >= 0) || !std::isfinite(major_)) throw ParameterError("torus major radius must not be negative", p.where("major"));
    if (!(minor_ > 0) || !std::isfinite(minor_)) throw ParameterError("torus minor radius must be positive", p.where("minor"));
  }

  Bounds3 bounds() const override {
    const double outer = (major_ + minor_) * (1 + gamma_bound(4));
    const double h = minor_ * (1 + gamma_bound(4));
    return {Vec3{-outer, -h, -outer}, Vec3{outer, h, outer}};
  }

  bool intersect(const Ray& ray, double t_min, double t_max, SurfaceHit& hit) const noexcept override {
    HitList<4> hits;
    solve(ray, t_min, t_max, hits);
    return hits.first(hit);
  }
  void all_hits(const Ray& ray, double t_min, double t_max, HitSink& sink) const noexcept override {
    HitList<4> hits;
    solve(ray, t_min, t_max, hits);
    hits.emit(sink);
  }

  bool inside(const Vec3& p) const noexcept override {
    const double rho = std::sqrt(p.x * p.x + p.z * p.z);
    return p.y * p.y + (rho - major_) * (rho - major_) <= minor_ * minor_;
  }

  /// The implicit function and a bound on its rounding at p.
  double implicit(const Vec3& p, double& error) const noexcept {
    const double R2 = major_ * major_, r2 = minor_ * minor_;
    const double s = glm::dot(p, p) + R2 - r2, h = p.x * p.x + p.z * p.z;
    const double magnitude = (glm::dot(p, p) + R2 + r2);
    error = gamma_bound(12) * (magnitude * magnitude + 4 * R2 * h);
    return s * s - 4 * R2 * h;
  }
  Vec3 gradient(const Vec3& p) const noexcept {
    const double s = glm::dot(p, p) + major_ * major_ - minor_ * minor_;
    return 4 * s * p - 8 * major_ * major_ * Vec3{p.x, 0, p.z};
  }

 private:
  void solve(const Ray& ray, double t_min, double t_max, HitList<4>& out) const noexcept {
    const Vec3& d = ray.direction;
    const double dd = glm::dot(d, d);
    if (!(dd > 0)) return;
    const double dlen = std::sqrt(dd);
    // Move the origin to the point of the ray nearest the centre.
    const double shift = -glm::dot(ray.origin, d) / dd;
    const Vec3 o = ray.origin + shift * d;
    const double shift_error = (gamma_bound(3) * (glm::length(ray.origin) + std::abs(shift) * dlen)) / dlen +
                               gamma_bound(2) * std::abs(shift);
    // The bounding sphere |p| <= R + r: the interval of the ray to search.
    const double outer = (major_ + minor_) * (1 + gamma_bound(8));
    const double oo = glm::dot(o, o);
    if (oo > outer * outer * (1 + gamma_bound(8))) return;
    const double half = std::sqrt(std::max(0.0, outer * outer - oo) / dd) * (1 + gamma_bound(4));
    const double lo = std::max(-half, t_min - shift - shift_error), hi = std::min(half, t_max - shift);
    if (!(lo <= hi)) return;

    const double R2 = major_ * major_, r2 = minor_ * minor_;
    const double alpha = dd, beta = glm::dot(o, d), gamma = oo + R2 - r2;
    const double a2 = d.x * d.x + d.z * d.z, b2 = o.x * d.x + o.z * d.z, c2 = o.x * o.x + o.z * o.z;
    const double c[5] = {gamma * gamma - 4 * R2 * c2, 4 * beta * gamma - 8 * R2 * b2,
                         4 * beta * beta + 2 * alpha * gamma - 4 * R2 * a2, 4 * alpha * beta, alpha * alpha};
    double roots[4];
    const int n = plugin_support::polynomial_roots(c, 4, lo, hi, roots);
    for (int i = 0; i < n; ++i) {
      double t_local = roots[i];
      // Polish on the implicit function at the point (no coefficient rounding).
      double f_error;
      Vec3 p = o + t_local * d;
      double f = implicit(p, f_error);
      double slope = glm::dot(gradient(p), d);
      if (slope != 0) {
        const double next = t_local - f / slope;
        double next_error;
        const Vec3 pn = o + next * d;
        const double fn = implicit(pn, next_error);
        if (std::abs(fn) < std::abs(f)) {
          t_local = next;
          p = pn;
          f = fn;
          f_error = next_error;
          slope = glm::dot(gradient(p), d);
        }
      }
      const double t = t_local + shift;
      const double t_error =
          (slope != 0 ? (f_error + std::abs(f)) / std::abs(slope) : 0.0) + shift_error + gamma_bound(4) * std::abs(t);
      if (!(t > t_min + t_error && t < t_max)) continue;
      SurfaceHit h;
      if (!surface_point(p, slope != 0 ? f_error / std::abs(slope) * dlen : 0.0, h)) continue;
      h.t = t;
      out.insert(h, glm::dot(h.normal, d) < 0);
    }
  }

  bool surface_point(const Vec3& p, double along_ray_error, SurfaceHit& h) const noexcept {
    const double rho = std::sqrt(p.x * p.x + p.z * p.z);
    // Nearest point of the tube's centre circle; on the axis any point of it will do.
    const Vec3 centre = rho > 0 ? Vec3{p.x, 0, p.z} * (major_ / rho) : Vec3{major_, 0, 0};
    Vec3 v = p - centre;
    const double vl = glm::length(v);
    if (!(vl > 0)) return false;
    v *= minor_ / vl;
    h.point = centre + v;
    h.point_error = gamma_bound(10) * (glm::abs(centre) + glm::abs(v)) + Vec3{gamma_bound(2) * along_ray_error};
    h.normal = v / minor_;
    // POV-Ray's Torus::CalcUV: u clockwise about y seen from above, from +x;
    // v around the tube from its inner edge.
    h.uv = Vec2{1.0 - (std::atan2(p.z, p.x) + kPi) / (2 * kPi), (std::atan2(v.y, rho - major_) + kPi) / (2 * kPi)};
    return true;
  }

  double major_, minor_;
};

const vm_param_decl kParams[] = {
    required("major", VM_PARAM_FLOAT, "radius of the circle the tube follows", Positional),
    required("minor", VM_PARAM_FLOAT, "radius of the tube", Positional),
    flag("sturm", "accepted for POV-Ray compatibility; roots are always isolated exactly"),
};

}  // namespace

VERMEER_PRIMITIVE_PLUGIN(Torus, "torus", "a torus about the y axis", kParams)
