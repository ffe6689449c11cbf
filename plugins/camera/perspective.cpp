/// @plugin perspective
/// POV-Ray's default pinhole camera (POV-Ray 3.7 documentation, "Camera",
/// "Perspective projection", "Placing the Camera").
///
/// | parameter | type   | placement | default      | meaning                                 |
/// |-----------|--------|-----------|--------------|-----------------------------------------|
/// | location  | vector | named     | <0,0,0>      | the eye point                           |
/// | look_at   | vector | named     | (none)       | point the centre of the image sees      |
/// | right     | vector | named     | <1.33,0,0>   | image-plane horizontal extent           |
/// | up        | vector | named     | <0,1,0>      | image-plane vertical extent             |
/// | direction | vector | named     | <0,0,1>      | eye to image-plane centre               |
/// | angle     | float  | named     | (none)       | horizontal field of view, degrees       |
/// | sky       | vector | named     | <0,1,0>      | the "up" look_at keeps the image upright|
///
/// The modifiers apply in POV-Ray's fixed order (povray_camera.hpp): with
/// `angle`, direction is made unit and scaled to |right| / (2 tan(angle/2));
/// `look_at` then turns direction towards the point, right to sky x
/// direction (keeping the handedness the given vectors had) and up to
/// direction x right, each keeping its length. The coordinate system is
/// left-handed: with the defaults right is +x, up +y and direction +z.
///
/// A ray for film position (u, v) leaves the location along
/// direction + (u - 0.5) right + (0.5 - v) up (POV-Ray's CreateCameraRay;
/// a pixel centre is u = (x + 0.5) / width).
#include "povray_camera.hpp"

namespace {

using namespace vermeer;
using namespace vermeer::povray_camera;

class Perspective final : public Camera {
 public:
  explicit Perspective(const ParameterMap& p) : f_(make_frame(p, AngleSetsDirection::Yes)) {}

  bool generate_ray(const CameraSample& s, Ray& ray) const noexcept override {
    return finish_ray(f_.location, f_.direction + centred_x(s) * f_.right + centred_y(s) * f_.up, s, ray);
  }

 private:
  Frame f_;
};

}  // namespace

VERMEER_CAMERA_PLUGIN(Perspective, "perspective", "POV-Ray's perspective (pinhole) camera", kCommonParameters)
