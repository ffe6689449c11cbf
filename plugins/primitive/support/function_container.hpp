#pragma once
// The `contained_by { box { A, B } | sphere { C, R } }` of the function
// primitives (POV-Ray 3.7 documentation, "Isosurface Object" and
// "Parametric Object"): a box (default box { -1, 1 }) or a sphere that
// bounds the surface; the ray's interval in it, with the container's
// normals at both ends, is where the root search runs.

#include <vermeer/math.hpp>
#include <vermeer/parameters.hpp>
#include <vermeer/plugin_abi.h>
#include <vermeer/ray.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

namespace vermeer::plugin_support {

/// The two parameters FunctionContainer::from reads, for the declarations
/// of the primitives that take a container (the language fills them from
/// `contained_by { box { ... } }` and `contained_by { sphere { ... } }`).
inline constexpr vm_param_decl kContainedByBox{"contained_by_box", VM_PARAM_VECTOR_LIST, 0, 0, {0, 0, 0, 0, 0}, nullptr,
                                               "contained_by { box { corner1, corner2 } } (default box { -1, 1 })"};
inline constexpr vm_param_decl kContainedBySphere{"contained_by_sphere", VM_PARAM_VECTOR_LIST, 0, 0, {0, 0, 0, 0, 0},
                                                  nullptr, "contained_by { sphere { center, radius } }"};

struct FunctionContainer {
  bool sphere = false;
  Vec3 center{0};
  double radius = 1;
  Vec3 lower{-1}, upper{1};

  /// Reads `contained_by_box` / `contained_by_sphere`; `owner` names the
  /// primitive in messages.
  static FunctionContainer from(const ParameterMap& p, const std::string& owner) {
    FunctionContainer c;
    const VectorList& box = p.get_vector_list("contained_by_box");
    const VectorList& sphere = p.get_vector_list("contained_by_sphere");
    if (!box.empty() && !sphere.empty())
      throw ParameterError("a " + owner + " is contained by one shape", p.where("contained_by_sphere"));
    if (!sphere.empty()) {
      if (sphere.size() != 2) throw ParameterError("contained_by { sphere { center, radius } }", p.where("contained_by_sphere"));
      c.sphere = true;
      c.center = sphere[0];
      c.radius = sphere[1].x;
      if (!(c.radius > 0)) throw ParameterError("the containing sphere's radius must be positive", p.where("contained_by_sphere"));
      c.lower = c.center - Vec3{c.radius};
      c.upper = c.center + Vec3{c.radius};
    } else if (!box.empty()) {
      if (box.size() != 2) throw ParameterError("contained_by { box { corner1, corner2 } }", p.where("contained_by_box"));
      c.lower = glm::min(box[0], box[1]);
      c.upper = glm::max(box[0], box[1]);
    }
    return c;
  }

  /// The largest distance of a container point from the origin (bounds).
  double extent() const { return std::max(glm::length(glm::abs(lower)), glm::length(glm::abs(upper))); }

  bool contains(const Vec3& p) const noexcept {
    if (sphere) return glm::dot(p - center, p - center) <= radius * radius;
    return p.x >= lower.x && p.x <= upper.x && p.y >= lower.y && p.y <= upper.y && p.z >= lower.z && p.z <= upper.z;
  }

  /// The ray's interval [t0, t1] in the container and the container's
  /// outward normals there; false when the ray misses it.
  bool clip(const Ray& ray, double& t0, double& t1, Vec3& n0, Vec3& n1) const noexcept {
    const Vec3& o = ray.origin;
    const Vec3& d = ray.direction;
    if (sphere) {
      // The stable quadratic (pbrt-v4's sphere test): q = -(b + sign(b) sqrt(disc)).
      const Vec3 oc = o - center;
      const double a = glm::dot(d, d), b = glm::dot(oc, d), c = glm::dot(oc, oc) - radius * radius;
      const double disc = b * b - a * c;
      if (!(disc >= 0) || a == 0) return false;
      const double q = -(b + std::copysign(std::sqrt(disc), b));
      double r0 = q / a, r1 = q != 0 ? c / q : r0;
      if (r0 > r1) std::swap(r0, r1);
      t0 = r0;
      t1 = r1;
      n0 = (o + t0 * d - center) / radius;
      n1 = (o + t1 * d - center) / radius;
      return true;
    }
    t0 = -kInfinity;
    t1 = kInfinity;
    for (int a = 0; a < 3; ++a) {
      if (d[a] == 0) {
        if (o[a] < lower[a] || o[a] > upper[a]) return false;
        continue;
      }
      double near = (lower[a] - o[a]) / d[a], far = (upper[a] - o[a]) / d[a];
      Vec3 nn{0}, nf{0};
      nn[a] = -1;
      nf[a] = 1;
      if (near > far) {
        std::swap(near, far);
        std::swap(nn, nf);
      }
      if (near > t0) { t0 = near; n0 = nn; }
      if (far < t1) { t1 = far; n1 = nf; }
    }
    return t0 <= t1;
  }
};

}  // namespace vermeer::plugin_support
