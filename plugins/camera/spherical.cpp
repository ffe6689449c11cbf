/// @plugin spherical
/// POV-Ray's spherical camera (POV-Ray 3.7 documentation, "Spherical
/// projection"): longitude across the width, latitude across the height,
/// `angle H` degrees horizontally (default 360) and half that vertically,
/// or `angle H, V` for both (POV-Ray's H_Angle and V_Angle; the scene
/// language hands a keyword's second value to the parameter `angle_2`).
#include "povray_camera.hpp"

#include <iterator>

namespace {

using namespace vermeer;
using namespace vermeer::povray_camera;

constexpr vm_param_decl kParameters[] = {
    kCommonParameters[0], kCommonParameters[1], kCommonParameters[2], kCommonParameters[3],
    kCommonParameters[4], kCommonParameters[5], kCommonParameters[6],
    with_default("angle_2", 180.0, "vertical field of view in degrees, the second value of `angle H, V` "
                                   "(default half the horizontal angle)"),
};
static_assert(std::size(kCommonParameters) == 7, "spherical repeats every common camera parameter");

/// Rodrigues' rotation of v about the unit axis a by angle t.
Vec3 rotate_about(const Vec3& v, const Vec3& a, double t) {
  return v * std::cos(t) + glm::cross(a, v) * std::sin(t) + a * glm::dot(a, v) * (1 - std::cos(t));
}

class Spherical final : public Camera {
 public:
  explicit Spherical(const ParameterMap& p) : f_(make_frame(p, AngleSetsDirection::No)) {
    h_angle_ = p.given("angle") ? f_.angle : 360.0;
    v_angle_ = p.given("angle_2") ? p.get_float("angle_2") : h_angle_ * 0.5;
    if (v_angle_ < 0.0) throw ParameterError("negative vertical angle not allowed", p.where("angle_2"));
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

VERMEER_CAMERA_PLUGIN(Spherical, "spherical", "POV-Ray's spherical camera", kParameters)
