/// @plugin ultra_wide_angle
/// POV-Ray's ultra-wide-angle camera (POV-Ray 3.7 documentation, "Ultra
/// wide angle projection"): horizontal and vertical angles proportional to
/// the image position, `angle` (default 90) across the width and
/// angle × |up| / |right| across the height.
#include "povray_camera.hpp"

namespace {

using namespace vermeer;
using namespace vermeer::povray_camera;

class UltraWideAngle final : public Camera {
 public:
  explicit UltraWideAngle(const ParameterMap& p) : f_(make_frame(p, AngleSetsDirection::No)) {
    aspect_ = glm::length(f_.up) / glm::length(f_.right);
    normalise(f_);
  }

  bool generate_ray(const CameraSample& s, Ray& ray) const noexcept override {
    const double x0 = centred_x(s) * f_.angle * kPi / 180.0;
    const double y0 = centred_y(s) * f_.angle * aspect_ * kPi / 180.0;
    const Vec3 d = std::sin(x0) * f_.right + std::sin(y0) * f_.up + std::cos(x0) * std::cos(y0) * f_.direction;
    return finish_ray(f_.location, d, s, ray);
  }

 private:
  Frame f_;
  double aspect_ = 1;
};

}  // namespace

VERMEER_CAMERA_PLUGIN(UltraWideAngle, "ultra_wide_angle", "POV-Ray's ultra wide angle camera", kCommonParameters)
