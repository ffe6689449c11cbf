#include "geometry_queries.hpp"

#include <vermeer/kernel/error.hpp>
#include <vermeer/kernel/function_binding.hpp>
#include <vermeer/kernel/object_query.hpp>
#include <vermeer/primitive.hpp>

namespace vermeer::cli {
namespace {

Vec3 apply_point(const Mat4& m, const Vec3& p) { return Vec3(m * Vec4(p, 1.0)); }

/// The primitives of an object tree with their world transforms, for the
/// extents (POV-Ray's bounding boxes, which are the leaves' too).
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
  // Built as a render builds it, so CSG is exact (object_query.hpp).
  const ObjectQuery query(object, registry_, &cache_);
  const auto hit = query.trace(origin, direction);
  if (!hit) return std::nullopt;
  return lang::GeometryHit{hit->point, hit->normal};
}

bool KernelGeometryQueries::inside(const std::vector<description::Object>& object, const Vec3& point) const {
  return ObjectQuery(object, registry_, &cache_).inside(point);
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

std::shared_ptr<const Function> KernelGeometryQueries::bind_function(const std::shared_ptr<const Function>& f,
                                                                     const description::GlobalSettings& globals) const {
  return vermeer::bind_function(f, globals);
}

}  // namespace vermeer::cli
