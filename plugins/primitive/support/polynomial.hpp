#pragma once
// Real roots of a polynomial in an interval, by isolation through the
// derivative's roots and safeguarded Newton iteration (C. Yuksel, "High-
// Performance Polynomial Root Finding for Graphics", Proc. ACM Comput.
// Graph. Interact. Tech. 5(3), HPG 2022). Between two consecutive roots of
// p' the polynomial is monotonic, so a sign change brackets exactly one
// root, which Newton's method with a bisection fallback converges to at
// full precision: every root comes out polished. Unlike closed-form
// Ferrari/Cardano solutions it loses no accuracy to cancellation, and
// unlike POV-Ray's Sturm sequences it needs no tolerance.
//
// Coefficients c[0..n] are for p(x) = c[0] + c[1] x + ... + c[n] x^n.

#include <algorithm>
#include <cmath>
#include <limits>

namespace vermeer::plugin_support {

inline constexpr int kMaxPolynomialDegree = 35;  // POV-Ray's highest poly order

template <class Real>
Real evaluate_polynomial(const Real* c, int degree, Real x) {
  Real v = c[degree];
  for (int i = degree - 1; i >= 0; --i) v = v * x + c[i];
  return v;
}

namespace detail {

/// The one root of a monotonic p in [lo, hi] where p(lo), p(hi) differ in sign.
template <class Real>
Real bracketed_root(const Real* c, const Real* dc, int degree, Real lo, Real hi, Real p_lo) {
  Real x = (lo + hi) / 2;
  for (int iteration = 0; iteration < 200; ++iteration) {
    const Real p = evaluate_polynomial(c, degree, x);
    if (p == 0) return x;
    // Keep the bracket: the side with p's sign of p_lo moves.
    if ((p < 0) == (p_lo < 0)) lo = x;
    else hi = x;
    const Real dp = evaluate_polynomial(dc, degree - 1, x);
    Real next = dp != 0 ? x - p / dp : (lo + hi) / 2;
    if (!(next > lo && next < hi)) next = (lo + hi) / 2;  // Newton left the bracket: bisect
    if (next == x || hi - lo <= std::numeric_limits<Real>::epsilon() * std::max(std::abs(lo), std::abs(hi)))
      return next;
    x = next;
  }
  return x;
}

}  // namespace detail

/// The real roots of p in [lo, hi], ascending, into roots[]; returns how
/// many. A root of even multiplicity (a tangent ray) is found when p
/// vanishes exactly at a critical point; otherwise it is missed, which is
/// the measure-zero case of a ray that only touches the surface.
template <class Real>
int polynomial_roots(const Real* coefficients, int degree, Real lo, Real hi, Real* roots) {
  // Drop vanishing leading coefficients.
  while (degree > 0 && coefficients[degree] == 0) --degree;
  if (degree <= 0) return 0;
  if (degree == 1) {
    const Real x = -coefficients[0] / coefficients[1];
    if (x >= lo && x <= hi) { roots[0] = x; return 1; }
    return 0;
  }
  Real derivative[kMaxPolynomialDegree];
  for (int i = 1; i <= degree; ++i) derivative[i - 1] = coefficients[i] * static_cast<Real>(i);
  Real critical[kMaxPolynomialDegree];
  const int n_critical = polynomial_roots(derivative, degree - 1, lo, hi, critical);

  int count = 0;
  Real a = lo, p_a = evaluate_polynomial(coefficients, degree, lo);
  if (p_a == 0) roots[count++] = lo;
  for (int i = 0; i <= n_critical; ++i) {
    const Real b = i < n_critical ? critical[i] : hi;
    if (!(b > a) && i < n_critical) continue;
    const Real p_b = evaluate_polynomial(coefficients, degree, b);
    if (p_b == 0) {
      if (count == 0 || roots[count - 1] != b) roots[count++] = b;
    } else if (p_a != 0 && (p_a < 0) != (p_b < 0)) {
      roots[count++] = detail::bracketed_root(coefficients, derivative, degree, a, b, p_a);
    }
    a = b;
    p_a = p_b;
  }
  return count;
}

}  // namespace vermeer::plugin_support
