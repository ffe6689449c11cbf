/// @plugin orthographic
/// POV-Ray's orthographic camera (POV-Ray 3.7 documentation, "Orthographic
/// projection"): parallel rays along direction, from points of the image
/// plane location + (u - 0.5) right + (0.5 - v) up.
///
/// Parameters: those of every POV-Ray camera (see perspective). As in
/// POV-Ray's parser, when neither `up` nor `right` is given, or `angle` is,
/// right and up are scaled by |look_at - location| / |direction| so the view
/// covers what the perspective camera would show at the look_at distance.
#include "povray_camera.hpp"

namespace {

using namespace vermeer;
using namespace vermeer::povray_camera;

class Orthographic final : public Camera {
 public:
  explicit Orthographic(const ParameterMap& p) : f_(make_frame(p, AngleSetsDirection::Yes)) {
    if ((!f_.had_up && !f_.had_right) || f_.had_angle) {
      const double k1 = glm::length(p.get_vector("look_at") - f_.location);
      const double k2 = glm::length(f_.direction);
      if (k1 > 1e-10 && k2 > 1e-10) {
        f_.right *= k1 / k2;
        f_.up *= k1 / k2;
      }
    }
  }

  bool generate_ray(const CameraSample& s, Ray& ray) const noexcept override {
    return finish_ray(f_.location + centred_x(s) * f_.right + centred_y(s) * f_.up, f_.direction, s, ray);
  }

 private:
  Frame f_;
};

}  // namespace

VERMEER_CAMERA_PLUGIN(Orthographic, "orthographic", "POV-Ray's orthographic (parallel) camera", kCommonParameters)
