// test_throw: a primitive whose constructor throws std::runtime_error, to
// show that the SDK's guard keeps the exception on the plugin's side and
// the loader reports its message at the plugin call.

#include <vermeer/plugin.hpp>

#include <stdexcept>

namespace {

const vm_param_decl kParams[] = {
    vermeer::with_default("size", 1.0, "unused: the constructor throws first"),
};

class TestThrow final : public vermeer::Primitive {
 public:
  explicit TestThrow(const vermeer::ParameterMap&) { throw std::runtime_error("test_throw refuses to be built"); }
  vermeer::Bounds3 bounds() const override { return {}; }
  bool intersect(const vermeer::Ray&, double, double, vermeer::SurfaceHit&) const noexcept override { return false; }
  bool inside(const vermeer::Vec3&) const noexcept override { return false; }
};

}  // namespace

VERMEER_PRIMITIVE_PLUGIN(TestThrow, "test_throw", "always fails to build", kParams)
