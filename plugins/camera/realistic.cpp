/// @plugin realistic
/// A Vermeer camera beyond POV-Ray: a real lens system traced ray by ray
/// (Kolb, Mitchell and Hanrahan, "A realistic camera model for computer
/// graphics", SIGGRAPH 1995), read from a prescription file
/// (lens_system.hpp: radius, thickness, index, aperture per surface, in
/// mm). Each camera ray starts at its point of the film, goes towards a
/// point of the exit pupil (the lens sample) and is refracted
/// through every surface to the scene, or lost where an aperture stops it
/// (vignetting: such a ray is black and transparent); the lens's own
/// distortion and aberrations come with it. The film is focused by
/// tracing a paraxial ray from the point in focus through the lens.
///
/// | parameter      | type   | default    | meaning                                           |
/// |----------------|--------|------------|---------------------------------------------------|
/// | location … sky | vector | as POV-Ray | the camera frame; the front vertex sits at location, the axis along direction |
/// | lens_file      | file   | (required) | the prescription                                  |
/// | film_diagonal  | float  | 35         | the film's diagonal, mm (its shape: the image's)  |
/// | focus_distance | float  | look_at's  | from location to the plane in focus, scene units  |
/// | stop_diameter  | float  | the file's | the aperture stop's diameter, mm (at most the file's) |
/// | mm_per_unit    | float  | 1000       | millimetres in one scene unit                     |
/// | blur_samples   | float  | 37         | most lens samples per camera sample (or the fewest, with blur_samples_2) |
/// | confidence, variance | float | 0.9, 1/10000 | POV-Ray's adaptive stopping, as focal blur |
///
/// The lens samples cover the exit pupil as the film's centre sees it (a
/// disc on the rear vertex's plane), so the image's centre is exposed in
/// full; off the axis the part of the pupil outside that disc is not
/// sampled, which darkens the corners a little more than the lens does.
/// Not modelled: the cos^4 fall-off of irradiance across the film (each
/// ray carries radiance), dispersion, reflections inside the lens.
#include "lens_system.hpp"
#include "povray_camera.hpp"

#include <iterator>

namespace {

using namespace vermeer;
using namespace vermeer::povray_camera;

constexpr vm_param_decl kParameters[] = {
    kCommonParameters[0], kCommonParameters[1], kCommonParameters[2], kCommonParameters[3],
    kCommonParameters[4], kCommonParameters[5], kCommonParameters[6],
    vm_param_decl{"lens_file", VM_PARAM_FILE, 0, 1, {0, 0, 0, 0, 0}, nullptr,
                  "the lens prescription: radius, thickness, index, aperture (mm) per surface, front first"},
    with_default("film_diagonal", 35.0, "the film's diagonal in mm"),
    with_default("focus_distance", 0.0, "distance in focus, scene units (default: to look_at)"),
    with_default("stop_diameter", 0.0, "the aperture stop's diameter in mm (default and most: the file's)"),
    with_default("mm_per_unit", 1000.0, "millimetres in one scene unit"),
    with_default("blur_samples", 37.0, "most lens samples per camera sample, or the fewest with blur_samples_2"),
    with_default("blur_samples_2", 0.0, "most lens samples, the second value of `blur_samples MIN, MAX`"),
    with_default("confidence", 0.9, "confidence that the adaptive stopping test is right, in (0, 1)"),
    with_default("variance", 1.0 / 10000.0, "the variance of a pixel's mean the stopping test accepts"),
};

Vec2 concentric_disc(const Vec2& u) {
  // Shirley and Chiu, "A Low Distortion Map Between Disk and Square", JGT 2(3), 1997.
  const double a = 2 * u.x - 1, b = 2 * u.y - 1;
  if (a == 0 && b == 0) return Vec2{0};
  if (std::abs(a) > std::abs(b)) {
    const double t = kPi / 4 * (b / a);
    return a * Vec2{std::cos(t), std::sin(t)};
  }
  const double t = kPi / 2 - kPi / 4 * (a / b);
  return b * Vec2{std::cos(t), std::sin(t)};
}

class Realistic final : public Camera {
 public:
  explicit Realistic(const ParameterMap& p) : f_(make_frame(p, AngleSetsDirection::No)) {
    try {
      lens_ = lens::LensSystem::read(p.get_file("lens_file"));
    } catch (const std::runtime_error& e) {
      throw ParameterError(e.what(), p.where("lens_file"));
    }
    if (p.given("stop_diameter")) {
      const double d = p.get_float("stop_diameter");
      bool found = false;
      for (auto& s : lens_.surfaces)
        if (s.radius == 0) {
          if (!(d > 0) || d > s.aperture)
            throw ParameterError("stop_diameter must lie in (0, " + std::to_string(s.aperture) + "], the file's stop",
                                 p.where("stop_diameter"));
          s.aperture = d;
          found = true;
        }
      if (!found) throw ParameterError("the lens has no aperture stop (a surface of radius 0)", p.where("stop_diameter"));
    }
    mm_per_unit_ = p.get_float("mm_per_unit");
    if (!(mm_per_unit_ > 0)) throw ParameterError("mm_per_unit must be above 0", p.where("mm_per_unit"));
    const double diagonal = p.get_float("film_diagonal");
    if (!(diagonal > 0)) throw ParameterError("film_diagonal must be above 0", p.where("film_diagonal"));
    // The film has the image's shape: |right| : |up|.
    const double aspect = glm::length(f_.right) / glm::length(f_.up);
    film_height_ = diagonal / std::sqrt(1 + aspect * aspect);
    film_width_ = film_height_ * aspect;
    double focus = p.get_float("focus_distance");
    if (!p.given("focus_distance")) {
      if (!p.given("look_at")) throw ParameterError("give focus_distance or look_at", p.where("lens_file"));
      focus = glm::length(p.get_vector("look_at") - f_.location);
    }
    film_ = lens_.focus(focus * mm_per_unit_);
    if (!std::isfinite(film_))
      throw ParameterError("the lens brings no image of a point " + std::to_string(focus) + " away to a focus behind it",
                           p.where(p.given("focus_distance") ? "focus_distance" : "lens_file"));
    // The lens samples cover the exit pupil seen from the film's centre:
    // the widest disc about the axis, on the rear vertex's plane, whose
    // rays from the centre all pass (found by bisection; the set is a disc).
    // The centre of the image then loses no sample; off the axis the
    // apertures cut into it (vignetting).
    double lo = 0, hi = 0.5 * lens_.rear_aperture();
    for (int i = 0; i < 60; ++i) {
      const double mid = 0.5 * (lo + hi);
      Vec3 o{0, 0, film_}, d = Vec3{mid, 0, lens_.rear_vertex()} - o;
      (lens_.trace(o, d, true) ? lo : hi) = mid;
    }
    pupil_ = lo;
    if (!(pupil_ > 0)) throw ParameterError("no ray from the film's centre passes the lens", p.where("lens_file"));
    right_ = glm::normalize(f_.right);
    up_ = glm::normalize(f_.up);
    forward_ = glm::normalize(f_.direction);
    const double samples = p.get_float("blur_samples");
    if (p.given("blur_samples_2")) {
      sampling_.min_samples = static_cast<int>(samples);
      sampling_.max_samples = static_cast<int>(p.get_float("blur_samples_2"));
    } else {
      sampling_.max_samples = static_cast<int>(samples);
    }
    if (sampling_.max_samples < 1 || sampling_.min_samples < 0 || sampling_.min_samples > sampling_.max_samples)
      throw ParameterError("blur_samples must be at least 1, the fewest at most the most", p.where("blur_samples"));
    sampling_.confidence = p.get_float("confidence");
    sampling_.variance = p.get_float("variance");
    if (!(sampling_.confidence > 0 && sampling_.confidence < 1))
      throw ParameterError("confidence must lie between 0 and 1", p.where("confidence"));
  }

  bool generate_ray(const CameraSample& s, Ray& ray) const noexcept override {
    // The lens turns the image over: the film point behind the lower left
    // sees the upper right.
    const Vec3 film{-(s.film.x - 0.5) * film_width_, -(0.5 - s.film.y) * film_height_, film_};
    const Vec2 disc = pupil_ * concentric_disc(s.lens);
    Vec3 origin = film;
    Vec3 direction = Vec3{disc.x, disc.y, lens_.rear_vertex()} - film;
    if (!lens_.trace(origin, direction, true)) return false;
    // Lens coordinates (x, y, s) in mm to the camera frame: s runs back
    // from the front vertex at location, against direction.
    ray.origin = f_.location + (origin.x * right_ + origin.y * up_ - origin.z * forward_) / mm_per_unit_;
    ray.direction = direction.x * right_ + direction.y * up_ - direction.z * forward_;
    ray.time = s.time;
    return true;
  }

  bool uses_lens() const noexcept override { return true; }
  LensSampling lens_sampling() const noexcept override { return sampling_; }

 private:
  Frame f_;
  lens::LensSystem lens_;
  double mm_per_unit_ = 1000, film_width_ = 0, film_height_ = 0, film_ = 0;
  double pupil_ = 0;  ///< radius of the sampled disc on the rear vertex's plane, mm
  Vec3 right_{1, 0, 0}, up_{0, 1, 0}, forward_{0, 0, 1};
  LensSampling sampling_;
};

}  // namespace

VERMEER_CAMERA_PLUGIN(Realistic, "realistic",
                      "a lens system from its prescription, traced ray by ray (Kolb et al. 1995); a Vermeer camera",
                      kParameters)
