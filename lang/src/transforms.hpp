#pragma once
// POV-Ray's transformations as object-to-world matrices (POV-Ray 3.7
// documentation, "Transformations"). POV-Ray is left-handed and multiplies
// row vectors; the numbers of each matrix are the same as for the usual
// column-vector form, so `rotate <a,b,c>` is Rz(c)·Ry(b)·Rx(a): x first,
// then y, then z, each by the left-hand rule (rotate <0,90,0> takes +x to -z).

#include <vermeer/math.hpp>

namespace vermeer::lang {

Mat4 translate_matrix(const Vec3& t);
Mat4 scale_matrix(const Vec3& s);
/// Degrees about x, then y, then z.
Mat4 rotate_matrix(const Vec3& degrees);
/// `matrix <m00,m01,m02, m10,m11,m12, m20,m21,m22, m30,m31,m32>`: POV-Ray's
/// rows (row-vector convention; the last row is the translation).
Mat4 pov_matrix(const double (&m)[12]);

}  // namespace vermeer::lang
