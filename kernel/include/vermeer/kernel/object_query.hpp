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

class ObjectQuery {
 public:
  /// Builds the objects' plugins. Throws KernelError when a plugin refuses
  /// its parameters.
  ObjectQuery(const std::vector<description::Object>& objects, const PluginRegistry& plugins);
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
