/// @plugin isosurface
/// The surface where a user function equals a threshold (POV-Ray 3.7
/// documentation, "Isosurface Object"):
/// `isosurface { function { F(x,y,z) } [contained_by { box {A, B} | sphere {C, R} }]
///   [threshold T] [accuracy A] [max_gradient G] [open] [max_trace N | all_intersections] }`.
///
/// | parameter           | type        | default          | meaning                                          |
/// |---------------------|-------------|------------------|--------------------------------------------------|
/// | function            | function    | required         | F; the solid is where F < threshold              |
/// | contained_by_box    | vector list | box {-1, 1}      | `contained_by { box { A, B } }`                  |
/// | contained_by_sphere | vector list | none             | `contained_by { sphere { C, R } }`               |
/// | threshold           | float       | 0                | the level of F that is the surface               |
/// | accuracy            | float       | 0.001            | the root search stops at intervals this short    |
/// | max_gradient        | float       | 1.1              | a bound on |grad F|, which makes the search safe  |
/// | open                | bool        | off              | no surface where the container cuts the solid    |
/// | max_trace           | int         | 1                | function roots found per ray (CSG sees these)    |
/// | all_intersections   | bool        | off              | every root                                       |
///
/// The root search is POV-Ray's (isosurf.cpp, R. Suzuki's method 2): an
/// interval [t1, t2] of the ray may hold a root only if
/// g(t1) + g(t2) < max_gradient * |d| * (t2 - t1), where g is F - threshold
/// signed to be positive at the start; such an interval is halved, nearer
/// half first, down to `accuracy`. The bracket found is then bisected to
/// the root (POV-Ray stops at the bracket's far end), so the hit lies on
/// the surface and a spawned ray starts on the right side of it. Normals
/// are POV-Ray's forward differences of F with step `accuracy`; on the
/// container's surface, the container's normal.
///
/// Inside (POV-Ray's Inside): in the container and F - threshold <= 0.
#include "support/function_container.hpp"
#include "support/hit_list.hpp"

#include <vermeer/float_error.hpp>
#include <vermeer/function.hpp>
#include <vermeer/plugin.hpp>

#include <cmath>

namespace {

using namespace vermeer;
using plugin_support::HitList;

class Isosurface final : public Primitive {
 public:
  explicit Isosurface(const ParameterMap& p)
      : function_(p.get_function("function")),
        threshold_(p.get_float("threshold")),
        accuracy_(p.get_float("accuracy")),
        max_gradient_(p.get_float("max_gradient")),
        open_(p.get_bool("open")) {
    if (!function_ || function_->arity() != 3)
      throw ParameterError("the isosurface function must take three parameters (x, y, z)", p.where("function"));
    if (!(accuracy_ > 0)) throw ParameterError("isosurface accuracy must be positive", p.where("accuracy"));
    if (!(max_gradient_ > 0)) throw ParameterError("isosurface max_gradient must be positive", p.where("max_gradient"));
    const int max_trace = p.get_int("max_trace");
    if (max_trace < 1) throw ParameterError("isosurface max_trace must be at least 1", p.where("max_trace"));
    max_roots_ = p.get_bool("all_intersections") ? kMaxRoots : std::min(max_trace, kMaxRoots);
    container_ = plugin_support::FunctionContainer::from(p, "isosurface");
    extent_ = container_.extent();
  }

  Bounds3 bounds() const override {
    const Vec3 pad{gamma_bound(4) * extent_};
    return {container_.lower - pad, container_.upper + pad};
  }

  bool intersect(const Ray& ray, double t_min, double t_max, SurfaceHit& hit) const noexcept override {
    HitList<2> hits;
    solve(ray, t_min, t_max, 1, hits);
    return hits.first(hit);
  }
  void all_hits(const Ray& ray, double t_min, double t_max, HitSink& sink) const noexcept override {
    HitList<kMaxRoots + 2> hits;
    solve(ray, t_min, t_max, max_roots_, hits);
    hits.emit(sink);
  }

  bool inside(const Vec3& p) const noexcept override {
    if (!container_.contains(p)) return false;
    return g(p) <= 0;
  }

 private:
  static constexpr int kMaxRoots = 32;

  double g(const Vec3& p) const noexcept { return (*function_)(p.x, p.y, p.z) - threshold_; }

  /// POV-Ray's interval test, nearer half first: the first sub-interval
  /// narrower than accuracy whose far end has s * g < 0 (a sign change
  /// from the start), as its ends.
  bool find_root(const Ray& ray, double s, double ta, double ga, double tb, double gb, double slope, int depth,
                 double& lo, double& hi) const noexcept {
    const double width = tb - ta;
    if (width < accuracy_ || depth > 60) {
      if (gb < 0) { lo = ta; hi = tb; return true; }
      return false;
    }
    if (!(ga + gb - slope * width < 0)) return false;
    const double tm = ta + 0.5 * width;
    const double gm = s * g(ray.origin + tm * ray.direction);
    return find_root(ray, s, ta, ga, tm, gm, slope, depth + 1, lo, hi) ||
           find_root(ray, s, tm, gm, tb, gb, slope, depth + 1, lo, hi);
  }

  template <int N>
  void solve(const Ray& ray, double t_min, double t_max, int max_roots, HitList<N>& out) const noexcept {
    const Vec3& d = ray.direction;
    const double dlen = glm::length(d);
    if (!(dlen > 0)) return;
    double t0, t1;
    Vec3 n0{0}, n1{0};
    if (!container_.clip(ray, t0, t1, n0, n1)) return;
    const double scale = extent_ + glm::length(ray.origin);
    const double t_error = gamma_bound(16) * scale / dlen;
    // The container's surface where it cuts the solid.
    const double from = std::max(t0, t_min + t_error), to = std::min(t1, t_max);
    if (!(from < to)) return;
    if (!open_ && t0 > t_min + t_error && t0 < t_max) {
      const Vec3 p = ray.origin + t0 * d;
      if (g(p) < 0) out.insert(container_hit(t0, p, n0), true);
    }
    // Function roots, each search starting where the last ended with the sign flipped.
    const double slope = max_gradient_ * dlen;
    double ta = from;
    double ga = g(ray.origin + ta * d);
    double s = ga < 0 ? -1.0 : 1.0;
    int found = 0;
    while (found < max_roots && to - ta >= accuracy_) {
      const double gb = s * g(ray.origin + to * d);
      double lo, hi;
      if (!find_root(ray, s, ta, s * ga, to, gb, slope, 0, lo, hi)) break;
      // Bisect the bracket to the root: s * g(lo) >= 0 > s * g(hi).
      for (int i = 0; i < 80 && hi - lo > 2 * gamma_bound(2) * std::abs(hi); ++i) {
        const double mid = 0.5 * (lo + hi);
        if (s * g(ray.origin + mid * d) < 0) hi = mid;
        else lo = mid;
      }
      const double t = hi;
      if (t > t_min + t_error && t < t_max) {
        SurfaceHit h;
        h.t = t;
        h.point = ray.origin + t * d;
        h.point_error = Vec3{(hi - lo) * dlen + gamma_bound(16) * scale};
        h.normal = normal(h.point);
        out.insert(h, s > 0);  // g went from positive (outside) to negative
        ++found;
      }
      // Step past the root as POV-Ray does (accuracy), with the sign flipped.
      ta = hi + accuracy_;
      s = -s;
      ga = g(ray.origin + ta * d);
      if (s * ga < 0) {
        // Already across again within the step: a root in (hi, ta).
        s = -s;
      }
    }
    if (!open_ && t1 < t_max && t1 > t_min + t_error) {
      const Vec3 p = ray.origin + t1 * d;
      if (g(p) < 0) out.insert(container_hit(t1, p, n1), false);
    }
  }

  /// A hit on the container's surface, the point put back onto it (a
  /// sphere's radius, a box's face), so its error is the surface's own and
  /// not the ray origin's.
  SurfaceHit container_hit(double t, const Vec3& p, const Vec3& n) const noexcept {
    SurfaceHit h;
    h.t = t;
    h.normal = n;
    if (container_.sphere) {
      const Vec3 v = p - container_.center;
      const double len = glm::length(v);
      h.point = len > 0 ? container_.center + v * (container_.radius / len) : p;
      h.point_error = gamma_bound(8) * (glm::abs(container_.center) + Vec3{container_.radius});
    } else {
      h.point = p;
      for (int a = 0; a < 3; ++a)
        if (n[a] != 0) h.point[a] = n[a] < 0 ? container_.lower[a] : container_.upper[a];
      h.point_error = gamma_bound(4) * glm::abs(h.point);
      for (int a = 0; a < 3; ++a)
        if (n[a] != 0) h.point_error[a] = 0;
    }
    return h;
  }

  /// POV-Ray's normal: forward differences of F with step `accuracy`.
  Vec3 normal(const Vec3& p) const noexcept {
    const double f = (*function_)(p.x, p.y, p.z);
    Vec3 n{(*function_)(p.x + accuracy_, p.y, p.z) - f, (*function_)(p.x, p.y + accuracy_, p.z) - f,
           (*function_)(p.x, p.y, p.z + accuracy_) - f};
    if (n == Vec3{0}) n = Vec3{1, 0, 0};
    return n;
  }

  FunctionRef function_;
  double threshold_, accuracy_, max_gradient_;
  bool open_;
  int max_roots_ = 1;
  plugin_support::FunctionContainer container_;
  double extent_ = 0;
};

const vm_param_decl kParams[] = {
    vm_param_decl{"function", VM_PARAM_FUNCTION, 0, 1, {0, 0, 0, 0, 0}, nullptr,
                  "F(x, y, z); the solid is where F < threshold"},
    plugin_support::kContainedByBox,
    plugin_support::kContainedBySphere,
    with_default("threshold", 0.0, "the level of F that is the surface"),
    with_default("accuracy", 0.001, "the root search stops at intervals this short"),
    with_default("max_gradient", 1.1, "a bound on the gradient of F along the ray"),
    flag("open", "no surface where the container cuts the solid"),
    with_default("max_trace", 1.0, "function roots found per ray (CSG sees these)", VM_PARAM_INT),
    flag("all_intersections", "find every root along the ray"),
};

}  // namespace

VERMEER_PRIMITIVE_PLUGIN(Isosurface, "isosurface", "the surface where a user function equals a threshold", kParams)
