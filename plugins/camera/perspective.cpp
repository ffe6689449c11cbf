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
///
/// Focal blur (documentation "Focal Blur"; POV-Ray 3.7's JitterCameraRay):
///
/// | parameter      | type  | default  | meaning                                          |
/// |----------------|-------|----------|--------------------------------------------------|
/// | aperture       | float | 0        | lens size; 0 is the pinhole                      |
/// | focal_point    | vector| (none)   | a point in focus; default distance: see below    |
/// | blur_samples   | float | 0        | `blur_samples MAX` or `blur_samples MIN, MAX`    |
/// | confidence     | float | 0.9      | confidence of the adaptive stopping test         |
/// | variance       | float | 1/10000  | variance the stopping test accepts               |
///
/// With aperture and blur samples the eye moves to a point of a lens disc
/// across the plane of right and up (POV-Ray's XPerp = up x direction and
/// YPerp = direction x XPerp) and the ray turns to pass through the same
/// point of the focal plane, at the focal distance along direction. POV-Ray
/// scales its lens sample grid, a disc of radius 1/2, by aperture / 2, so
/// the lens has radius aperture / 4. The focal distance is
/// |focal_point - location| before the camera's transforms; without
/// focal_point it is the length of direction after `angle` or `look_at`,
/// and 1 when neither is given (POV-Ray's Parse_Camera).
#include "povray_camera.hpp"

#include <iterator>

namespace {

using namespace vermeer;
using namespace vermeer::povray_camera;

constexpr vm_param_decl kParameters[] = {
    kCommonParameters[0], kCommonParameters[1], kCommonParameters[2], kCommonParameters[3],
    kCommonParameters[4], kCommonParameters[5], kCommonParameters[6],
    with_default("aperture", 0.0, "focal blur: size of the lens (0: a pinhole, no blur)"),
    with_default("focal_point", Vec3{0, 0, 1}, "focal blur: a point in focus (optional)"),
    with_default("blur_samples", 0.0, "focal blur: most lens samples per camera sample, or the fewest when "
                                      "a second value gives the most"),
    with_default("blur_samples_2", 0.0, "focal blur: most lens samples, the second value of "
                                        "`blur_samples MIN, MAX`"),
    with_default("confidence", 0.9, "focal blur: confidence that the stopping test is right, in (0, 1)"),
    with_default("variance", 1.0 / 10000.0, "focal blur: the variance of a pixel's mean the stopping test "
                                            "accepts, in [0, 1]"),
};
static_assert(std::size(kCommonParameters) == 7, "perspective repeats every common camera parameter");

/// Shirley and Chiu's concentric map of the unit square onto the unit disc
/// ("A Low Distortion Map Between Disk and Square", JGT 2(3), 1997): it
/// keeps strata as strata.
Vec2 concentric_disc(const Vec2& u) {
  const double a = 2 * u.x - 1, b = 2 * u.y - 1;
  if (a == 0 && b == 0) return Vec2{0};
  if (std::abs(a) > std::abs(b)) {
    const double t = kPi / 4 * (b / a);
    return a * Vec2{std::cos(t), std::sin(t)};
  }
  const double t = kPi / 2 - kPi / 4 * (a / b);
  return b * Vec2{std::cos(t), std::sin(t)};
}

class Perspective final : public Camera {
 public:
  explicit Perspective(const ParameterMap& p) : f_(make_frame(p, AngleSetsDirection::Yes)) {
    const double aperture = p.get_float("aperture");
    const double samples = p.get_float("blur_samples");
    if (p.given("blur_samples_2")) {
      lens_.min_samples = static_cast<int>(samples);
      lens_.max_samples = static_cast<int>(p.get_float("blur_samples_2"));
      if (lens_.min_samples <= 0) throw ParameterError("illegal number of focal blur samples", p.where("blur_samples"));
      if (lens_.min_samples > lens_.max_samples)
        throw ParameterError("focal blur samples minimum must not be larger than maximum", p.where("blur_samples"));
    } else {
      lens_.max_samples = static_cast<int>(samples);
      if (p.given("blur_samples") && lens_.max_samples <= 0)
        throw ParameterError("illegal number of focal blur samples", p.where("blur_samples"));
    }
    lens_.confidence = p.get_float("confidence");
    if (!(lens_.confidence > 0 && lens_.confidence < 1))
      throw ParameterError("focal blur confidence must lie between 0 and 1", p.where("confidence"));
    lens_.variance = p.get_float("variance");
    if (!(lens_.variance >= 0 && lens_.variance <= 1))
      throw ParameterError("focal blur variance must lie in [0, 1]", p.where("variance"));
    // Direction_Length in Parse_Camera: set by angle or look_at, else 1.
    double focal = (f_.had_angle && f_.angle > 0) || p.given("look_at") ? glm::length(f_.direction) : 1.0;
    if (p.given("focal_point")) focal = glm::length(p.get_vector("focal_point") - f_.location);
    if (focal == 0.0) focal = 1.0;
    // POV-Ray's useFocalBlur: a non-zero aperture and some blur samples.
    if (aperture == 0.0 || lens_.max_samples <= 0) {
      lens_ = LensSampling{};
      return;
    }
    const double direction_length = glm::length(f_.direction);
    if (!(direction_length > 0)) throw ParameterError("camera direction must not be zero", p.where("direction"));
    focal_scale_ = focal / direction_length;
    lens_radius_ = aperture / 4;
    x_perp_ = glm::normalize(glm::cross(f_.up, f_.direction));
    y_perp_ = glm::normalize(glm::cross(f_.direction, x_perp_));
  }

  bool generate_ray(const CameraSample& s, Ray& ray) const noexcept override {
    const Vec3 d = f_.direction + centred_x(s) * f_.right + centred_y(s) * f_.up;
    if (lens_radius_ == 0.0) return finish_ray(f_.location, d, s, ray);
    // The eye moves across the lens; the ray still meets the pinhole ray
    // at the focal plane.
    const Vec2 disc = lens_radius_ * concentric_disc(s.lens);
    const Vec3 deflection = disc.x * x_perp_ - disc.y * y_perp_;
    return finish_ray(f_.location + deflection, d * focal_scale_ - deflection, s, ray);
  }

  bool uses_lens() const noexcept override { return lens_.max_samples > 0; }
  LensSampling lens_sampling() const noexcept override { return lens_; }

 private:
  Frame f_;
  LensSampling lens_;
  double lens_radius_ = 0, focal_scale_ = 1;
  Vec3 x_perp_{1, 0, 0}, y_perp_{0, 1, 0};
};

}  // namespace

VERMEER_CAMERA_PLUGIN(Perspective, "perspective", "POV-Ray's perspective (pinhole) camera, with focal blur", kParameters)
