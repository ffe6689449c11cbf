#pragma once
// lang's trace, inside, min_extent and max_extent over the kernel's
// primitives: each description object is made by its plugin through the
// registry, and queried in its own object space; and pattern functions
// called while parsing, bound to the kernel's pigments.

#include <vermeer/kernel/object_query.hpp>
#include <vermeer/kernel/plugin_registry.hpp>
#include <vermeer/lang/load.hpp>

namespace vermeer::cli {

class KernelGeometryQueries : public lang::GeometryQueries {
 public:
  explicit KernelGeometryQueries(const PluginRegistry& registry) : registry_(registry) {}

  std::optional<lang::GeometryHit> trace(const std::vector<description::Object>& object, const Vec3& origin,
                                         const Vec3& direction) const override;
  bool inside(const std::vector<description::Object>& object, const Vec3& point) const override;
  std::pair<Vec3, Vec3> bounds(const std::vector<description::Object>& object) const override;
  std::shared_ptr<const Function> bind_function(const std::shared_ptr<const Function>& f,
                                                const description::GlobalSettings& globals) const override;

 private:
  const PluginRegistry& registry_;
  /// The objects' primitives, kept from one trace() or inside() to the next.
  mutable ObjectQueryCache cache_;
};

}  // namespace vermeer::cli
