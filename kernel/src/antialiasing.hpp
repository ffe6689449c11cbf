#pragma once
// The colour distance POV-Ray's antialiasing compares with its threshold
// (methods 1 and 2; render.cpp and adaptive_subdivision.hpp use it).

#include "whitted_integrator.hpp"

#include <cmath>

namespace vermeer {

/// A sample as POV-Ray's antialiasing compares it: red, green and blue
/// after the antialiasing gamma, and transmit.
struct AntialiasColour {
  Rgb color{0};
  double transmit = 0;
};

AntialiasColour antialias_encode(const TraceResult& r, double assumed_gamma);

/// POV-Ray's colour distance: the sum of the absolute differences of red,
/// green, blue and transmit.
inline double antialias_distance(const AntialiasColour& a, const AntialiasColour& b) {
  return std::abs(a.color.x - b.color.x) + std::abs(a.color.y - b.color.y) + std::abs(a.color.z - b.color.z) +
         std::abs(a.transmit - b.transmit);
}

}  // namespace vermeer
