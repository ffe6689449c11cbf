// test_reject: a primitive that rejects a bad value with
// vermeer::ParameterError at the value's position, the way a real plugin
// refuses a negative radius.

#include <vermeer/plugin.hpp>

#include <string>

namespace {

const vm_param_decl kParams[] = {
    vermeer::required("radius", VM_PARAM_FLOAT, "must be positive", vermeer::Positional),
};

class TestReject final : public vermeer::Primitive {
 public:
  explicit TestReject(const vermeer::ParameterMap& p) : radius_(p.get_float("radius")) {
    if (!(radius_ > 0))
      throw vermeer::ParameterError("radius must be positive, not " + std::to_string(static_cast<int>(radius_)),
                                    p.where("radius"));
  }
  vermeer::Bounds3 bounds() const override { return {vermeer::Vec3(-radius_), vermeer::Vec3(radius_)}; }
  bool intersect(const vermeer::Ray&, double, double, vermeer::SurfaceHit&) const noexcept override { return false; }
  bool inside(const vermeer::Vec3&) const noexcept override { return false; }

 private:
  double radius_;
};

}  // namespace

VERMEER_PRIMITIVE_PLUGIN(TestReject, "test_reject", "rejects a radius that is not positive", kParams)
