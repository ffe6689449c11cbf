#pragma once
// POV-Ray 3.7's recursive (Whitted-style) shading: ambient, diffuse,
// phong, specular, reflection and straight-through transmission.

#include "embree_scene.hpp"
#include "scene_builder.hpp"

#include <vermeer/kernel/counters.hpp>
#include <vermeer/kernel/effect_plan.hpp>

#include <memory>

namespace vermeer {

/// A traced colour: RGB in the scene's working (assumed_gamma) space and
/// the fraction of the background that shows through (for alpha).
struct TraceResult {
  Rgb color{0};
  double transmit = 0;
};

class Integrator {
 public:
  virtual ~Integrator() = default;
  /// Traces a world-space camera ray at trace level 0 with weight 1.
  virtual TraceResult trace_camera_ray(const Ray& ray, RayCounters& counters) const noexcept = 0;
};

/// The integrator compiled for exactly the effects the plan turns on: a
/// template instance per combination, so an effect that is off has no
/// code on the ray path (DESIGN-NOTES 7).
/// `output_alpha`: RenderOptions::output_alpha (the background POV-Ray's
/// +UA makes transparent).
std::unique_ptr<Integrator> make_whitted_integrator(const BuiltScene& scene, const EmbreeScene& accel,
                                                    const EffectPlan& plan, bool output_alpha = false);

}  // namespace vermeer
