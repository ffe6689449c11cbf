// Built twice (dup_a.so and dup_b.so): two plugins claiming the same
// keyword for the same kind. The loader must name both files.

#include <vermeer/plugin.hpp>

namespace {

const vm_param_decl kParams[] = {
    vermeer::with_default("size", 1.0, "size"),
};

class TestDup final : public vermeer::Primitive {
 public:
  explicit TestDup(const vermeer::ParameterMap& p) : size_(p.get_float("size")) {}
  vermeer::Bounds3 bounds() const override { return {vermeer::Vec3(-size_), vermeer::Vec3(size_)}; }
  bool intersect(const vermeer::Ray&, double, double, vermeer::SurfaceHit&) const noexcept override { return false; }
  bool inside(const vermeer::Vec3&) const noexcept override { return false; }

 private:
  double size_;
};

}  // namespace

VERMEER_PRIMITIVE_PLUGIN(TestDup, "test_dup", "one of two plugins with one keyword", kParams)
