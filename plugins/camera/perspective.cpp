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
/// POV-Ray 3.5+ applies the modifiers in a fixed order whatever the order
/// written (POV-Ray's parser, Parse_Camera): right, direction, then angle
/// (direction made unit and scaled to |right| / (2 tan(angle / 2))), up,
/// sky, location, then look_at:
///   direction = unit(look_at - location) * |direction|
///   right     = unit(sky x direction) * |right|, negated unless the given
///               vectors had (up x direction) . right > 0
///   up        = (unit direction x unit right) * |up|
/// The coordinate system is left-handed; the cross products are the usual
/// formula, so with the defaults right is +x, up +y and direction +z.
///
/// A ray for film position (u, v) in [0,1]^2 from the top-left leaves the
/// location along direction + (u - 0.5) right + (0.5 - v) up, normalised
/// (POV-Ray's CreateCameraRay; a pixel centre is u = (x + 0.5) / width).
#include <vermeer/plugin.hpp>

#include <cmath>

namespace {

using namespace vermeer;

class Perspective final : public Camera {
 public:
  explicit Perspective(const ParameterMap& p)
      : location_(p.get_vector("location")),
        right_(p.get_vector("right")),
        up_(p.get_vector("up")),
        direction_(p.get_vector("direction")) {
    const Vec3 sky = p.get_vector("sky");
    if (p.given("angle")) {
      const double angle = p.get_float("angle");
      if (!(angle >= 0.0)) throw ParameterError("negative viewing angle", p.where("angle"));
      if (angle >= 180.0) throw ParameterError("viewing angle has to be smaller than 180 degrees", p.where("angle"));
      if (angle > 0.0) {
        const double dl = glm::length(direction_);
        if (!(dl > 0)) throw ParameterError("camera direction must not be zero", p.where("direction"));
        direction_ = direction_ / dl * (glm::length(right_) / std::tan(angle * kPi / 360.0) / 2.0);
      }
    }
    if (p.given("look_at")) {
      const Vec3 look_at = p.get_vector("look_at");
      const double direction_length = glm::length(direction_);
      const double up_length = glm::length(up_);
      const double right_length = glm::length(right_);
      const double handedness = glm::dot(glm::cross(up_, direction_), right_);
      Vec3 d = look_at - location_;
      if (glm::dot(d, d) < 1e-10)
        throw ParameterError("camera location and look_at point must be different", p.where("look_at"));
      d = glm::normalize(d);
      Vec3 r = glm::cross(sky, d);
      // POV-Ray keeps the given right when sky and direction are parallel.
      if (std::abs(r.x) < 1e-10 && std::abs(r.y) < 1e-10 && std::abs(r.z) < 1e-10) r = right_;
      r = glm::normalize(r);
      const Vec3 u = glm::cross(d, r);
      direction_ = d * direction_length;
      right_ = r * (handedness > 0.0 ? right_length : -right_length);
      up_ = u * up_length;
    }
  }

  bool generate_ray(const CameraSample& sample, Ray& ray) const noexcept override {
    const double x = sample.film.x - 0.5;
    const double y = 0.5 - sample.film.y;
    const Vec3 d = direction_ + x * right_ + y * up_;
    const double len = glm::length(d);
    if (!(len > 0)) return false;
    ray.origin = location_;
    ray.direction = d / len;
    ray.time = sample.time;
    return true;
  }

 private:
  Vec3 location_, right_, up_, direction_;
};

const vm_param_decl kParams[] = {
    with_default("location", Vec3{0, 0, 0}, "the eye point"),
    // Optional without a default: the plugin asks ParameterMap::given.
    with_default("look_at", Vec3{0, 0, 1}, "the point the image centre sees (optional)"),
    with_default("right", Vec3{1.33, 0, 0}, "horizontal extent of the image plane"),
    with_default("up", Vec3{0, 1, 0}, "vertical extent of the image plane"),
    with_default("direction", Vec3{0, 0, 1}, "from the eye to the image-plane centre"),
    with_default("angle", 0.0, "horizontal field of view in degrees (optional)"),
    with_default("sky", Vec3{0, 1, 0}, "which way is up for look_at"),
};

}  // namespace

VERMEER_CAMERA_PLUGIN(Perspective, "perspective", "POV-Ray's perspective (pinhole) camera", kParams)
