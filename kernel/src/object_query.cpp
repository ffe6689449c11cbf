// ObjectQuery (object_query.hpp): the objects become a BuiltScene of their
// own; a ray is tested against each solid as the renderer's closest-hit
// query does (embree_scene.cpp's hit_object, without Embree: the parse-time
// queries are few).
#include <vermeer/kernel/object_query.hpp>

#include "csg.hpp"
#include "scene_builder.hpp"

namespace vermeer {
namespace {

/// The nearest crossing of a CSG node's surface.
class Closest final : public CsgSink {
 public:
  explicit Closest(double t_max) : best_(t_max) {}
  bool add(const CsgHit& h) noexcept override {
    if (h.hit.t < best_) {
      best_ = h.hit.t;
      hit = h;
      found = true;
    }
    return true;
  }
  double limit() const noexcept override { return best_; }
  CsgHit hit;
  bool found = false;

 private:
  double best_;
};

}  // namespace

ObjectQueryCache::ObjectQueryCache() : primitives_(std::make_unique<PrimitiveCache>()) {}
ObjectQueryCache::~ObjectQueryCache() = default;

ObjectQuery::ObjectQuery(const std::vector<description::Object>& objects, const PluginRegistry& plugins,
                         ObjectQueryCache* cache) {
  description::Scene scene;
  scene.objects = objects;
  // A scene is built with a camera; the queries never use it. Every query's
  // scene has the default global settings, so kept primitives stay valid.
  scene.camera.projection.keyword = "perspective";
  scene_ = std::make_unique<BuiltScene>(build_kernel_scene(scene, plugins, cache ? cache->primitives_.get() : nullptr));
}

ObjectQuery::~ObjectQuery() = default;

std::optional<ObjectQuery::Hit> ObjectQuery::trace(const Vec3& origin, const Vec3& direction) const {
  const BuiltScene& s = *scene_;
  const Ray ray{origin, direction, 0.0};
  double best_t = kInfinity;
  int best_object = -1;
  SurfaceHit best_hit;
  for (int index : s.solids) {
    const CsgNode& node = s.nodes[static_cast<size_t>(index)];
    if (node.simple()) {
      const SceneObject& object = s.objects[static_cast<size_t>(node.object)];
      SurfaceHit hit;
      if (object.primitive->intersect(object.transform.ray_to_object(ray), 0.0, best_t, hit) && hit.t > 0.0 &&
          hit.t < best_t) {
        best_t = hit.t;
        best_object = node.object;
        best_hit = hit;
      }
      continue;
    }
    Closest closest(best_t);
    csg_hits(s, index, ray, 0.0, best_t, closest);
    if (closest.found) {
      best_t = closest.hit.hit.t;
      best_object = closest.hit.object;
      best_hit = closest.hit.hit;
    }
  }
  if (best_object < 0) return std::nullopt;
  const SceneObject& object = s.objects[static_cast<size_t>(best_object)];
  Hit out;
  out.point = object.transform.point_to_world(best_hit.point);
  Vec3 n = object.transform.normal_to_world(best_hit.normal);
  if (glm::length(n) > 0.0) n = glm::normalize(n);
  // POV-Ray's Parse_Trace reverses the normal of an inverted object, and a
  // difference's subtracted children are inverted.
  out.normal = object.inverse ? -n : n;
  return out;
}

bool ObjectQuery::inside(const Vec3& point) const {
  for (int index : scene_->solids)
    if (csg_inside(*scene_, index, point)) return true;
  return false;
}

}  // namespace vermeer
