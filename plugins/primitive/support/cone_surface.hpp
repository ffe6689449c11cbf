#pragma once
// A finite cone (or cylinder, when the radii are equal) between two end
// points, with or without end caps: what POV-Ray 3.7's `cone` and
// `cylinder` share (documentation "Cone", "Cylinder"; backend/shape/
// cones.cpp).
//
// Intersection in double, in the original coordinates (no canonical-space
// transform, which would add its own rounding). With a the unit axis,
// s = (p - base).a the axial coordinate and q the radial vector, the side
// is |q| = r_base + k s, k = (r_cap - r_base) / length; squared, this is a
// quadratic in t. The ray origin is first moved along the ray to the point
// nearest the cone's centre, so a distant ray's coefficients keep their
// precision (POV-Ray moves distant rays close for the torus for the same
// reason); the quadratic is solved without cancellation (Press et al.,
// "Numerical Recipes", section 5.6) and, for a cylinder, with the
// discriminant factored as for the sphere (Hearn and Baker; PBRT 4th ed.
// 6.8.5). Side hits are reprojected onto the surface radially, cap hits
// onto the cap plane, so the point errors stay a few ulps.
//
// Inside (POV-Ray's Inside_Cone): strictly between the end planes and
// within the radius there, whether or not the cone is open.

#include "hit_list.hpp"

#include <vermeer/float_error.hpp>
#include <vermeer/parameters.hpp>
#include <vermeer/primitive.hpp>

#include <algorithm>
#include <cmath>

namespace vermeer::plugin_support {

class ConeSurface {
 public:
  ConeSurface(const Vec3& base, double base_radius, const Vec3& cap, double cap_radius, bool open)
      : base_(base), cap_(cap), r_base_(base_radius), r_cap_(cap_radius), open_(open) {
    const Vec3 axis = cap - base;
    length_ = glm::length(axis);
    axis_ = axis / length_;
    slope_ = (r_cap_ - r_base_) / length_;
    centre_ = 0.5 * (base + cap);
  }

  /// Throws ParameterError for POV-Ray's "degenerate cone/cylinder".
  static void check(const ParameterMap& p, const Vec3& base, const Vec3& cap, const char* base_name,
                    double r_base, const char* r_base_name, double r_cap, const char* r_cap_name) {
    const double length = glm::length(cap - base);
    if (!(length > 0) || !std::isfinite(length))
      throw ParameterError("degenerate cone or cylinder: the two end points coincide", p.where(base_name));
    if (!(r_base >= 0) || !std::isfinite(r_base)) throw ParameterError("radius must not be negative", p.where(r_base_name));
    if (!(r_cap >= 0) || !std::isfinite(r_cap)) throw ParameterError("radius must not be negative", p.where(r_cap_name));
  }

  Bounds3 bounds() const {
    Bounds3 b;
    for (int end = 0; end < 2; ++end) {
      const Vec3& c = end ? cap_ : base_;
      const double r = end ? r_cap_ : r_base_;
      // A disc of radius r about axis a spans r sqrt(1 - a_i^2) along axis i.
      const Vec3 extent = r * glm::sqrt(glm::max(Vec3{0}, Vec3{1} - axis_ * axis_));
      b.extend(c - extent);
      b.extend(c + extent);
    }
    const Vec3 pad = gamma_bound(4) * (glm::abs(b.lower) + glm::abs(b.upper));
    return {b.lower - pad, b.upper + pad};
  }

  template <int N>
  void hits(const Ray& ray, double t_min, double t_max, HitList<N>& out) const noexcept {
    const double dd = glm::dot(ray.direction, ray.direction);
    if (!(dd > 0)) return;
    const double shift = glm::dot(centre_ - ray.origin, ray.direction) / dd;
    const Vec3 o = ray.origin + shift * ray.direction;
    const Vec3& d = ray.direction;
    // The shifted origin carries the rounding of o + shift d.
    const double shift_error = gamma_bound(3) * (glm::length(ray.origin) + std::abs(shift) * std::sqrt(dd));
    const Vec3 w = o - base_;
    const double s0 = glm::dot(w, axis_), sd = glm::dot(d, axis_);
    const Vec3 w_perp = w - s0 * axis_, d_perp = d - sd * axis_;
    const double rad0 = r_base_ + slope_ * s0;
    const double scale = glm::length(w) + std::max(r_base_, r_cap_);
    const double dlen = std::sqrt(dd);
    const double t_base_error = shift_error / dlen + gamma_bound(6) * std::abs(shift);

    auto side_roots = [&](double& t0, double& t1) -> int {
      const double a = glm::dot(d_perp, d_perp) - slope_ * slope_ * sd * sd;
      const double b = glm::dot(w_perp, d_perp) - slope_ * sd * rad0;
      const double c = glm::dot(w_perp, w_perp) - rad0 * rad0;
      double disc;
      if (slope_ == 0.0) {
        if (!(a > 0)) return 0;
        const Vec3 f = w_perp - (b / a) * d_perp;
        const double fl = glm::length(f);
        disc = a * (r_base_ - fl) * (r_base_ + fl);
      } else {
        disc = b * b - a * c;
      }
      if (a == 0.0) {
        if (b == 0.0) return 0;
        t0 = -c / (2 * b);
        return 1;
      }
      if (disc < 0) return 0;
      const double root = std::sqrt(disc);
      const double q = b < 0 ? -b + root : -b - root;
      if (q == 0) return 0;
      t0 = c / q;
      t1 = q / a;
      return 2;
    };

    double roots[2];
    const int n = side_roots(roots[0], roots[1]);
    const double c_error = gamma_bound(8) * (scale * scale) * 2;
    for (int i = 0; i < n; ++i) {
      const double t_local = roots[i];
      const double s = s0 + t_local * sd;
      if (!(s >= 0 && s <= length_)) continue;
      if (r_base_ + slope_ * s < 0) continue;  // the mirrored nappe of the squared equation
      const double t = t_local + shift;
      const double slope_dt = std::abs(2 * (glm::dot(d_perp, d_perp) - slope_ * slope_ * sd * sd) * t_local +
                                       2 * (glm::dot(w_perp, d_perp) - slope_ * sd * rad0));
      const double t_error = (slope_dt > 0 ? c_error / slope_dt : 0.0) + t_base_error + gamma_bound(6) * std::abs(t);
      if (!(t > t_min + t_error && t < t_max)) continue;
      SurfaceHit h;
      if (!side_hit(o + t_local * d, h)) continue;
      h.t = t;
      out.insert(h, glm::dot(h.normal, d) < 0);
    }
    if (open_ || sd == 0.0) return;
    for (int end = 0; end < 2; ++end) {
      const double r = end ? r_cap_ : r_base_;
      if (!(r > 0)) continue;
      const double s_plane = end ? length_ : 0.0;
      const double t_local = (s_plane - s0) / sd;
      const Vec3 q = w_perp + t_local * d_perp;
      if (glm::dot(q, q) > r * r) continue;
      const double t = t_local + shift;
      const double t_error =
          gamma_bound(4) * (std::abs(s0) + length_) / std::abs(sd) + t_base_error + gamma_bound(4) * std::abs(t);
      if (!(t > t_min + t_error && t < t_max)) continue;
      SurfaceHit h;
      Vec3 p = o + t_local * d;
      p -= (glm::dot(p - base_, axis_) - s_plane) * axis_;
      h.t = t;
      h.point = p;
      h.point_error = gamma_bound(8) * (glm::abs(p) + glm::abs(base_) + Vec3{length_});
      h.normal = end ? axis_ : -axis_;
      h.uv = Vec2{0.5 + std::atan2(q.x, q.z) / (2 * kPi), end ? 1.0 : 0.0};
      out.insert(h, glm::dot(h.normal, d) < 0);
    }
  }

  bool inside(const Vec3& p) const noexcept {
    const Vec3 w = p - base_;
    const double s = glm::dot(w, axis_);
    if (!(s > 0 && s < length_)) return false;
    const Vec3 q = w - s * axis_;
    const double r = r_base_ + slope_ * s;
    return glm::dot(q, q) < r * r;
  }

 private:
  bool side_hit(const Vec3& p_raw, SurfaceHit& h) const noexcept {
    const Vec3 w = p_raw - base_;
    const double s = glm::dot(w, axis_);
    Vec3 q = w - s * axis_;
    const double ql = glm::length(q);
    if (!(ql > 0)) return false;
    const double r = r_base_ + slope_ * s;
    q *= r / ql;
    h.point = base_ + s * axis_ + q;
    h.point_error = gamma_bound(10) * (glm::abs(base_) + glm::abs(s * axis_) + glm::abs(q));
    // Gradient of |q| - (r_base + k s): the radial direction tilted back by the slope.
    h.normal = q / r - slope_ * axis_;
    if (!(r > 0)) h.normal = q / ql - slope_ * axis_;
    h.uv = Vec2{0.5 + std::atan2(q.x, q.z) / (2 * kPi), s / length_};
    return true;
  }

  Vec3 base_, cap_, axis_, centre_;
  double r_base_, r_cap_, length_, slope_;
  bool open_;
};


/// The cone and cylinder plugins: a ConeSurface made from the plugin's own
/// parameters by `Make`, answering every Primitive query from its hits.
template <ConeSurface (*Make)(const ParameterMap&)>
class ConeSurfacePrimitive final : public Primitive {
 public:
  explicit ConeSurfacePrimitive(const ParameterMap& p) : surface_(Make(p)) {}
  Bounds3 bounds() const override { return surface_.bounds(); }
  bool intersect(const Ray& ray, double t_min, double t_max, SurfaceHit& hit) const noexcept override {
    HitList<4> hits;
    surface_.hits(ray, t_min, t_max, hits);
    return hits.first(hit);
  }
  void all_hits(const Ray& ray, double t_min, double t_max, HitSink& sink) const noexcept override {
    HitList<4> hits;
    surface_.hits(ray, t_min, t_max, hits);
    hits.emit(sink);
  }
  bool inside(const Vec3& p) const noexcept override { return surface_.inside(p); }

 private:
  ConeSurface surface_;
};

}  // namespace vermeer::plugin_support
