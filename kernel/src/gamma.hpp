#pragma once
// POV-Ray 3.7's output gamma rule. Scene colours live in assumed_gamma
// space: the working-gamma curve decodes a value v to linear v^assumed_gamma
// (an assumed_gamma of 1 means the scene is linear), and the file's own
// transfer curve encodes it: sRGB by default (File_Gamma), or a power law
// v^(1/file_gamma). POV-Ray 3.7 documentation, sections "assumed_gamma" and
// "File_Gamma"; IEC 61966-2-1 for the sRGB curve.

#include <algorithm>
#include <cmath>

namespace vermeer::gamma {

/// Working-gamma space to linear.
inline double decode_working(double value, double assumed_gamma) {
  const double v = std::max(value, 0.0);
  return assumed_gamma == 1.0 ? v : std::pow(v, assumed_gamma);
}

/// The sRGB transfer curve, linear to encoded.
inline double srgb_encode(double linear) {
  return linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
}

/// Linear to the file's encoding; file_gamma <= 0 selects sRGB.
inline double encode_file(double linear, double file_gamma) {
  const double v = std::max(linear, 0.0);
  if (file_gamma <= 0.0) return srgb_encode(v);
  return file_gamma == 1.0 ? v : std::pow(v, 1.0 / file_gamma);
}

/// Quantisation as POV-Ray does it: clip to [0,1], scale, round half up.
inline unsigned quantize(double encoded, unsigned max_value) {
  const double c = std::clamp(encoded, 0.0, 1.0);
  return static_cast<unsigned>(std::floor(c * static_cast<double>(max_value) + 0.5));
}

}  // namespace vermeer::gamma
