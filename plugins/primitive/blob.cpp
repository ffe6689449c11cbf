/// @plugin blob
/// A blob (POV-Ray 3.7 documentation, "Blob"): `blob { threshold T
/// sphere { <C>, R, [strength] S } cylinder { <E1>, <E2>, R, [strength] S }
/// component S, R, <C> ... [sturm] [hierarchy] }`; each component may carry
/// its own translate/rotate/scale (a scaled sphere is an ellipsoid).
///
/// | parameter          | type        | placement | default | meaning                                   |
/// |--------------------|-------------|-----------|---------|-------------------------------------------|
/// | threshold          | float       | named     | 1       | the field value of the surface (> 0)      |
/// | component_sphere   | vector list | named     | none    | `sphere { <C>, R, S }` blocks             |
/// | component_cylinder | vector list | named     | none    | `cylinder { <E1>, <E2>, R, S }` blocks    |
/// | component          | vector list | named     | none    | POV-Ray 3.1's `component S, R, <C>`        |
/// | sturm              | bool        | named     | off     | accepted; roots are always isolated exactly |
/// | hierarchy          | bool        | named     | on      | accepted; the kernel's BVH bounds the blob |
///
/// The field (POV-Ray's, blob.cpp): a component of radius R and strength S
/// adds S (1 - d^2/R^2)^2 where the distance d to it is below R: to the
/// centre for a sphere, to the axis for a cylinder, whose ends are
/// hemispheres of the same field. The surface is where the field equals
/// the threshold; inside is where it exceeds it. Along a ray each
/// component's d^2 is a quadratic in t on the interval where d < R, so the
/// field is a quartic between consecutive interval ends; each such piece's
/// roots are isolated and polished (support/polynomial.hpp), then refined
/// by Newton steps on the field evaluated at the point. The ray's origin is
/// first moved near the blob (distant rays keep their precision). A root
/// counts beyond its error bound (the field's rounding over its slope).
/// Normal: minus the field's gradient. Per-component textures are not
/// rendered yet (the language warns and uses the blob's texture).
#include "support/hit_list.hpp"
#include "support/polynomial.hpp"

#include <vermeer/float_error.hpp>
#include <vermeer/plugin.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace {

using namespace vermeer;

enum class PieceKind { Sphere, Cylinder, Base, Apex };

/// One field piece of a component, in the component's own space.
struct Element {
  PieceKind kind = PieceKind::Sphere;
  Vec3 center{0};      ///< sphere centre, or the cylinder's first end
  Vec3 axis{0, 0, 1};  ///< unit axis (cylinder pieces)
  double length = 0;   ///< axis length (cylinder pieces)
  double radius2 = 1, strength = 1;
  bool transformed = false;
  Mat4 to_blob{1.0}, to_component{1.0};
  Mat3 normal_to_blob{1.0};  ///< inverse transpose of the linear part
};

/// A piece of the field along one ray: where it applies, and d^2(t).
struct Span {
  double t0, t1;
  double a, b, c;  ///< d^2 = a t^2 + b t + c
  const Element* element;
};

class Blob final : public Primitive {
 public:
  explicit Blob(const ParameterMap& p) : threshold_(p.get_float("threshold")) {
    (void)p.get_bool("sturm");
    (void)p.get_bool("hierarchy");
    if (!(threshold_ > 0) || !std::isfinite(threshold_))
      throw ParameterError("blob threshold must be positive", p.where("threshold"));
    if (p.has("component_sphere")) read_entries(p, "component_sphere", 3);
    if (p.has("component_cylinder")) read_entries(p, "component_cylinder", 4);
    if (p.has("component")) {
      const VectorList& list = p.get_vector_list("component");
      if (list.size() % 3 != 0)
        throw ParameterError("blob 'component' takes a strength, a radius and a centre", p.where("component"));
      for (std::size_t i = 0; i < list.size(); i += 3)
        add_sphere(list[i + 2], list[i + 1].x, list[i].x, Mat4(1.0), p, "component");
    }
    if (elements_.empty()) throw ParameterError("a blob needs at least one component", p.owner());
    if (!(bounds_.lower.x <= bounds_.upper.x)) bounds_ = Bounds3{Vec3{0}, Vec3{0}};  // only negative components
    centre_ = 0.5 * (bounds_.lower + bounds_.upper);
  }

  Bounds3 bounds() const override { return bounds_; }

  bool intersect(const Ray& ray, double t_min, double t_max, SurfaceHit& hit) const noexcept override {
    plugin_support::HitList<64> hits;
    solve(ray, t_min, t_max, hits);
    return hits.first(hit);
  }
  void all_hits(const Ray& ray, double t_min, double t_max, HitSink& sink) const noexcept override {
    plugin_support::HitList<64> hits;
    solve(ray, t_min, t_max, hits);
    hits.emit(sink);
  }
  bool inside(const Vec3& p) const noexcept override {
    double error;
    Vec3 gradient;
    return field(p, error, gradient) > threshold_;
  }

  /// The field at p, a bound on its rounding, and its gradient.
  double field(const Vec3& p, double& error, Vec3& gradient) const noexcept {
    double sum = 0, magnitude = 0;
    gradient = Vec3{0};
    for (const Element& e : elements_) {
      const Vec3 q = e.transformed ? Vec3(e.to_component * Vec4(p, 1.0)) : p;
      Vec3 v = q - e.center;  // from the nearest point of the piece's core
      switch (e.kind) {
        case PieceKind::Sphere: break;
        case PieceKind::Cylinder: {
          const double h = glm::dot(v, e.axis);
          if (h < 0 || h > e.length) continue;
          v -= h * e.axis;
          break;
        }
        case PieceKind::Base:
          if (glm::dot(v, e.axis) > 0) continue;
          break;
        case PieceKind::Apex:
          v -= e.length * e.axis;
          if (glm::dot(v, e.axis) < 0) continue;
          break;
      }
      const double d2 = glm::dot(v, v);
      if (d2 >= e.radius2) continue;
      const double u = 1 - d2 / e.radius2;
      sum += e.strength * u * u;
      magnitude += std::abs(e.strength) * (1 + d2 / e.radius2) * (1 + d2 / e.radius2);
      // d/dq of S u^2 is -4 S u v / R^2, taken back to blob space.
      Vec3 g = (-4 * e.strength * u / e.radius2) * v;
      if (e.transformed) g = e.normal_to_blob * g;
      gradient += g;
    }
    error = gamma_bound(24) * (magnitude + threshold_);
    return sum;
  }

 private:
  void read_entries(const ParameterMap& p, const char* name, std::size_t values) {
    const VectorList& list = p.get_vector_list(name);
    const char* shape = values == 3 ? "sphere" : "cylinder";
    std::size_t i = 0;
    while (i < list.size()) {
      const std::size_t n = static_cast<std::size_t>(list[i].x);
      if (n != values || i + 1 + n + 4 > list.size())
        throw ParameterError(std::string("a blob's ") + shape + " takes " +
                                 (values == 3 ? "<centre>, radius, strength" : "<end1>, <end2>, radius, strength") +
                                 ", found " + std::to_string(n) + " values",
                             p.where(name));
      const Vec3* v = &list[i + 1];
      Mat4 m(1.0);
      for (int c = 0; c < 4; ++c) m[c] = Vec4(v[n + static_cast<std::size_t>(c)], c == 3 ? 1.0 : 0.0);
      if (values == 3) add_sphere(v[0], v[1].x, v[2].x, m, p, name);
      else add_cylinder(v[0], v[1], v[2].x, v[3].x, m, p, name);
      i += 1 + n + 4;
    }
  }

  Element base(double radius, double strength, const Mat4& m, const ParameterMap& p, const char* name) const {
    if (!(radius > 0) || !std::isfinite(radius)) throw ParameterError("a blob component's radius must be positive", p.where(name));
    if (!std::isfinite(strength)) throw ParameterError("a blob component's strength must be finite", p.where(name));
    Element e;
    e.radius2 = radius * radius;
    e.strength = strength;
    e.transformed = m != Mat4(1.0);
    if (e.transformed) {
      if (!(std::abs(glm::determinant(Mat3(m))) > 0))
        throw ParameterError("a blob component's transformation is singular", p.where(name));
      e.to_blob = m;
      e.to_component = glm::inverse(m);
      e.normal_to_blob = glm::transpose(Mat3(e.to_component));
    }
    return e;
  }

  void add_sphere(const Vec3& c, double r, double s, const Mat4& m, const ParameterMap& p, const char* name) {
    Element e = base(r, s, m, p, name);
    e.center = c;
    elements_.push_back(e);
    if (s > 0) grow(e, c - Vec3{r}, c + Vec3{r});
  }

  void add_cylinder(const Vec3& a, const Vec3& b, double r, double s, const Mat4& m, const ParameterMap& p,
                    const char* name) {
    Element e = base(r, s, m, p, name);
    const double length = glm::length(b - a);
    if (!(length > 0)) {
      // Both ends at one point: POV-Ray's field there is a sphere's.
      add_sphere(a, r, s, m, p, name);
      return;
    }
    e.center = a;
    e.axis = (b - a) / length;
    e.length = length;
    for (PieceKind k : {PieceKind::Cylinder, PieceKind::Base, PieceKind::Apex}) {
      e.kind = k;
      elements_.push_back(e);
    }
    if (s > 0) grow(e, glm::min(a, b) - Vec3{r}, glm::max(a, b) + Vec3{r});
  }

  /// Adds a component-space box, taken to blob space, to the bounds.
  void grow(const Element& e, const Vec3& lo, const Vec3& hi) {
    for (int corner = 0; corner < 8; ++corner) {
      Vec3 q{corner & 1 ? hi.x : lo.x, corner & 2 ? hi.y : lo.y, corner & 4 ? hi.z : lo.z};
      if (e.transformed) q = Vec3(e.to_blob * Vec4(q, 1.0));
      const Vec3 pad = glm::abs(q) * gamma_bound(8);
      bounds_.lower = glm::min(bounds_.lower, q - pad);
      bounds_.upper = glm::max(bounds_.upper, q + pad);
    }
  }

  /// The ray's span inside one piece (d^2 < R^2 and the piece's half-space or slab).
  static bool span_of(const Element& e, const Vec3& o, const Vec3& d, Span& s) {
    Vec3 w = o - e.center, dv = d;
    double lo = -kInfinity, hi = kInfinity;
    auto slab = [&](double h0, double hd, double from, double to) {
      // from <= h0 + t hd <= to
      if (hd == 0) return h0 >= from && h0 <= to;
      double a = (from - h0) / hd, b = (to - h0) / hd;
      if (a > b) std::swap(a, b);
      lo = std::max(lo, a);
      hi = std::min(hi, b);
      return lo <= hi;
    };
    const double h0 = glm::dot(w, e.axis), hd = glm::dot(dv, e.axis);
    switch (e.kind) {
      case PieceKind::Sphere: break;
      case PieceKind::Cylinder:
        if (!slab(h0, hd, 0, e.length)) return false;
        w -= h0 * e.axis;
        dv -= hd * e.axis;
        break;
      case PieceKind::Base:
        if (!slab(h0, hd, -kInfinity, 0)) return false;
        break;
      case PieceKind::Apex:
        if (!slab(h0, hd, e.length, kInfinity)) return false;
        w -= e.length * e.axis;
        break;
    }
    const double a = glm::dot(dv, dv), half_b = glm::dot(w, dv), c = glm::dot(w, w);
    if (a == 0) {
      if (!(c < e.radius2)) return false;
    } else {
      // a t^2 + 2 half_b t + (c - R^2) = 0 without cancellation (Numerical Recipes 5.6).
      const double disc = half_b * half_b - a * (c - e.radius2);
      if (!(disc > 0)) return false;
      const double q = -(half_b + std::copysign(std::sqrt(disc), half_b));
      double r0 = q / a, r1 = q != 0 ? (c - e.radius2) / q : -r0;
      if (r0 > r1) std::swap(r0, r1);
      lo = std::max(lo, r0);
      hi = std::min(hi, r1);
      if (!(lo < hi)) return false;
    }
    s = Span{lo, hi, a, 2 * half_b, c, &e};
    return true;
  }

  template <int N>
  void solve(const Ray& ray, double t_min, double t_max, plugin_support::HitList<N>& out) const noexcept {
    const Vec3& d = ray.direction;
    const double dd = glm::dot(d, d);
    if (!(dd > 0)) return;
    const double dlen = std::sqrt(dd);
    // Move the origin to the ray's point nearest the blob's centre.
    const double shift = glm::dot(centre_ - ray.origin, d) / dd;
    const Vec3 o = ray.origin + shift * d;
    const double shift_error =
        (gamma_bound(3) * (glm::length(ray.origin) + std::abs(shift) * dlen)) / dlen + gamma_bound(2) * std::abs(shift);
    const double lo_t = t_min - shift - shift_error, hi_t = t_max - shift;

    // The spans of the ray in each piece, in each component's space (t is shared: transforms are affine).
    thread_local std::vector<Span> spans;
    thread_local std::vector<double> cuts;
    spans.clear();
    cuts.clear();
    for (const Element& e : elements_) {
      Vec3 oe = o, de = d;
      if (e.transformed) {
        oe = Vec3(e.to_component * Vec4(o, 1.0));
        de = Vec3(e.to_component * Vec4(d, 0.0));
      }
      Span s;
      if (!span_of(e, oe, de, s)) continue;
      if (s.t1 < lo_t || s.t0 > hi_t) continue;
      spans.push_back(s);
      cuts.push_back(s.t0);
      cuts.push_back(s.t1);
    }
    if (spans.empty()) return;
    std::sort(cuts.begin(), cuts.end());
    cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());

    double last_root = -kInfinity;
    for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
      const double a = std::max(cuts[k], lo_t), b = std::min(cuts[k + 1], hi_t);
      if (!(a <= b)) continue;
      const double mid = 0.5 * (cuts[k] + cuts[k + 1]);
      // Field - threshold on (cuts[k], cuts[k+1]): a quartic in t.
      double c[5] = {-threshold_, 0, 0, 0, 0};
      bool any = false;
      for (const Span& s : spans) {
        if (!(s.t0 <= mid && mid <= s.t1)) continue;
        any = true;
        const double r2 = s.element->radius2;
        // S u^2 with u = 1 - d^2 / R^2 = u0 + u1 t + u2 t^2.
        const double u0 = 1 - s.c / r2, u1 = -s.b / r2, u2 = -s.a / r2, S = s.element->strength;
        c[0] += S * u0 * u0;
        c[1] += S * 2 * u0 * u1;
        c[2] += S * (u1 * u1 + 2 * u0 * u2);
        c[3] += S * 2 * u1 * u2;
        c[4] += S * u2 * u2;
      }
      if (!any) continue;
      double roots[4];
      const int n = plugin_support::polynomial_roots(c, 4, a, b, roots);
      for (int i = 0; i < n; ++i) {
        if (roots[i] == last_root) continue;  // at a cut, found on both sides
        last_root = roots[i];
        add_root(roots[i], o, d, dlen, shift, shift_error, t_min, t_max, out);
      }
    }
  }

  template <int N>
  void add_root(double tl, const Vec3& o, const Vec3& d, double dlen, double shift, double shift_error, double t_min,
                double t_max, plugin_support::HitList<N>& out) const noexcept {
    Vec3 p = o + tl * d;
    double f_error;
    Vec3 grad;
    double f = field(p, f_error, grad) - threshold_;
    double slope = glm::dot(grad, d);
    // Newton on the field at the point itself.
    for (int step = 0; step < 3 && slope != 0 && std::abs(f) > f_error; ++step) {
      const double next = tl - f / slope;
      const Vec3 pn = o + next * d;
      double next_error;
      Vec3 next_grad;
      const double fn = field(pn, next_error, next_grad) - threshold_;
      if (!(std::abs(fn) < std::abs(f))) break;
      tl = next;
      p = pn;
      f = fn;
      f_error = next_error;
      grad = next_grad;
      slope = glm::dot(grad, d);
    }
    const double t = tl + shift;
    const double t_error =
        (slope != 0 ? (f_error + std::abs(f)) / std::abs(slope) : 0.0) + shift_error + gamma_bound(4) * std::abs(t);
    if (!(t > t_min + t_error && t < t_max)) return;
    SurfaceHit h;
    h.t = t;
    h.point = p;
    const double glen = glm::length(grad);
    if (glen > 0) {
      h.normal = -grad;
      h.point_error = Vec3{(f_error + std::abs(f)) / glen * (1 + gamma_bound(4))} + gamma_bound(1) * glm::abs(p);
    } else {
      h.normal = -d;
      h.point_error = Vec3{(slope != 0 ? (f_error + std::abs(f)) / std::abs(slope) : 0.0) * dlen} +
                      gamma_bound(2) * glm::abs(p);
    }
    out.insert(h, glm::dot(h.normal, d) < 0);
  }

  double threshold_;
  std::vector<Element> elements_;
  Bounds3 bounds_;
  Vec3 centre_{0};
};

const vm_param_decl kParams[] = {
    with_default("threshold", 1.0, "the field value of the surface (positive)"),
    vm_param_decl{"component_sphere", VM_PARAM_VECTOR_LIST, 0, 0, {0, 0, 0, 0, 0}, nullptr,
                  "sphere { <centre>, radius, [strength] s } components, each with its own transformation"},
    vm_param_decl{"component_cylinder", VM_PARAM_VECTOR_LIST, 0, 0, {0, 0, 0, 0, 0}, nullptr,
                  "cylinder { <end1>, <end2>, radius, [strength] s } components (hemispherical ends)"},
    vm_param_decl{"component", VM_PARAM_VECTOR_LIST, 0, 0, {0, 0, 0, 0, 0}, nullptr,
                  "POV-Ray 3.1's component strength, radius, <centre>"},
    flag("sturm", "accepted for POV-Ray compatibility; roots are always isolated exactly"),
    vm_param_decl{"hierarchy", VM_PARAM_BOOL, 0, 0, {1, 0, 0, 0, 0}, nullptr,
                  "accepted for POV-Ray compatibility; the kernel's BVH bounds the blob"},
};

}  // namespace

VERMEER_PRIMITIVE_PLUGIN(Blob, "blob", "an implicit surface of spherical and cylindrical field components", kParams)
