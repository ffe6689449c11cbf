#pragma once
// Motion blur, a Vermeer extension (POV-Ray 3.7 has none): an object's
// `motion { translate <...> rotate <...> scale <...> }` is the extra
// transform it has reached at shutter time 1; at time 0 it stands where
// the scene places it, and in between each step grows linearly (a
// translation by t v, a rotation by t times its angles, a scale from 1
// towards its factors), so a rotation of any angle, even past 360 degrees,
// turns as far as it says. The camera's `shutter <open, close>` says which
// times the image sees (description::Camera).

#include <vermeer/math.hpp>
#include <vermeer/source_location.hpp>

#include <vector>

namespace vermeer::description {

struct MotionStep {
  enum class Kind { Translate, Rotate, Scale };
  Kind kind = Kind::Translate;
  Vec3 amount{0};  ///< the vector, the degrees about x, y, z, or the factors, at time 1
};

struct Motion {
  /// Applied in order, the first written first; empty: the object does not move.
  std::vector<MotionStep> steps;
  /// The object's transforms written after `motion`: the motion sits
  /// between the transforms before it and these (its world placement at
  /// time t is parent * after * motion(t) * before).
  Mat4 after{1.0};
  SourceLocation where;
  bool moves() const { return !steps.empty(); }
};

}  // namespace vermeer::description
