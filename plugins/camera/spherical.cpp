/// @plugin spherical
/// POV-Ray's spherical camera (POV-Ray 3.7 documentation, "Spherical
/// projection"): longitude across the width, latitude across the height,
/// `angle` degrees horizontally (default 360) and half that vertically.
/// (POV-Ray's second angle value, `angle H, V`, is not accepted yet.)
#include "povray_camera.hpp"

namespace {

using namespace vermeer;
using namespace vermeer::povray_camera;

/// Rodrigues' rotation of v about the unit axis a by angle t.
Vec3 rotate_about(const Vec3& v, const Vec3& a, double t) {
  return v * std::cos(t) + glm::cross(a, v) * std::sin(t) + a * glm::dot(a, v) * (1 - std::cos(t));
}

class Spherical final : public Camera {
 public:
  explicit Spherical(const ParameterMap& p) : f_(make_frame(p, AngleSetsDirection::No)) {
    h_angle_ = p.given("angle") ? f_.angle : 360.0;
    v_angle_ = h_angle_ * 0.5;
    right_axis_ = glm::normalize(f_.right);
    up_axis_ = glm::normalize(f_.up);
  }

  bool generate_ray(const CameraSample& s, Ray& ray) const noexcept override {
    const double y0 = centred_y(s) * v_angle_ / 360.0 * 2 * kPi;
    const double x0 = centred_x(s) * h_angle_ / 360.0 * 2 * kPi;
    // POV-Ray rotates direction about right by -y0, then about up by x0,
    // with its left-handed rotation sense (a negated angle in right-handed terms).
    const Vec3 v1 = rotate_about(f_.direction, right_axis_, -y0);
    return finish_ray(f_.location, rotate_about(v1, up_axis_, -x0), s, ray);
  }

 private:
  Frame f_;
  double h_angle_ = 360, v_angle_ = 180;
  Vec3 right_axis_, up_axis_;
};

}  // namespace

VERMEER_CAMERA_PLUGIN(Spherical, "spherical", "POV-Ray's spherical camera", kCommonParameters)
