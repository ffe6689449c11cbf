// Every primitive plugin against the same five questions (issue #5's "Done
// when": hits, misses, inside, normals, grazing rays), each on a simple
// configuration whose answers are known in closed form: where a ray hits
// and with which outward normal, which rays miss, which points are inside,
// and what rays that graze the surface do (1e-6 outside a silhouette or a
// face: nothing; 1e-3 inside it: a hit where the geometry says; exactly
// tangent: a finite hit or nothing). A primitive plugin without a case here
// fails the first test, so a new primitive comes with its answers. The
// primitives' own tests go deeper (roots against references, CSG senses,
// spawned rays, parameters); this is the matrix that shows none is skipped.
#include "primitive_test_support.hpp"

#include <vermeer/function.hpp>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace vermeer {
namespace {

using test::param;
using test::primitive;
using C = FunctionOpCode;

enum class Expect { Hit, Miss, Either };

struct Probe {
  Ray ray;
  Expect expect;
  std::optional<Vec3> point;   ///< where it hits (Hit)
  std::optional<Vec3> normal;  ///< the outward unit normal there (Hit)
};

struct Case {
  std::string name;  ///< the plugin's keyword, then what is tested
  std::string keyword;
  std::function<std::vector<Parameter>()> parameters;
  double tolerance = 1e-9;     ///< on hit points
  double normal_cosine = 0.9999;  ///< the least cosine between the hit's normal and the expected one
  bool two_sided = false;      ///< a surface without an inside: the normal's sign is the winding's
  std::vector<Probe> probes;   ///< hits, misses and grazing rays
  std::vector<Vec3> inside, outside;
};

Vec3 unit(Vec3 v) { return glm::normalize(v); }

Probe hit(Vec3 origin, Vec3 direction, Vec3 point, std::optional<Vec3> normal = std::nullopt) {
  return {Ray{origin, unit(direction)}, Expect::Hit, point, normal ? std::optional<Vec3>(unit(*normal)) : std::nullopt};
}
Probe miss(Vec3 origin, Vec3 direction) { return {Ray{origin, unit(direction)}, Expect::Miss, std::nullopt, std::nullopt}; }
Probe either(Vec3 origin, Vec3 direction) {
  return {Ray{origin, unit(direction)}, Expect::Either, std::nullopt, std::nullopt};
}

/// Rays along `direction` past a silhouette: through `tangent` (where the
/// surface's outward normal is `outward`, perpendicular to the ray), 1e-6
/// further out, and 1e-3 further in, which hits at `inner_hit` (when given).
std::vector<Probe> graze(Vec3 tangent, Vec3 outward, Vec3 direction, std::optional<Vec3> inner_hit) {
  const Vec3 d = unit(direction), out = unit(outward);
  Probe inner{Ray{tangent - 1e-3 * out - 5.0 * d, d}, Expect::Hit, inner_hit, std::nullopt};
  return {miss(tangent + 1e-6 * out - 5.0 * d, d), inner, either(tangent - 5.0 * d, d)};
}

/// A ray at a small angle to a flat face that crosses it at `point`, and
/// the parallel rays in the face's plane (tangent) and 1e-6 outside it.
std::vector<Probe> skim(Vec3 point, Vec3 outward, Vec3 along, double angle = 1e-3) {
  const Vec3 n = unit(outward), a = unit(along);
  const Vec3 d = unit(a - angle * n);
  return {hit(point - 0.5 * d, d, point, n), miss(point + 1e-6 * n - 0.5 * a, a), either(point - 0.5 * a, a)};
}

/// The unit sphere's standard questions (for the primitives that can be it).
void unit_sphere(Case& c) {
  const double inner = 1.0 - 1e-3;
  c.probes = {hit({0, 0, -5}, {0, 0, 1}, {0, 0, -1}, Vec3{0, 0, -1}), hit({0, 0, 0}, {0, 1, 0}, {0, 1, 0}, Vec3{0, 1, 0}),
              hit({3, 0, 0}, {-1, 0, 0}, {1, 0, 0}, Vec3{1, 0, 0}), miss({0, 1.01, -5}, {0, 0, 1}),
              miss({0, 0, -5}, {0, 0, -1})};
  for (const Probe& p : graze({0, 1, 0}, {0, 1, 0}, {0, 0, 1}, Vec3{0, inner, -std::sqrt(1 - inner * inner)}))
    c.probes.push_back(p);
  c.inside = {{0, 0, 0}, {0.5, 0.5, 0.5}, {0, -0.99, 0}};
  c.outside = {{0, 1.01, 0}, {0.6, 0.6, 0.6}, {2, 0, 0}};
}

FunctionRef program(std::vector<FunctionOp> code, std::vector<double> constants = {}) {
  auto f = std::make_shared<Function>();
  f->parameters = {"x", "y", "z"};
  f->code = std::move(code);
  f->constants = std::move(constants);
  return f;
}

/// The language's entry for one component block: <n>, its n values, then
/// an identity transformation as four vectors.
void component(VectorList& list, std::vector<Vec3> values) {
  list.push_back(Vec3{static_cast<double>(values.size())});
  for (const Vec3& v : values) list.push_back(v);
  for (int k = 0; k < 4; ++k) list.push_back(Vec3{k == 0, k == 1, k == 2});
}

/// The octahedron |x| + |y| + |z| = 1 as triangles wound outward.
std::vector<std::array<Vec3, 3>> octahedron() {
  std::vector<std::array<Vec3, 3>> faces;
  for (int sx : {-1, 1})
    for (int sy : {-1, 1})
      for (int sz : {-1, 1}) {
        const Vec3 a{double(sx), 0, 0}, b{0, double(sy), 0}, c{0, 0, double(sz)};
        if (sx * sy * sz > 0) faces.push_back({a, b, c});
        else faces.push_back({a, c, b});
      }
  return faces;
}

/// The octahedron's questions (mesh and mesh2): a face hit, an edge grazed.
void octahedron_questions(Case& c) {
  const double e = 1e-3 / std::sqrt(2.0);
  c.probes = {hit({0.1, 0.2, -5}, {0, 0, 1}, {0.1, 0.2, -0.7}, Vec3{1, 1, -1}), miss({0.6, 0.6, -5}, {0, 0, 1}),
              miss({0, 0, -5}, {0, 0, -1})};
  for (const Probe& p : graze({0.5, 0.5, 0}, {1, 1, 0}, {0, 0, 1}, Vec3{0.5 - e, 0.5 - e, -2 * e})) c.probes.push_back(p);
  c.inside = {{0, 0, 0}, {0.2, 0.2, 0.2}, {-0.3, 0.1, -0.4}};
  c.outside = {{0.5, 0.5, 0.5}, {0, 0, 1.5}, {-0.9, -0.2, 0.1}};
}

/// The sphere x^2 + y^2 + z^2 = 1 in POV-Ray's coefficient order for
/// `count` coefficients of a polynomial of `order` (zero leading terms).
VectorList sphere_coefficients(int order) {
  // Terms in POV-Ray's order: x^i y^j z^k, i descending, then j, then k,
  // over i + j + k <= order.
  VectorList coefficients;
  for (int i = order; i >= 0; --i)
    for (int j = order - i; j >= 0; --j)
      for (int k = order - i - j; k >= 0; --k) {
        const bool square = (i == 2 && j == 0 && k == 0) || (i == 0 && j == 2 && k == 0) || (i == 0 && j == 0 && k == 2);
        const bool constant = i == 0 && j == 0 && k == 0;
        coefficients.push_back(Vec3{square ? 1.0 : constant ? -1.0 : 0.0});
      }
  return coefficients;
}

std::vector<Case> cases() {
  std::vector<Case> all;
  auto add = [&](Case c) { all.push_back(std::move(c)); };

  {
    Case c{"sphere (the unit sphere)", "sphere", [] { return std::vector<Parameter>{param("center", Vec3{0}), param("radius", 1.0)}; }};
    unit_sphere(c);
    add(c);
  }
  {
    Case c{"box {-1, 1}", "box",
           [] { return std::vector<Parameter>{param("corner1", Vec3{-1}), param("corner2", Vec3{1})}; }};
    c.probes = {hit({0.3, 0.2, -5}, {0, 0, 1}, {0.3, 0.2, -1}, Vec3{0, 0, -1}), hit({0, 0, 0}, {1, 0, 0}, {1, 0, 0}, Vec3{1, 0, 0}),
                hit({0.2, 5, -0.4}, {0, -1, 0}, {0.2, 1, -0.4}, Vec3{0, 1, 0}), miss({0, 1.2, -5}, {0, 0, 1}),
                miss({1.5, 0, -5}, {0, 0, 1})};
    for (const Probe& p : graze({0.3, 1, 0}, {0, 1, 0}, {0, 0, 1}, Vec3{0.3, 1 - 1e-3, -1})) c.probes.push_back(p);
    // Along an edge: through it, or just outside both faces.
    c.probes.push_back(either({1, 1, -5}, {0, 0, 1}));
    c.probes.push_back(miss({1 + 1e-6, 1 + 1e-6, -5}, {0, 0, 1}));
    c.inside = {{0, 0, 0}, {0.99, -0.99, 0.5}};
    c.outside = {{1.01, 0, 0}, {0, 0, -1.5}};
    add(c);
  }
  {
    Case c{"plane { y, 0 }", "plane", [] { return std::vector<Parameter>{param("normal", Vec3{0, 1, 0}), param("distance", 0.0)}; }};
    c.probes = {hit({0.3, 5, 0.2}, {0, -1, 0}, {0.3, 0, 0.2}, Vec3{0, 1, 0}), hit({1, -5, 2}, {0, 1, 0}, {1, 0, 2}, Vec3{0, 1, 0}),
                miss({0, 5, 0}, {0, 1, 0}), miss({0, 5, 0}, {1, 0, 0})};
    for (const Probe& p : skim({0.4, 0, -0.7}, {0, 1, 0}, {0, 0, 1})) c.probes.push_back(p);
    c.inside = {{0, -1, 0}, {1e3, -1e-3, -1e3}};
    c.outside = {{0, 1, 0}, {-1e3, 1e-3, 1e3}};
    add(c);
  }
  {
    Case c{"cylinder from y = -1 to 1, radius 1", "cylinder", [] {
             return std::vector<Parameter>{param("base", Vec3{0, -1, 0}), param("cap", Vec3{0, 1, 0}), param("radius", 1.0)};
           }};
    const double inner = 1 - 1e-3;
    c.probes = {hit({0, 0, -5}, {0, 0, 1}, {0, 0, -1}, Vec3{0, 0, -1}), hit({0.3, 5, 0.2}, {0, -1, 0}, {0.3, 1, 0.2}, Vec3{0, 1, 0}),
                hit({0, 0, 0}, {0, -1, 0}, {0, -1, 0}, Vec3{0, -1, 0}), miss({0, 1.5, -5}, {0, 0, 1}), miss({1.01, 0, -5}, {0, 0, 1})};
    for (const Probe& p : graze({1, 0, 0}, {1, 0, 0}, {0, 0, 1}, Vec3{inner, 0, -std::sqrt(1 - inner * inner)})) c.probes.push_back(p);
    for (const Probe& p : graze({0.5, 1, 0}, {0, 1, 0}, {0, 0, 1}, std::nullopt)) c.probes.push_back(p);  // along the cap
    c.inside = {{0, 0, 0}, {0.7, 0.9, 0.7}};
    c.outside = {{0, 1.1, 0}, {0.8, 0, 0.8}};
    add(c);
  }
  {
    // Radius 0.75 - 0.25 y: 0.75 at y = 0, where the side's outward normal
    // leans up by atan(0.25) (the slope of the radius).
    Case c{"cone from radius 1 at y = -1 to 0.5 at y = 1", "cone", [] {
             return std::vector<Parameter>{param("base", Vec3{0, -1, 0}), param("base_radius", 1.0), param("cap", Vec3{0, 1, 0}),
                                           param("cap_radius", 0.5)};
           }};
    const double r = 0.75, inner = r - 1e-3;
    c.probes = {hit({0, 0, -5}, {0, 0, 1}, {0, 0, -r}, Vec3{0, 0.25, -1}), hit({0.2, 5, 0}, {0, -1, 0}, {0.2, 1, 0}, Vec3{0, 1, 0}),
                hit({0.2, -5, 0}, {0, 1, 0}, {0.2, -1, 0}, Vec3{0, -1, 0}), miss({0.8, 0, -5}, {0, 0, 1}),
                miss({0, 1.2, -5}, {0, 0, 1})};
    for (const Probe& p : graze({r, 0, 0}, {1, 0, 0}, {0, 0, 1}, Vec3{inner, 0, -std::sqrt(r * r - inner * inner)}))
      c.probes.push_back(p);
    c.inside = {{0, 0, 0}, {0.9, -0.9, 0}};
    c.outside = {{0.8, 0, 0}, {0.55, 0.9, 0}};
    add(c);
  }
  {
    Case c{"torus { 1, 0.25 }", "torus", [] { return std::vector<Parameter>{param("major", 1.0), param("minor", 0.25)}; }};
    const double r = 0.25, inner = r - 1e-3;
    c.probes = {hit({0, 0, -5}, {0, 0, 1}, {0, 0, -1.25}, Vec3{0, 0, -1}), hit({0, 0, 0}, {1, 0, 0}, {0.75, 0, 0}, Vec3{-1, 0, 0}),
                hit({1, 5, 0}, {0, -1, 0}, {1, r, 0}, Vec3{0, 1, 0}), miss({0, 5, 0}, {0, -1, 0}), miss({0, 0.3, -5}, {0, 0, 1})};
    // Over the top of the tube (tangent at z = -1 and z = 1).
    for (const Probe& p : graze({0, r, -1}, {0, 1, 0}, {0, 0, 1}, Vec3{0, inner, -1 - std::sqrt(r * r - inner * inner)}))
      c.probes.push_back(p);
    c.inside = {{0, 0, -1}, {1.2, 0, 0}, {0, 0.2, 1}};
    c.outside = {{0, 0, 0}, {0, 0, -1.3}, {0, 0.26, 1}};
    add(c);
  }
  {
    Case c{"disc radius 1, hole 0.25, normal y", "disc", [] {
             return std::vector<Parameter>{param("center", Vec3{0}), param("normal", Vec3{0, 1, 0}), param("radius", 1.0),
                                           param("hole_radius", 0.25)};
           }};
    c.probes = {hit({0.5, 5, 0}, {0, -1, 0}, {0.5, 0, 0}, Vec3{0, 1, 0}), hit({0, -5, 0.5}, {0, 1, 0}, {0, 0, 0.5}, Vec3{0, 1, 0}),
                miss({0, 5, 0}, {0, -1, 0}), miss({0.2, 5, 0}, {0, -1, 0}), miss({1.5, 5, 0}, {0, -1, 0}),
                // The rim: just inside it and just outside.
                hit({1 - 1e-9, 5, 0}, {0, -1, 0}, {1 - 1e-9, 0, 0}, Vec3{0, 1, 0}), miss({1 + 1e-6, 5, 0}, {0, -1, 0})};
    for (const Probe& p : skim({0.5, 0, 0.5}, {0, 1, 0}, {1, 0, 0})) c.probes.push_back(p);
    c.inside = {{0, -0.5, 0}, {5, -1e-3, 5}};  // POV-Ray: the side opposite the normal
    c.outside = {{0, 0.5, 0}, {5, 1e-3, 5}};
    add(c);
  }
  const VectorList flat_corners{{-1, 0, -1}, {1, 0, -1}, {0, 0, 1}};
  auto flat_triangle_probes = [](Case& c) {
    c.two_sided = true;
    c.probes = {hit({0, 5, 0}, {0, -1, 0}, {0, 0, 0}, Vec3{0, 1, 0}), hit({0.2, -5, -0.5}, {0, 1, 0}, {0.2, 0, -0.5}, Vec3{0, 1, 0}),
                miss({1, 5, 1}, {0, -1, 0}),
                // The edge z = -1: just inside and just outside.
                hit({0, 5, -1 + 1e-9}, {0, -1, 0}, {0, 0, -1 + 1e-9}, Vec3{0, 1, 0}), miss({0, 5, -1 - 1e-6}, {0, -1, 0})};
    for (const Probe& p : skim({0, 0, -0.2}, {0, 1, 0}, {1, 0, 0})) c.probes.push_back(p);
    c.outside = {{0, 0, 0}, {0, -0.1, 0}, {0, 0.1, 0}};  // no inside (POV-Ray's Inside_Triangle)
  };
  {
    Case c{"triangle in y = 0", "triangle", [flat_corners] {
             return std::vector<Parameter>{param("corner1", flat_corners[0]), param("corner2", flat_corners[1]),
                                           param("corner3", flat_corners[2])};
           }};
    flat_triangle_probes(c);
    add(c);
  }
  {
    Case c{"smooth_triangle in y = 0 with normals y", "smooth_triangle", [flat_corners] {
             return std::vector<Parameter>{param("corner1", flat_corners[0]), param("normal1", Vec3{0, 1, 0}),
                                           param("corner2", flat_corners[1]), param("normal2", Vec3{0, 1, 0}),
                                           param("corner3", flat_corners[2]), param("normal3", Vec3{0, 1, 0})};
           }};
    flat_triangle_probes(c);
    add(c);
  }
  {
    Case c{"polygon: the square [-1, 1]^2 in z = 0", "polygon", [] {
             return std::vector<Parameter>{param("count", 5.0),
                                           param("points", VectorList{{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}, {-1, -1, 0}})};
           }};
    c.two_sided = true;
    c.probes = {hit({0.3, 0.2, -5}, {0, 0, 1}, {0.3, 0.2, 0}, Vec3{0, 0, -1}), miss({1.5, 0, -5}, {0, 0, 1}),
                hit({1 - 1e-9, 0, -5}, {0, 0, 1}, {1 - 1e-9, 0, 0}, Vec3{0, 0, 1}), miss({1 + 1e-6, 0, -5}, {0, 0, 1})};
    for (const Probe& p : skim({0.2, 0.3, 0}, {0, 0, -1}, {1, 0, 0})) c.probes.push_back(p);
    c.outside = {{0, 0, 0}, {0, 0, 0.1}};  // no inside (POV-Ray's Inside_Polygon)
    add(c);
  }
  {
    Case c{"mesh: the octahedron |x| + |y| + |z| = 1 with inside_vector", "mesh", [] {
             VectorList triangles;
             for (const auto& f : octahedron()) component(triangles, {f[0], f[1], f[2]});
             return std::vector<Parameter>{param("component_triangle", triangles), param("inside_vector", Vec3{0.13, 0.27, 1})};
           }};
    octahedron_questions(c);
    add(c);
  }
  {
    Case c{"mesh2: the octahedron with inside_vector", "mesh2", [] {
             VectorList vertices, faces;
             for (const auto& f : octahedron()) {
               const double base = static_cast<double>(vertices.size());
               for (const Vec3& v : f) vertices.push_back(v);
               faces.push_back(Vec3{base, base + 1, base + 2});
             }
             return std::vector<Parameter>{param("vertex_vectors", vertices), param("face_indices", faces),
                                           param("inside_vector", Vec3{0.13, 0.27, 1})};
           }};
    octahedron_questions(c);
    add(c);
  }
  {
    Case c{"superellipsoid <1, 1> (the unit sphere)", "superellipsoid",
           [] { return std::vector<Parameter>{param("exponents", Vec3{1, 1, 0})}; }};
    unit_sphere(c);
    c.tolerance = 1e-6;
    add(c);
  }
  {
    Case c{"quadric x^2 + y^2 + z^2 - 1", "quadric", [] {
             return std::vector<Parameter>{param("square", Vec3{1}), param("mixed", Vec3{0}), param("linear", Vec3{0}),
                                           param("constant", -1.0)};
           }};
    unit_sphere(c);
    add(c);
  }
  for (const auto& [keyword, order] : std::vector<std::pair<std::string, int>>{{"cubic", 3}, {"quartic", 4}}) {
    Case c{keyword + ": the unit sphere with zero leading terms", keyword,
           [order = order] { return std::vector<Parameter>{param("coefficients", sphere_coefficients(order))}; }};
    unit_sphere(c);
    c.tolerance = 1e-8;
    add(c);
  }
  {
    Case c{"poly order 2: the unit sphere", "poly",
           [] { return std::vector<Parameter>{param("order", 2.0), param("coefficients", sphere_coefficients(2))}; }};
    unit_sphere(c);
    c.tolerance = 1e-8;
    add(c);
  }
  {
    // A closed square profile: a thick tube, radii 0.5 to 1, y from -1 to 1.
    Case c{"lathe: a thick tube (linear_spline)", "lathe", [] {
             return std::vector<Parameter>{param("count", 5.0),
                                           param("points", VectorList{{0.5, -1, 0}, {1, -1, 0}, {1, 1, 0}, {0.5, 1, 0}, {0.5, -1, 0}}),
                                           param("linear_spline", true)};
           }};
    const double inner = 1 - 1e-3;
    c.probes = {hit({0, 0, -5}, {0, 0, 1}, {0, 0, -1}, Vec3{0, 0, -1}), hit({0, 0, 0}, {1, 0, 0}, {0.5, 0, 0}, Vec3{-1, 0, 0}),
                hit({0.75, 5, 0}, {0, -1, 0}, {0.75, 1, 0}, Vec3{0, 1, 0}), miss({0, 5, 0}, {0, -1, 0}),
                miss({1.1, 0, -5}, {0, 0, 1})};
    for (const Probe& p : graze({1, 0, 0}, {1, 0, 0}, {0, 0, 1}, Vec3{inner, 0, -std::sqrt(1 - inner * inner)})) c.probes.push_back(p);
    c.inside = {{0.75, 0, 0}, {0, 0.5, -0.75}};
    c.outside = {{0, 0, 0}, {1.2, 0, 0}, {0.75, 1.2, 0}};
    add(c);
  }
  {
    Case c{"sor: the cylinder r = 1, y from -1 to 1, with its end discs", "sor", [] {
             return std::vector<Parameter>{param("count", 4.0), param("points", VectorList{{1, -2, 0}, {1, -1, 0}, {1, 1, 0}, {1, 2, 0}})};
           }};
    const double inner = 1 - 1e-3;
    c.probes = {hit({0, 0, -5}, {0, 0, 1}, {0, 0, -1}, Vec3{0, 0, -1}), hit({0.3, 5, 0}, {0, -1, 0}, {0.3, 1, 0}, Vec3{0, 1, 0}),
                miss({0, 1.5, -5}, {0, 0, 1}), miss({1.1, 0, -5}, {0, 0, 1})};
    for (const Probe& p : graze({1, 0, 0}, {1, 0, 0}, {0, 0, 1}, Vec3{inner, 0, -std::sqrt(1 - inner * inner)})) c.probes.push_back(p);
    c.inside = {{0, 0, 0}, {0.9, 0.9, 0}};
    c.outside = {{0, 1.5, 0}, {1.1, 0, 0}};
    add(c);
  }
  {
    Case c{"prism: the square [-1, 1]^2 from y = 0 to 1", "prism", [] {
             return std::vector<Parameter>{param("height1", 0.0), param("height2", 1.0), param("count", 5.0),
                                           param("points", VectorList{{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}, {-1, -1, 0}}),
                                           param("linear_spline", true)};
           }};
    c.probes = {hit({0.3, 5, 0.2}, {0, -1, 0}, {0.3, 1, 0.2}, Vec3{0, 1, 0}), hit({-5, 0.5, 0}, {1, 0, 0}, {-1, 0.5, 0}, Vec3{-1, 0, 0}),
                hit({0, 0.5, 0}, {0, -1, 0}, {0, 0, 0}, Vec3{0, -1, 0}), miss({1.5, 5, 0}, {0, -1, 0}), miss({-5, 1.5, 0}, {1, 0, 0})};
    // Along the top cap: just below it the side at x = -1 is hit.
    for (const Probe& p : graze({0, 1, 0}, {0, 1, 0}, {1, 0, 0}, Vec3{-1, 1 - 1e-3, 0})) c.probes.push_back(p);
    c.inside = {{0, 0.5, 0}, {0.9, 0.1, -0.9}};
    c.outside = {{0, 1.5, 0}, {0, -0.5, 0}, {1.5, 0.5, 0}};
    add(c);
  }
  {
    // One component S (1 - d^2/R^2)^2 with S = 1, R = 2 at threshold 0.25:
    // the sphere d = R sqrt(1 - sqrt(0.25)) = sqrt(2).
    Case c{"blob: one sphere component (a sphere of radius sqrt 2)", "blob", [] {
             VectorList spheres;
             component(spheres, {Vec3{0}, Vec3{2}, Vec3{1}});
             return std::vector<Parameter>{param("threshold", 0.25), param("component_sphere", spheres)};
           }};
    const double r = std::sqrt(2.0), inner = r - 1e-3;
    c.tolerance = 1e-8;
    c.probes = {hit({0, 0, -5}, {0, 0, 1}, {0, 0, -r}, Vec3{0, 0, -1}), hit({0, 0, 0}, {0, 1, 0}, {0, r, 0}, Vec3{0, 1, 0}),
                miss({0, 1.5, -5}, {0, 0, 1})};
    for (const Probe& p : graze({0, r, 0}, {0, 1, 0}, {0, 0, 1}, Vec3{0, inner, -std::sqrt(r * r - inner * inner)}))
      c.probes.push_back(p);
    c.inside = {{0, 0, 0}, {1, 0, 0.9}};
    c.outside = {{0, 1.5, 0}, {1, 1, 1}};
    add(c);
  }
  {
    // A level field at F = 0.5: height 32767 / 65536 (POV-Ray's 16 bits).
    Case c{"height_field { function 5, 5 { 0.5 } }", "height_field", [] {
             return std::vector<Parameter>{param("function", program({{C::Constant, 0}}, {0.5})),
                                           param("function_resolution", Vec3{5, 5, 0})};
           }};
    const double h = 32767.0 / 65536.0;
    c.probes = {hit({0.3, 2, 0.4}, {0, -1, 0}, {0.3, h, 0.4}, Vec3{0, 1, 0}), hit({0.6, 0.1, 0.3}, {0, 1, 0}, {0.6, h, 0.3}, Vec3{0, 1, 0}),
                miss({1.5, 2, 0.5}, {0, -1, 0}), miss({0.5, 2, 0.5}, {0, 1, 0})};
    for (const Probe& p : skim({0.5, h, 0.5}, {0, 1, 0}, {1, 0, 0})) c.probes.push_back(p);
    c.inside = {{0.5, 0.2, 0.5}, {0.1, h - 1e-3, 0.9}};
    c.outside = {{0.5, 0.8, 0.5}, {1.5, 0.2, 0.5}, {0.5, 0.2, -0.1}};
    add(c);
  }
  {
    Case c{"isosurface x^2 + y^2 + z^2 - 1 in a box of 2", "isosurface", [] {
             const FunctionRef f = program({{C::Argument, 0}, {C::Sqr, 0}, {C::Argument, 1}, {C::Sqr, 0}, {C::Add, 0},
                                            {C::Argument, 2}, {C::Sqr, 0}, {C::Add, 0}, {C::Constant, 0}, {C::Subtract, 0}},
                                           {1.0});
             return std::vector<Parameter>{param("function", f), param("contained_by_box", VectorList{Vec3{-2}, Vec3{2}}),
                                           param("max_gradient", 8.0)};
           }};
    unit_sphere(c);
    c.tolerance = 1e-6;
    c.normal_cosine = 0.999;  // forward differences with step `accuracy`
    add(c);
  }
  {
    Case c{"sphere_sweep: a capsule of radius 0.5 from x = -1 to 1", "sphere_sweep", [] {
             return std::vector<Parameter>{param("count", 2.0),
                                           param("spheres", VectorList{Vec3{-1, 0, 0}, Vec3{0.5}, Vec3{1, 0, 0}, Vec3{0.5}}),
                                           param("linear_spline", true)};
           }};
    const double r = 0.5, inner = r - 1e-3;
    c.probes = {hit({0, 0, -5}, {0, 0, 1}, {0, 0, -r}, Vec3{0, 0, -1}), hit({-5, 0, 0}, {1, 0, 0}, {-1.5, 0, 0}, Vec3{-1, 0, 0}),
                hit({0, 0, 0}, {0, 1, 0}, {0, r, 0}, Vec3{0, 1, 0}), miss({0, 0.6, -5}, {0, 0, 1}), miss({1.6, 0, -5}, {0, 0, 1})};
    for (const Probe& p : graze({0, r, 0}, {0, 1, 0}, {0, 0, 1}, Vec3{0, inner, -std::sqrt(r * r - inner * inner)}))
      c.probes.push_back(p);
    c.inside = {{0, 0, 0}, {1.2, 0, 0}};
    c.outside = {{0, 0.6, 0}, {1.6, 0, 0}};
    add(c);
  }
  {
    // POV-Ray's timrom.ttf "I": its stem spans x from 0.05 to 0.28 and y
    // from 0 to 0.66 (font units over the em); thickness 0.5 in z.
    Case c{"text: timrom's \"I\", 0.5 thick", "text", [] {
             return std::vector<Parameter>{param("ttf", std::string("/usr/share/povray-3.7/include/timrom.ttf")),
                                           param("string", std::string("I")), param("thickness", 0.5)};
           }};
    c.probes = {hit({0.16, 0.3, -5}, {0, 0, 1}, {0.16, 0.3, 0}, Vec3{0, 0, -1}), hit({0.16, 0.3, 5}, {0, 0, -1}, {0.16, 0.3, 0.5}, Vec3{0, 0, 1}),
                miss({0.16, 0.8, -5}, {0, 0, 1}), miss({0.5, 0.3, -5}, {0, 0, 1}),
                // In the front cap's plane: 1e-6 in front misses, 1e-3 behind meets the stem's side.
                miss({-1, 0.3, -1e-6}, {1, 0, 0}), either({-1, 0.3, 0}, {1, 0, 0})};
    Probe side{Ray{{-1, 0.3, 1e-3}, {1, 0, 0}}, Expect::Hit, std::nullopt, Vec3{-1, 0, 0}};
    c.probes.push_back(side);
    c.inside = {{0.16, 0.3, 0.25}};
    c.outside = {{0.16, 0.3, -0.1}, {0.16, 0.3, 0.6}, {0.5, 0.3, 0.25}};
    add(c);
  }
  {
    // A flat patch: the 4 x 4 points (c, r, 0), c and r from 0 to 3.
    Case c{"bicubic_patch: flat in z = 0 over [0, 3]^2", "bicubic_patch", [] {
             VectorList points;
             for (int r = 0; r < 4; ++r)
               for (int k = 0; k < 4; ++k) points.push_back(Vec3{double(k), double(r), 0});
             return std::vector<Parameter>{param("points", points), param("type", 1.0), param("u_steps", 3.0), param("v_steps", 3.0)};
           }};
    c.two_sided = true;
    c.tolerance = 1e-7;
    c.probes = {hit({1.2, 1.7, -5}, {0, 0, 1}, {1.2, 1.7, 0}, Vec3{0, 0, 1}), miss({3.5, 1, -5}, {0, 0, 1}),
                hit({3 - 1e-9, 1.5, -5}, {0, 0, 1}, {3 - 1e-9, 1.5, 0}, Vec3{0, 0, 1}), miss({3 + 1e-6, 1.5, -5}, {0, 0, 1})};
    for (const Probe& p : skim({1.5, 1.5, 0}, {0, 0, -1}, {1, 0, 0})) c.probes.push_back(p);
    c.outside = {{1.5, 1.5, 0}, {1.5, 1.5, -0.1}};  // no inside (POV-Ray's Inside_Bicubic_Patch)
    add(c);
  }
  {
    Case c{"julia_fractal with c = 0 (the unit ball)", "julia_fractal",
           [] { return std::vector<Parameter>{param("parameter", Color5{0, 0, 0, 0, 0})}; }};
    unit_sphere(c);
    c.tolerance = 1e-5;  // the march's bisection stops at 1e-7 of t, the normal is a difference
    c.normal_cosine = 0.999;
    add(c);
  }
  {
    // X = u, Y = v, Z = 0.25 over [-0.5, 0.5]^2. POV-Ray's parametric is
    // shifted by -accuracy on every axis (see parametric.cpp).
    Case c{"parametric: the flat patch z = 0.25", "parametric", [] {
             return std::vector<Parameter>{param("function_x", program({{C::Argument, 0}})),
                                           param("function_y", program({{C::Argument, 1}})),
                                           param("function_z", program({{C::Constant, 0}}, {0.25})),
                                           param("uv_min", Vec3{-0.5, -0.5, 0}), param("uv_max", Vec3{0.5, 0.5, 0})};
           }};
    c.two_sided = true;
    c.tolerance = 2e-3;
    const double a = 1e-3;
    c.probes = {hit({0.1, 0.2, -5}, {0, 0, 1}, {0.1 - a, 0.2 - a, 0.25 - a}, Vec3{0, 0, 1}), miss({0.7, 0, -5}, {0, 0, 1}),
                miss({0, 0, -5}, {0, 0, -1}),
                // Skimming at 1e-2 (its cells' boxes are that coarse near the
                // plane), and parallel 1e-2 outside it.
                Probe{Ray{{-0.4, 0, 0.25 - a + 0.004}, unit({1, 0, -1e-2})}, Expect::Hit, std::nullopt, Vec3{0, 0, 1}},
                miss({-0.9, 0, 0.26}, {1, 0, 0}), either({-0.9, 0, 0.25 - a}, {1, 0, 0})};
    c.outside = {{0, 0, 0.25}, {0, 0, 0}};  // never inside (POV-Ray's All_Parametric_Intersections has no inside)
    add(c);
  }
  {
    Case c{"ovus { 1, 0.5 }", "ovus", [] { return std::vector<Parameter>{param("bottom_radius", 1.0), param("top_radius", 0.5)}; }};
    const double inner = 1 - 1e-3;
    c.probes = {hit({0, -5, 0}, {0, 1, 0}, {0, -1, 0}, Vec3{0, -1, 0}), hit({0, 0, -5}, {0, 0, 1}, {0, 0, -1}, Vec3{0, 0, -1}),
                miss({2, 0, -5}, {0, 0, 1}), miss({0, -1.01, -5}, {0, 0, 1})};
    for (const Probe& p : graze({1, 0, 0}, {1, 0, 0}, {0, 0, 1}, Vec3{inner, 0, -std::sqrt(1 - inner * inner)})) c.probes.push_back(p);
    c.inside = {{0, 0, 0}, {0, -0.9, 0}};
    c.outside = {{0, -1.2, 0}, {1.1, 0, 0}};
    add(c);
  }
  return all;
}

TEST(Conformance, EveryPrimitivePluginHasACase) {
  std::set<std::string> covered;
  for (const Case& c : cases()) covered.insert(c.keyword);
  int primitives = 0;
  for (const auto& d : test::plugins().catalog().plugins) {
    if (d.kind != VM_PLUGIN_PRIMITIVE) continue;
    ++primitives;
    EXPECT_TRUE(covered.count(d.keyword)) << "no conformance case for the primitive '" << d.keyword << "'";
  }
  EXPECT_GE(primitives, 29);  // every POV-Ray primitive issue #5 names
}

TEST(Conformance, HitsMissesInsideNormalsAndGrazingRays) {
  for (const Case& c : cases()) {
    SCOPED_TRACE(c.name);
    auto p = primitive(c.keyword, c.parameters());
    ASSERT_TRUE(p);
    const Bounds3 b = p->bounds();
    for (std::size_t i = 0; i < c.probes.size(); ++i) {
      const Probe& probe = c.probes[i];
      SCOPED_TRACE("probe " + std::to_string(i));
      SurfaceHit h;
      const bool found = p->intersect(probe.ray, 0, kInfinity, h);
      test::CollectHits all;
      p->all_hits(probe.ray, 0, kInfinity, all);
      if (probe.expect == Expect::Miss) {
        EXPECT_FALSE(found) << "hit at t = " << h.t;
        EXPECT_TRUE(all.hits.empty());
        continue;
      }
      if (probe.expect == Expect::Hit) {
        ASSERT_TRUE(found);
      }
      if (!found) continue;
      // Whatever is found is finite, on the ray, inside the bounds, with a normal.
      ASSERT_TRUE(std::isfinite(h.t));
      EXPECT_GT(h.t, 0.0);
      const Vec3 on_ray = probe.ray.origin + h.t * probe.ray.direction;
      EXPECT_LT(glm::length(h.point - on_ray), std::max(c.tolerance, 1e-9));
      const double nl = glm::length(h.normal);
      ASSERT_TRUE(std::isfinite(nl) && nl > 0);
      if (b.finite()) {
        const Vec3 pad{1e-6};
        EXPECT_TRUE(glm::all(glm::greaterThanEqual(h.point, b.lower - pad)) && glm::all(glm::lessThanEqual(h.point, b.upper + pad)));
      }
      // all_hits' first crossing is the closest hit.
      ASSERT_FALSE(all.hits.empty());
      EXPECT_NEAR(all.hits[0].t, h.t, std::max(c.tolerance, 1e-9));
      if (probe.point) {
        EXPECT_LT(glm::length(h.point - *probe.point), c.tolerance) << "hit at t = " << h.t;
      }
      if (probe.normal) {
        const double cosine = glm::dot(h.normal / nl, *probe.normal);
        EXPECT_GT(c.two_sided ? std::abs(cosine) : cosine, c.normal_cosine);
      }
    }
    for (const Vec3& q : c.inside) EXPECT_TRUE(p->inside(q)) << q.x << ", " << q.y << ", " << q.z;
    for (const Vec3& q : c.outside) EXPECT_FALSE(p->inside(q)) << q.x << ", " << q.y << ", " << q.z;
  }
}

}  // namespace
}  // namespace vermeer
