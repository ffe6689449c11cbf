/// @plugin point
/// POV-Ray's point light, `light_source { location, color }` (POV-Ray 3.7
/// documentation, "Point Lights", "Parallel Lights", "Light Fading").
///
/// | parameter     | type   | placement    | default  | meaning                                       |
/// |---------------|--------|--------------|----------|-----------------------------------------------|
/// | location      | vector | positional 1 | required | where the light is (light space)              |
/// | color         | color  | positional 2 | required | its colour (filter/transmit unused)           |
/// | shadowless    | bool   | named flag   | off      | casts no shadows ("shadowless")               |
/// | parallel      | bool   | named flag   | off      | rays parallel to location -> point_at         |
/// | point_at      | vector | named        | <0,0,1>  | the direction of parallel rays                |
/// | fade_distance | float  | named        | 0        | 2 / (1 + (d/fade_distance)^fade_power) ...    |
/// | fade_power    | float  | named        | 0        | ... scales the light when both are above 0    |
///
/// Without fade_distance/fade_power a POV-Ray light does not fall off with
/// distance: the colour arrives unchanged at every point it reaches.
#include "povray_light.hpp"

#include <vermeer/plugin.hpp>

namespace {

using namespace vermeer;

class PointLight final : public Light {
 public:
  explicit PointLight(const ParameterMap& p) : light_(p) {}

  bool sample(const Vec3& point, const Vec2&, LightSample& out) const noexcept override {
    double distance;
    if (!light_.towards(point, out.position, distance)) return false;
    out.radiance = light_.color * light_.fade(distance);
    out.at_infinity = false;
    return true;
  }

  bool casts_shadows() const noexcept override { return !light_.shadowless; }
  const AreaLightGrid* area_grid() const noexcept override { return light_.is_area ? &light_.area : nullptr; }

 private:
  povray_light::Common light_;
};

const vm_param_decl kParams[] = {VERMEER_POVRAY_LIGHT_COMMON_PARAMS};

}  // namespace

VERMEER_LIGHT_PLUGIN(PointLight, "point", "a point light, optionally parallel and fading", kParams)
