#include "geometry_queries.hpp"

#include <vermeer/kernel/error.hpp>
#include <vermeer/primitive.hpp>

namespace vermeer::cli {
namespace {

Vec3 apply_point(const Mat4& m, const Vec3& p) { return Vec3(m * Vec4(p, 1.0)); }
Vec3 apply_vector(const Mat4& m, const Vec3& v) { return Vec3(m * Vec4(v, 0.0)); }

/// The primitives of an object tree with their world transforms. A CSG is
/// answered as the union of its leaves: exact for unions and merges, an
/// approximation for intersections and differences (noted in docs).
struct Leaf {
  const description::Object* object;
  Mat4 transform;
  bool inverse;
};
void collect_leaves(const description::Object& o, const Mat4& parent, bool inverse, std::vector<Leaf>& out) {
  const Mat4 world = parent * o.transform;
  const bool flipped = inverse != o.inverse;
  if (o.kind == description::ObjectKind::Primitive) {
    out.push_back({&o, world, flipped});
    return;
  }
  for (const auto& child : o.children) collect_leaves(child, world, flipped, out);
}
std::vector<Leaf> leaves(const std::vector<description::Object>& objects) {
  std::vector<Leaf> out;
  for (const auto& o : objects) collect_leaves(o, Mat4(1.0), false, out);
  return out;
}

}  // namespace

std::optional<lang::GeometryHit> KernelGeometryQueries::trace(const std::vector<description::Object>& object,
                                                              const Vec3& origin, const Vec3& direction) const {
  // The ray is taken into each part's object space unnormalised, so t is
  // the same parameter in every part and the nearest hit wins.
  std::optional<lang::GeometryHit> best;
  double best_t = kInfinity;
  for (const Leaf& part : leaves(object)) {
    auto primitive = registry_.create_primitive(part.object->shape);
    const Mat4 inverse = glm::inverse(part.transform);
    Ray ray;
    ray.origin = apply_point(inverse, origin);
    ray.direction = apply_vector(inverse, direction);
    SurfaceHit hit;
    if (!primitive->intersect(ray, 0.0, best_t, hit)) continue;
    best_t = hit.t;
    lang::GeometryHit h;
    h.point = apply_point(part.transform, hit.point);
    // Normals transform with the inverse transpose.
    const Vec3 n = Vec3(glm::transpose(inverse) * Vec4(hit.normal, 0.0));
    h.normal = glm::length(n) > 0 ? glm::normalize(n) : n;
    best = h;
  }
  return best;
}

bool KernelGeometryQueries::inside(const std::vector<description::Object>& object, const Vec3& point) const {
  for (const Leaf& part : leaves(object)) {
    auto primitive = registry_.create_primitive(part.object->shape);
    const bool in = primitive->inside(apply_point(glm::inverse(part.transform), point));
    if (in != part.inverse) return true;
  }
  return false;
}

std::pair<Vec3, Vec3> KernelGeometryQueries::bounds(const std::vector<description::Object>& object) const {
  Bounds3 world;
  for (const Leaf& part : leaves(object)) {
    auto primitive = registry_.create_primitive(part.object->shape);
    const Bounds3 b = primitive->bounds();
    if (!b.finite()) return {Vec3(-kInfinity), Vec3(kInfinity)};
    for (int corner = 0; corner < 8; ++corner) {
      const Vec3 c((corner & 1) ? b.upper.x : b.lower.x, (corner & 2) ? b.upper.y : b.lower.y,
                   (corner & 4) ? b.upper.z : b.lower.z);
      world.extend(apply_point(part.transform, c));
    }
  }
  // POV-Ray gives an empty object's extents as zero vectors.
  if (world.empty()) return {Vec3(0.0), Vec3(0.0)};
  return {world.lower, world.upper};
}

}  // namespace vermeer::cli
