/// @plugin superellipsoid
/// A superquadric ellipsoid in the unit cube (POV-Ray 3.7 documentation,
/// "Superquadric Ellipsoid"): `superellipsoid { <e, n> }` is
/// (|x|^(2/e) + |y|^(2/e))^(e/n) + |z|^(2/n) = 1.
///
/// | parameter | type   | placement    | default  | meaning                                   |
/// |-----------|--------|--------------|----------|-------------------------------------------|
/// | exponents | vector | positional 1 | required | <e, n>: east-west and north-south exponents |
///
/// The function is evaluated as POV-Ray's super.cpp does, as nested
/// g(a, b, p) = (a^p + b^p)^(1/p) with the larger argument factored out,
/// so it stays finite for large exponents. The ray is clipped to the unit
/// cube and split where it crosses the planes of symmetry (x, y, z = 0 and
/// x = +-y), between which the function along the ray has no sharp turn;
/// each piece is sampled and every sign change refined by bisection to
/// full precision. A root is accepted only beyond the bracket it was
/// refined to; the point's error bound is the function's rounding
/// (gamma(16) times the exponents, since a power multiplies relative
/// error by its exponent) over the gradient. Inside: f(p) < 1.
#include "support/hit_list.hpp"

#include <vermeer/float_error.hpp>
#include <vermeer/plugin.hpp>

#include <algorithm>
#include <cmath>

namespace {

using namespace vermeer;
using plugin_support::HitList;

class Superellipsoid final : public Primitive {
 public:
  explicit Superellipsoid(const ParameterMap& p) {
    const Vec3 v = p.get_vector("exponents");
    if (!(v.x > 0) || !(v.y > 0) || !std::isfinite(v.x) || !std::isfinite(v.y))
      throw ParameterError("superellipsoid exponents <e, n> must be positive", p.where("exponents"));
    e_ = v.x;
    n_ = v.y;
    power_xy_ = 2 / e_;
    power_z_ = 2 / n_;
    value_error_ = gamma_bound(16) * (2 + power_xy_ + power_z_ + e_ / n_);
  }

  Bounds3 bounds() const override {
    const double b = 1 + gamma_bound(4);
    return {Vec3{-b}, Vec3{b}};
  }

  bool intersect(const Ray& ray, double t_min, double t_max, SurfaceHit& hit) const noexcept override {
    HitList<16> hits;
    solve(ray, t_min, t_max, hits, true);
    return hits.first(hit);
  }
  void all_hits(const Ray& ray, double t_min, double t_max, HitSink& sink) const noexcept override {
    HitList<16> hits;
    solve(ray, t_min, t_max, hits, false);
    hits.emit(sink);
  }
  bool inside(const Vec3& p) const noexcept override { return value(p) < 0; }

 private:
  static double g(double a, double b, double p) {
    if (a < b) std::swap(a, b);
    if (a == 0) return 0;
    double s = 1 + std::pow(b / a, p);
    if (s != 1) s = std::pow(s, 1 / p);
    return s * a;
  }
  /// f(p) - 1: negative inside.
  double value(const Vec3& p) const noexcept {
    return g(g(std::abs(p.x), std::abs(p.y), power_xy_), std::abs(p.z), power_z_) - 1;
  }
  Vec3 gradient(const Vec3& p) const noexcept {
    // Of H = (|x|^(2/e) + |y|^(2/e))^(e/n) + |z|^(2/n), whose level set 1 is the surface.
    const double ax = std::abs(p.x), ay = std::abs(p.y), az = std::abs(p.z);
    const double s = std::pow(ax, power_xy_) + std::pow(ay, power_xy_);
    const double outer = s > 0 ? power_z_ * std::pow(s, e_ / n_ - 1) : 0.0;
    Vec3 grad{outer * (ax > 0 ? std::pow(ax, power_xy_ - 1) : 0.0) * (p.x < 0 ? -1 : 1),
              outer * (ay > 0 ? std::pow(ay, power_xy_ - 1) : 0.0) * (p.y < 0 ? -1 : 1),
              power_z_ * (az > 0 ? std::pow(az, power_z_ - 1) : 0.0) * (p.z < 0 ? -1 : 1)};
    if (!std::isfinite(grad.x) || !std::isfinite(grad.y) || !std::isfinite(grad.z) || grad == Vec3{0})
      grad = p;  // at a cusp: the radial direction
    return grad;
  }

  void solve(const Ray& ray, double t_min, double t_max, HitList<16>& out, bool first_only) const noexcept {
    const Vec3& o = ray.origin;
    const Vec3& d = ray.direction;
    // Clip to the unit cube.
    double lo = t_min, hi = t_max;
    for (int i = 0; i < 3; ++i) {
      if (d[i] == 0) {
        if (std::abs(o[i]) > 1) return;
        continue;
      }
      double a = (-1 - o[i]) / d[i], b = (1 - o[i]) / d[i];
      if (a > b) std::swap(a, b);
      lo = std::max(lo, a);
      hi = std::min(hi, b);
    }
    if (!(lo < hi)) return;
    // Split points: where the ray crosses the planes of symmetry.
    double cuts[8];
    int n_cuts = 0;
    cuts[n_cuts++] = lo;
    auto cut = [&](double num, double den) {
      if (den == 0) return;
      const double t = num / den;
      if (t > lo && t < hi) cuts[n_cuts++] = t;
    };
    cut(-o.x, d.x);
    cut(-o.y, d.y);
    cut(-o.z, d.z);
    cut(o.y - o.x, d.x - d.y);
    cut(-(o.x + o.y), d.x + d.y);
    cuts[n_cuts++] = hi;
    for (int i = 1; i < n_cuts; ++i)  // insertion sort of at most 7 values
      for (int j = i; j > 0 && cuts[j - 1] > cuts[j]; --j) std::swap(cuts[j - 1], cuts[j]);
    const double t_scale = (glm::length(o) + 2) / glm::length(d);
    constexpr int kSamples = 8;
    double t_prev = lo, f_prev = value(o + lo * d);
    for (int piece = 0; piece + 1 < n_cuts; ++piece) {
      const double a = cuts[piece], b = cuts[piece + 1];
      for (int k = 1; k <= kSamples; ++k) {
        const double t = k == kSamples ? b : a + (b - a) * k / kSamples;
        const double f = value(o + t * d);
        if ((f < 0) != (f_prev < 0)) {
          add_root(ray, t_prev, f_prev, t, t_min, t_max, t_scale, out);
          if (first_only && out.size() > 0) return;
        }
        t_prev = t;
        f_prev = f;
      }
    }
  }

  void add_root(const Ray& ray, double a, double fa, double b, double t_min, double t_max, double t_scale,
                HitList<16>& out) const noexcept {
    const Vec3& o = ray.origin;
    const Vec3& d = ray.direction;
    for (int i = 0; i < 200 && b - a > gamma_bound(2) * std::max(std::abs(a), std::abs(b)); ++i) {
      const double m = 0.5 * (a + b);
      if (m <= a || m >= b) break;
      const double fm = value(o + m * d);
      if ((fm < 0) == (fa < 0)) { a = m; fa = fm; }
      else b = m;
    }
    const double t = 0.5 * (a + b);
    const Vec3 p = o + t * d;
    const Vec3 grad = gradient(p);
    const double gl = glm::length(grad);
    const double slope = std::abs(glm::dot(grad, d));
    // The root is certain only to the function's rounding over its slope.
    const double t_error = (b - a) + (slope > 0 ? value_error_ / slope : 0.0) + gamma_bound(4) * t_scale;
    if (!(t > t_min + t_error && t < t_max)) return;
    SurfaceHit h;
    h.t = t;
    h.point = p;
    h.point_error = gamma_bound(4) * (glm::abs(o) + glm::abs(t * d)) + Vec3{2 * value_error_ / gl} +
                    glm::abs(d) * (b - a);
    h.normal = grad;
    h.uv = Vec2{0.5 + std::atan2(p.x, p.z) / (2 * kPi), 0.5 + 0.5 * p.y};
    out.insert(h, glm::dot(grad, d) < 0);
  }

  double e_, n_, power_xy_, power_z_, value_error_;
};

const vm_param_decl kParams[] = {
    required("exponents", VM_PARAM_VECTOR, "<e, n>: the east-west and north-south exponents", Positional),
};

}  // namespace

VERMEER_PRIMITIVE_PLUGIN(Superellipsoid, "superellipsoid", "a superquadric ellipsoid in the unit cube", kParams)
