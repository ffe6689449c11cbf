/// @plugin sphere_sweep
/// The solid a sphere of varying radius sweeps along a spline (POV-Ray 3.7
/// documentation, "Sphere Sweep"): `sphere_sweep { linear_spline | b_spline |
///   cubic_spline  N, <C1>, R1, <C2>, R2, ... [tolerance T] }`.
///
/// | parameter     | type        | placement    | default  | meaning                                    |
/// |---------------|-------------|--------------|----------|--------------------------------------------|
/// | count         | float       | positional 1 | required | N, the number of spheres                   |
/// | spheres       | vector list | positional 2 | required | each sphere's centre, then its radius      |
/// | linear_spline | bool        | named        | off      | straight segments between the spheres      |
/// | b_spline      | bool        | named        | off      | a uniform cubic B-spline (N - 3 segments)  |
/// | cubic_spline  | bool        | named        | off      | a Catmull-Rom spline through the spheres (N - 3 segments) |
/// | tolerance     | float       | named        | 1e-6     | hits nearer than this along the ray are dropped (POV-Ray's depth tolerance) |
///
/// Each segment is POV-Ray's (SphereSweep::Compute): centre c(u) and
/// radius r(u) polynomials in u in [0, 1], linear or cubic through the
/// Catmull-Rom or B-spline matrix. The solid is the union of the balls
/// B(c(u), |r(u)|). Along a ray o + t d, ball u is met where
/// |d|^2 t^2 + 2 b(u) t + q(u) = 0 (b = d . (o - c), q = |o - c|^2 - r^2),
/// i.e. on [t-(u), t+(u)] where the discriminant D(u) = b^2 - |d|^2 q >= 0.
/// Over an interval of u where D >= 0 these ray intervals overlap
/// continuously, so their union is [min t-, max t+]: the extremes lie at
/// the interval's ends or where t-' or t+' vanish, the real roots of
/// D'^2 - 4 b'^2 D (degree 2 for linear segments, 10 for cubic ones; the
/// same envelope condition POV-Ray solves). The roots are isolated and
/// polished (support/polynomial.hpp); the segments' intervals are merged,
/// so inner surfaces never show (POV-Ray drops them by counting). Each
/// crossing is then recomputed on the one ball that makes it, with the
/// origin first moved next to the ball (distant rays keep their digits),
/// and reprojected onto that sphere, which gives its normal and its
/// error bound.
///
/// Inside: some ball contains the point (the minimum over u of
/// |p - c(u)|^2 - r(u)^2 is at most 0).
#include "support/first_hit.hpp"
#include "support/polynomial.hpp"

#include <vermeer/float_error.hpp>
#include <vermeer/plugin.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace {

using namespace vermeer;
using plugin_support::evaluate_polynomial;
using plugin_support::polynomial_roots;

/// A polynomial of degree at most 12 in u, coefficients from u^0.
struct Poly {
  std::array<double, 13> c{};
  int degree = 0;
  double operator()(double u) const { return evaluate_polynomial(c.data(), degree, u); }
};
Poly operator*(const Poly& a, const Poly& b) {
  Poly r;
  r.degree = a.degree + b.degree;
  for (int i = 0; i <= a.degree; ++i)
    for (int j = 0; j <= b.degree; ++j) r.c[i + j] += a.c[i] * b.c[j];
  return r;
}
Poly operator+(const Poly& a, const Poly& b) {
  Poly r;
  r.degree = std::max(a.degree, b.degree);
  for (int i = 0; i <= r.degree; ++i) r.c[i] = (i <= a.degree ? a.c[i] : 0) + (i <= b.degree ? b.c[i] : 0);
  return r;
}
Poly operator*(double s, const Poly& a) {
  Poly r = a;
  for (int i = 0; i <= r.degree; ++i) r.c[i] *= s;
  return r;
}
Poly derivative(const Poly& a) {
  Poly r;
  r.degree = std::max(0, a.degree - 1);
  for (int i = 1; i <= a.degree; ++i) r.c[i - 1] = i * a.c[i];
  return r;
}

/// POV-Ray's spline matrices (sphsweep.cpp): row k gives u^k's coefficient
/// from the four spheres of a segment.
constexpr double kCatmullRom[4][4] = {
    {0, 1, 0, 0}, {-0.5, 0, 0.5, 0}, {1, -2.5, 2, -0.5}, {-0.5, 1.5, -1.5, 0.5}};
constexpr double kBSpline[4][4] = {{1.0 / 6, 4.0 / 6, 1.0 / 6, 0},
                                   {-3.0 / 6, 0, 3.0 / 6, 0},
                                   {3.0 / 6, -6.0 / 6, 3.0 / 6, 0},
                                   {-1.0 / 6, 3.0 / 6, -3.0 / 6, 1.0 / 6}};

struct Segment {
  int degree = 1;            ///< 1 or 3
  Vec3 centre[4]{};          ///< c(u) = sum centre[k] u^k
  double radius[4]{};        ///< r(u) = sum radius[k] u^k
  Vec3 box_lo{0}, box_hi{0}; ///< bounds of the swept balls
  Vec3 mid{0};               ///< the centre of the box

  Vec3 c(double u) const {
    Vec3 v = centre[degree];
    for (int k = degree - 1; k >= 0; --k) v = v * u + centre[k];
    return v;
  }
  double r(double u) const {
    double v = radius[degree];
    for (int k = degree - 1; k >= 0; --k) v = v * u + radius[k];
    return v;
  }
  Poly axis(int a) const {
    Poly p;
    p.degree = degree;
    for (int k = 0; k <= degree; ++k) p.c[k] = centre[k][a];
    return p;
  }
  Poly radius_poly() const {
    Poly p;
    p.degree = degree;
    for (int k = 0; k <= degree; ++k) p.c[k] = radius[k];
    return p;
  }
};

/// Where a ray is inside the union of one segment's balls: [t0, t1], the
/// ends made by the balls at u0 and u1.
struct Span {
  double t0, t1;
  int segment;
  double u0, u1;
};

class SphereSweep final : public Primitive {
 public:
  explicit SphereSweep(const ParameterMap& p) : tolerance_(p.get_float("tolerance")) {
    const bool linear = p.get_bool("linear_spline"), b = p.get_bool("b_spline"), cubic = p.get_bool("cubic_spline");
    if (int(linear) + int(b) + int(cubic) != 1)
      throw ParameterError("sphere_sweep needs exactly one of linear_spline, b_spline and cubic_spline", p.owner());
    const double count = p.get_float("count");
    const VectorList& values = p.get_vector_list("spheres");
    const int n = static_cast<int>(count);
    if (count != n || n < 2 || (!linear && n < 4))
      throw ParameterError("sphere_sweep: too few spheres for the spline (linear needs 2, b_spline and cubic_spline 4)",
                           p.where("count"));
    if (values.size() != 2 * static_cast<std::size_t>(n))
      throw ParameterError("sphere_sweep says " + std::to_string(n) + " spheres but gives " +
                               std::to_string(values.size() / 2) + (values.size() % 2 ? " and a half" : ""),
                           p.where("spheres"));
    std::vector<Vec3> centres(n);
    std::vector<double> radii(n);
    for (int i = 0; i < n; ++i) {
      centres[i] = values[2 * i];
      radii[i] = values[2 * i + 1].x;
    }
    if (linear) {
      for (int i = 0; i + 1 < n; ++i) {
        Segment s;
        s.degree = 1;
        s.centre[0] = centres[i];
        s.centre[1] = centres[i + 1] - centres[i];
        s.radius[0] = radii[i];
        s.radius[1] = radii[i + 1] - radii[i];
        segments_.push_back(s);
      }
    } else {
      const auto& m = cubic ? kCatmullRom : kBSpline;
      for (int i = 0; i + 3 < n; ++i) {
        Segment s;
        s.degree = 3;
        for (int k = 0; k < 4; ++k) {
          s.centre[k] = Vec3{0};
          s.radius[k] = 0;
          for (int j = 0; j < 4; ++j) {
            s.centre[k] += m[k][j] * centres[i + j];
            s.radius[k] += m[k][j] * radii[i + j];
          }
        }
        segments_.push_back(s);
      }
    }
    for (Segment& s : segments_) segment_bounds(s);
  }

  Bounds3 bounds() const override { return bounds_; }

  bool intersect(const Ray& ray, double t_min, double t_max, SurfaceHit& hit) const noexcept override {
    plugin_support::FirstHit first(hit);
    crossings(ray, t_min, t_max, first);
    return first.found();
  }

  void all_hits(const Ray& ray, double t_min, double t_max, HitSink& sink) const noexcept override {
    crossings(ray, t_min, t_max, sink);
  }

  bool inside(const Vec3& point) const noexcept override {
    for (const Segment& s : segments_) {
      // q(u) = |p - c(u)|^2 - r(u)^2, at most 0 somewhere in [0, 1].
      Poly q;
      for (int a = 0; a < 3; ++a) {
        Poly w = -1.0 * s.axis(a);
        w.c[0] += point[a];
        q = q + w * w;
      }
      const Poly r = s.radius_poly();
      q = q + (-1.0) * (r * r);
      if (q(0) <= 0 || q(1) <= 0) return true;
      const Poly dq = derivative(q);
      double roots[12];
      const int k = polynomial_roots(dq.c.data(), dq.degree, 0.0, 1.0, roots);
      for (int i = 0; i < k; ++i)
        if (q(roots[i]) <= 0) return true;
    }
    return false;
  }

 private:
  void segment_bounds(Segment& s) {
    // The range of each coordinate of c(u) on [0, 1] and the largest |r(u)|.
    Vec3 lo{kInfinity}, hi{-kInfinity};
    double rmax = 0;
    auto extend_at = [&](double u) {
      const Vec3 c = s.c(u);
      lo = glm::min(lo, c);
      hi = glm::max(hi, c);
      rmax = std::max(rmax, std::abs(s.r(u)));
    };
    extend_at(0);
    extend_at(1);
    for (int a = 0; a < 4; ++a) {
      const Poly p = a < 3 ? s.axis(a) : s.radius_poly();
      const Poly dp = derivative(p);
      double roots[4];
      const int k = polynomial_roots(dp.c.data(), dp.degree, 0.0, 1.0, roots);
      for (int i = 0; i < k; ++i) extend_at(roots[i]);
    }
    const double pad = rmax * (1 + gamma_bound(8)) + gamma_bound(8) * glm::length(glm::max(glm::abs(lo), glm::abs(hi)));
    s.box_lo = lo - Vec3{pad};
    s.box_hi = hi + Vec3{pad};
    s.mid = 0.5 * (s.box_lo + s.box_hi);
    bounds_.extend(s.box_lo);
    bounds_.extend(s.box_hi);
  }

  /// The ray's spans inside one segment's balls, appended to `out`.
  void segment_spans(const Ray& ray, int index, std::vector<Span>& out) const {
    const Segment& s = segments_[static_cast<std::size_t>(index)];
    // Quick rejection by the segment's box.
    double t0 = -kInfinity, t1 = kInfinity;
    for (int a = 0; a < 3; ++a) {
      if (ray.direction[a] == 0) {
        if (ray.origin[a] < s.box_lo[a] || ray.origin[a] > s.box_hi[a]) return;
        continue;
      }
      double ta = (s.box_lo[a] - ray.origin[a]) / ray.direction[a], tb = (s.box_hi[a] - ray.origin[a]) / ray.direction[a];
      if (ta > tb) std::swap(ta, tb);
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
    }
    if (!(t0 <= t1 * (1 + gamma_bound(4)) + gamma_bound(4) * std::abs(t1))) return;
    // The ray relative to the box's centre: smaller terms, fewer lost digits.
    const Vec3 d = ray.direction;
    const double shift = glm::dot(s.mid - ray.origin, d) / glm::dot(d, d);
    const Vec3 o = ray.origin + shift * d - s.mid;
    Poly b, q;
    for (int a = 0; a < 3; ++a) {
      Poly w = -1.0 * s.axis(a);  // o - (c(u) - mid)
      w.c[0] = o[a] + (s.mid[a] - s.centre[0][a]);
      b = b + d[a] * w;
      q = q + w * w;
    }
    const Poly r = s.radius_poly();
    q = q + (-1.0) * (r * r);
    const double dd = glm::dot(d, d);
    const Poly disc = b * b + (-dd) * q;
    // The u intervals where the ray meets the balls.
    double cuts[16];
    int n_cuts = 0;
    cuts[n_cuts++] = 0;
    double roots[16];
    const int k = polynomial_roots(disc.c.data(), disc.degree, 0.0, 1.0, roots);
    for (int i = 0; i < k; ++i)
      if (roots[i] > cuts[n_cuts - 1]) cuts[n_cuts++] = roots[i];
    if (cuts[n_cuts - 1] < 1) cuts[n_cuts++] = 1;
    // The extremes of t- and t+: roots of D'^2 - 4 b'^2 D.
    const Poly ddisc = derivative(disc), db = derivative(b);
    const Poly envelope = ddisc * ddisc + (-4.0) * (db * db * disc);
    double critical[16];
    const int n_critical = polynomial_roots(envelope.c.data(), envelope.degree, 0.0, 1.0, critical);
    auto t_of = [&](double u, double sign) {
      const double bu = b(u), du = std::max(0.0, disc(u));
      return (-bu + sign * std::sqrt(du)) / dd;
    };
    for (int i = 0; i + 1 < n_cuts; ++i) {
      const double ua = cuts[i], ub = cuts[i + 1];
      const double probe = disc(0.5 * (ua + ub));
      if (!(probe >= 0) && !(ua == ub && disc(ua) >= 0)) continue;
      Span span{kInfinity, -kInfinity, index, ua, ua};
      auto consider = [&](double u) {
        const double lo = t_of(u, -1), hi = t_of(u, 1);
        if (lo < span.t0) span.t0 = lo, span.u0 = u;
        if (hi > span.t1) span.t1 = hi, span.u1 = u;
      };
      consider(ua);
      consider(ub);
      for (int c = 0; c < n_critical; ++c)
        if (critical[c] > ua && critical[c] < ub) consider(critical[c]);
      span.t0 += shift;
      span.t1 += shift;
      out.push_back(span);
    }
  }

  /// The crossing where the ray meets the ball at u of segment `index`
  /// (entering: its near side), recomputed on that sphere.
  bool on_ball(const Ray& ray, int index, double u, bool entering, double t_guess, SurfaceHit& h) const noexcept {
    const Segment& s = segments_[static_cast<std::size_t>(index)];
    const Vec3 c = s.c(u);
    const double r = std::abs(s.r(u));
    const Vec3& d = ray.direction;
    const double dd = glm::dot(d, d);
    // The origin moved to the point of the ray nearest the centre.
    const double shift = glm::dot(c - ray.origin, d) / dd;
    const Vec3 o = ray.origin + shift * d - c;
    const double half2 = r * r - glm::dot(o, o);
    double t = t_guess;
    if (half2 >= 0) t = shift + (entering ? -1 : 1) * std::sqrt(half2 / dd);
    const Vec3 p = ray.origin + t * d;
    Vec3 v = p - c;
    const double l = glm::length(v);
    if (!(l > 0) || !(r > 0)) return false;
    v *= r / l;
    h.t = t;
    h.point = c + v;
    h.point_error = gamma_bound(12) * (glm::abs(c) + glm::abs(v) + Vec3{r});
    h.normal = v / r;
    h.uv = Vec2{0};
    return true;
  }

  void crossings(const Ray& ray, double t_min, double t_max, HitSink& sink) const noexcept {
    if (!(glm::dot(ray.direction, ray.direction) > 0)) return;
    thread_local std::vector<Span> spans;
    spans.clear();
    for (int i = 0; i < static_cast<int>(segments_.size()); ++i) segment_spans(ray, i, spans);
    if (spans.empty()) return;
    std::sort(spans.begin(), spans.end(), [](const Span& a, const Span& b) { return a.t0 < b.t0; });
    const double from = std::max(t_min, tolerance_);
    auto emit = [&](const Span& end, bool entering) {
      const double t = entering ? end.t0 : end.t1;
      if (!(t > from && t < t_max)) return true;
      SurfaceHit h;
      if (!on_ball(ray, end.segment, entering ? end.u0 : end.u1, entering, t, h)) return true;
      // Beyond the rounding of t (a spawned ray does not re-find its start).
      const double t_error = glm::length(h.point_error) / std::sqrt(glm::dot(ray.direction, ray.direction));
      if (!(h.t > from + t_error && h.t < t_max)) return true;
      return sink.add(h, entering);
    };
    Span merged = spans[0];
    Span start = spans[0];
    for (std::size_t i = 1; i <= spans.size(); ++i) {
      if (i < spans.size() && spans[i].t0 <= merged.t1) {
        if (spans[i].t1 > merged.t1) {
          merged.t1 = spans[i].t1;
          merged.segment = spans[i].segment;
          merged.u1 = spans[i].u1;
        }
        continue;
      }
      // One run of overlapping spans: enter at its start, leave at its end.
      Span enter = start;
      enter.t0 = start.t0;
      if (!emit(enter, true)) return;
      if (!emit(merged, false)) return;
      if (i < spans.size()) merged = start = spans[i];
    }
  }

  double tolerance_;
  std::vector<Segment> segments_;
  Bounds3 bounds_;
};

const vm_param_decl kParams[] = {
    required("count", VM_PARAM_FLOAT, "the number of spheres", Positional),
    required("spheres", VM_PARAM_VECTOR_LIST, "each sphere's centre, then its radius", Positional),
    flag("linear_spline", "straight segments between consecutive spheres"),
    flag("b_spline", "a uniform cubic B-spline (the first and last spheres only steer it)"),
    flag("cubic_spline", "a Catmull-Rom spline through the spheres (the first and last only steer it)"),
    with_default("tolerance", 1e-6, "hits nearer than this along the ray are dropped (POV-Ray's depth tolerance)"),
};

}  // namespace

VERMEER_PRIMITIVE_PLUGIN(SphereSweep, "sphere_sweep", "a sphere of varying radius swept along a spline", kParams)
