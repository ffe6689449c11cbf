/// @plugin parametric
/// The surface <X(u,v), Y(u,v), Z(u,v)> over a rectangle of (u, v) (POV-Ray 3.7
/// documentation, "Parametric Object"):
/// `parametric { function { X } function { Y } function { Z } <u1, v1>, <u2, v2>
///   [contained_by { box {A, B} | sphere {C, R} }] [max_gradient G] [accuracy A]
///   [precompute DEPTH, x, y, z] }`.
///
/// | parameter           | type        | default          | meaning                                          |
/// |---------------------|-------------|------------------|--------------------------------------------------|
/// | uv_min              | vector      | required         | <u1, v1>, one corner of the parameter rectangle  |
/// | uv_max              | vector      | required         | <u2, v2>, the other corner                       |
/// | function_x          | function    | required         | X(u, v), the first `function { }` (u, v are x, y)|
/// | function_y          | function    | required         | Y(u, v), the second `function { }`               |
/// | function_z          | function    | required         | Z(u, v), the third `function { }`                |
/// | contained_by_box    | vector list | box {-1, 1}      | `contained_by { box { A, B } }`                  |
/// | contained_by_sphere | vector list | none             | `contained_by { sphere { C, R } }`               |
/// | max_gradient        | float       | 1                | a bound on each function's rate of change in u, v|
/// | accuracy            | float       | 0.001            | the subdivision stops at cells this small        |
/// | precompute          | vector list | none             | `precompute DEPTH, x, y, z`: cached cell bounds   |
///
/// The search is POV-Ray's (fpmetric.cpp, D. Skarda and T. Bily): a cell of
/// the (u, v) rectangle is bounded, per coordinate, from its four corner
/// values and max_gradient (along an edge of length L with end values a
/// and b, a function of gradient at most G stays within
/// (a + b)/2 +- G L / 2); the ray's slabs through those three intervals must
/// overlap inside the container and before the best hit so far, else the
/// cell is dropped; otherwise it is halved across its longer side, lower
/// half first, until it or its slab is shorter than `accuracy`. `precompute`
/// stores the bounds of the first 2^DEPTH cells of that subdivision for the
/// coordinates named (POV-Ray's Precompute_Parametric_Values). A cell keeps
/// S at its corners and hands two to each half, so a split costs two
/// points of S where POV-Ray's costs up to four.
///
/// Where POV-Ray takes the entry of the last cell's box as the hit (a point
/// up to G * accuracy in front of the surface), the hit here is then solved
/// for exactly: Newton's method on S(u, v) = origin + t * direction from the
/// cell's centre; a root past a seam of a closed surface (u = 2 pi where
/// S(2 pi, v) = S(0, v)) is the point on the other side. Only where Newton
/// finds no root in the rectangle (rays grazing the silhouette or passing
/// beside an open edge) is POV-Ray's box entry the hit, with the box as its
/// error bound, and an exact root wins unless such a box lies wholly before
/// it. So silhouettes and open edges are as thick as POV-Ray draws them,
/// and every other hit lies on the surface.
///
/// As in POV-Ray, hits count from 4 * accuracy past the container's entry
/// (a box's entry is no earlier than the ray's start, a sphere's may be
/// behind it), and only the nearest is kept: in a sphere container a ray
/// leaving the surface finds the point it left, behind its start, and so
/// nothing (a sphere-contained parametric casts no shadow on itself in
/// POV-Ray). POV-Ray subtracts `accuracy` from every function value while
/// bounding cells (it passes the accuracy as Evaluate_Function_Interval_UV's
/// threshold), so its surface is S(u, v) - accuracy * <1, 1, 1>; that shift
/// is reproduced (it is 0.004 units in tests/scenes/parametric.pov, a
/// visible fraction of a pixel). Normals are POV-Ray's:
/// cross(S(u + accuracy, v) - S(u, v), S(u, v + accuracy) - S(u, v)).
///
/// Inside: never (POV-Ray's Inside_Parametric returns false), so CSG sees a
/// parametric as a surface without interior; every ray crosses it once.
#include "support/function_container.hpp"

#include <vermeer/float_error.hpp>
#include <vermeer/function.hpp>
#include <vermeer/plugin.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace {

using namespace vermeer;

class Parametric final : public Primitive {
 public:
  explicit Parametric(const ParameterMap& p)
      : accuracy_(p.get_float("accuracy")), max_gradient_(p.get_float("max_gradient")) {
    const char* names[3] = {"function_x", "function_y", "function_z"};
    for (int a = 0; a < 3; ++a) {
      f_[a] = p.get_function(names[a]);
      if (!f_[a] || f_[a]->arity() < 2 || f_[a]->arity() > 3)
        throw ParameterError("a parametric function takes the parameters (u, v)", p.where(names[a]));
    }
    const Vec3 a = p.get_vector("uv_min"), b = p.get_vector("uv_max");
    lo_[0] = std::min(a.x, b.x);
    hi_[0] = std::max(a.x, b.x);
    lo_[1] = std::min(a.y, b.y);
    hi_[1] = std::max(a.y, b.y);
    if (!(accuracy_ > 0)) throw ParameterError("parametric accuracy must be positive", p.where("accuracy"));
    if (!(max_gradient_ > 0)) throw ParameterError("parametric max_gradient must be positive", p.where("max_gradient"));
    container_ = plugin_support::FunctionContainer::from(p, "parametric");
    extent_ = container_.extent();
    const VectorList& pre = p.get_vector_list("precompute");
    if (!pre.empty()) precompute(pre, p);
  }

  Bounds3 bounds() const override {
    const Vec3 pad{gamma_bound(4) * extent_};
    return {container_.lower - pad, container_.upper + pad};
  }

  bool intersect(const Ray& ray, double t_min, double t_max, SurfaceHit& hit) const noexcept override {
    return search(ray, t_min, t_max, hit);
  }
  bool occluded(const Ray& ray, double t_min, double t_max) const noexcept override {
    SurfaceHit hit;
    return search(ray, t_min, t_max, hit, true);
  }

  /// POV-Ray's All_Parametric_Intersections gives the first hit only.
  void all_hits(const Ray& ray, double t_min, double t_max, HitSink& sink) const noexcept override {
    SurfaceHit hit;
    if (search(ray, t_min, t_max, hit)) sink.add(hit, glm::dot(hit.normal, ray.direction) < 0);
  }

  bool inside(const Vec3&) const noexcept override { return false; }

 private:
  /// A cell of the (u, v) rectangle and its number in POV-Ray's
  /// subdivision (the root is 1; cell k's halves are 2k and 2k + 1).
  struct Cell {
    double lo[2], hi[2];
    long sector;
    /// S at the corners (u lo, v lo), (u lo, v hi), (u hi, v lo), (u hi,
    /// v hi): a half shares two with its cell, so a split costs two points.
    Vec3 corner[4];
  };
  static constexpr int kStack = 96;
  static constexpr long kMaxSector = 10000000;  // POV-Ray's Max_intNumber

  Vec3 surface(double u, double v) const noexcept {
    const double args[3] = {u, v, 0};
    return Vec3{(*f_[0])(args), (*f_[1])(args), (*f_[2])(args)} - Vec3{accuracy_};
  }
  double eval(int axis, double u, double v) const noexcept {
    const double args[3] = {u, v, 0};
    return (*f_[axis])(args) - accuracy_;
  }

  /// POV-Ray's Interval(): the range of a function over an edge of length
  /// `length` whose ends have values a and b.
  void edge_range(double length, double a, double b, double& low, double& high) const noexcept {
    const double offset = std::max(0.0, (max_gradient_ * length - std::abs(a - b)) / 2);
    high = std::max(a, b) + offset;
    low = std::min(a, b) - offset;
  }
  /// POV-Ray's Evaluate_Function_Interval_UV: the range over a cell from its
  /// corners, the two v edges first, then across u.
  void cell_range(int axis, const double lo[2], const double hi[2], double& low, double& high) const noexcept {
    const double f00 = eval(axis, lo[0], lo[1]), f01 = eval(axis, lo[0], hi[1]);
    const double f10 = eval(axis, hi[0], lo[1]), f11 = eval(axis, hi[0], hi[1]);
    double min0, max0, min1, max1, unused;
    edge_range(hi[1] - lo[1], f00, f01, min0, max0);
    edge_range(hi[1] - lo[1], f10, f11, min1, max1);
    edge_range(hi[0] - lo[0], max0, max1, unused, high);
    edge_range(hi[0] - lo[0], min0, min1, low, unused);
  }
  void range(int axis, const Cell& c, double& low, double& high) const noexcept {
    if (c.sector < precomputed_sectors_[axis]) {
      low = pre_low_[axis][static_cast<std::size_t>(c.sector)];
      high = pre_high_[axis][static_cast<std::size_t>(c.sector)];
      return;
    }
    double min0, max0, min1, max1, unused;
    edge_range(c.hi[1] - c.lo[1], c.corner[0][axis], c.corner[1][axis], min0, max0);
    edge_range(c.hi[1] - c.lo[1], c.corner[2][axis], c.corner[3][axis], min1, max1);
    edge_range(c.hi[0] - c.lo[0], max0, max1, unused, high);
    edge_range(c.hi[0] - c.lo[0], min0, min1, low, unused);
  }
  /// The halves of a cell split across `split` (0: u, 1: v) at its middle.
  void halve(const Cell& c, int split, Cell& lower, Cell& upper) const noexcept {
    lower = c;
    upper = c;
    const double m = (c.lo[split] + c.hi[split]) / 2;
    lower.hi[split] = upper.lo[split] = m;
    const long child = std::min(2 * c.sector, kMaxSector);
    lower.sector = child;
    upper.sector = std::min(child + 1, kMaxSector);
    if (split == 0) {
      const Vec3 a = surface(m, c.lo[1]), b = surface(m, c.hi[1]);
      lower.corner[2] = upper.corner[0] = a;
      lower.corner[3] = upper.corner[1] = b;
    } else {
      const Vec3 a = surface(c.lo[0], m), b = surface(c.hi[0], m);
      lower.corner[1] = upper.corner[0] = a;
      lower.corner[3] = upper.corner[2] = b;
    }
  }

  /// POV-Ray's Precomp_Par_Int: the ranges of the subdivision's first
  /// cells, leaves evaluated, inner cells the hull of their halves.
  void precompute(const VectorList& list, const ParameterMap& p) {
    const double depth = list[0].x;
    if (!(depth >= 1 && depth <= 20) || depth != std::floor(depth))
      throw ParameterError("precompute's depth must be a whole number from 1 to 20", p.where("precompute"));
    bool axes[3] = {false, false, false};
    for (std::size_t i = 1; i < list.size(); ++i) {
      const Vec3& v = list[i];
      int axis = -1;
      for (int a = 0; a < 3; ++a)
        if (v == Vec3{a == 0, a == 1, a == 2}) axis = a;
      if (axis < 0) throw ParameterError("precompute names its coordinates as x, y, z", p.where("precompute"));
      axes[axis] = true;
    }
    const long count = 1L << static_cast<int>(depth);
    for (int a = 0; a < 3; ++a) {
      if (!axes[a]) continue;
      pre_low_[a].assign(static_cast<std::size_t>(count), 0);
      pre_high_[a].assign(static_cast<std::size_t>(count), 0);
      precomputed_sectors_[a] = count;
    }
    fill(1, count / 2, Cell{{lo_[0], lo_[1]}, {hi_[0], hi_[1]}, 1, {}}, axes);
  }
  void fill(long sector, long leaves, const Cell& c, const bool axes[3]) {
    const auto s = static_cast<std::size_t>(sector);
    if (sector >= leaves) {
      for (int a = 0; a < 3; ++a)
        if (axes[a]) cell_range(a, c.lo, c.hi, pre_low_[a][s], pre_high_[a][s]);
      return;
    }
    Cell lower = c, upper = c;
    const int split = c.hi[0] - c.lo[0] < c.hi[1] - c.lo[1] ? 1 : 0;
    lower.hi[split] = upper.lo[split] = (c.lo[split] + c.hi[split]) / 2;
    fill(2 * sector, leaves, lower, axes);
    fill(2 * sector + 1, leaves, upper, axes);
    for (int a = 0; a < 3; ++a) {
      if (!axes[a]) continue;
      pre_low_[a][s] = std::min(pre_low_[a][2 * s], pre_low_[a][2 * s + 1]);
      pre_high_[a][s] = std::max(pre_high_[a][2 * s], pre_high_[a][2 * s + 1]);
    }
  }

  /// Newton's method on S(u, v) - (o + s dn) = 0 for (u, v, s), the
  /// Jacobian by central differences; true when it converged.
  bool solve_exact(const Vec3& o, const Vec3& dn, double& u, double& v, double& s, Vec3& point, Vec3& residual) const
      noexcept {
    const double hu = 6e-6 * std::max(hi_[0] - lo_[0], std::abs(u));
    const double hv = 6e-6 * std::max(hi_[1] - lo_[1], std::abs(v));
    for (int i = 0; i < 12; ++i) {
      point = surface(u, v);
      residual = point - (o + s * dn);
      const Vec3 su = (surface(u + hu, v) - surface(u - hu, v)) / (2 * hu);
      const Vec3 sv = (surface(u, v + hv) - surface(u, v - hv)) / (2 * hv);
      // [su sv -dn] (du, dv, ds) = -residual, by Cramer's rule.
      const Vec3 m = -dn;
      const double det = glm::dot(su, glm::cross(sv, m));
      if (!(std::abs(det) > 1e-14 * glm::length(su) * glm::length(sv))) return false;
      const Vec3 r = -residual;
      const double du = glm::dot(r, glm::cross(sv, m)) / det;
      const double dv = glm::dot(su, glm::cross(r, m)) / det;
      const double ds = glm::dot(su, glm::cross(sv, r)) / det;
      u += du;
      v += dv;
      s += ds;
      if (!std::isfinite(u + v + s)) return false;
      const double scale = glm::length(glm::abs(point)) + glm::length(o) + std::abs(s) + extent_;
      if (glm::length(residual) <= 64 * kUnitRoundoff * scale && std::abs(du) <= 1e-12 * (hi_[0] - lo_[0] + 1) &&
          std::abs(dv) <= 1e-12 * (hi_[1] - lo_[1] + 1)) {
        point = surface(u, v);
        residual = point - (o + s * dn);
        return true;
      }
    }
    const double scale = glm::length(glm::abs(point)) + glm::length(o) + std::abs(s) + extent_;
    point = surface(u, v);
    residual = point - (o + s * dn);
    return glm::length(residual) <= 1e-9 * scale;
  }

  Vec3 normal(double u, double v) const noexcept {
    const Vec3 p = surface(u, v);
    Vec3 n = glm::cross(surface(u + accuracy_, v) - p, surface(u, v + accuracy_) - p);
    if (n == Vec3{0} || !std::isfinite(n.x + n.y + n.z)) n = Vec3{0, 1, 0};
    return n;
  }

  /// The nearest hit (POV-Ray's one hit per ray); `any`: a shadow ray's
  /// question, answered at the first hit where that is the same answer.
  bool search(const Ray& ray, double t_min, double t_max, SurfaceHit& out, bool any = false) const noexcept {
    const double dlen = glm::length(ray.direction);
    if (!(dlen > 0)) return false;
    double t0, t1;
    Vec3 n0, n1;
    if (!container_.clip(ray, t0, t1, n0, n1)) return false;
    // Distances along the unit direction from here on, as POV-Ray's rays.
    const Vec3 o = ray.origin;
    const Vec3 dn = ray.direction / dlen;
    const double scale = extent_ + glm::length(o);
    const double s_error = gamma_bound(16) * scale;
    // POV-Ray's Depth1: the container's entry (a box's no earlier than the
    // ray's start, a sphere's wherever it is), then 4 accuracy on.
    const double start = t_min * dlen;
    const double depth1 = (container_.sphere ? t0 * dlen : std::max(t0 * dlen, start)) + 4 * accuracy_;
    const double depth2 = std::min(t1 * dlen, t_max * dlen);
    if (!(depth1 < depth2)) return false;
    // Behind the start only in a sphere container: then the nearest hit
    // decides (below), else any hit answers a shadow ray.
    const bool nearest_decides = depth1 <= start + s_error;
    const bool stop_at_first = any && !nearest_decides;

    std::array<Cell, kStack> stack;
    int top = 0;
    stack[0] = Cell{{lo_[0], lo_[1]},
                    {hi_[0], hi_[1]},
                    1,
                    {surface(lo_[0], lo_[1]), surface(lo_[0], hi_[1]), surface(hi_[0], lo_[1]), surface(hi_[0], hi_[1])}};
    Found found;
    while (top >= 0) {
      const Cell c = stack[static_cast<std::size_t>(top)];
      double enter = depth1, exit = depth2, t_len = 0;
      bool keep = true;
      double box_lo[3], box_hi[3];
      const double bound = found.bound();
      for (int a = 0; a < 3 && keep; ++a) {
        range(a, c, box_lo[a], box_hi[a]);
        if (std::abs(dn[a]) < 1e-10) {  // POV-Ray's EPSILON: a ray parallel to the slab
          keep = o[a] >= box_lo[a] && o[a] <= box_hi[a];
          continue;
        }
        double s0 = (box_lo[a] - o[a]) / dn[a], s1 = (box_hi[a] - o[a]) / dn[a];
        if (s0 > s1) std::swap(s0, s1);
        enter = std::max(enter, s0);
        exit = std::min(exit, s1);
        t_len = std::max(t_len, s1 - s0);
        keep = enter <= exit && enter <= bound;
      }
      if (!keep) {
        --top;
        continue;
      }
      const int split = c.hi[1] - c.lo[1] > c.hi[0] - c.lo[0] ? 1 : 0;
      const double len = std::min(c.hi[split] - c.lo[split], t_len);
      if (len < accuracy_ || top + 1 >= kStack) {
        --top;
        leaf(c, o, dn, enter, exit, depth1, depth2, box_lo, box_hi, found);
        if (stop_at_first && found.any()) break;
        continue;
      }
      // Halve across the longer side; the lower half is searched first.
      Cell lower, upper;
      halve(c, split, lower, upper);
      stack[static_cast<std::size_t>(top)] = upper;
      stack[static_cast<std::size_t>(++top)] = lower;
    }
    // POV-Ray keeps one hit per ray, the nearest past Depth1; one behind the
    // ray's start (the surface a ray spawned in a sphere container left)
    // is dropped and hides the rest, so such a surface casts no shadow on
    // itself in POV-Ray, nor here.
    const SurfaceHit* hit = found.best();
    if (!hit || hit->t <= start + s_error) return false;
    out = *hit;
    out.t /= dlen;
    return true;
  }

  /// The best hits so far, in distances along the ray: exact roots, and
  /// box entries of cells where Newton found no root.
  struct Found {
    SurfaceHit exact, box;
    double box_exit = kInfinity;  ///< where the ray leaves the box entry's box
    bool any() const { return exact.t < kInfinity || box.t < kInfinity; }
    /// Cells entered beyond this hold no better hit.
    double bound() const { return std::min(exact.t, box_exit); }
    /// The exact root, unless a box entry's box lies wholly before it.
    const SurfaceHit* best() const {
      if (exact.t < kInfinity && !(box_exit < exact.t)) return &exact;
      return box.t < kInfinity ? &box : nullptr;
    }
  };

  /// Whether (u, v) is in the rectangle, after moving it by the rectangle's
  /// width where S is the same there: a root found past a seam (u = 2 pi
  /// of a surface that closes at u = 0) is the point on the other side.
  bool in_rectangle(double& u, double& v, const Vec3& point) const noexcept {
    double w[2] = {u, v};
    const double tolerance = 1e-9 * (glm::length(point) + extent_);
    for (int a = 0; a < 2; ++a) {
      const double width = hi_[a] - lo_[a], slack = 1e-9 * width;
      if (w[a] >= lo_[a] - slack && w[a] <= hi_[a] + slack) continue;
      double twin[2] = {w[0], w[1]};
      twin[a] += w[a] < lo_[a] ? width : -width;
      if (!(twin[a] >= lo_[a] - slack && twin[a] <= hi_[a] + slack)) return false;
      if (!(glm::length(surface(twin[0], twin[1]) - point) <= tolerance)) return false;
      w[a] = twin[a];
    }
    u = w[0];
    v = w[1];
    return true;
  }

  /// A cell the subdivision stopped at: the root Newton finds from it, or,
  /// when Newton does not settle, the entry of the cell's box.
  void leaf(const Cell& c, const Vec3& o, const Vec3& dn, double enter, double exit, double depth1, double depth2,
            const double box_lo[3], const double box_hi[3], Found& found) const noexcept {
    double u = (c.lo[0] + c.hi[0]) / 2, v = (c.lo[1] + c.hi[1]) / 2, s = enter;
    Vec3 point, residual;
    if (solve_exact(o, dn, u, v, s, point, residual) && in_rectangle(u, v, point)) {
      // A point of the surface on the ray. It is a hit if in the ray's
      // interval (else it is, say, the point a spawned ray left); the
      // nearest cell's own start finds the nearest root.
      if (s > depth1 && s < depth2 && s < found.exact.t) {
        SurfaceHit& h = found.exact;
        h.t = s;
        h.point = point;
        h.point_error = glm::abs(residual) + gamma_bound(32) * (glm::abs(point) + Vec3{extent_});
        h.normal = normal(u, v);
        h.uv = Vec2{u, v};
      }
      return;
    }
    // No root in the rectangle from this cell (a ray grazing the silhouette
    // or passing beside an edge): POV-Ray's hit, the entry of the cell's
    // box, with the box as its error. (A box entry on one side of a seam
    // such as u = 0 = 2 pi, where the root is on the other, loses to the
    // exact root: the ray is still in the box there.)
    if (enter > depth1 && enter < depth2 && enter < found.box.t) {
      SurfaceHit& h = found.box;
      const Vec3 size{box_hi[0] - box_lo[0], box_hi[1] - box_lo[1], box_hi[2] - box_lo[2]};
      h.t = enter;
      h.point = o + enter * dn;
      h.point_error = size + gamma_bound(16) * (glm::abs(h.point) + Vec3{extent_});
      u = (c.lo[0] + c.hi[0]) / 2;
      v = (c.lo[1] + c.hi[1]) / 2;
      h.normal = normal(u, v);
      h.uv = Vec2{u, v};
      found.box_exit = exit;
    }
  }

  FunctionRef f_[3];
  double lo_[2] = {0, 0}, hi_[2] = {1, 1};
  double accuracy_, max_gradient_;
  plugin_support::FunctionContainer container_;
  double extent_ = 0;
  long precomputed_sectors_[3] = {0, 0, 0};
  std::vector<double> pre_low_[3], pre_high_[3];
};

const vm_param_decl kParams[] = {
    required("uv_min", VM_PARAM_VECTOR, "<u1, v1>: one corner of the (u, v) rectangle", Positional),
    required("uv_max", VM_PARAM_VECTOR, "<u2, v2>: the opposite corner", Positional),
    required("function_x", VM_PARAM_FUNCTION, "X(u, v): the first 'function { ... }'"),
    required("function_y", VM_PARAM_FUNCTION, "Y(u, v): the second 'function { ... }'"),
    required("function_z", VM_PARAM_FUNCTION, "Z(u, v): the third 'function { ... }'"),
    plugin_support::kContainedByBox,
    plugin_support::kContainedBySphere,
    with_default("max_gradient", 1.0, "a bound on each function's rate of change in u and v"),
    with_default("accuracy", 0.001, "the subdivision stops at cells this small"),
    vm_param_decl{"precompute", VM_PARAM_VECTOR_LIST, 0, 0, {0, 0, 0, 0, 0}, nullptr,
                  "precompute DEPTH, x, y, z: cache the bounds of the first 2^DEPTH cells for those coordinates"},
};

}  // namespace

VERMEER_PRIMITIVE_PLUGIN(Parametric, "parametric", "a surface given by three functions of (u, v)", kParams)
