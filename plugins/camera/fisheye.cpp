/// @plugin fisheye
/// POV-Ray's fisheye camera (POV-Ray 3.7 documentation, "Fisheye
/// projection"): a spherical projection in which the distance from the
/// image centre is proportional to the angle from the viewing direction;
/// `angle` (default 90) is the full angle across the circle. Points
/// outside the circle of radius 1 (scaled by |right| and |up|) get no ray.
#include "povray_camera.hpp"

namespace {

using namespace vermeer;
using namespace vermeer::povray_camera;

class Fisheye final : public Camera {
 public:
  explicit Fisheye(const ParameterMap& p) : f_(make_frame(p, AngleSetsDirection::No)) {
    right_length_ = glm::length(f_.right);
    up_length_ = glm::length(f_.up);
    normalise(f_);
  }

  bool generate_ray(const CameraSample& s, Ray& ray) const noexcept override {
    const double x0 = 2 * centred_x(s) * right_length_;
    const double y0 = 2 * centred_y(s) * up_length_;
    const double rad = std::sqrt(x0 * x0 + y0 * y0);
    if (rad > 1.0) return false;
    const double phi = rad == 0.0 ? 0.0 : x0 < 0.0 ? kPi - std::asin(y0 / rad) : std::asin(y0 / rad);
    const double theta = rad * f_.angle * kPi / 360.0;
    const Vec3 d = std::cos(phi) * std::sin(theta) * f_.right + std::sin(phi) * std::sin(theta) * f_.up +
                   std::cos(theta) * f_.direction;
    return finish_ray(f_.location, d, s, ray);
  }

 private:
  Frame f_;
  double right_length_ = 1, up_length_ = 1;
};

}  // namespace

VERMEER_CAMERA_PLUGIN(Fisheye, "fisheye", "POV-Ray's fisheye camera", kCommonParameters)
