/// @plugin lathe
/// A 2D spline curve rotated about the y axis (POV-Ray 3.7 documentation,
/// "Lathe"): `lathe { [linear_spline | quadratic_spline | cubic_spline |
/// bezier_spline] count, <r1, y1>, ... [sturm] }`; point <a, b> is at
/// radius a, height b.
///
/// | parameter        | type        | placement    | default  | meaning                                      |
/// |------------------|-------------|--------------|----------|----------------------------------------------|
/// | count            | int         | positional 1 | required | how many points follow                       |
/// | points           | vector list | positional 2 | required | the 2D points, <radius, height>              |
/// | linear_spline …  | bool        | named        | linear   | how the points make segments                 |
/// | sturm            | bool        | named        | off      | accepted; roots are always isolated exactly  |
///
/// Segments are POV-Ray's (lathe.cpp, Compute_Lathe): linear between
/// consecutive points; quadratic and cubic (Catmull-Rom) with one (two)
/// leading control points; Bézier four points per segment. Each segment is
/// a cubic (r(s), y(s)), s in [0, 1]. A ray o + t d meets the segment's
/// surface where (o_xz + t d_xz)^2 = r(s)^2 with t = (y(s) - o_y) / d_y:
/// times d_y^2, a polynomial of degree 6 in s, whose roots in [0, 1] are
/// isolated and polished (support/polynomial.hpp). For a ray nearly level
/// (|d_y| below 1e-3 |d|, where that polynomial's coefficients would
/// cancel) the heights y(s) = o_y are solved instead and the ray meets each
/// circle. Either way each hit is refined by Newton's method on the pair
/// y(s) = o_y + t d_y, r(s)^2 = |o_xz + t d_xz|^2, after the ray's origin
/// is moved near the lathe (distant rays keep their precision).
///
/// Inside (POV-Ray's Inside_Lathe): an odd number of the curve's points at
/// the point's height lie at a radius at least the point's.
#include "support/hit_list.hpp"
#include "support/polynomial.hpp"

#include <vermeer/float_error.hpp>
#include <vermeer/plugin.hpp>

#include <cmath>
#include <string>
#include <vector>

namespace {

using namespace vermeer;
using plugin_support::HitList;

/// r(s) = ((a s + b) s + c) s + d in .x, y(s) likewise in .y.
struct Segment {
  Vec2 a, b, c, d;
  Vec2 at(double s) const { return ((a * s + b) * s + c) * s + d; }
  Vec2 slope(double s) const { return (3.0 * a * s + 2.0 * b) * s + c; }
};

/// Cubic coefficients (ascending) of one coordinate of a segment.
void cubic_of(const Segment& s, int axis, double out[4]) {
  out[0] = s.d[axis];
  out[1] = s.c[axis];
  out[2] = s.b[axis];
  out[3] = s.a[axis];
}

class Lathe final : public Primitive {
 public:
  explicit Lathe(const ParameterMap& p) {
    (void)p.get_bool("sturm");
    const int count = p.get_int("count");
    const VectorList& list = p.get_vector_list("points");
    if (count < 0 || static_cast<std::size_t>(count) != list.size())
      throw ParameterError("lathe count is " + std::to_string(count) + " but " + std::to_string(list.size()) +
                               " points follow",
                           p.where("count"));
    std::vector<Vec2> P;
    for (const Vec3& v : list) P.emplace_back(v.x, v.y);
    int kind = 0;
    const char* names[] = {"linear_spline", "quadratic_spline", "cubic_spline", "bezier_spline"};
    for (int k = 0; k < 4; ++k)
      if (p.get_bool(names[k])) kind = k;
    const std::size_t n = P.size();
    const std::size_t minimum[] = {2, 3, 4, 4};
    if (n < minimum[kind] || (kind == 3 && n % 4 != 0))
      throw ParameterError(std::string("lathe with ") + names[kind] + " needs " +
                               (kind == 3 ? "four points per segment" : "at least " + std::to_string(minimum[kind]) + " points"),
                           p.where("points"));
    for (std::size_t i = 0; i < n;) {
      Segment s{};
      switch (kind) {
        case 0:
          if (i + 1 >= n) { i = n; continue; }
          s.c = P[i + 1] - P[i];
          s.d = P[i];
          ++i;
          break;
        case 1:
          if (i + 2 >= n) { i = n; continue; }
          s.b = 0.5 * P[i] - P[i + 1] + 0.5 * P[i + 2];
          s.c = -0.5 * P[i] + 0.5 * P[i + 2];
          s.d = P[i + 1];
          ++i;
          break;
        case 2:
          if (i + 3 >= n) { i = n; continue; }
          s.a = -0.5 * P[i] + 1.5 * P[i + 1] - 1.5 * P[i + 2] + 0.5 * P[i + 3];
          s.b = P[i] - 2.5 * P[i + 1] + 2.0 * P[i + 2] - 0.5 * P[i + 3];
          s.c = -0.5 * P[i] + 0.5 * P[i + 2];
          s.d = P[i + 1];
          ++i;
          break;
        default:
          s.a = P[i + 3] - 3.0 * P[i + 2] + 3.0 * P[i + 1] - P[i];
          s.b = 3.0 * P[i + 2] - 6.0 * P[i + 1] + 3.0 * P[i];
          s.c = 3.0 * P[i + 1] - 3.0 * P[i];
          s.d = P[i];
          i += 4;
          break;
      }
      segments_.push_back(s);
    }
    // Bounds: a cubic piece lies in the convex hull of its Bézier control points.
    for (const Segment& s : segments_) {
      const Vec2 control[4] = {s.d, s.d + s.c / 3.0, s.d + (2.0 * s.c + s.b) / 3.0, s.a + s.b + s.c + s.d};
      for (const Vec2& q : control) {
        max_radius_ = std::max(max_radius_, std::abs(q.x));
        y0_ = std::min(y0_, q.y);
        y1_ = std::max(y1_, q.y);
      }
    }
    const double pad = gamma_bound(8) * (max_radius_ + std::abs(y0_) + std::abs(y1_));
    max_radius_ += pad;
    y0_ -= pad;
    y1_ += pad;
    extent_ = max_radius_ + (y1_ - y0_);
  }

  Bounds3 bounds() const override { return {Vec3{-max_radius_, y0_, -max_radius_}, Vec3{max_radius_, y1_, max_radius_}}; }

  bool intersect(const Ray& ray, double t_min, double t_max, SurfaceHit& hit) const noexcept override {
    HitList<32> hits;
    solve(ray, t_min, t_max, hits);
    return hits.first(hit);
  }
  void all_hits(const Ray& ray, double t_min, double t_max, HitSink& sink) const noexcept override {
    HitList<32> hits;
    solve(ray, t_min, t_max, hits);
    hits.emit(sink);
  }

  bool inside(const Vec3& p) const noexcept override {
    const double r = std::sqrt(p.x * p.x + p.z * p.z);
    int crossings = 0;
    for (const Segment& s : segments_) {
      double c[4];
      cubic_of(s, 1, c);
      c[0] -= p.y;
      double roots[3];
      const int n = plugin_support::polynomial_roots(c, 3, 0.0, 1.0, roots);
      for (int i = 0; i < n; ++i) {
        if (roots[i] >= 1.0) continue;  // half-open, so a shared end point counts once
        if (s.at(roots[i]).x >= r) ++crossings;
      }
    }
    return (crossings & 1) != 0;
  }

 private:
  template <int N>
  void solve(const Ray& ray, double t_min, double t_max, HitList<N>& out) const noexcept {
    const Vec3& d = ray.direction;
    const double dd = glm::dot(d, d);
    if (!(dd > 0)) return;
    const double dlen = std::sqrt(dd);
    // Move the origin to the ray's point nearest the lathe's centre.
    const Vec3 centre{0, 0.5 * (y0_ + y1_), 0};
    const double shift = glm::dot(centre - ray.origin, d) / dd;
    const Vec3 o = ray.origin + shift * d;
    const double shift_error =
        (gamma_bound(3) * (glm::length(ray.origin) + std::abs(shift) * dlen)) / dlen + gamma_bound(2) * std::abs(shift);
    // The bounding cylinder's slab in y first: most rays stop here.
    const double dxz = d.x * d.x + d.z * d.z;
    const bool level = std::abs(d.y) < 1e-3 * dlen;
    for (std::size_t k = 0; k < segments_.size(); ++k) {
      const Segment& s = segments_[k];
      double roots[6];
      double times[6];
      int n = 0;
      if (!level) {
        // (o_x d_y + Y d_x)^2 + (o_z d_y + Y d_z)^2 - (r d_y)^2 with Y = y(s) - o_y.
        double Y[4], R[4];
        cubic_of(s, 1, Y);
        Y[0] -= o.y;
        cubic_of(s, 0, R);
        double X[4], Z[4];
        for (int i = 0; i < 4; ++i) {
          X[i] = Y[i] * d.x;
          Z[i] = Y[i] * d.z;
          R[i] *= d.y;
        }
        X[0] += o.x * d.y;
        Z[0] += o.z * d.y;
        double poly[7] = {};
        for (int i = 0; i < 4; ++i)
          for (int j = 0; j < 4; ++j) poly[i + j] += X[i] * X[j] + Z[i] * Z[j] - R[i] * R[j];
        double sr[6];
        const int m = plugin_support::polynomial_roots(poly, 6, 0.0, 1.0, sr);
        for (int i = 0; i < m; ++i) {
          roots[n] = sr[i];
          times[n] = (s.at(sr[i]).y - o.y) / d.y;
          ++n;
        }
      } else {
        // Level ray: the curve's points at the ray's height, each a circle.
        double Y[4];
        cubic_of(s, 1, Y);
        Y[0] -= o.y;
        double sr[3];
        const int m = plugin_support::polynomial_roots(Y, 3, 0.0, 1.0, sr);
        for (int i = 0; i < m && dxz > 0; ++i) {
          const double r = s.at(sr[i]).x;
          // |o_xz + t d_xz|^2 = r^2.
          const double half_b = o.x * d.x + o.z * d.z, c = o.x * o.x + o.z * o.z - r * r;
          const double disc = half_b * half_b - dxz * c;
          if (!(disc >= 0)) continue;
          const double q = -(half_b + std::copysign(std::sqrt(disc), half_b));
          const double t0 = q / dxz, t1 = q != 0 ? c / q : -t0;
          for (double t : {t0, t1}) {
            if (n >= 6) break;
            roots[n] = sr[i];
            times[n] = t;
            ++n;
          }
        }
      }
      for (int i = 0; i < n; ++i) add_hit(k, roots[i], times[i], o, d, dlen, shift, shift_error, t_min, t_max, out);
    }
  }

  template <int N>
  void add_hit(std::size_t k, double s, double tl, const Vec3& o, const Vec3& d, double dlen, double shift,
               double shift_error, double t_min, double t_max, HitList<N>& out) const noexcept {
    const Segment& seg = segments_[k];
    // Newton on G1 = y(s) - o_y - t d_y, G2 = r(s)^2 - |o_xz + t d_xz|^2.
    auto residual = [&](double ss, double tt, double& g1, double& g2) {
      const Vec2 q = seg.at(ss);
      const double px = o.x + tt * d.x, pz = o.z + tt * d.z;
      g1 = q.y - o.y - tt * d.y;
      g2 = q.x * q.x - px * px - pz * pz;
    };
    double g1, g2;
    residual(s, tl, g1, g2);
    for (int step = 0; step < 4; ++step) {
      const Vec2 q = seg.at(s), dq = seg.slope(s);
      const double px = o.x + tl * d.x, pz = o.z + tl * d.z;
      const double j11 = dq.y, j12 = -d.y, j21 = 2 * q.x * dq.x, j22 = -2 * (px * d.x + pz * d.z);
      const double det = j11 * j22 - j12 * j21;
      if (!(det != 0)) break;
      const double ns = s - (g1 * j22 - j12 * g2) / det, nt = tl - (j11 * g2 - j21 * g1) / det;
      double n1, n2;
      residual(ns, nt, n1, n2);
      // G2 is an area: over the lathe's size it weighs as a length, as G1 does, at any scale.
      if (!(std::abs(n1) + std::abs(n2) / extent_ < std::abs(g1) + std::abs(g2) / extent_)) break;
      s = ns;
      tl = nt;
      g1 = n1;
      g2 = n2;
    }
    if (s < -1e-9 || s > 1 + 1e-9) return;  // polished off the segment: its neighbour has it
    const double t = tl + shift;
    const Vec3 p = o + tl * d;
    const double rho = std::sqrt(p.x * p.x + p.z * p.z);
    // What Newton left: the height and the radius (r^2 - rho^2 over r + rho) the point is off by.
    const double radius_sum = std::abs(seg.at(s).x) + rho;
    const double residual_length = std::abs(g1) + (radius_sum > 0 ? std::abs(g2) / radius_sum : std::sqrt(std::abs(g2)));
    const double scale = extent_ + glm::length(p);
    const double point_error = gamma_bound(32) * (scale + std::abs(tl) * dlen) + 2 * residual_length;
    const double t_error = point_error / dlen + shift_error + gamma_bound(4) * std::abs(t);
    if (!(t > t_min + t_error && t < t_max)) return;
    SurfaceHit h;
    h.t = t;
    h.point = p;
    h.point_error = Vec3{point_error};
    const Vec2 dq = seg.slope(s);
    const Vec3 e = rho > 0 ? Vec3{p.x / rho, 0, p.z / rho} : Vec3{1, 0, 0};
    Vec3 normal{dq.y * e.x, -dq.x, dq.y * e.z};
    if (!(glm::dot(normal, normal) > 0)) normal = -d;
    // Either side may be solid (the curve's direction is the scene's): the
    // normal is the one that points out, checked by the inside rule beside the point.
    const Vec3 probe = p + (1e-7 * extent_) * glm::normalize(normal);
    if (inside(probe)) normal = -normal;
    h.normal = normal;
    h.uv = Vec2{0.5 + std::atan2(p.x, p.z) / (2 * kPi), (static_cast<double>(k) + std::clamp(s, 0.0, 1.0)) /
                                                            static_cast<double>(segments_.size())};
    out.insert(h, glm::dot(h.normal, d) < 0);
  }

  std::vector<Segment> segments_;
  double max_radius_ = 0, y0_ = kInfinity, y1_ = -kInfinity, extent_ = 0;
};

const vm_param_decl kParams[] = {
    required("count", VM_PARAM_INT, "how many points follow", Positional),
    required("points", VM_PARAM_VECTOR_LIST, "the 2D points <radius, height>", Positional),
    flag("linear_spline", "straight segments between the points (the default)"),
    flag("quadratic_spline", "quadratic segments; the first point is a control point"),
    flag("cubic_spline", "Catmull-Rom segments; the first and last points are control points"),
    flag("bezier_spline", "cubic Bézier segments, four points each"),
    flag("sturm", "accepted for POV-Ray compatibility; roots are always isolated exactly"),
};

}  // namespace

VERMEER_PRIMITIVE_PLUGIN(Lathe, "lathe", "a 2D spline curve rotated about the y axis", kParams)
