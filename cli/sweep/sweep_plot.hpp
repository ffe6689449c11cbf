#pragma once
// A sweep's plot: error against render time, both axes logarithmic, one
// curve per parameter. plot_svg writes it as SVG text; plot_image draws
// the same layout (the same axes, ticks, points and legend, from one
// PlotLayout) into pixels for the PNG, with a built-in bitmap font.

#include <vermeer/kernel/image_io.hpp>

#include <string>
#include <vector>

namespace vermeer::cli::sweep {

struct PlotPoint {
  double seconds = 0;
  double rmse = 0;
  std::string label;  ///< the setting's value, written beside the point
};

struct PlotCurve {
  std::string name;
  std::vector<PlotPoint> points;  ///< joined in this order
  bool dashed = false;            ///< POV-Ray's curves
};

struct Plot {
  std::string title;
  std::vector<PlotCurve> curves;
};

/// Points with a time or error of 0 or less cannot be placed on a log
/// axis: they are left out (the CSV still has them).
std::string plot_svg(const Plot& plot);
FloatImage plot_image(const Plot& plot);

}  // namespace vermeer::cli::sweep
