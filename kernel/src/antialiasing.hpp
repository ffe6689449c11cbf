#pragma once
// The colour distance POV-Ray's antialiasing compares with its threshold
// (methods 1 and 2; render.cpp and adaptive_subdivision.hpp use it).

#include "whitted_integrator.hpp"

namespace vermeer {

/// POV-Ray's colour distance for antialiasing: the sum of the absolute
/// differences of red, green, blue and transmit after the antialiasing
/// gamma.
double antialias_distance(const TraceResult& a, const TraceResult& b, double assumed_gamma);

}  // namespace vermeer
