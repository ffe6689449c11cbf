#pragma once
// A moving solid's placement over the shutter, in world space: the map
// P(t) from where the solid stands at time 0 to where it stands at time t,
// a product of steps - fixed matrices, and translations, rotations and
// scales that grow linearly in t (description/motion.hpp). A moving solid
// is intersected by taking the ray back to time 0, P(t)^-1, so primitives
// and CSG never see the time; shading places the hit with P(t).
//
// Bounds over a time span are what Embree's motion blur needs (Embree 3,
// rtcSetGeometryTimeStepCount: the bounds of each time step, linearly
// interpolated in between). They are made conservative without any tuned
// margin: the box corners' paths are sampled, and each sample box widened
// by a bound on how fast a corner moves (a Lipschitz constant derived step
// by step) times half the sample spacing.

#include <vermeer/description/motion.hpp>
#include <vermeer/math.hpp>

#include <memory>
#include <vector>

namespace vermeer {

class MotionPath {
 public:
  struct Step {
    enum class Kind { Fixed, Translate, Rotate, Scale };
    Kind kind = Kind::Fixed;
    Vec3 amount{0};         ///< translate vector, rotation in radians (x, y, z), or scale factors at t = 1
    Mat4 matrix{1.0};       ///< Fixed
    Mat4 inverse{1.0};      ///< Fixed
  };

  /// The motion of an object whose placement is parent * after * motion(t) * before,
  /// for `outer` the motion of its ancestors (or null): outer(t) * F motion(t) F^-1
  /// with F = parent * after.
  static std::shared_ptr<const MotionPath> compose(const description::Motion& motion, const Mat4& parent,
                                                   const std::shared_ptr<const MotionPath>& outer);

  /// P(t): world at time 0 to world at time t.
  Mat4 at(double t) const;
  /// P(t)^-1, from the inverses of the steps (no matrix inversion).
  Mat4 inverse_at(double t) const;
  /// A box holding every point of `rest` (a box at time 0) at every time in [t0, t1].
  Bounds3 swept_bounds(const Bounds3& rest, double t0, double t1) const;
  /// How many Embree time steps give tight bounds: 2 for translations and
  /// scales, one more for every 15 degrees a rotation turns.
  int time_steps() const;
  /// True when the steps have some motion (not only fixed matrices).
  bool moves() const;

  std::vector<Step> steps;  ///< applied to a point in order
};

}  // namespace vermeer
