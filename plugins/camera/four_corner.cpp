/// @plugin four_corner
/// A Vermeer camera (POV-Ray has none like it): the image plane given by
/// its four corner points and the eye,
/// `camera { four_corner location <E> lower_left <LL> lower_right <LR> upper_left <UL> upper_right <UR> }`.
/// The point for film position (u, v) — (0, 0) the top-left corner — is the
/// bilinear interpolation of the corners,
/// P = (1 - v) ((1 - u) UL + u UR) + v ((1 - u) LL + u LR),
/// and the ray leaves the eye towards it. Any quadrilateral works, so
/// keystone and shear are the corners' business; with a rectangle
/// centred on location + direction, spanned by right and up, it is the
/// perspective camera.
///
/// | parameter   | type   | default      | meaning                     |
/// |-------------|--------|--------------|-----------------------------|
/// | location    | vector | <0,0,0>      | the eye point               |
/// | lower_left  | vector | <-0.665,-0.5,1> | the image's lower-left corner  |
/// | lower_right | vector | <0.665,-0.5,1>  | the image's lower-right corner |
/// | upper_left  | vector | <-0.665,0.5,1>  | the image's upper-left corner  |
/// | upper_right | vector | <0.665,0.5,1>   | the image's upper-right corner |
///
/// The defaults are the corners of POV-Ray's default perspective camera.
#include <vermeer/plugin.hpp>

#include <cmath>

namespace {

using namespace vermeer;

constexpr vm_param_decl kParameters[] = {
    with_default("location", Vec3{0, 0, 0}, "the eye point"),
    with_default("lower_left", Vec3{-0.665, -0.5, 1}, "the image plane's lower-left corner"),
    with_default("lower_right", Vec3{0.665, -0.5, 1}, "the image plane's lower-right corner"),
    with_default("upper_left", Vec3{-0.665, 0.5, 1}, "the image plane's upper-left corner"),
    with_default("upper_right", Vec3{0.665, 0.5, 1}, "the image plane's upper-right corner"),
};

class FourCorner final : public Camera {
 public:
  explicit FourCorner(const ParameterMap& p)
      : eye_(p.get_vector("location")),
        ll_(p.get_vector("lower_left")),
        lr_(p.get_vector("lower_right")),
        ul_(p.get_vector("upper_left")),
        ur_(p.get_vector("upper_right")) {}

  bool generate_ray(const CameraSample& s, Ray& ray) const noexcept override {
    const double u = s.film.x, v = s.film.y;
    const Vec3 top = (1 - u) * ul_ + u * ur_;
    const Vec3 bottom = (1 - u) * ll_ + u * lr_;
    const Vec3 d = (1 - v) * top + v * bottom - eye_;
    const double len = glm::length(d);
    // A corner at the eye gives no direction there: no ray.
    if (!(len > 0) || !std::isfinite(len)) return false;
    ray.origin = eye_;
    ray.direction = d / len;
    ray.time = s.time;
    return true;
  }

 private:
  Vec3 eye_, ll_, lr_, ul_, ur_;
};

}  // namespace

VERMEER_CAMERA_PLUGIN(FourCorner, "four_corner", "the image plane given by its four corners (a Vermeer extension)",
                      kParameters)
