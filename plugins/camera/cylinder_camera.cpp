/// @plugin cylinder
/// POV-Ray's four cylindrical cameras, `cylinder 1` to `cylinder 4`
/// (POV-Ray 3.7 documentation, "Cylindrical projection"; the formulas of
/// its CreateCameraRay, CYL_1_CAMERA to CYL_4_CAMERA):
///
/// | type | axis  | rays                                                     |
/// |------|-------|----------------------------------------------------------|
/// | 1    | up    | from the eye; `angle` degrees around up across the width  |
/// | 2    | right | from the eye; `angle` degrees around right up the height  |
/// | 3    | up    | like 1, but parallel along up (origin moves along up)     |
/// | 4    | right | like 2, but parallel along right (origin moves along right)|
///
/// `angle` defaults to 90. The other axis spans |up| (types 1, 3) or
/// |right| (types 2, 4) as POV-Ray's aspect ratio does; right, up and
/// direction are then made unit vectors. The type is the positional value
/// after the keyword.
#include "povray_camera.hpp"

#include <iterator>

namespace {

using namespace vermeer;
using namespace vermeer::povray_camera;

constexpr vm_param_decl kParameters[] = {
    required("type", VM_PARAM_INT, "which cylinder: 1, 2, 3 or 4", Positional),
    kCommonParameters[0], kCommonParameters[1], kCommonParameters[2], kCommonParameters[3],
    kCommonParameters[4], kCommonParameters[5], kCommonParameters[6],
};
static_assert(std::size(kCommonParameters) == 7, "cylinder repeats every common camera parameter");

class Cylinder final : public Camera {
 public:
  explicit Cylinder(const ParameterMap& p) : f_(make_frame(p, AngleSetsDirection::No)), type_(p.get_int("type")) {
    if (type_ < 1 || type_ > 4)
      throw ParameterError("invalid cylinder camera type, valid are types 1 to 4", p.where("type"));
    // POV-Ray's SetupCamera: the straight axis spans |up| or |right|.
    aspect_ = (type_ == 1 || type_ == 3) ? glm::length(f_.up) : glm::length(f_.right);
    normalise(f_);
    radians_ = f_.angle * kPi / 180.0;
  }

  bool generate_ray(const CameraSample& s, Ray& ray) const noexcept override {
    const double x0 = centred_x(s), y0 = centred_y(s);
    switch (type_) {
      case 1: {
        const double a = x0 * radians_;
        return finish_ray(f_.location, std::sin(a) * f_.right + y0 * aspect_ * f_.up + std::cos(a) * f_.direction, s, ray);
      }
      case 2: {
        const double a = y0 * radians_;
        return finish_ray(f_.location, x0 * aspect_ * f_.right + std::sin(a) * f_.up + std::cos(a) * f_.direction, s, ray);
      }
      case 3: {
        const double a = x0 * radians_;
        return finish_ray(f_.location + y0 * aspect_ * f_.up, std::sin(a) * f_.right + std::cos(a) * f_.direction, s, ray);
      }
      default: {
        const double a = y0 * radians_;
        return finish_ray(f_.location + x0 * aspect_ * f_.right, std::sin(a) * f_.up + std::cos(a) * f_.direction, s, ray);
      }
    }
  }

 private:
  Frame f_;
  int type_;
  double aspect_ = 1, radians_ = kPi / 2;
};

}  // namespace

VERMEER_CAMERA_PLUGIN(Cylinder, "cylinder", "POV-Ray's cylindrical cameras (types 1 to 4)", kParameters)
