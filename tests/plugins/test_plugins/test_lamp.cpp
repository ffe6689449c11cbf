// test_lamp: a light plugin for the loader's tests, POV-Ray's
// `light_source { <position>, colour }` shape.

#include <vermeer/plugin.hpp>

namespace {

const vm_param_decl kParams[] = {
    vermeer::required("position", VM_PARAM_VECTOR, "where the light is", vermeer::Positional),
    vermeer::required("color", VM_PARAM_COLOR, "its colour", vermeer::Positional),
    vermeer::flag("shadowless", "casts no shadows"),
};

class TestLamp final : public vermeer::Light {
 public:
  explicit TestLamp(const vermeer::ParameterMap& p)
      : position_(p.get_vector("position")), color_(p.get_color("color")), shadowless_(p.get_bool("shadowless")) {}
  bool sample(const vermeer::Vec3&, const vermeer::Vec2&, vermeer::LightSample& out) const noexcept override {
    out.position = position_;
    out.radiance = vermeer::Rgb(color_.red, color_.green, color_.blue);
    return true;
  }
  bool casts_shadows() const noexcept override { return !shadowless_; }

 private:
  vermeer::Vec3 position_;
  vermeer::Color5 color_;
  bool shadowless_;
};

}  // namespace

VERMEER_LIGHT_PLUGIN(TestLamp, "test_lamp", "a light for the loader's tests", kParams)
