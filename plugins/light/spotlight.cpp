/// @plugin spotlight
/// POV-Ray's spotlight, `light_source { location, color spotlight point_at
/// P radius R falloff F tightness T }` (POV-Ray 3.7 documentation,
/// "Spotlights"; point.cpp's Attenuate_Light). Seen from the light, a point
/// at angle a from the axis gets cos(a)^tightness of the light, times a
/// smooth step from full strength inside `radius` to none past `falloff`.
///
/// | parameter     | type   | placement    | default  | meaning                                   |
/// |---------------|--------|--------------|----------|-------------------------------------------|
/// | location      | vector | positional 1 | required | where the light is                        |
/// | color         | color  | positional 2 | required | its colour                                |
/// | point_at      | vector | named        | <0,0,1>  | the point the spot is aimed at            |
/// | radius        | float  | named        | 30       | half-angle of the fully lit cone, degrees |
/// | falloff       | float  | named        | 45       | half-angle where the light ends, degrees  |
/// | tightness     | float  | named        | 0        | exponent of cos(angle)                    |
/// | shadowless, parallel, fade_distance, fade_power | | named | | as for `point`                  |
#include "povray_light.hpp"

#include <vermeer/plugin.hpp>

namespace {

using namespace vermeer;

constexpr double kDegree = kPi / 180.0;

class SpotLight final : public Light {
 public:
  explicit SpotLight(const ParameterMap& p)
      : light_(p),
        // POV-Ray keeps the cosines of the two angles.
        cos_radius_(std::cos(p.get_float("radius") * kDegree)),
        cos_falloff_(std::cos(p.get_float("falloff") * kDegree)),
        tightness_(p.get_float("tightness")) {}

  bool sample(const Vec3& point, const Vec2&, LightSample& out) const noexcept override {
    double distance;
    if (!light_.towards(point, out.position, distance)) return false;
    out.at_infinity = false;
    const double len = glm::length(point - out.position);
    if (!(len > 0)) return false;
    // The angle between the spot's axis and the ray from the light.
    const double c = glm::dot((point - out.position) / len, light_.direction);
    if (!(c > 0.0)) return false;
    double attenuation = std::pow(c, tightness_);
    if (cos_radius_ > 0.0 && c < cos_radius_) attenuation *= povray_light::cubic_spline(cos_falloff_, cos_radius_, c);
    if (!(attenuation > 0.0)) return false;
    out.radiance = light_.color * (attenuation * light_.fade(distance));
    return true;
  }

  bool casts_shadows() const noexcept override { return !light_.shadowless; }
  const AreaLightGrid* area_grid() const noexcept override { return light_.is_area ? &light_.area : nullptr; }

 private:
  povray_light::Common light_;
  double cos_radius_;
  double cos_falloff_;
  double tightness_;
};

const vm_param_decl kParams[] = {
    VERMEER_POVRAY_LIGHT_COMMON_PARAMS,
    with_default("radius", 30.0, "half-angle of the fully lit cone, in degrees"),
    with_default("falloff", 45.0, "half-angle at which the light has fallen to nothing, in degrees"),
    with_default("tightness", 0.0, "exponent of the cosine of the angle from the axis"),
};

}  // namespace

VERMEER_LIGHT_PLUGIN(SpotLight, "spotlight", "POV-Ray's spotlight: a cone of light with a soft edge", kParams)
