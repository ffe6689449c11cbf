#include "spectral.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace vermeer {
namespace {

/// POV-Ray 3.1's hue of a dispersion element at hue coordinate `hc`
/// (0.03 violet, 0.964 red): clipped parabolas whose peaks and widths
/// follow RGB colour-matching functions (trace.cpp, ComputeDispersion, as
/// quoted in POV-Ray 3.7's spectral.cpp).
Rgb old_hue(double hc) {
  const double b = 0.98 * (1.0 - (4.0 * (hc - 0.28)) * (4.0 * (hc - 0.28)));
  const double g = 0.97 * (1.1 - (4.5 * (hc - 0.57)) * (4.5 * (hc - 0.57)));
  double r = 1.15 - (5.0 * (hc - 0.75)) * (5.0 * (hc - 0.75));
  if (r < 0.0) r = 0.12 - (4.0 * (hc - 0.12)) * (4.0 * (hc - 0.12));
  return {std::max(r, 0.0), std::max(g, 0.0), std::max(b, 0.0)};
}

constexpr int kTableSize = 74;       // 375, 380, ..., 740 nm
constexpr double kTableBase = 375.0;
constexpr double kTableStep = 5.0;
constexpr double kCurveFrom = 372.5;  // where the hue coordinate starts and ends
constexpr double kCurveTo = 737.5;

/// The running integral, normalised, at the table's wavelengths.
std::array<Rgb, kTableSize> make_table() {
  std::array<Rgb, kTableSize> table{};
  constexpr int kSteps = 200;  // midpoint rule per 5 nm step: far below the table's 1e-4
  Rgb sum{0};
  table[0] = sum;
  for (int k = 1; k < kTableSize; ++k) {
    const double from = kTableBase + kTableStep * (k - 1);
    for (int s = 0; s < kSteps; ++s) {
      const double w = from + kTableStep * (s + 0.5) / kSteps;
      const double hc = 0.964 - 0.934 * (1.0 - (w - kCurveFrom) / (kCurveTo - kCurveFrom));
      sum += old_hue(hc) * (kTableStep / kSteps);
    }
    table[static_cast<size_t>(k)] = sum;
  }
  for (Rgb& v : table) v /= sum;
  return table;
}

}  // namespace

Rgb spectral_hue_integral(double wavelength) {
  static const std::array<Rgb, kTableSize> table = make_table();
  double offset = std::clamp((wavelength - kTableBase) / kTableStep, 0.0, kTableSize - 1.0);
  const int index = std::min(static_cast<int>(offset), kTableSize - 2);
  offset -= index;
  return (1.0 - offset) * table[static_cast<size_t>(index)] + offset * table[static_cast<size_t>(index + 1)];
}

double SpectralBand::ior(double nominal_ior, double dispersion) const {
  return nominal_ior * std::pow(dispersion, -(wavelength - kCentre) / kWidth);
}

Rgb SpectralBand::hue() const {
  return (spectral_hue_integral(wavelength + bandwidth / 2) - spectral_hue_integral(wavelength - bandwidth / 2)) *
         (kWidth / bandwidth);
}

}  // namespace vermeer
