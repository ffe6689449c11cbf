/// @plugin prism
/// A closed 2D spline curve in the xz plane swept along y (POV-Ray 3.7
/// documentation, "Prism"): `prism { [linear_spline | quadratic_spline |
/// cubic_spline | bezier_spline] [linear_sweep] height1, height2, count,
/// <a1, b1>, ... [open] [sturm] }`; point <a, b> is (x, z) = (a, b).
///
/// | parameter        | type        | placement    | default  | meaning                                      |
/// |------------------|-------------|--------------|----------|----------------------------------------------|
/// | height1, height2 | float       | positional   | required | the sweep's ends in y (either order)         |
/// | count            | int         | positional   | required | how many points follow                       |
/// | points           | vector list | positional   | required | the 2D points, <x, z>                        |
/// | linear_spline …  | bool        | named        | linear   | how the points make segments                 |
/// | linear_sweep     | bool        | named        | on       | the curve swept straight along y             |
/// | conic_sweep      | bool        | named        | off      | the curve scaled by y: a cone from the origin |
/// | open             | bool        | named        | off      | no caps                                      |
/// | sturm            | bool        | named        | off      | accepted; roots are always isolated exactly  |
///
/// Segments are POV-Ray's (prism.cpp, Compute_Prism): linear, quadratic
/// and cubic (Catmull-Rom) splines take consecutive points with one (two)
/// leading control points, a sub-curve closing where a point repeats the
/// sub-curve's first; Bézier takes four points per segment. Each segment is
/// a cubic (x(s), z(s)); the ray meets its side where the cubic
/// cross((x, z)(s) - o, d) vanishes (support/polynomial.hpp: isolated and
/// polished roots), and the caps where the even-odd count of the curve's
/// crossings says inside (POV-Ray's in_curve).
///
/// conic_sweep (POV-Ray's CONIC_SWEEP): the section at height y is the
/// curve scaled by y, a cone with its apex at the origin. The ray and the
/// origin span a plane with normal m = o x d; the generator through the
/// curve's point (X, Z) is the line through the origin and (X, 1, Z), which
/// lies in that plane where m.x X(s) + m.y + m.z Z(s) = 0, a cubic in s.
/// The ray meets the generator where (o + t d) x g = 0 (t by least squares
/// over the three components, robust for any direction). Caps at either
/// height where (x/y, z/y) is inside the curve.
///
/// Inside: height1 <= y < height2 and (x, z) (over y for conic_sweep) inside the curve.
#include "support/hit_list.hpp"
#include "support/polynomial.hpp"

#include <vermeer/float_error.hpp>
#include <vermeer/plugin.hpp>

#include <cmath>
#include <vector>

namespace {

using namespace vermeer;
using plugin_support::HitList;

/// x(s) = ((a s + b) s + c) s + d, and z likewise, for s in [0, 1].
struct Segment {
  Vec2 a, b, c, d;
  Vec2 lower, upper;  ///< bounds of the curve piece
  Vec2 at(double s) const { return ((a * s + b) * s + c) * s + d; }
  Vec2 slope(double s) const { return (3.0 * a * s + 2.0 * b) * s + c; }
};

enum class SplineKind { Linear, Quadratic, Cubic, Bezier };

bool same_point(const Vec2& p, const Vec2& q) {
  // POV-Ray closes a sub-curve where a point repeats its first (prism.cpp, to EPSILON 1e-10).
  return std::abs(p.x - q.x) < 1e-10 && std::abs(p.y - q.y) < 1e-10;
}

std::vector<Segment> make_segments(SplineKind kind, const std::vector<Vec2>& P) {
  std::vector<Segment> out;
  const std::size_t n = P.size();
  Vec2 first = kind == SplineKind::Linear ? P[0] : P[1];
  for (std::size_t i = 0; i + 1 < n; ++i) {
    Segment s{};
    const std::size_t i1 = i + 1, i2 = i + 2, i3 = i + 3;
    switch (kind) {
      case SplineKind::Linear:
        s.c = P[i1] - P[i];
        s.d = P[i];
        break;
      case SplineKind::Quadratic:
        if (i2 >= n) return out;
        s.b = 0.5 * P[i] - P[i1] + 0.5 * P[i2];
        s.c = -0.5 * P[i] + 0.5 * P[i2];
        s.d = P[i1];
        break;
      case SplineKind::Cubic:
        if (i3 >= n) return out;
        s.a = -0.5 * P[i] + 1.5 * P[i1] - 1.5 * P[i2] + 0.5 * P[i3];
        s.b = P[i] - 2.5 * P[i1] + 2.0 * P[i2] - 0.5 * P[i3];
        s.c = -0.5 * P[i] + 0.5 * P[i2];
        s.d = P[i1];
        break;
      case SplineKind::Bezier:
        if (i3 >= n) return out;
        // POV-Ray's coefficients run the segment from P[i3] (s = 0) back to P[i] (s = 1).
        s.a = P[i] - 3.0 * P[i1] + 3.0 * P[i2] - P[i3];
        s.b = 3.0 * P[i1] - 6.0 * P[i2] + 3.0 * P[i3];
        s.c = 3.0 * P[i2] - 3.0 * P[i3];
        s.d = P[i3];
        break;
    }
    // Bounds: the ends and the extrema of each coordinate.
    s.lower = glm::min(s.at(0), s.at(1));
    s.upper = glm::max(s.at(0), s.at(1));
    for (int axis = 0; axis < 2; ++axis) {
      const double c[3] = {s.c[axis], 2 * s.b[axis], 3 * s.a[axis]};
      int degree = c[2] != 0 ? 2 : c[1] != 0 ? 1 : 0;
      if (degree == 0) continue;
      double roots[2];
      const int k = plugin_support::polynomial_roots(c, degree, 0.0, 1.0, roots);
      for (int r = 0; r < k; ++r) {
        const Vec2 q = s.at(roots[r]);
        s.lower[axis] = std::min(s.lower[axis], q[axis]);
        s.upper[axis] = std::max(s.upper[axis], q[axis]);
      }
    }
    out.push_back(s);
    switch (kind) {
      case SplineKind::Linear:
        if (same_point(P[i1], first)) {
          ++i;
          if (i + 1 < n) first = P[i + 1];
        }
        break;
      case SplineKind::Quadratic:
        if (same_point(P[i2], first)) {
          i += 2;
          if (i + 2 < n) first = P[i + 2];
        }
        break;
      case SplineKind::Cubic:
        if (same_point(P[i2], first)) {
          i += 3;
          if (i + 2 < n) first = P[i + 2];
        }
        break;
      case SplineKind::Bezier: i += 3; break;
    }
  }
  return out;
}

/// Roots in [0, 1] of c[0] + c[1] s + c[2] s^2 + c[3] s^3 (leading zeros dropped).
int unit_roots(double c[4], double roots[3]) {
  int degree = 3;
  while (degree > 0 && c[degree] == 0) --degree;
  if (degree == 0) return 0;
  return plugin_support::polynomial_roots(c, degree, 0.0, 1.0, roots);
}

class Prism final : public Primitive {
 public:
  explicit Prism(const ParameterMap& p) : open_(p.get_bool("open")) {
    (void)p.get_bool("sturm");
    (void)p.get_bool("linear_sweep");
    conic_ = p.get_bool("conic_sweep");
    SplineKind kind = SplineKind::Linear;
    int kinds = 0;
    if (p.get_bool("linear_spline")) { kind = SplineKind::Linear; ++kinds; }
    if (p.get_bool("quadratic_spline")) { kind = SplineKind::Quadratic; ++kinds; }
    if (p.get_bool("cubic_spline")) { kind = SplineKind::Cubic; ++kinds; }
    if (p.get_bool("bezier_spline")) { kind = SplineKind::Bezier; ++kinds; }
    if (kinds > 1) throw ParameterError("give one spline type", p.owner());
    y0_ = p.get_float("height1");
    y1_ = p.get_float("height2");
    if (y0_ > y1_) std::swap(y0_, y1_);
    const int count = p.get_int("count");
    const VectorList& points = p.get_vector_list("points");
    if (count < 0 || static_cast<std::size_t>(count) != points.size())
      throw ParameterError("prism says " + std::to_string(count) + " points but has " + std::to_string(points.size()),
                           p.where("points"));
    // POV-Ray's minimum counts (parse.cpp, Parse_Prism).
    const int minimum = kind == SplineKind::Linear ? 3 : kind == SplineKind::Quadratic ? 5 : kind == SplineKind::Cubic ? 6 : 4;
    if (count < minimum)
      throw ParameterError("prism with this spline needs at least " + std::to_string(minimum) + " points", p.where("count"));
    if (kind == SplineKind::Bezier && count % 4 != 0)
      throw ParameterError("prism with bezier_spline needs four points per segment", p.where("count"));
    std::vector<Vec2> pts;
    for (const Vec3& v : points) pts.push_back(Vec2{v.x, v.y});
    // A linear prism that does not return to its first point is closed by POV-Ray (with a warning).
    if (kind == SplineKind::Linear && !same_point(pts.back(), pts.front())) pts.push_back(pts.front());
    segments_ = make_segments(kind, pts);
    for (const Segment& s : segments_) {
      lower_ = glm::min(lower_, s.lower);
      upper_ = glm::max(upper_, s.upper);
    }
    if (conic_) {
      // The sections scale with y: the bounds of the curve at both heights.
      const Vec2 a = lower_ * y0_, b = lower_ * y1_, c = upper_ * y0_, d = upper_ * y1_;
      lower_ = glm::min(glm::min(a, b), glm::min(c, d));
      upper_ = glm::max(glm::max(a, b), glm::max(c, d));
    }
    extent_ = std::max({glm::length(glm::abs(lower_)), glm::length(glm::abs(upper_)), std::abs(y0_), std::abs(y1_)});
  }

  Bounds3 bounds() const override {
    const double pad = gamma_bound(8) * extent_;
    return {Vec3{lower_.x - pad, y0_ - pad, lower_.y - pad}, Vec3{upper_.x + pad, y1_ + pad, upper_.y + pad}};
  }

  bool intersect(const Ray& ray, double t_min, double t_max, SurfaceHit& hit) const noexcept override {
    HitList<8> hits;
    solve(ray, t_min, t_max, hits);
    return hits.first(hit);
  }
  void all_hits(const Ray& ray, double t_min, double t_max, HitSink& sink) const noexcept override {
    HitList<64> hits;
    solve(ray, t_min, t_max, hits);
    hits.emit(sink);
  }

  bool inside(const Vec3& p) const noexcept override {
    if (!(p.y >= y0_ && p.y < y1_)) return false;
    if (!conic_) return in_curve(p.x, p.z);
    return p.y != 0 && in_curve(p.x / p.y, p.z / p.y);
  }

 private:
  /// POV-Ray's in_curve: an odd number of the curve's crossings of the
  /// line z = v lie at x >= u.
  bool in_curve(double u, double v) const noexcept {
    if (u < lower_.x || u > upper_.x || v < lower_.y || v > upper_.y) return false;
    int crossings = 0;
    for (const Segment& s : segments_) {
      if (v < s.lower.y || v > s.upper.y || u > s.upper.x) continue;
      double c[4] = {s.d.y - v, s.c.y, s.b.y, s.a.y};
      double roots[3];
      const int n = unit_roots(c, roots);
      for (int i = 0; i < n; ++i) {
        // Half-open at the segment's end, so a shared end point counts once.
        if (roots[i] >= 1.0) continue;
        if (s.at(roots[i]).x >= u) ++crossings;
      }
    }
    return (crossings & 1) != 0;
  }

  template <int N>
  void solve_conic(const Ray& ray, double t_min, double t_max, HitList<N>& out) const noexcept {
    const Vec3& o = ray.origin;
    const Vec3& d = ray.direction;
    const double dlen = glm::length(d);
    if (!(dlen > 0)) return;
    const double scale = extent_ + glm::length(o);
    if (!open_ && d.y != 0) {
      for (int cap = 0; cap < 2; ++cap) {
        const double y = cap == 0 ? y0_ : y1_;
        if (y == 0) continue;  // the apex: no cap
        const double t = (y - o.y) / d.y;
        const double t_error = gamma_bound(4) * (std::abs(y) + std::abs(o.y)) / std::abs(d.y);
        if (!(t > t_min + t_error && t < t_max)) continue;
        const double x = o.x + t * d.x, z = o.z + t * d.z;
        if (!in_curve(x / y, z / y)) continue;
        SurfaceHit h;
        h.t = t;
        h.point = Vec3{x, y, z};
        h.point_error = Vec3{gamma_bound(6) * (std::abs(x) + std::abs(o.x) + std::abs(t * d.x)), 0,
                             gamma_bound(6) * (std::abs(z) + std::abs(o.z) + std::abs(t * d.z))};
        h.normal = Vec3{0, cap == 0 ? -1.0 : 1.0, 0};
        out.insert(h, glm::dot(h.normal, d) < 0);
      }
    }
    const Vec3 m = glm::cross(o, d);
    for (const Segment& s : segments_) {
      double c[4] = {m.x * s.d.x + m.z * s.d.y + m.y, m.x * s.c.x + m.z * s.c.y, m.x * s.b.x + m.z * s.b.y,
                     m.x * s.a.x + m.z * s.a.y};
      double roots[3];
      const int n = unit_roots(c, roots);
      for (int i = 0; i < n; ++i) {
        const Vec2 q = s.at(roots[i]);
        const Vec3 g{q.x, 1, q.y};
        const Vec3 dg = glm::cross(d, g);
        const double dg2 = glm::dot(dg, dg);
        if (!(dg2 > 0)) continue;  // the ray runs along the generator
        const double t = -glm::dot(glm::cross(o, g), dg) / dg2;
        const double glen = glm::length(g);
        const double t_error = gamma_bound(32) * (scale + std::abs(t) * dlen) * glen * glen / std::sqrt(dg2);
        if (!(t > t_min + t_error && t < t_max)) continue;
        const Vec3 p = o + t * d;
        if (!(p.y >= y0_ && p.y <= y1_)) continue;
        const Vec2 tangent = s.slope(roots[i]);
        Vec3 n3{tangent.y, q.y * tangent.x - q.x * tangent.y, -tangent.x};
        if (!(glm::dot(n3, n3) > 0)) continue;
        SurfaceHit h;
        h.t = t;
        h.point = p;
        h.point_error = Vec3{gamma_bound(32) * (scale + std::abs(t) * dlen) * glen * glen};
        const double step = 1e-7 * (extent_ > 0 ? extent_ : 1.0);
        if (inside(h.point + step * glm::normalize(n3))) n3 = -n3;
        h.normal = n3;
        out.insert(h, glm::dot(h.normal, d) < 0);
      }
    }
  }

  template <int N>
  void solve(const Ray& ray, double t_min, double t_max, HitList<N>& out) const noexcept {
    if (conic_) {
      solve_conic(ray, t_min, t_max, out);
      return;
    }
    const Vec3& o = ray.origin;
    const Vec3& d = ray.direction;
    const double dlen = glm::length(d);
    if (!(dlen > 0)) return;
    const double scale = extent_ + glm::length(o);
    // Caps.
    if (!open_ && d.y != 0) {
      for (int cap = 0; cap < 2; ++cap) {
        const double y = cap == 0 ? y0_ : y1_;
        const double t = (y - o.y) / d.y;
        const double t_error = gamma_bound(4) * (std::abs(y) + std::abs(o.y)) / std::abs(d.y);
        if (!(t > t_min + t_error && t < t_max)) continue;
        const double x = o.x + t * d.x, z = o.z + t * d.z;
        if (!in_curve(x, z)) continue;
        SurfaceHit h;
        h.t = t;
        h.point = Vec3{x, y, z};
        h.point_error = Vec3{gamma_bound(6) * (std::abs(x) + std::abs(o.x) + std::abs(t * d.x)), 0,
                             gamma_bound(6) * (std::abs(z) + std::abs(o.z) + std::abs(t * d.z))};
        h.normal = Vec3{0, cap == 0 ? -1.0 : 1.0, 0};
        out.insert(h, glm::dot(h.normal, d) < 0);
      }
    }
    // Sides: cross(P(s) - o, d) = 0 in the xz plane.
    const Vec2 o2{o.x, o.z}, d2{d.x, d.z};
    const double dd2 = glm::dot(d2, d2);
    if (!(dd2 > 0)) return;
    const double d2len = std::sqrt(dd2);
    auto cross = [](const Vec2& a, const Vec2& b) { return a.x * b.y - a.y * b.x; };
    for (const Segment& s : segments_) {
      double c[4] = {cross(s.d - o2, d2), cross(s.c, d2), cross(s.b, d2), cross(s.a, d2)};
      double roots[3];
      const int n = unit_roots(c, roots);
      for (int i = 0; i < n; ++i) {
        const Vec2 q = s.at(roots[i]);
        const double t = glm::dot(q - o2, d2) / dd2;
        const double t_error = gamma_bound(24) * (scale + std::abs(t) * dlen) / d2len;
        if (!(t > t_min + t_error && t < t_max)) continue;
        const double y = o.y + t * d.y;
        if (!(y >= y0_ && y <= y1_)) continue;
        const Vec2 tangent = s.slope(roots[i]);
        SurfaceHit h;
        h.t = t;
        h.point = Vec3{q.x, y, q.y};
        const double e = gamma_bound(24) * (scale + std::abs(t) * dlen);
        h.point_error = Vec3{e, gamma_bound(4) * (std::abs(o.y) + std::abs(t * d.y)) + e * std::abs(d.y) / d2len, e};
        // Either side may be solid (the curve's orientation is the scene's):
        // the normal is the one that points out, checked by in_curve beside the point.
        Vec3 n3{tangent.y, 0, -tangent.x};
        if (!(glm::dot(n3, n3) > 0)) continue;
        const double step = 1e-7 * (extent_ > 0 ? extent_ : 1.0);
        const Vec3 probe = h.point + step * glm::normalize(n3);
        if (in_curve(probe.x, probe.z)) n3 = -n3;
        h.normal = n3;
        out.insert(h, glm::dot(h.normal, d) < 0);
      }
    }
  }

  std::vector<Segment> segments_;
  double y0_ = 0, y1_ = 1;
  bool open_;
  bool conic_ = false;
  Vec2 lower_{kInfinity}, upper_{-kInfinity};
  double extent_ = 0;
};

const vm_param_decl kParams[] = {
    required("height1", VM_PARAM_FLOAT, "one end of the sweep in y", Positional),
    required("height2", VM_PARAM_FLOAT, "the other end of the sweep in y", Positional),
    required("count", VM_PARAM_INT, "how many points follow", Positional),
    required("points", VM_PARAM_VECTOR_LIST, "the 2D points <x, z>", Positional),
    flag("linear_spline", "straight segments between the points (the default)"),
    flag("quadratic_spline", "quadratic segments; the first point is a control point"),
    flag("cubic_spline", "Catmull-Rom segments; the first and last points are control points"),
    flag("bezier_spline", "cubic Bézier segments, four points each"),
    flag("linear_sweep", "the curve swept straight along y (the default)"),
    flag("conic_sweep", "the curve scaled by the height: a cone with its apex at the origin"),
    flag("open", "no caps"),
    flag("sturm", "accepted for POV-Ray compatibility; roots are always isolated exactly"),
};

}  // namespace

VERMEER_PRIMITIVE_PLUGIN(Prism, "prism", "a 2D spline curve swept along y", kParams)
