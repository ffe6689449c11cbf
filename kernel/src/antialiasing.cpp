// POV-Ray 3.7 measures colour differences after an antialiasing gamma
// (Antialias_Gamma, default 2.5) applied to the linear value, i.e. the
// working-gamma value decoded first; the distance is the sum of absolute
// differences of red, green, blue and transmit (colour.cpp,
// Colour_Distance_RGBT; documentation "Anti-Aliasing Options").
#include "antialiasing.hpp"

#include "gamma.hpp"

#include <cmath>

namespace vermeer {
namespace {

constexpr double kAntialiasGamma = 2.5;

TraceResult encode(const TraceResult& r, double assumed_gamma) {
  TraceResult e;
  for (int k = 0; k < 3; ++k)
    e.color[k] = std::pow(gamma::decode_working(r.color[k], assumed_gamma), 1.0 / kAntialiasGamma);
  e.transmit = r.transmit;
  return e;
}

double distance(const TraceResult& a, const TraceResult& b) {
  return std::abs(a.color.x - b.color.x) + std::abs(a.color.y - b.color.y) + std::abs(a.color.z - b.color.z) +
         std::abs(a.transmit - b.transmit);
}

}  // namespace

double antialias_distance(const TraceResult& a, const TraceResult& b, double assumed_gamma) {
  return distance(encode(a, assumed_gamma), encode(b, assumed_gamma));
}

}  // namespace vermeer
