/// @plugin omnimax
/// POV-Ray's omnimax camera (POV-Ray 3.7 documentation, "Omnimax
/// projection"): a 180-degree fisheye for dome projection, with its
/// documented radial polynomial, seeing no lower than 45 degrees below the
/// projection axis. `angle` is not used.
#include "povray_camera.hpp"

namespace {

using namespace vermeer;
using namespace vermeer::povray_camera;

class Omnimax final : public Camera {
 public:
  explicit Omnimax(const ParameterMap& p) : f_(make_frame(p, AngleSetsDirection::No)) {
    aspect_ = glm::length(f_.right) / glm::length(f_.up);
    normalise(f_);
  }

  bool generate_ray(const CameraSample& s, Ray& ray) const noexcept override {
    double x0 = 2 * centred_x(s);
    double y0 = 2 * centred_y(s);
    // The 1.283458 aspect is the omnimax frame's; wider images are cropped.
    if (aspect_ > 1.0) {
      if (aspect_ > 1.283458) {
        x0 *= aspect_ / 1.283458;
        y0 = (y0 - 1.0) / 1.283458 + 1.0;
      } else {
        y0 = (y0 - 1.0) / aspect_ + 1.0;
      }
    } else {
      y0 /= aspect_;
    }
    const double rad = std::sqrt(x0 * x0 + y0 * y0);
    if (rad > 1.0) return false;
    const double phi = rad == 0.0 ? 0.0 : x0 < 0.0 ? kPi - std::asin(y0 / rad) : std::asin(y0 / rad);
    const double theta = 1.411269 * rad - 0.09439 * rad * rad * rad + 0.25674 * std::pow(rad, 5);
    const double cx = std::cos(phi), sx = std::sin(phi), cy = std::cos(theta), sy = std::sin(theta);
    if (sx * sy < std::tan(135.0 * kPi / 180.0) * cy) return false;
    return finish_ray(f_.location, cx * sy * f_.right + sx * sy * f_.up + cy * f_.direction, s, ray);
  }

 private:
  Frame f_;
  double aspect_ = 1;
};

}  // namespace

VERMEER_CAMERA_PLUGIN(Omnimax, "omnimax", "POV-Ray's omnimax camera", kCommonParameters)
