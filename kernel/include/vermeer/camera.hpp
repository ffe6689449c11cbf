#pragma once
#include <vermeer/math.hpp>
#include <vermeer/ray.hpp>

namespace vermeer {

/// Where on the film, the lens and the shutter a camera ray is taken.
struct CameraSample {
  Vec2 film{0.5};  ///< (0,0) top-left corner of the image, (1,1) bottom-right
  Vec2 lens{0.5};  ///< in [0,1)^2; ignored by pinhole cameras
  double time = 0;
};

class Camera {
 public:
  virtual ~Camera() = default;
  /// A world-space ray for the sample; false where the projection has no
  /// ray (outside a fisheye's circle, say): the sample is black and fully
  /// transparent, as in POV-Ray.
  virtual bool generate_ray(const CameraSample& sample, Ray& ray) const noexcept = 0;
  /// True when the camera draws lens samples (depth of field).
  virtual bool uses_lens() const noexcept { return false; }
};

}  // namespace vermeer
