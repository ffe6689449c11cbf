/// @plugin point
/// POV-Ray's point light, `light_source { location, color }` (POV-Ray 3.7
/// documentation, "Point Lights").
///
/// | parameter  | type   | placement    | default  | meaning                           |
/// |------------|--------|--------------|----------|-----------------------------------|
/// | location   | vector | positional 1 | required | where the light is (light space)  |
/// | color      | color  | positional 2 | required | its colour (filter/transmit unused)|
/// | shadowless | bool   | named flag   | off      | casts no shadows ("shadowless")   |
///
/// Without fade_distance/fade_power a POV-Ray light does not fall off with
/// distance: the colour arrives unchanged at every point it reaches.
#include <vermeer/plugin.hpp>

namespace {

using namespace vermeer;

class PointLight final : public Light {
 public:
  explicit PointLight(const ParameterMap& p)
      : location_(p.get_vector("location")), shadowless_(p.get_bool("shadowless")) {
    const Color5 c = p.get_color("color");
    color_ = Rgb{c.red, c.green, c.blue};
  }

  bool sample(const Vec3&, const Vec2&, LightSample& out) const noexcept override {
    out.position = location_;
    out.radiance = color_;
    out.at_infinity = false;
    return true;
  }

  bool casts_shadows() const noexcept override { return !shadowless_; }

 private:
  Vec3 location_;
  Rgb color_;
  bool shadowless_;
};

const vm_param_decl kParams[] = {
    required("location", VM_PARAM_VECTOR, "position of the light", Positional),
    required("color", VM_PARAM_COLOR, "colour of the light", Positional),
    flag("shadowless", "cast no shadows"),
};

}  // namespace

VERMEER_LIGHT_PLUGIN(PointLight, "point", "a point light without falloff", kParams)
