#pragma once
// Which pixels POV-Ray's antialiasing method 1 supersamples: those whose
// centre colour differs from a neighbour's by at least the threshold.
// POV-Ray compares each pixel with its left and upper neighbours and
// supersamples both of a differing pair, so a pixel is supersampled when
// any of its four neighbours differs from it.

#include "whitted_integrator.hpp"

#include <vector>

namespace vermeer {

/// POV-Ray's colour distance for antialiasing: the sum of the absolute
/// differences of red, green, blue and transmit after the antialiasing
/// gamma.
double antialias_distance(const TraceResult& a, const TraceResult& b, double assumed_gamma);

class AntialiasDecision {
 public:
  AntialiasDecision(const std::vector<TraceResult>& centres, int width, int height, double threshold,
                    double assumed_gamma);
  bool supersample(int x, int y) const {
    return flags_[static_cast<size_t>(y) * static_cast<size_t>(width_) + static_cast<size_t>(x)] != 0;
  }

 private:
  int width_;
  std::vector<char> flags_;
};

}  // namespace vermeer
