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

}  // namespace

AntialiasColour antialias_encode(const TraceResult& r, double assumed_gamma) {
  AntialiasColour e;
  for (int k = 0; k < 3; ++k)
    e.color[k] = std::pow(gamma::decode_working(r.color[k], assumed_gamma), 1.0 / kAntialiasGamma);
  e.transmit = r.transmit;
  return e;
}

}  // namespace vermeer
