// test_crash: a primitive that builds but takes the process down the
// first time a ray meets its bounds (a null write: a plugin's bug), to
// show that a crashing plugin never leaves a half-written image behind.

#include <vermeer/plugin.hpp>

#include <csignal>

namespace {

const vm_param_decl kParams[] = {
    vermeer::with_default("size", 1.0, "half the side of its bounding box"),
};

class TestCrash final : public vermeer::Primitive {
 public:
  explicit TestCrash(const vermeer::ParameterMap& p) : size_(p.get_float("size")) {}
  vermeer::Bounds3 bounds() const override { return {vermeer::Vec3(-size_), vermeer::Vec3(size_)}; }
  bool intersect(const vermeer::Ray&, double, double, vermeer::SurfaceHit&) const noexcept override {
    std::raise(SIGSEGV);
    return false;
  }
  bool inside(const vermeer::Vec3&) const noexcept override { return false; }

 private:
  double size_;
};

}  // namespace

VERMEER_PRIMITIVE_PLUGIN(TestCrash, "test_crash", "crashes when a ray reaches it", kParams)
