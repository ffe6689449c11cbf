#pragma once
#include <vermeer/math.hpp>

namespace vermeer {

/// One sample of a light as seen from a shading point.
struct LightSample {
  Vec3 position{0};     ///< the point sampled on the light (light space)
  Rgb radiance{0};      ///< the colour arriving at the shading point, before shadowing
  bool at_infinity = false;  ///< position is then a direction towards the light
};

class Light {
 public:
  virtual ~Light() = default;
  /// How many samples a shading point takes (1 for a point light).
  virtual unsigned sample_count() const noexcept { return 1; }
  /// Sample the light for a light-space shading point; u in [0,1)^2.
  virtual bool sample(const Vec3& shading_point, const Vec2& u, LightSample& out) const noexcept = 0;
  /// False for POV-Ray's shadowless lights: no shadow rays are cast.
  virtual bool casts_shadows() const noexcept { return true; }
};

}  // namespace vermeer
