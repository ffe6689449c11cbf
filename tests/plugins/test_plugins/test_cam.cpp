// test_cam: a camera plugin for the loader's tests; every ray starts at
// `location` and looks down +z, so a test can see its parameters arrive.

#include <vermeer/plugin.hpp>

namespace {

const vm_param_decl kParams[] = {
    vermeer::with_default("location", vermeer::Vec3(0, 0, -5), "where the rays start"),
    vermeer::with_default("angle", 60.0, "field of view in degrees"),
};

class TestCam final : public vermeer::Camera {
 public:
  explicit TestCam(const vermeer::ParameterMap& p)
      : location_(p.get_vector("location")), angle_(p.get_float("angle")) {}
  bool generate_ray(const vermeer::CameraSample&, vermeer::Ray& ray) const noexcept override {
    ray.origin = location_;
    ray.direction = vermeer::Vec3(0, 0, angle_);
    return true;
  }

 private:
  vermeer::Vec3 location_;
  double angle_;
};

}  // namespace

VERMEER_CAMERA_PLUGIN(TestCam, "test_cam", "a camera for the loader's tests", kParams)
