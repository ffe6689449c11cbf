#pragma once
// Splines (POV-Ray 3.7 documentation, "Splines"): built from an evaluated
// `spline { ... }` block and evaluated at a parameter, with POV-Ray's
// interpolations (linear, quadratic, Catmull-Rom "cubic", natural cubic).

#include "evaluated.hpp"
#include "reporter.hpp"

namespace vermeer::lang {

/// The spline a `spline { [Spline] [type] t0, P0, t1, P1 ... }` block gives.
SplineValue make_spline(const EItem& block, Reporter& reporter);

/// The spline's point at t; `size` components (1 for a float spline).
Vector spline_at(const SplineValue& spline, double t);

}  // namespace vermeer::lang
