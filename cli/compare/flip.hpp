#pragma once
// A perceptual difference between two display images: LDR-FLIP.
//
// Andersson, Nilsson, Akenine-Möller, Oskarsson, Åström, Fairchild,
// "FLIP: A Difference Evaluator for Alternating Images", HPG 2020.
// Chosen over PSNR/SSIM for the report because it models what a person
// flipping between the two renders notices: colour differences weighed by
// the eye's contrast sensitivity at the viewing distance (so sub-pixel noise
// a viewer cannot resolve counts less), and edges or points present in one
// image and not the other (so a shifted shadow edge counts more than a
// uniform tint of the same energy). Its values are in [0, 1] per pixel,
// 0 for identical images, and the mean over the image is the usual summary.
//
// The images are sRGB-encoded display values in [0, 1] (PNG files as both
// renderers write them).

#include "compare/image_metrics.hpp"

#include <vector>

namespace vermeer::compare {

/// Pixels per degree of visual angle for the paper's default observer: a
/// 0.7 m wide 3840-pixel monitor seen from 0.7 m.
inline constexpr double kDefaultPixelsPerDegree = 3840.0 * 3.14159265358979323846 / 180.0;

struct FlipMap {
  int width = 0, height = 0;
  std::vector<float> values;  ///< per pixel, row-major, in [0, 1]
  double mean() const;
};

/// The per-pixel FLIP error of `test` against `reference`.
/// Throws std::invalid_argument on a size mismatch.
FlipMap flip(const RgbImage& reference, const RgbImage& test, double pixels_per_degree = kDefaultPixelsPerDegree);

/// The error map as a picture: black at 0 through red and orange to pale
/// yellow at 1, like the perceptually ordered maps the FLIP paper shows.
RgbImage flip_heat_map(const FlipMap& map);

}  // namespace vermeer::compare
