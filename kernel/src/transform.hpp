#pragma once
// An object's placement: object-to-world and world-to-object in double,
// the normal matrix, and the conservative transformation of a point's
// rounding-error bound (Pharr, Jakob, Humphreys, "Physically Based
// Rendering", 4th ed., section 6.8.6 "Transformations of error bounds").

#include <vermeer/float_error.hpp>
#include <vermeer/math.hpp>
#include <vermeer/ray.hpp>

#include <cmath>

namespace vermeer {

class Transform {
 public:
  Transform() = default;
  explicit Transform(const Mat4& to_world)
      : to_world_(to_world),
        to_object_(glm::inverse(to_world)),
        // Normals transform by the inverse transpose of the linear part.
        normal_(glm::transpose(Mat3(to_object_))),
        identity_(to_world == Mat4(1.0)) {}

  bool identity() const { return identity_; }
  const Mat4& to_world() const { return to_world_; }
  const Mat4& to_object() const { return to_object_; }

  Vec3 point_to_world(const Vec3& p) const { return identity_ ? p : Vec3(to_world_ * Vec4(p, 1.0)); }
  Vec3 vector_to_world(const Vec3& v) const { return identity_ ? v : Vec3(to_world_ * Vec4(v, 0.0)); }
  Vec3 normal_to_world(const Vec3& n) const { return identity_ ? n : normal_ * n; }
  Vec3 point_to_object(const Vec3& p) const { return identity_ ? p : Vec3(to_object_ * Vec4(p, 1.0)); }
  Vec3 vector_to_object(const Vec3& v) const { return identity_ ? v : Vec3(to_object_ * Vec4(v, 0.0)); }

  /// The ray in object space; the direction is not renormalised, so t
  /// keeps its meaning (ray.hpp).
  Ray ray_to_object(const Ray& r) const {
    if (identity_) return r;
    return Ray{point_to_object(r.origin), vector_to_object(r.direction), r.time};
  }

  /// Bound on the world-space error of a transformed point whose object-
  /// space error is `error`. Each output component is a dot product of
  /// three terms plus a translation (gamma(3) of rounding), and the ray
  /// that later leaves the point is transformed back to object space by
  /// the inverse with a similar rounding; gamma(6) covers both so that an
  /// offset origin stays outside the error region in either space.
  Vec3 error_to_world(const Vec3& p, const Vec3& error) const {
    if (identity_) return error;
    Vec3 out{0};
    for (int i = 0; i < 3; ++i) {
      double propagated = 0, magnitude = std::abs(to_world_[3][i]);
      for (int j = 0; j < 3; ++j) {
        const double m = std::abs(to_world_[j][i]);  // glm is column-major: [column][row]
        propagated += m * error[j];
        magnitude += m * std::abs(p[j]);
      }
      out[i] = (1.0 + gamma_bound(6)) * propagated + gamma_bound(6) * magnitude;
    }
    return out;
  }

 private:
  Mat4 to_world_{1.0};
  Mat4 to_object_{1.0};
  Mat3 normal_{1.0};
  bool identity_ = true;
};

}  // namespace vermeer
