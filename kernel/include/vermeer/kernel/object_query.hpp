#pragma once
// Ray and point queries against description objects outside a render: the
// language's trace() and inside() while a scene is parsed (POV-Ray 3.7
// documentation, "Functions": trace, inside). The objects are built as a
// render builds them, and CSG is answered by the renderer's own CSG walk,
// so intersections, differences, clips and inverses are exact.

#include <vermeer/description/object.hpp>
#include <vermeer/kernel/plugin_registry.hpp>

#include <memory>
#include <optional>
#include <vector>

namespace vermeer {

struct BuiltScene;
struct PrimitiveCache;

/// Plugin objects kept from one query's build for the next: a parse that
/// traces one declared object many times (advanced/landscape.pov places 625
/// trees with trace() on a 500 x 500 function height field) builds its
/// primitives once. Equal plugin calls, compared in full, share.
class ObjectQueryCache {
 public:
  ObjectQueryCache();
  ~ObjectQueryCache();
  ObjectQueryCache(const ObjectQueryCache&) = delete;
  ObjectQueryCache& operator=(const ObjectQueryCache&) = delete;

 private:
  friend class ObjectQuery;
  std::unique_ptr<PrimitiveCache> primitives_;
};

class ObjectQuery {
 public:
  /// Builds the objects' plugins. Throws KernelError when a plugin refuses
  /// its parameters.
  ObjectQuery(const std::vector<description::Object>& objects, const PluginRegistry& plugins,
              ObjectQueryCache* cache = nullptr);
  ~ObjectQuery();
  ObjectQuery(const ObjectQuery&) = delete;
  ObjectQuery& operator=(const ObjectQuery&) = delete;

  struct Hit {
    Vec3 point;
    Vec3 normal;  ///< unit, world space; reversed on an inverted or subtracted surface, as POV-Ray's trace()
  };
  /// The first surface the ray meets (direction need not be unit length).
  std::optional<Hit> trace(const Vec3& origin, const Vec3& direction) const;
  /// Whether a world point is inside the objects (any of them).
  bool inside(const Vec3& point) const;

 private:
  std::unique_ptr<BuiltScene> scene_;
  std::vector<int> roots_;  ///< the node of each object
};

}  // namespace vermeer
