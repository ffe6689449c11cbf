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

/// How many lens samples one camera sample takes, and when it may stop
/// early: POV-Ray's focal blur (documentation "Focal Blur": blur_samples
/// min and max, confidence, variance).
struct LensSampling {
  int min_samples = 0;      ///< the confidence test is made only from this many on
  int max_samples = 0;      ///< 0: the camera draws no lens samples
  double confidence = 0.9;  ///< in (0, 1)
  double variance = 1.0 / 10000.0;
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
  /// The lens sampling the camera asks for; read only when uses_lens().
  virtual LensSampling lens_sampling() const noexcept { return {}; }
};

}  // namespace vermeer
