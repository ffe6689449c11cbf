/// @plugin julia_fractal
/// A 3D slice of a 4D Julia set (POV-Ray 3.7 documentation, "Julia Fractal"):
/// `julia_fractal { <x, y, z, t> [quaternion | hypercomplex] [sqr | cube | reciprocal | exp | ln | sin |
///   asin | cos | acos | tan | atan | sinh | asinh | cosh | acosh | tanh | atanh]
///   [max_iteration N] [precision P] [slice <a, b, c, d>, D] }`.
///
/// | parameter      | type   | placement    | default      | meaning                                        |
/// |----------------|--------|--------------|--------------|------------------------------------------------|
/// | parameter      | colour | positional 1 | required     | the Julia parameter c, a 4-vector <x, y, z, t> |
/// | slice_distance | float  | positional 2 | 0            | D of `slice <a, b, c, d>, D`                    |
/// | quaternion     | bool   | named        | on           | the quaternion algebra                         |
/// | hypercomplex   | bool   | named        | off          | the (commutative) hypercomplex algebra         |
/// | sqr, cube, ... | bool   | named        | sqr          | the function f in z <- f(z) + c                |
/// | max_iteration  | float  | named        | 20           | steps before a point counts as inside          |
/// | precision      | float  | named        | 20           | the march's smallest step is 1 / precision     |
/// | slice          | colour | named        | <0, 0, 0, 1> | normal of the hyperplane 3-space is cut from   |
///
/// Of several algebras or functions, the last written wins (POV-Ray reads
/// them in order). Quaternions take only sqr and cube. POV-Ray's
/// `pwr(X, Y)` is not provided (the language cannot read it yet).
///
/// The intersection is POV-Ray's (Fractal::All_Intersections): the ray,
/// its direction made unit in object space, is marched through the
/// bounding sphere in steps of at least 1 / precision (longer where the
/// distance estimate allows), and where the inside test changes between
/// two samples the crossing is bisected down to 1e-7. The hit point is
/// the bracket's inside end, as in POV-Ray, and its error box is the
/// bracket (and the rounding of the march's sums), so spawned rays leave
/// from outside the bracket. A ray whose start is inside steps 2e-7 first
/// (POV-Ray's "light ray starting inside"). Unlike POV-Ray, the depths of
/// the second and later crossings (which only CSG sees) are those of the
/// points sampled, and the march's last step ends on the bounding sphere
/// instead of stopping short of it (POV-Ray loses a crossing there). Normals are the gradient of |z_n|^2 along the orbit
/// (Normal_Calc_*); the iterations and estimates are in support/julia_algebra.hpp.
///
/// Inside: the orbit of the point stays within the exit value for
/// max_iteration steps.
#include "support/first_hit.hpp"
#include "support/julia_algebra.hpp"

#include <vermeer/float_error.hpp>
#include <vermeer/plugin.hpp>

#include <cmath>
#include <string>
#include <vector>

namespace {

using namespace vermeer;
namespace julia = plugin_support::julia;

constexpr const char* kFunctionNames[] = {"sqr",  "cube", "reciprocal", "exp",  "ln",    "sin",  "asin", "cos",  "acos",
                                          "tan",  "atan", "sinh",       "asinh", "cosh", "acosh", "tanh", "atanh"};
constexpr int kFunctionCount = sizeof(kFunctionNames) / sizeof(kFunctionNames[0]);

bool later(const SourceLocation& a, const SourceLocation& b) {
  return a.line != b.line ? a.line > b.line : a.column > b.column;
}

class JuliaFractal final : public Primitive {
 public:
  explicit JuliaFractal(const ParameterMap& p) {
    const Color5 c = p.get_color("parameter");
    spec_.c[0] = c.red, spec_.c[1] = c.green, spec_.c[2] = c.blue, spec_.c[3] = c.filter;
    // The algebra and the function: the last written of each.
    SourceLocation algebra_at;
    if (p.get_bool("hypercomplex")) spec_.algebra = julia::Algebra::Hypercomplex, algebra_at = p.where("hypercomplex");
    if (p.get_bool("quaternion") && p.given("quaternion") &&
        (!algebra_at.known() || later(p.where("quaternion"), algebra_at)))
      spec_.algebra = julia::Algebra::Quaternion;
    SourceLocation function_at;
    std::string function_name = "sqr";
    for (int i = 0; i < kFunctionCount; ++i) {
      if (!p.get_bool(kFunctionNames[i])) continue;
      const SourceLocation at = p.where(kFunctionNames[i]);
      if (function_at.known() && !later(at, function_at)) continue;
      function_at = at;
      function_name = kFunctionNames[i];
      spec_.function = static_cast<julia::Function>(i);
    }
    if (spec_.algebra == julia::Algebra::Quaternion && spec_.function != julia::Function::Sqr &&
        spec_.function != julia::Function::Cube)
      throw ParameterError("julia_fractal: quaternions take only 'sqr' and 'cube', not '" + function_name + "'",
                           function_at);

    // POV-Ray's Parse_Julia_Fractal: the count floored, at least 1; the
    // precision at least 1; the slice normalised (its distance is not).
    const double iterations = std::floor(p.get_float("max_iteration"));
    if (!std::isfinite(iterations) || iterations > 1e6)
      throw ParameterError("julia_fractal: max_iteration is too large", p.where("max_iteration"));
    spec_.iterations = iterations < 1 ? 1 : static_cast<int>(iterations);
    double precision = p.get_float("precision");
    if (!(precision >= 1.0)) precision = 1.0;
    spec_.step = 1.0 / precision;
    const Color5 s = p.get_color("slice");
    double slice[4] = {s.red, s.green, s.blue, s.filter};
    const double length2 = slice[0] * slice[0] + slice[1] * slice[1] + slice[2] * slice[2] + slice[3] * slice[3];
    constexpr double kEpsilon = 1e-10;  // POV-Ray's EPSILON
    if (std::fabs(length2) < kEpsilon) throw ParameterError("julia_fractal: the slice vector is zero", p.where("slice"));
    if (std::fabs(slice[3]) < kEpsilon)
      throw ParameterError("julia_fractal: the slice vector's t component is zero", p.where("slice"));
    for (int k = 0; k < 4; ++k) spec_.slice[k] = slice[k] / std::sqrt(length2);
    spec_.slice_distance = p.get_float("slice_distance");
    julia::set_bounds(spec_);
  }

  Bounds3 bounds() const override {
    const double r = spec_.radius * (1 + gamma_bound(2));
    return {Vec3{-r}, Vec3{r}};
  }

  bool intersect(const Ray& ray, double t_min, double t_max, SurfaceHit& hit) const noexcept override {
    plugin_support::FirstHit first(hit);
    march(ray, t_min, t_max, first);
    return first.found();
  }

  void all_hits(const Ray& ray, double t_min, double t_max, HitSink& sink) const noexcept override {
    march(ray, t_min, t_max, sink);
  }

  bool inside(const Vec3& point) const noexcept override {
    const double p[3] = {point.x, point.y, point.z};
    return julia::iterate(spec_, p, orbit());
  }

 private:
  /// The orbit's storage: one per thread, grown once (nothing allocates
  /// per ray).
  julia::Orbit orbit() const noexcept {
    thread_local std::vector<double> storage;
    const std::size_t need = 4 * static_cast<std::size_t>(spec_.iterations + 1);
    if (storage.size() < need) storage.resize(need);  // out of memory here ends the process (noexcept)
    const std::size_t n = spec_.iterations + 1;
    return julia::Orbit{{storage.data(), storage.data() + n, storage.data() + 2 * n, storage.data() + 3 * n}};
  }

  /// Every crossing in increasing t (Fractal::All_Intersections), handed to
  /// the sink while it accepts them and t is in (t_min, t_max).
  void march(const Ray& ray, double t_min, double t_max, HitSink& sink) const noexcept {
    const double length2 = glm::dot(ray.direction, ray.direction);
    if (!(length2 > 0)) return;
    const double length = std::sqrt(length2);
    const Vec3 dir = ray.direction / length;
    const double d[3] = {dir.x, dir.y, dir.z};
    const Vec3& o = ray.origin;
    // The bounding sphere (Sphere::Intersect with POV-Ray's EPSILON).
    constexpr double kEpsilon = 1e-10;
    const double r2 = spec_.radius * spec_.radius, oc2 = glm::dot(o, o), closest = -glm::dot(o, dir);
    if (oc2 >= r2 && closest < kEpsilon) return;
    const double half2 = r2 - oc2 + closest * closest;
    if (!(half2 > kEpsilon)) return;
    const double half = std::sqrt(half2);
    double depth = closest - half;
    const double depth_max = std::min(closest + half, t_max * length);
    const double tol = julia::kMarchTolerance;
    if (depth_max < tol) return;
    if (depth < tol) depth = tol;

    const julia::Orbit orbit = this->orbit();
    int sums = 1;  // additions along the ray so far, for the rounding bound of the points
    Vec3 next = o + depth * dir;
    double dist = 0;
    bool current = julia::estimate(spec_, &next.x, d, orbit, dist);
    if (current) {
      next += 2.0 * tol * dir;
      depth += 2.0 * tol;
      ++sums;
      if (depth > depth_max) return;
      current = julia::estimate(spec_, &next.x, d, orbit, dist);
    }
    double next_depth = depth;  // the depth of `next`
    while (next_depth < depth_max) {
      Vec3 ipoint;
      double idepth;
      bool crossed;
      double dist_next = 0;
      for (;;) {
        if (!(dist >= spec_.step)) dist = spec_.step;
        // The last step ends on the bounding sphere (POV-Ray stops short of
        // it and loses a crossing in that step: the far side of a set the
        // sphere touches).
        if (next_depth >= depth_max) return;
        if (next_depth + dist > depth_max) dist = depth_max - next_depth;
        next_depth += dist;
        ipoint = next;
        idepth = next_depth - dist;
        next += dist * dir;
        ++sums;
        crossed = julia::estimate(spec_, &next.x, d, orbit, dist_next);
        if (crossed != current) break;
        dist = dist_next;
      }
      // Bisect between ipoint (on the `current` side) and next.
      bool last = false;
      while (dist > tol) {
        dist *= 0.5;
        const Vec3 mid = ipoint + dist * dir;
        last = julia::iterate(spec_, &mid.x, orbit);
        if (last == current) {
          ipoint = mid;
          idepth += dist;
          ++sums;
          if (idepth > depth_max) return;
        }
      }
      // The hit is the bracket's inside end; the orbit there gives the normal.
      if (!current) {
        ipoint += dist * dir;
        idepth += dist;
        ++sums;
        julia::iterate(spec_, &ipoint.x, orbit);
      } else if (last != current) {
        julia::iterate(spec_, &ipoint.x, orbit);
      }
      const double t = idepth / length;
      if (t > t_min && t < t_max) {
        double n[3];
        julia::normal(spec_, spec_.iterations, orbit, n);
        SurfaceHit h;
        h.t = t;
        h.point = ipoint;
        // The crossing lies within `dist` of the point along the ray; the
        // point itself carries the rounding of the sums that made it.
        h.point_error = dist * glm::abs(dir) + gamma_bound(2 * sums + 4) * (glm::abs(o) + depth_max * glm::abs(dir));
        h.normal = Vec3{n[0], n[1], n[2]};
        if (!(glm::dot(h.normal, h.normal) > 0) || !std::isfinite(h.normal.x + h.normal.y + h.normal.z))
          h.normal = current ? dir : -dir;
        if (!sink.add(h, !current)) return;
      }
      ipoint = next;
      dist = dist_next;
      current = crossed;
    }
  }

  julia::Spec spec_;
};

const vm_param_decl kParams[] = {
    required("parameter", VM_PARAM_COLOR, "the Julia parameter c, a 4-vector <x, y, z, t>", Positional),
    with_default("slice_distance", 0.0, "D in 'slice <a, b, c, d>, D': the slice hyperplane's distance from the origin",
                 VM_PARAM_FLOAT, Positional),
    flag("quaternion", "the quaternion algebra (the default)"),
    flag("hypercomplex", "the commutative hypercomplex algebra"),
    flag("sqr", "f(z) = z^2 (the default)"),
    flag("cube", "f(z) = z^3 (POV-Ray 3.7's hypercomplex cube iterates z^2)"),
    flag("reciprocal", "f(z) = 1/z (hypercomplex)"),
    flag("exp", "f(z) = exp(z) (hypercomplex)"),
    flag("ln", "f(z) = ln(z) (hypercomplex)"),
    flag("sin", "f(z) = sin(z) (hypercomplex)"),
    flag("asin", "f(z) = asin(z) (hypercomplex)"),
    flag("cos", "f(z) = cos(z) (hypercomplex)"),
    flag("acos", "f(z) = acos(z) (hypercomplex)"),
    flag("tan", "f(z) = tan(z) (hypercomplex)"),
    flag("atan", "f(z) = atan(z) (hypercomplex)"),
    flag("sinh", "f(z) = sinh(z) (hypercomplex)"),
    flag("asinh", "f(z) = asinh(z) (hypercomplex)"),
    flag("cosh", "f(z) = cosh(z) (hypercomplex)"),
    flag("acosh", "f(z) = acosh(z) (hypercomplex)"),
    flag("tanh", "f(z) = tanh(z) (hypercomplex)"),
    flag("atanh", "f(z) = atanh(z) (hypercomplex)"),
    with_default("max_iteration", 20.0, "iterations after which a point counts as inside (floored, at least 1)"),
    with_default("precision", 20.0, "the march's smallest step is 1 / precision (at least 1)"),
    with_default("slice", Color5{0, 0, 0, 1, 0}, "normal <a, b, c, d> of the hyperplane 3-space is cut from"),
};

}  // namespace

VERMEER_PRIMITIVE_PLUGIN(JuliaFractal, "julia_fractal", "a 3D slice of a quaternion or hypercomplex Julia set", kParams)
