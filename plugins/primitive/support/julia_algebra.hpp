#pragma once
// The iterations behind julia_fractal (POV-Ray 3.7 documentation, "Julia
// Fractal"; the formulas are those of POV-Ray's quatern.cpp and
// hcmplx.cpp, by Pascal Massimino): z <- f(z) + c in four dimensions, a
// point of 3-space taken into 4-space by the slice hyperplane
// s . (x, y, z, w) = d. A point is in the set when |z|^2 stays at most the
// exit value for max_iteration steps.
//
// Three queries per algebra and function, each filling the orbit (the
// "iteration stack": z_0 .. z_n, one array per component):
//   iterate   - whether the point is in the set;
//   estimate  - the same, plus how far the ray may step: POV-Ray's lower
//               bound on the distance to the set (quaternions) or a
//               Newton-like step along the ray (hypercomplex), or the
//               precision step when no better step is known;
//   normal    - the gradient of |z_n|^2 (up to a positive factor) from the
//               Jacobian of the orbit, after an iterate of an inside point.
//
// Hypercomplex numbers are commutative: x + yi + zj + wk with ij = k,
// i^2 = j^2 = -1, k^2 = 1. They split into two complex numbers ("duplex
// form", a = (x - w) + (y + z)i, b = (x + w) + (y - z)i) on which an
// analytic function acts separately; POV-Ray's hypercomplex functions are
// evaluated that way.
#include <cmath>

namespace vermeer::plugin_support::julia {

enum class Algebra { Quaternion, Hypercomplex };

/// POV-Ray's sub types. The analytic functions act on hypercomplex
/// numbers only; quaternions take sqr and cube.
enum class Function {
  Sqr, Cube, Reciprocal, Exp, Ln, Sin, Asin, Cos, Acos, Tan, Atan, Sinh, Asinh, Cosh, Acosh, Tanh, Atanh
};

/// fractal.cpp's tolerance (the march's smallest step, the bisection's
/// end) and hcmplx.cpp's (the slope below which no Newton step is taken).
inline constexpr double kMarchTolerance = 1e-7;
inline constexpr double kSlopeTolerance = 1e-8;

struct Spec {
  Algebra algebra = Algebra::Quaternion;
  Function function = Function::Sqr;
  double c[4] = {1, 0, 0, 0};      ///< the Julia parameter
  double slice[4] = {0, 0, 0, 1};  ///< unit normal of the slice hyperplane (t component nonzero)
  double slice_distance = 0;
  int iterations = 20;
  double step = 1.0 / 20;  ///< 1 / precision: the march's smallest step
  double exit_value = 4;   ///< |z|^2 above this escapes
  double radius = 2;       ///< the bounding sphere about the origin
};

/// The escape radius and bound (POV-Ray's Fractal::Compute_BBox): for
/// quaternions 1 + |c| (plus the tolerance, so c = 0 still bounds), at
/// most 2; hypercomplex sets are bounded by 4.
inline void set_bounds(Spec& s) {
  if (s.algebra == Algebra::Quaternion) {
    double r = 1.0 + std::sqrt(s.c[0] * s.c[0] + s.c[1] * s.c[1] + s.c[2] * s.c[2] + s.c[3] * s.c[3]);
    r += kMarchTolerance;
    if (r > 2.0) r = 2.0;
    s.radius = r;
    s.exit_value = r * r + kMarchTolerance;
  } else {
    s.radius = 4;
    s.exit_value = 16;
  }
}

/// The orbit: z[k][i] is component k of z_i, i = 0 .. iterations.
struct Orbit {
  double* z[4];
};

struct Complex {
  double x, y;
};

inline Complex mul(Complex a, Complex b) { return {a.x * b.x - a.y * b.y, a.x * b.y + a.y * b.x}; }
/// a / b; POV-Ray leaves the target unchanged when b is 0 (Complex_Div).
inline Complex div(Complex a, Complex b, Complex unchanged) {
  const double m = b.x * b.x + b.y * b.y;
  if (m == 0) return unchanged;
  const double bx = b.x / m, by = -b.y / m;
  return {a.x * bx - a.y * by, a.x * by + a.y * bx};
}
inline Complex ln(Complex a) { return {std::log(std::sqrt(a.x * a.x + a.y * a.y)), std::atan2(a.y, a.x)}; }
inline Complex csqrt(Complex a) {
  if (a.x == 0 && a.y == 0) return {0, 0};
  const double mag = std::sqrt(std::sqrt(a.x * a.x + a.y * a.y)), theta = std::atan2(a.y, a.x) / 2;
  return {mag * std::cos(theta), mag * std::sin(theta)};
}
inline Complex catanh(Complex a, Complex unchanged) {
  if (a.x == 0) return {0, std::atan(a.y)};
  if (std::fabs(a.x) == 1.0 && a.y == 0) return unchanged;
  if (std::fabs(a.x) < 1.0 && a.y == 0) return {std::log((1 + a.x) / (1 - a.x)) / 2, 0};
  const Complex q = ln(div({1 + a.x, a.y}, {1 - a.x, -a.y}, {0, 0}));
  return {0.5 * q.x, 0.5 * q.y};
}

/// The analytic functions as hcmplx.cpp's Complex_* define them (the
/// branch cuts and degenerate cases included: where POV-Ray leaves its
/// target unwritten, the target here is the value it had, `unchanged`).
inline Complex apply(Function f, Complex a, Complex unchanged) {
  switch (f) {
    case Function::Exp: {
      const double e = std::exp(a.x);
      return {e * std::cos(a.y), e * std::sin(a.y)};
    }
    case Function::Ln: return ln(a);
    case Function::Sin: return {std::sin(a.x) * std::cosh(a.y), std::cos(a.x) * std::sinh(a.y)};
    case Function::Sinh: return {std::sinh(a.x) * std::cos(a.y), std::cosh(a.x) * std::sin(a.y)};
    case Function::Cos: return {std::cos(a.x) * std::cosh(a.y), -std::sin(a.x) * std::sinh(a.y)};
    case Function::Cosh: return {std::cosh(a.x) * std::cos(a.y), std::sinh(a.x) * std::sin(a.y)};
    case Function::Asin: {  // -i ln(i z + sqrt(1 - z^2))
      Complex t = mul(a, a);
      t = csqrt({1 - t.x, -t.y});
      t = ln({t.x - a.y, t.y + a.x});
      return {t.y, -t.x};
    }
    case Function::Acos: {  // -i ln(z + sqrt(z^2 - 1))
      Complex t = mul(a, a);
      t = csqrt({t.x - 1, t.y});
      t = ln({t.x + a.x, t.y + a.y});
      return {t.y, -t.x};
    }
    case Function::Asinh: {  // ln(z + sqrt(z^2 + 1))
      Complex t = mul(a, a);
      t = csqrt({t.x + 1, t.y});
      return ln({t.x + a.x, t.y + a.y});
    }
    case Function::Acosh: {  // ln(z + sqrt(z^2 - 1))
      Complex t = mul(a, a);
      t = csqrt({t.x - 1, t.y});
      return ln({a.x + t.x, a.y + t.y});
    }
    case Function::Atanh: return catanh(a, unchanged);
    case Function::Atan: {  // i/2 ln((1 - iz) / (1 + iz))
      if (a.x == 0 && a.y == 0) return {0, 0};
      if (a.y == 0) return {std::atan(a.x), 0};
      if (a.x == 0) {
        const Complex t = catanh({a.y, 0}, {a.y, 0});
        return {-t.y, t.x};
      }
      const Complex iz{-a.y, a.x};
      const Complex q = ln(div({1 - iz.x, -iz.y}, {1 + iz.x, iz.y}, {0, 0}));
      return {-q.y * 0.5, 0.5 * q.x};
    }
    case Function::Tan: {
      const double x = 2 * a.x, y = 2 * a.y, d = std::cos(x) + std::cosh(y);
      if (d == 0) return unchanged;
      return {std::sin(x) / d, std::sinh(y) / d};
    }
    case Function::Tanh: {
      const double x = 2 * a.x, y = 2 * a.y, d = std::cosh(x) + std::cos(y);
      if (d == 0) return unchanged;
      return {std::sinh(x) / d, std::sin(y) / d};
    }
    default: return a;
  }
}

struct H {
  double x, y, z, w;
};

/// Hypercomplex product (commutative).
inline H hmul(H a, H b) {
  return {a.x * b.x - a.y * b.y - a.z * b.z + a.w * b.w, a.y * b.x + a.x * b.y - a.w * b.z - a.z * b.w,
          a.z * b.x - a.w * b.y + a.x * b.z - a.y * b.w, a.w * b.x + a.z * b.y + a.y * b.z + a.x * b.w};
}
inline H hsqr(H a) {
  return {a.x * a.x - a.y * a.y - a.z * a.z + a.w * a.w, 2.0 * (a.x * a.y - a.z * a.w), 2.0 * (a.z * a.x - a.w * a.y),
          2.0 * (a.w * a.x + a.z * a.y)};
}
/// 1 / a, or false where a is a zero divisor (its determinant vanishes).
inline bool hreciprocal(H a, H& out) {
  const double det = ((a.x - a.w) * (a.x - a.w) + (a.y + a.z) * (a.y + a.z)) *
                     ((a.x + a.w) * (a.x + a.w) + (a.y - a.z) * (a.y - a.z));
  if (det == 0.0) return false;
  const double mod = a.x * a.x + a.y * a.y + a.z * a.z + a.w * a.w, t = a.x * a.w - a.y * a.z;
  out = {(a.x * mod - 2 * a.w * t) / det, (-a.y * mod - 2 * a.z * t) / det, (-a.z * mod - 2 * a.y * t) / det,
         (a.w * mod - 2 * a.x * t) / det};
  return true;
}
/// f applied to each half of the duplex form. `previous` stands for what
/// POV-Ray's HFunc leaves in its outputs' complex parts when a function
/// does not write them (it reuses the caller's variables).
inline H hfunc(Function f, H a, H previous) {
  const Complex pa{previous.x - previous.w, previous.y + previous.z}, pb{previous.x + previous.w, previous.y - previous.z};
  const Complex ra = apply(f, {a.x - a.w, a.y + a.z}, pa);
  const Complex rb = apply(f, {a.x + a.w, a.y - a.z}, pb);
  return {0.5 * (ra.x + rb.x), 0.5 * (ra.y + rb.y), 0.5 * (ra.y - rb.y), 0.5 * (rb.x - ra.x)};
}

inline H at(const Orbit& o, int i) { return {o.z[0][i], o.z[1][i], o.z[2][i], o.z[3][i]}; }
inline void store(const Orbit& o, int i, H v) {
  o.z[0][i] = v.x;
  o.z[1][i] = v.y;
  o.z[2][i] = v.z;
  o.z[3][i] = v.w;
}
inline double norm2(H v) { return v.x * v.x + v.y * v.y + v.z * v.z + v.w * v.w; }

/// z_0: the point, with w from the slice hyperplane.
inline H start(const Spec& s, const double p[3]) {
  return {p[0], p[1], p[2], (s.slice_distance - s.slice[0] * p[0] - s.slice[1] * p[1] - s.slice[2] * p[2]) / s.slice[3]};
}

/// One step z -> f(z) + c.
inline H step(const Spec& s, H v) {
  H r = v;
  if (s.algebra == Algebra::Quaternion) {
    const double d = v.y * v.y + v.z * v.z + v.w * v.w, x2 = v.x * v.x;
    if (s.function == Function::Cube) {
      const double t = 3.0 * x2 - d;
      r = {v.x * (x2 - 3.0 * d), v.y * t, v.z * t, v.w * t};
    } else {
      const double x = 2.0 * v.x;
      r = {x2 - d, x * v.y, x * v.z, x * v.w};
    }
  } else {
    switch (s.function) {
      case Function::Sqr:
      case Function::Cube:  // POV-Ray 3.7's hypercomplex cube iterates z^2 as well (hcmplx.cpp)
        r = hsqr(v);
        break;
      case Function::Reciprocal: {
        // POV-Ray ignores a zero divisor and uses what its variables held: z itself.
        H q;
        if (hreciprocal(v, q)) r = q;
        break;
      }
      default: r = hfunc(s.function, v, v); break;
    }
  }
  return {r.x + s.c[0], r.y + s.c[1], r.z + s.c[2], r.w + s.c[3]};
}

/// Whether p is in the set; fills the orbit up to the escape.
inline bool iterate(const Spec& s, const double p[3], const Orbit& o) {
  // POV-Ray 3.7's Iteration_HCompl_Func starts z (and w through the slice)
  // with y where z belongs (hcmplx.cpp); its images of those functions
  // depend on it, so it is kept for inside tests and the bisection, which
  // use this iteration.
  const double q[3] = {p[0], p[1], s.algebra == Algebra::Hypercomplex && s.function >= Function::Exp ? p[1] : p[2]};
  H v = start(s, q);
  store(o, 0, v);
  for (int i = 1; i <= s.iterations; ++i) {
    if (norm2(v) > s.exit_value) return false;
    v = step(s, v);
    store(o, i, v);
  }
  return true;
}

/// The normal after an orbit of n steps (POV-Ray's Normal_Calc_*): the
/// orbit's derivative applied to z_n. Any positive length.
inline void normal(const Spec& s, int n, const Orbit& o, double out[3]) {
  if (s.algebra == Algebra::Quaternion) {
    // Rows of the Jacobian of z_n with respect to x, y, z of the point.
    double m[3][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}};
    H v = at(o, 0);
    for (int i = 1; i <= n; ++i) {
      for (auto& r : m) {
        if (s.function == Function::Cube) {
          const double tmp = v.y * v.y + v.z * v.z + v.w * v.w, x2 = v.x * v.x;
          const double x3 = x2 - tmp, x4 = 3.0 * x2 - tmp;
          const double d = 2.0 * (r[1] * v.y + r[2] * v.z + r[3] * v.w), d2 = 6.0 * v.x * r[0] - d;
          r[0] = (r[0] * x3 - v.x * d) * 3.0;
          r[1] = r[1] * x4 + v.y * d2;
          r[2] = r[2] * x4 + v.z * d2;
          r[3] = r[3] * x4 + v.w * d2;
        } else {
          const double t = r[0] * v.x - r[1] * v.y - r[2] * v.z - r[3] * v.w;
          r[1] = r[0] * v.y + v.x * r[1];
          r[2] = r[0] * v.z + v.x * r[2];
          r[3] = r[0] * v.w + v.x * r[3];
          r[0] = t;
        }
      }
      v = at(o, i);
    }
    for (int k = 0; k < 3; ++k) out[k] = m[k][0] * v.x + m[k][1] * v.y + m[k][2] * v.z + m[k][3] * v.w;
    return;
  }
  // Hypercomplex: the derivative of z_n is the product of f'(z_i), a
  // hypercomplex number D; the gradient of |z_n|^2 is conj-like
  // combinations of D and z_n.
  H d = at(o, 0);
  double scale = 1.0;
  for (int i = 1; i < n; ++i) {
    const H zi = at(o, i);
    switch (s.function) {
      case Function::Sqr:
        d = hmul(zi, d);
        scale *= 2.0;
        break;
      case Function::Cube: d = hmul(zi, d); break;
      case Function::Reciprocal: {
        H r{0, 0, 0, 0};  // POV-Ray's uninitialised outputs; a zero divisor is not met on an orbit that stays bounded
        hreciprocal(zi, r);
        const H r2 = hsqr(r);
        d = hmul(d, H{-r2.x, -r2.y, -r2.z, -r2.w});
        break;
      }
      default: d = hmul(hfunc(s.function, zi, zi), d); break;
    }
  }
  if (s.function == Function::Sqr) scale *= 2.0;
  const H zn = at(o, n);
  const double n1 = zn.x * scale, n2 = zn.y * scale, n3 = zn.z * scale, n4 = zn.w * scale;
  out[0] = d.x * n1 + d.y * n2 + d.z * n3 + d.w * n4;
  out[1] = -d.y * n1 + d.x * n2 - d.w * n3 + d.z * n4;
  out[2] = -d.z * n1 - d.w * n2 + d.x * n3 + d.y * n4;
}

/// iterate() plus the step the march may take from p along the unit
/// direction dir (POV-Ray's D_Iteration_*): at least nothing is promised;
/// the march takes max(step, s.step).
inline bool estimate(const Spec& s, const double p[3], const double dir[3], const Orbit& o, double& step_out) {
  H v = start(s, p);
  store(o, 0, v);
  for (int i = 1; i <= s.iterations; ++i) {
    const double norm = norm2(v);
    if (norm > s.exit_value) {
      step_out = s.step;
      if (s.algebra == Algebra::Quaternion) {
        // Distance estimate: 1/2^i (or 1/3^i) |z_i| log|z_i|^2 / |P|, P the
        // product of z_0 .. z_{i-1} (POV-Ray's estimator).
        H q = at(o, 0);
        double power = s.function == Function::Cube ? 1.0 / 3.0 : 0.5;
        for (int j = 1; j < i; ++j) {
          const H zj = at(o, j);
          q = {q.x * zj.x - q.y * zj.y - q.z * zj.z - q.w * zj.w, q.x * zj.y + q.y * zj.x + q.w * zj.z - q.z * zj.w,
               q.x * zj.z + q.z * zj.x + q.y * zj.w - q.w * zj.y, q.x * zj.w + q.w * zj.x + q.z * zj.y - q.y * zj.z};
          power /= s.function == Function::Cube ? 3.0 : 2.0;
        }
        const double d = power * std::sqrt(norm / norm2(q)) * std::log(norm);
        if (std::isfinite(d)) step_out = d;
      } else {
        // A Newton step towards the level |z|^2 = 0 along the ray when the
        // gradient points against the ray and the step is within 1 to 30
        // precision steps.
        double n[3];
        normal(s, i - 1, o, n);
        double slope = n[0] * dir[0] + n[1] * dir[1] + n[2] * dir[2];
        if (slope < -kSlopeTolerance) {
          slope = -2.0 * slope;
          if (norm > s.step * slope && norm < 30 * s.step * slope) step_out = norm / slope;
        }
      }
      return false;
    }
    v = step(s, v);
    store(o, i, v);
  }
  step_out = s.step;
  return true;
}

}  // namespace vermeer::plugin_support::julia
