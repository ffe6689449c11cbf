#include "transforms.hpp"

#include <cmath>

namespace vermeer::lang {

Mat4 translate_matrix(const Vec3& t) {
  Mat4 m(1.0);
  m[3] = Vec4(t, 1.0);
  return m;
}

Mat4 scale_matrix(const Vec3& s) {
  Mat4 m(1.0);
  m[0][0] = s.x;
  m[1][1] = s.y;
  m[2][2] = s.z;
  return m;
}

Mat4 rotate_matrix(const Vec3& degrees) {
  const Vec3 r = degrees * (kPi / 180.0);
  // glm is column-major: m[column][row].
  Mat4 rx(1.0), ry(1.0), rz(1.0);
  const double cx = std::cos(r.x), sx = std::sin(r.x);
  rx[1][1] = cx; rx[2][1] = -sx; rx[1][2] = sx; rx[2][2] = cx;    // y' = y c - z s; z' = y s + z c
  const double cy = std::cos(r.y), sy = std::sin(r.y);
  ry[0][0] = cy; ry[2][0] = sy; ry[0][2] = -sy; ry[2][2] = cy;    // x' = x c + z s; z' = -x s + z c
  const double cz = std::cos(r.z), sz = std::sin(r.z);
  rz[0][0] = cz; rz[1][0] = -sz; rz[0][1] = sz; rz[1][1] = cz;    // x' = x c - y s; y' = x s + y c
  return rz * ry * rx;
}

Mat4 pov_matrix(const double (&m)[12]) {
  // With row vectors p' = p·M, so POV-Ray's row j is glm's column j.
  Mat4 out(1.0);
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 3; ++i) out[j][i] = m[j * 3 + i];
  return out;
}

}  // namespace vermeer::lang
