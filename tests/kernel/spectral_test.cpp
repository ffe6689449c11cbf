// Dispersion's spectral bands (spectral.hpp): where the bands lie, the
// index of refraction each sees, and hues that add up to white.
#include "spectral.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace vermeer {
namespace {

TEST(Spectral, BandsCoverTheVisibleSpectrumInEqualWidths) {
  for (int n : {2, 3, 7, 16}) {
    double from = SpectralBand::kViolet;
    for (int i = 0; i < n; ++i) {
      const SpectralBand b = SpectralBand::of(i, n);
      EXPECT_NEAR(b.wavelength - b.bandwidth / 2, from, 1e-9) << i << " of " << n;
      EXPECT_NEAR(b.bandwidth, 350.0 / n, 1e-12);
      from += b.bandwidth;
    }
    EXPECT_NEAR(from, SpectralBand::kRed, 1e-9);
  }
}

TEST(Spectral, VioletOverRedIsTheDispersionAcrossTheSpectrumsEnds) {
  // The documented meaning of `dispersion D`: violet's ior over red's is D.
  const SpectralBand violet{SpectralBand::kViolet, 1.0}, red{SpectralBand::kRed, 1.0};
  EXPECT_NEAR(violet.ior(1.5, 1.2) / red.ior(1.5, 1.2), 1.2, 1e-12);
  // The middle of the spectrum sees the nominal index; so does every band
  // without dispersion.
  EXPECT_DOUBLE_EQ(SpectralBand::of(3, 7).ior(1.5, 1.2), 1.5);
  for (int i = 0; i < 7; ++i) EXPECT_DOUBLE_EQ(SpectralBand::of(i, 7).ior(1.33, 1.0), 1.33);
  // Violet bends more: a higher index towards the short wavelengths.
  for (int i = 1; i < 7; ++i)
    EXPECT_LT(SpectralBand::of(i, 7).ior(1.5, 1.05), SpectralBand::of(i - 1, 7).ior(1.5, 1.05));
  // Leaving glass the ratios are inverted, and so is the split.
  EXPECT_NEAR(SpectralBand::of(0, 5).ior(1 / 1.5, 1 / 1.2) * SpectralBand::of(0, 5).ior(1.5, 1.2), 1.0, 1e-12);
}

TEST(Spectral, TheHuesOfASplitAddUpToWhite) {
  // White seen through a dispersive pane stays white: the hues of the n
  // bands average to the hue integral across the spectrum, within 1 % of
  // white in each channel (the curve's tails outside 380-730 nm).
  for (int n : {2, 3, 5, 7, 12, 40}) {
    Rgb sum{0};
    for (int i = 0; i < n; ++i) sum += SpectralBand::of(i, n).hue();
    sum /= static_cast<double>(n);
    for (int c = 0; c < 3; ++c) {
      EXPECT_GT(sum[c], 0.99) << n << " bands, channel " << c;
      EXPECT_LE(sum[c], 1.0 + 1e-12) << n << " bands, channel " << c;
    }
  }
}

TEST(Spectral, HuesRunFromVioletThroughGreenToRed) {
  const auto hue = [](int i) { return SpectralBand::of(i, 7).hue(); };
  EXPECT_GT(hue(0).z, hue(0).y);  // violet: blue with a little red, no green
  EXPECT_GT(hue(0).x, 0.0);
  EXPECT_EQ(hue(0).y, 0.0);
  EXPECT_GT(hue(3).y, hue(3).x);  // the middle: green
  EXPECT_GT(hue(6).x, hue(6).y);  // the red end: red alone
  EXPECT_EQ(hue(6).z, 0.0);
  for (int i = 0; i < 7; ++i)
    for (int c = 0; c < 3; ++c) EXPECT_GE(hue(i)[c], 0.0);
}

TEST(Spectral, TheHueIntegralIsPovRaysTable) {
  // A few of POV-Ray 3.7's tabulated values (spectral.cpp, variant 3, four
  // decimals), which this integral of the POV-Ray 3.1 hue curve reproduces.
  struct Entry { double nm; Rgb value; };
  const Entry entries[] = {{375, {0, 0, 0}},
                           {400, {0.0135, 0.0000, 0.0534}},
                           {450, {0.0404, 0.0000, 0.3470}},
                           {530, {0.0404, 0.1095, 0.9020}},
                           {600, {0.1215, 0.6340, 1.0000}},
                           {650, {0.4873, 0.9501, 1.0000}},
                           {730, {0.9947, 1.0000, 1.0000}},
                           {740, {1, 1, 1}}};
  for (const Entry& e : entries)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(spectral_hue_integral(e.nm)[c], e.value[c], 1e-3) << e.nm << " nm";
  // Clamped outside the table, linear between its steps.
  EXPECT_EQ(spectral_hue_integral(100.0), spectral_hue_integral(375.0));
  EXPECT_EQ(spectral_hue_integral(900.0), spectral_hue_integral(740.0));
  const Rgb mid = spectral_hue_integral(602.5);
  EXPECT_NEAR(mid.x, 0.5 * (spectral_hue_integral(600).x + spectral_hue_integral(605).x), 1e-12);
}

}  // namespace
}  // namespace vermeer
