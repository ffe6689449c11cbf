#pragma once
// A polynomial surface P(x, y, z) = 0 of order n, with POV-Ray's
// coefficient order (POV-Ray 3.7 documentation, "Poly, Cubic and Quartic"):
// the terms x^i y^j z^k, i + j + k <= n, by decreasing i, then decreasing
// j, then decreasing k. For order 2 that is x^2, xy, xz, x, y^2, yz, y, z^2,
// z, 1; order n has (n+1)(n+2)(n+3)/6 terms (35 for a quartic).
//
// That order is exactly the nesting of Horner's rule,
//   P = (...(A_n x + A_{n-1}) x ...) + A_0,  A_i = Horner in y of B_ij,
//   B_ij = Horner in z of the c_ijk,
// so P, its gradient and its restriction to a ray are each one pass over
// the coefficients. Along a ray o + t d the same passes run on polynomials
// in t (each of x, y, z is linear in t), giving P(o + t d)'s coefficients.
//
// Roots along a ray: the ray's origin is first moved to its point nearest
// the object's origin (the surfaces of POV-Ray's scenes are built around
// it), so a distant camera does not make the coefficients huge and
// cancelling. Leading coefficients within their rounding bound of zero are
// dropped (the ray runs along an asymptotic direction; POV-Ray drops those
// below an absolute 1e-10 in polysolv.cpp). The roots are isolated and
// polished in double by support/polynomial.hpp, inside Fujiwara's bound on
// the roots' size when the ray is unbounded, then each gets Newton steps on
// P evaluated at the point itself (no coefficient rounding). A root counts
// beyond its error bound: P's rounding at the point (Higham's bound for
// Horner's rule, gamma(2n+4) times P evaluated on |c| and |p|) over P's
// slope along the ray.
#include "hit_list.hpp"
#include "polynomial.hpp"

#include <vermeer/float_error.hpp>
#include <vermeer/math.hpp>
#include <vermeer/ray.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace vermeer::plugin_support {

/// POV-Ray 3.7 accepts poly orders 2 to 35 (poly.h MAX_ORDER).
inline constexpr int kMaxSurfaceOrder = 35;
static_assert(kMaxSurfaceOrder <= kMaxPolynomialDegree, "the root finder must take every order");

constexpr int polynomial_term_count(int order) { return (order + 1) * (order + 2) * (order + 3) / 6; }

class AlgebraicSurface {
 public:
  AlgebraicSurface() = default;
  /// `coefficients` in POV-Ray's order; their count must be polynomial_term_count(order).
  AlgebraicSurface(int order, std::vector<double> coefficients) : n_(order), c_(std::move(coefficients)) {}

  int order() const { return n_; }

  /// P(p), and in `error` a bound on its rounding.
  double value(const Vec3& p, double& error) const noexcept {
    std::size_t term = 0;
    double px = 0, mx = 0;
    const Vec3 a = glm::abs(p);
    for (int i = n_; i >= 0; --i) {
      double py = 0, my = 0;
      for (int j = n_ - i; j >= 0; --j) {
        double pz = 0, mz = 0;
        for (int k = n_ - i - j; k >= 0; --k, ++term) {
          pz = pz * p.z + c_[term];
          mz = mz * a.z + std::abs(c_[term]);
        }
        py = py * p.y + pz;
        my = my * a.y + mz;
      }
      px = px * p.x + py;
      mx = mx * a.x + my;
    }
    error = gamma_bound(2 * n_ + 4) * mx;
    return px;
  }

  /// The gradient of P at p: the outward normal (P > 0 is outside).
  Vec3 gradient(const Vec3& p) const noexcept {
    std::size_t term = 0;
    // Horner with derivatives carried along: (value, d/dx, d/dy, d/dz).
    double P = 0, Px = 0, Py = 0, Pz = 0;
    for (int i = n_; i >= 0; --i) {
      double A = 0, Ay = 0, Az = 0;
      for (int j = n_ - i; j >= 0; --j) {
        double B = 0, Bz = 0;
        for (int k = n_ - i - j; k >= 0; --k, ++term) {
          Bz = Bz * p.z + B;
          B = B * p.z + c_[term];
        }
        Ay = Ay * p.y + A;
        A = A * p.y + B;
        Az = Az * p.y + Bz;
      }
      Px = Px * p.x + P;
      P = P * p.x + A;
      Py = Py * p.x + Ay;
      Pz = Pz * p.x + Az;
    }
    return {Px, Py, Pz};
  }

  /// c[0..n]: P(o + t d) = sum c[k] t^k; error[0..n]: bounds on their rounding.
  void along_ray(const Vec3& o, const Vec3& d, double* c, double* error) const noexcept {
    double X[kMaxSurfaceOrder + 1], MX[kMaxSurfaceOrder + 1];
    std::fill(X, X + n_ + 1, 0.0);
    std::fill(MX, MX + n_ + 1, 0.0);
    const Vec3 ao = glm::abs(o), ad = glm::abs(d);
    std::size_t term = 0;
    int deg_x = -1;  // degree of the running polynomial in t (-1: zero)
    for (int i = n_; i >= 0; --i) {
      double Y[kMaxSurfaceOrder + 1] = {}, MY[kMaxSurfaceOrder + 1] = {};
      int deg_y = -1;
      for (int j = n_ - i; j >= 0; --j) {
        double Z[kMaxSurfaceOrder + 1] = {}, MZ[kMaxSurfaceOrder + 1] = {};
        int deg_z = -1;
        for (int k = n_ - i - j; k >= 0; --k, ++term) {
          deg_z = times_linear(Z, MZ, deg_z, o.z, d.z, ao.z, ad.z);
          Z[0] += c_[term];
          MZ[0] += std::abs(c_[term]);
          deg_z = std::max(deg_z, 0);
        }
        deg_y = times_linear(Y, MY, deg_y, o.y, d.y, ao.y, ad.y);
        for (int k = 0; k <= deg_z; ++k) { Y[k] += Z[k]; MY[k] += MZ[k]; }
        deg_y = std::max(deg_y, deg_z);
      }
      deg_x = times_linear(X, MX, deg_x, o.x, d.x, ao.x, ad.x);
      for (int k = 0; k <= deg_y; ++k) { X[k] += Y[k]; MX[k] += MY[k]; }
      deg_x = std::max(deg_x, deg_y);
    }
    const double g = gamma_bound(4 * n_ + 4);
    for (int k = 0; k <= n_; ++k) {
      c[k] = X[k];
      error[k] = g * MX[k];
    }
  }

  bool inside(const Vec3& p) const noexcept {
    double error;
    return value(p, error) < 0;
  }

  /// Every crossing of the ray with the surface in (t_min, t_max).
  template <int N>
  void crossings(const Ray& ray, double t_min, double t_max, HitList<N>& out) const noexcept {
    const Vec3& d = ray.direction;
    const double dd = glm::dot(d, d);
    if (!(dd > 0)) return;
    const double dlen = std::sqrt(dd);
    // Move the origin to the ray's point nearest the object's origin.
    const double shift = -glm::dot(ray.origin, d) / dd;
    const Vec3 o = ray.origin + shift * d;
    const double shift_error =
        (gamma_bound(3) * (glm::length(ray.origin) + std::abs(shift) * dlen)) / dlen + gamma_bound(2) * std::abs(shift);

    double c[kMaxSurfaceOrder + 1], ce[kMaxSurfaceOrder + 1];
    along_ray(o, d, c, ce);
    int degree = n_;
    while (degree > 0 && std::abs(c[degree]) <= ce[degree]) --degree;
    if (degree == 0) return;
    // Fujiwara's bound: every root has |t| <= 2 max_k |c_k / c_n|^(1/(n-k)) (c_0 halved).
    double bound = 0;
    for (int k = 0; k < degree; ++k) {
      const double ratio = std::abs(c[k] / c[degree]) * (k == 0 ? 0.5 : 1.0);
      bound = std::max(bound, std::pow(ratio, 1.0 / (degree - k)));
    }
    bound = 2 * bound * (1 + gamma_bound(8));
    // Beyond this P would overflow at its degree: no scene reaches it.
    const double cap = std::pow(1e300, 1.0 / degree);
    if (!(bound <= cap)) bound = cap;
    const double lo = std::max(-bound, t_min - shift - shift_error);
    const double hi = std::min(bound, t_max - shift);
    if (!(lo <= hi)) return;

    double roots[kMaxSurfaceOrder];
    const int count = polynomial_roots(c, degree, lo, hi, roots);
    for (int r = 0; r < count; ++r) {
      double tl = roots[r];
      Vec3 p = o + tl * d;
      double f_error;
      double f = value(p, f_error);
      Vec3 grad = gradient(p);
      double slope = glm::dot(grad, d);
      // Newton on P at the point itself removes the coefficients' rounding.
      for (int step = 0; step < 3 && slope != 0 && std::abs(f) > f_error; ++step) {
        const double next = tl - f / slope;
        const Vec3 pn = o + next * d;
        double next_error;
        const double fn = value(pn, next_error);
        if (!(std::abs(fn) < std::abs(f))) break;
        tl = next;
        p = pn;
        f = fn;
        f_error = next_error;
        grad = gradient(p);
        slope = glm::dot(grad, d);
      }
      const double t = tl + shift;
      const double t_error = (slope != 0 ? (f_error + std::abs(f)) / std::abs(slope) : 0.0) + shift_error +
                             gamma_bound(4) * std::abs(t);
      if (!(t > t_min + t_error && t < t_max)) continue;
      SurfaceHit h;
      h.t = t;
      h.point = p;
      const double glen = glm::length(grad);
      if (glen > 0) {
        // The point is off the surface by at most |P| + its rounding over |grad P|.
        h.point_error = Vec3{(f_error + std::abs(f)) / glen * (1 + gamma_bound(4))} + gamma_bound(1) * glm::abs(p);
        h.normal = grad;
      } else {
        // A singular point (a cone's apex): no normal; face the ray.
        h.point_error = Vec3{(slope != 0 ? (f_error + std::abs(f)) / std::abs(slope) : 0.0) * dlen} +
                        gamma_bound(2) * glm::abs(p);
        h.normal = -d;
      }
      out.insert(h, glm::dot(h.normal, d) < 0);
    }
  }

 private:
  /// poly *= (o + d t), with |poly| *= (|o| + |d| t) alongside; returns the new degree.
  static int times_linear(double* poly, double* magnitude, int degree, double o, double d, double ao, double ad) {
    if (degree < 0) return -1;
    poly[degree + 1] = poly[degree] * d;
    magnitude[degree + 1] = magnitude[degree] * ad;
    for (int k = degree; k > 0; --k) {
      poly[k] = poly[k] * o + poly[k - 1] * d;
      magnitude[k] = magnitude[k] * ao + magnitude[k - 1] * ad;
    }
    poly[0] *= o;
    magnitude[0] *= ao;
    return degree + 1;
  }

  int n_ = 0;
  std::vector<double> c_;
};

}  // namespace vermeer::plugin_support
