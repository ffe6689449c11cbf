/// @plugin sor
/// A surface of revolution (POV-Ray 3.7 documentation, "Surface of
/// Revolution"): `sor { count, <r0, y0>, ..., <rn, yn> [open] [sturm] }`,
/// the radius squared a cubic in the height on each segment.
///
/// | parameter | type        | placement    | default  | meaning                                      |
/// |-----------|-------------|--------------|----------|----------------------------------------------|
/// | count     | int         | positional 1 | required | how many points follow (at least 4)          |
/// | points    | vector list | positional 2 | required | <radius, height>; heights rise from the second to the last |
/// | open      | bool        | named        | off      | no discs at the ends                         |
/// | sturm     | bool        | named        | off      | accepted; roots are always isolated exactly  |
///
/// Segments are POV-Ray's (sor.cpp, Compute_Sor): between points i+1 and
/// i+2, r^2 = A y^3 + B y^2 + C y + D takes the two points' radii squared
/// and the slopes of r^2 from their neighbours (2 r_i (r_{i+1} - r_{i-1}) /
/// (y_{i+1} - y_{i-1})); the first and last points only steer. The surface
/// is x^2 + z^2 = f(y): along the ray a cubic in t, whose roots in the
/// segment's height range are isolated, polished (support/polynomial.hpp)
/// and refined by Newton's method on the implicit function at the point,
/// after the ray's origin is moved near the object. Closed (the default),
/// discs cap the ends at the second and the next-to-last points.
///
/// Inside (POV-Ray's Inside_Sor): between the end heights and x^2 + z^2 <= f(y).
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

struct Piece {
  double A, B, C, D;  ///< r^2 = ((A y + B) y + C) y + D
  double y0, y1;      ///< heights it covers
  double f(double y) const { return ((A * y + B) * y + C) * y + D; }
  double df(double y) const { return (3 * A * y + 2 * B) * y + C; }
};

/// The cubic with values v0, v1 and slopes s0, s1 at y0, y1, in powers of y.
Piece hermite(double y0, double y1, double v0, double v1, double s0, double s1) {
  // In u = y - y0, h = y1 - y0: v0 + s0 u + c2 u^2 + c3 u^3.
  const double h = y1 - y0;
  const double c2 = (3 * (v1 - v0) / h - 2 * s0 - s1) / h;
  const double c3 = (s0 + s1 - 2 * (v1 - v0) / h) / (h * h);
  // Expand in powers of y (u = y - y0).
  Piece p{};
  p.A = c3;
  p.B = c2 - 3 * c3 * y0;
  p.C = s0 - 2 * c2 * y0 + 3 * c3 * y0 * y0;
  p.D = v0 - s0 * y0 + c2 * y0 * y0 - c3 * y0 * y0 * y0;
  p.y0 = y0;
  p.y1 = y1;
  return p;
}

class Sor final : public Primitive {
 public:
  explicit Sor(const ParameterMap& p) : open_(p.get_bool("open")) {
    (void)p.get_bool("sturm");
    const int count = p.get_int("count");
    const VectorList& list = p.get_vector_list("points");
    if (count < 0 || static_cast<std::size_t>(count) != list.size())
      throw ParameterError("sor count is " + std::to_string(count) + " but " + std::to_string(list.size()) +
                               " points follow",
                           p.where("count"));
    if (list.size() < 4) throw ParameterError("a surface of revolution needs at least four points", p.where("points"));
    const std::size_t n = list.size();
    for (std::size_t i = 0; i < n; ++i) {
      // POV-Ray's rule (Parse_Sor): radii not negative, heights rising from the second point to the last but one.
      if (list[i].x < 0 || (i > 1 && i < n - 1 && !(list[i].y > list[i - 1].y)))
        throw ParameterError("sor point " + std::to_string(i + 1) + " is incorrect: radii must not be negative and "
                                                                     "heights must rise from the second point on",
                             p.where("points"));
    }
    for (std::size_t i = 0; i + 3 < n; ++i) {
      const Vec3 &a = list[i], &b = list[i + 1], &c = list[i + 2], &e = list[i + 3];
      if (!(std::abs(c.y - a.y) > 0) || !(std::abs(e.y - b.y) > 0))
        throw ParameterError("sor point " + std::to_string(i + 1) + " is incorrect: neighbours at one height",
                             p.where("points"));
      const double s0 = 2 * b.x * (c.x - a.x) / (c.y - a.y), s1 = 2 * c.x * (e.x - b.x) / (e.y - b.y);
      pieces_.push_back(hermite(b.y, c.y, b.x * b.x, c.x * c.x, s0, s1));
    }
    base_y_ = list[1].y;
    cap_y_ = list[n - 2].y;
    base_r2_ = list[1].x * list[1].x;
    cap_r2_ = list[n - 2].x * list[n - 2].x;
    // Radius bound: the largest r^2 on each piece (at its ends or where f' = 0).
    double r2 = std::max(base_r2_, cap_r2_);
    for (const Piece& q : pieces_) {
      double c[3] = {q.C, 2 * q.B, 3 * q.A}, roots[2];
      const int m = plugin_support::polynomial_roots(c, 2, q.y0, q.y1, roots);
      for (int i = 0; i < m; ++i) r2 = std::max(r2, q.f(roots[i]));
    }
    max_radius_ = std::sqrt(r2) * (1 + gamma_bound(16)) + gamma_bound(16) * (std::abs(base_y_) + std::abs(cap_y_));
  }

  Bounds3 bounds() const override {
    const double pad = gamma_bound(8) * (std::abs(base_y_) + std::abs(cap_y_));
    return {Vec3{-max_radius_, base_y_ - pad, -max_radius_}, Vec3{max_radius_, cap_y_ + pad, max_radius_}};
  }

  bool intersect(const Ray& ray, double t_min, double t_max, SurfaceHit& hit) const noexcept override {
    HitList<16> hits;
    solve(ray, t_min, t_max, hits);
    return hits.first(hit);
  }
  void all_hits(const Ray& ray, double t_min, double t_max, HitSink& sink) const noexcept override {
    HitList<16> hits;
    solve(ray, t_min, t_max, hits);
    hits.emit(sink);
  }

  bool inside(const Vec3& p) const noexcept override {
    if (!(p.y >= base_y_ && p.y <= cap_y_)) return false;
    const Piece* q = piece_at(p.y);
    return q && p.x * p.x + p.z * p.z <= q->f(p.y);
  }

 private:
  const Piece* piece_at(double y) const noexcept {
    for (const Piece& q : pieces_)
      if (y >= q.y0 && y <= q.y1) return &q;
    return nullptr;
  }

  template <int N>
  void solve(const Ray& ray, double t_min, double t_max, HitList<N>& out) const noexcept {
    const Vec3& d = ray.direction;
    const double dd = glm::dot(d, d);
    if (!(dd > 0)) return;
    const double dlen = std::sqrt(dd);
    const Vec3 centre{0, 0.5 * (base_y_ + cap_y_), 0};
    const double shift = glm::dot(centre - ray.origin, d) / dd;
    const Vec3 o = ray.origin + shift * d;
    const double shift_error =
        (gamma_bound(3) * (glm::length(ray.origin) + std::abs(shift) * dlen)) / dlen + gamma_bound(2) * std::abs(shift);
    const double lo = t_min - shift - shift_error, hi = t_max - shift;
    // Discs at the ends.
    if (!open_ && d.y != 0) {
      for (int cap = 0; cap < 2; ++cap) {
        const double y = cap == 0 ? base_y_ : cap_y_, r2 = cap == 0 ? base_r2_ : cap_r2_;
        if (!(r2 > 0)) continue;
        const double tl = (y - o.y) / d.y;
        const double x = o.x + tl * d.x, z = o.z + tl * d.z;
        if (!(x * x + z * z <= r2)) continue;
        const double t = tl + shift;
        const double t_error = gamma_bound(4) * (std::abs(y) + std::abs(o.y)) / std::abs(d.y) + shift_error + gamma_bound(2) * std::abs(t);
        if (!(t > t_min + t_error && t < t_max)) continue;
        SurfaceHit h;
        h.t = t;
        h.point = Vec3{x, y, z};
        h.point_error = Vec3{gamma_bound(6) * (std::abs(x) + std::abs(o.x) + std::abs(tl * d.x)), 0,
                             gamma_bound(6) * (std::abs(z) + std::abs(o.z) + std::abs(tl * d.z))};
        h.normal = Vec3{0, cap == 0 ? -1.0 : 1.0, 0};
        h.uv = Vec2{0.5 + std::atan2(x, z) / (2 * kPi), cap == 0 ? 0.0 : 1.0};
        out.insert(h, glm::dot(h.normal, d) < 0);
      }
    }
    // The sides: x^2 + z^2 - f(o_y + t d_y) = 0 on each piece's height range.
    for (const Piece& q : pieces_) {
      double a = lo, b = hi;
      if (d.y != 0) {
        double t0 = (q.y0 - o.y) / d.y, t1 = (q.y1 - o.y) / d.y;
        if (t0 > t1) std::swap(t0, t1);
        // A little wider than the piece: the neighbour's roots there are refused by the height test below.
        const double slack = gamma_bound(8) * (std::abs(t0) + std::abs(t1) + (std::abs(q.y0) + std::abs(q.y1) + std::abs(o.y)) / std::abs(d.y));
        a = std::max(a, t0 - slack);
        b = std::min(b, t1 + slack);
      } else if (!(o.y >= q.y0 && o.y <= q.y1)) {
        continue;
      } else {
        // Level ray: the roots lie within the bounding cylinder.
        const double reach = (glm::length(Vec2{o.x, o.z}) + max_radius_) / std::sqrt(d.x * d.x + d.z * d.z);
        a = std::max(a, -reach);
        b = std::min(b, reach);
      }
      if (!(a <= b)) continue;
      const double oy = o.y, dy = d.y;
      // f(oy + t dy) expanded in t.
      const double f3 = q.A * dy * dy * dy;
      const double f2 = dy * dy * (3 * q.A * oy + q.B);
      const double f1 = dy * (oy * (3 * q.A * oy + 2 * q.B) + q.C);
      const double f0 = q.f(oy);
      const double c[4] = {o.x * o.x + o.z * o.z - f0, 2 * (o.x * d.x + o.z * d.z) - f1, d.x * d.x + d.z * d.z - f2, -f3};
      double roots[3];
      const int m = plugin_support::polynomial_roots(c, 3, a, b, roots);
      for (int i = 0; i < m; ++i) add_side_hit(q, roots[i], o, d, dlen, shift, shift_error, t_min, t_max, out);
    }
  }

  template <int N>
  void add_side_hit(const Piece& q, double tl, const Vec3& o, const Vec3& d, double dlen, double shift, double shift_error,
                    double t_min, double t_max, HitList<N>& out) const noexcept {
    auto G = [&](const Vec3& p, double& error) {
      error = gamma_bound(12) * (p.x * p.x + p.z * p.z + std::abs(q.A * p.y * p.y * p.y) + std::abs(q.B * p.y * p.y) +
                                 std::abs(q.C * p.y) + std::abs(q.D));
      return p.x * p.x + p.z * p.z - q.f(p.y);
    };
    auto gradient = [&](const Vec3& p) { return Vec3{2 * p.x, -q.df(p.y), 2 * p.z}; };
    Vec3 p = o + tl * d;
    double g_error, g = G(p, g_error);
    double slope = glm::dot(gradient(p), d);
    for (int step = 0; step < 3 && slope != 0 && std::abs(g) > g_error; ++step) {
      const double next = tl - g / slope;
      const Vec3 pn = o + next * d;
      double next_error;
      const double gn = G(pn, next_error);
      if (!(std::abs(gn) < std::abs(g))) break;
      tl = next;
      p = pn;
      g = gn;
      g_error = next_error;
      slope = glm::dot(gradient(p), d);
    }
    // Half-open, so a root at the height two pieces share counts once.
    if (!(p.y >= q.y0 && (p.y < q.y1 || &q == &pieces_.back()) && p.y <= q.y1)) return;
    const double t = tl + shift;
    const double t_error =
        (slope != 0 ? (g_error + std::abs(g)) / std::abs(slope) : 0.0) + shift_error + gamma_bound(4) * std::abs(t);
    if (!(t > t_min + t_error && t < t_max)) return;
    SurfaceHit h;
    h.t = t;
    h.point = p;
    const Vec3 n = gradient(p);
    const double nl = glm::length(n);
    h.normal = nl > 0 ? n : -d;
    h.point_error = Vec3{nl > 0 ? (g_error + std::abs(g)) / nl * (1 + gamma_bound(4)) : 0.0} + gamma_bound(2) * glm::abs(p);
    h.uv = Vec2{0.5 + std::atan2(p.x, p.z) / (2 * kPi), (p.y - base_y_) / (cap_y_ - base_y_)};
    out.insert(h, glm::dot(h.normal, d) < 0);
    (void)dlen;
  }

  std::vector<Piece> pieces_;
  bool open_;
  double base_y_ = 0, cap_y_ = 0, base_r2_ = 0, cap_r2_ = 0, max_radius_ = 0;
};

const vm_param_decl kParams[] = {
    required("count", VM_PARAM_INT, "how many points follow (at least 4)", Positional),
    required("points", VM_PARAM_VECTOR_LIST, "the 2D points <radius, height>", Positional),
    flag("open", "no discs at the ends"),
    flag("sturm", "accepted for POV-Ray compatibility; roots are always isolated exactly"),
};

}  // namespace

VERMEER_PRIMITIVE_PLUGIN(Sor, "sor", "a surface of revolution: radius squared a cubic in height", kParams)
