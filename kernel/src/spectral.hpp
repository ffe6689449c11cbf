#pragma once
// Dispersion by spectral sampling (POV-Ray 3.7 documentation, "Dispersion"):
// where an interior's `dispersion` D is not 1, a ray that refracts into or
// out of it is split into `dispersion_samples` N monochromatic rays, one per
// band of the visible spectrum (380 to 730 nm, equal widths). Band i's index
// of refraction is the nominal one times D to the power of how far the band
// lies from the spectrum's middle, from +1/2 at the violet end to -1/2 at
// the red end, so violet's ior over red's is D. Each band's traced colour is
// tinted by the band's hue and the N are averaged: the hues of all bands sum
// to white, so white light seen through a flat pane stays white.
//
// The hue of a band is the integral of a hue curve over the band, divided by
// its width relative to the whole spectrum. The curve is the one POV-Ray 3.1
// to 3.6 gave each dispersion element (trace.cpp's ComputeDispersion: three
// clipped parabolas in a hue coordinate from 0.03 at the violet end to 0.964
// at the red end, red with a second small peak at the violet end). POV-Ray
// 3.7 tabulates that curve's running integral, each channel normalised to
// reach 1, at 5 nm steps from 375 to 740 nm and interpolates linearly
// (spectral.cpp, "Variant 3"); the table is reproduced here, to its four
// decimals, by integrating the curve with its hue coordinate spread
// linearly over 372.5 to 737.5 nm.

#include <vermeer/math.hpp>

namespace vermeer {

struct SpectralBand {
  static constexpr double kViolet = 380.0;  ///< nm, the violet end
  static constexpr double kRed = 730.0;     ///< nm, the red end
  static constexpr double kWidth = kRed - kViolet;
  static constexpr double kCentre = (kViolet + kRed) / 2;

  double wavelength = kCentre;  ///< the band's middle, nm
  double bandwidth = kWidth;    ///< nm

  /// Band `i` of `n` (0 the most violet).
  static SpectralBand of(int i, int n) {
    const double w = kWidth / n;
    return {kViolet + w * (i + 0.5), w};
  }

  /// The index of refraction this band sees where the nominal ratio of
  /// indices is `ior` and the ratio of dispersions `dispersion`.
  double ior(double nominal_ior, double dispersion) const;

  /// The band's colour; the hues of the n bands of a split sum to n times
  /// (nearly) white.
  Rgb hue() const;
};

/// The running integral of the hue curve at `wavelength` nm, each channel
/// 0 below the spectrum and 1 above it (POV-Ray's GetHueIntegral).
Rgb spectral_hue_integral(double wavelength);

}  // namespace vermeer
