/// @plugin panoramic
/// POV-Ray's panoramic camera (POV-Ray 3.7 documentation, "Panoramic
/// projection"; Glassner, Graphics Gems III): a cylindrical projection, 180
/// degrees across the width, the height mapped through tan of up to ±90
/// degrees. `angle` is not used.
#include "povray_camera.hpp"

namespace {

using namespace vermeer;
using namespace vermeer::povray_camera;

class Panoramic final : public Camera {
 public:
  explicit Panoramic(const ParameterMap& p) : f_(make_frame(p, AngleSetsDirection::No)) {}

  bool generate_ray(const CameraSample& s, Ray& ray) const noexcept override {
    const double x0 = (1.0 - s.film.x) * kPi;
    const double y0 = 2 * centred_y(s) * kPi / 2;
    // Straight up or down: POV-Ray substitutes a huge finite slope.
    const double ty = std::abs(kPi / 2 - std::abs(y0)) < 1e-10 ? std::copysign(2e10, y0) : std::tan(y0);
    const Vec3 d = std::cos(x0) * f_.right + ty * f_.up + std::sin(x0) * f_.direction;
    return finish_ray(f_.location, d, s, ray);
  }

 private:
  Frame f_;
};

}  // namespace

VERMEER_CAMERA_PLUGIN(Panoramic, "panoramic", "POV-Ray's panoramic camera", kCommonParameters)
