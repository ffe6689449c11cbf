#pragma once
#include <vermeer/math.hpp>

namespace vermeer {

/// A ray origin + t * direction. The direction need not be unit length:
/// an object's inverse transform maps a world ray to its own space without
/// renormalising, so t means the same distance along the ray in both.
struct Ray {
  Vec3 origin{0};
  Vec3 direction{0, 0, 1};
  double time = 0;  ///< shutter time in [0,1]; 0 when the scene has no motion
};

}  // namespace vermeer
