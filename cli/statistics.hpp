#pragma once
// The end-of-render summary, as text (like POV-Ray's render statistics)
// and as JSON (`--stats`).

#include <vermeer/kernel/renderer.hpp>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

namespace vermeer::cli {

/// The render's own estimate of its error: the root mean square of the
/// per-pixel standard error of the mean, over the pixels that took two or
/// more samples (a single sample says nothing about its variance).
struct ErrorEstimate {
  double rmse = 0;
  size_t pixels_estimated = 0;
  size_t pixels = 0;
};
ErrorEstimate estimate_error(const Film& film);

struct RunStatistics {
  std::filesystem::path scene;
  std::filesystem::path output;
  int width = 0, height = 0;
  int threads = 0;
  double parse_seconds = 0, build_seconds = 0, render_seconds = 0, write_seconds = 0;
  BuildStatistics build;
  RenderStatistics render;
  EffectPlan plan;
  ErrorEstimate error;
};

nlohmann::json to_json(const RunStatistics& stats);
std::string to_text(const RunStatistics& stats);
/// `vermeer plan`: each effect on or off, why, and the scene places that call for it.
std::string to_text(const EffectPlan& plan);

}  // namespace vermeer::cli
