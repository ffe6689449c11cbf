#pragma once
// The camera frame every POV-Ray projection shares: location, direction,
// right and up after POV-Ray 3.7's fixed order of modifiers (Parse_Camera:
// up, right, angle — which resizes direction only for the perspective and
// orthographic projections — then look_at with sky), and the film-position
// conventions of its CreateCameraRay. Header-only, inside the camera
// plugins' folder: each projection is its own plugin, and this is what they
// have in common, not SDK.

#include <vermeer/plugin.hpp>

#include <cmath>

namespace vermeer::povray_camera {

/// The parameters every POV-Ray camera takes. `angle` defaults to 90, as
/// POV-Ray's; the perspective camera uses it only when given.
inline constexpr vm_param_decl kCommonParameters[] = {
    with_default("location", Vec3{0, 0, 0}, "the eye point"),
    with_default("look_at", Vec3{0, 0, 1}, "the point the image centre sees (optional)"),
    with_default("right", Vec3{1.33, 0, 0}, "horizontal extent of the image plane"),
    with_default("up", Vec3{0, 1, 0}, "vertical extent of the image plane"),
    with_default("direction", Vec3{0, 0, 1}, "from the eye to the image-plane centre"),
    with_default("angle", 90.0, "field of view in degrees (its meaning depends on the projection)"),
    with_default("sky", Vec3{0, 1, 0}, "which way is up for look_at"),
};

struct Frame {
  Vec3 location, direction, right, up;
  double angle = 90.0;
  bool had_angle = false, had_up = false, had_right = false;
};

enum class AngleSetsDirection { No, Yes };

inline Frame make_frame(const ParameterMap& p, AngleSetsDirection angle_sets_direction) {
  Frame f{p.get_vector("location"), p.get_vector("direction"), p.get_vector("right"), p.get_vector("up")};
  const Vec3 sky = p.get_vector("sky");
  const Vec3 look_at = p.get_vector("look_at");
  f.angle = p.get_float("angle");
  f.had_angle = p.given("angle");
  f.had_up = p.given("up");
  f.had_right = p.given("right");
  if (f.had_angle) {
    if (f.angle < 0.0) throw ParameterError("negative viewing angle", p.where("angle"));
    if (angle_sets_direction == AngleSetsDirection::Yes) {
      if (f.angle >= 180.0) throw ParameterError("viewing angle has to be smaller than 180 degrees", p.where("angle"));
      if (f.angle > 0.0) {
        const double dl = glm::length(f.direction);
        if (!(dl > 0)) throw ParameterError("camera direction must not be zero", p.where("direction"));
        f.direction = f.direction / dl * (glm::length(f.right) / std::tan(f.angle * kPi / 360.0) / 2.0);
      }
    }
  }
  if (p.given("look_at")) {
    const double direction_length = glm::length(f.direction);
    const double up_length = glm::length(f.up);
    const double right_length = glm::length(f.right);
    const double handedness = glm::dot(glm::cross(f.up, f.direction), f.right);
    Vec3 d = look_at - f.location;
    if (glm::dot(d, d) < 1e-10)
      throw ParameterError("camera location and look_at point must be different", p.where("look_at"));
    d = glm::normalize(d);
    Vec3 r = glm::cross(sky, d);
    // POV-Ray keeps the given right when sky and direction are parallel.
    if (std::abs(r.x) < 1e-10 && std::abs(r.y) < 1e-10 && std::abs(r.z) < 1e-10) r = f.right;
    r = glm::normalize(r);
    f.direction = d * direction_length;
    f.right = r * (handedness > 0.0 ? right_length : -right_length);
    f.up = glm::cross(d, r) * up_length;
  }
  return f;
}

/// The angular projections (fisheye, ultra wide angle, omnimax) work with
/// unit vectors; POV-Ray normalises them after noting their lengths.
inline void normalise(Frame& f) {
  f.right = glm::normalize(f.right);
  f.up = glm::normalize(f.up);
  f.direction = glm::normalize(f.direction);
}

/// Film position (u, v), (0,0) the top-left corner, in POV-Ray's centred
/// coordinates: x0 = u - 0.5 grows rightwards, y0 = 0.5 - v upwards.
inline double centred_x(const CameraSample& s) { return s.film.x - 0.5; }
inline double centred_y(const CameraSample& s) { return 0.5 - s.film.y; }

inline bool finish_ray(const Vec3& origin, const Vec3& direction, const CameraSample& s, Ray& ray) {
  const double len = glm::length(direction);
  if (!(len > 0) || !std::isfinite(len)) return false;
  ray.origin = origin;
  ray.direction = direction / len;
  ray.time = s.time;
  return true;
}

}  // namespace vermeer::povray_camera
