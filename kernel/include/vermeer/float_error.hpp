#pragma once
// Rounding-error bounds for floating-point arithmetic, used to offset
// spawned rays by what a hit point's computation can actually be off by
// instead of a tuned epsilon (Pharr, Jakob, Humphreys, "Physically Based
// Rendering", 4th ed., section 6.8; DESIGN-NOTES 3).

#include <vermeer/math.hpp>

#include <cmath>
#include <limits>

namespace vermeer {

/// Unit roundoff of double: half the machine epsilon.
inline constexpr double kUnitRoundoff = std::numeric_limits<double>::epsilon() * 0.5;

/// gamma(n) = n u / (1 - n u): bounds the relative error of n chained
/// floating-point operations (Higham, "Accuracy and Stability of
/// Numerical Algorithms", 2002, lemma 3.1).
constexpr double gamma_bound(int n) { return (n * kUnitRoundoff) / (1 - n * kUnitRoundoff); }

/// The next double above / below v (for conservative offsets).
inline double next_up(double v) { return std::nextafter(v, kInfinity); }
inline double next_down(double v) { return std::nextafter(v, -kInfinity); }

}  // namespace vermeer
