#pragma once
// What a sweep writes: one CSV row per render, the plot (SVG and PNG) and
// an HTML page with the plot and every render's image.

#include "sweep_plot.hpp"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace vermeer::cli::sweep {

struct SweepRow {
  std::string renderer = "vermeer";  ///< or "povray"
  std::string parameter;
  double value = 0;
  std::string settings;  ///< every setting that differs from the scene's, as given to the renderer
  double seconds = 0;
  double rmse = 0;
  std::optional<double> estimated_rmse;  ///< none without two samples in some pixel
  std::uint64_t camera_rays = 0, shadow_rays = 0, secondary_rays = 0;  ///< vermeer's counters; 0 for POV-Ray
  std::string image;      ///< relative to the sweep folder
  std::string reference;  ///< what the row was measured against
};

/// The CSV text, a header line then one line per row.
std::string sweep_csv(const std::vector<SweepRow>& rows);
/// The rows as curves, one per renderer and parameter, in the order met.
Plot sweep_plot(const std::string& title, const std::vector<SweepRow>& rows);
/// The HTML page: the plot, then per curve a table of its renders.
std::string sweep_html(const std::string& title, const std::vector<SweepRow>& rows);

/// Writes sweep.csv, sweep.svg, sweep.png and index.html into `folder`;
/// throws SweepError when a file cannot be written.
void write_sweep_report(const std::filesystem::path& folder, const std::string& title, const std::vector<SweepRow>& rows);

}  // namespace vermeer::cli::sweep
