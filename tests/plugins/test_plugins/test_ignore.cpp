// test_ignore: declares three parameters and reads only `size`, so the
// loader (not the plugin) must report the others when a scene gives them.
// Counts its objects to show that the loader destroys the one it refuses.

#include <vermeer/plugin.hpp>

namespace {

int live_objects = 0;
int created_objects = 0;

const vm_param_decl kParams[] = {
    vermeer::with_default("size", 1.0, "read"),
    vermeer::with_default("hint", vermeer::Color5{1, 1, 1, 0, 0}, "never read"),
    vm_param_decl{"note", VM_PARAM_STRING, 0, 0, {0, 0, 0, 0, 0}, "", "never read"},
};

class TestIgnore final : public vermeer::Primitive {
 public:
  explicit TestIgnore(const vermeer::ParameterMap& p) : size_(p.get_float("size")) {
    ++live_objects;
    ++created_objects;
  }
  ~TestIgnore() override { --live_objects; }
  vermeer::Bounds3 bounds() const override { return {vermeer::Vec3(-size_), vermeer::Vec3(size_)}; }
  bool intersect(const vermeer::Ray&, double, double, vermeer::SurfaceHit&) const noexcept override { return false; }
  bool inside(const vermeer::Vec3&) const noexcept override { return false; }

 private:
  double size_;
};

}  // namespace

VERMEER_PRIMITIVE_PLUGIN(TestIgnore, "test_ignore", "reads only its size", kParams)

extern "C" __attribute__((visibility("default"))) int test_ignore_live_objects(void) { return live_objects; }
extern "C" __attribute__((visibility("default"))) int test_ignore_created_objects(void) { return created_objects; }
