#pragma once
// The end-of-render summary, as text (like POV-Ray's render statistics)
// and as JSON (`--stats`).

#include <vermeer/kernel/renderer.hpp>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

namespace vermeer::cli {

struct RunStatistics {
  std::filesystem::path scene;
  std::filesystem::path output;
  int width = 0, height = 0;
  int threads = 0;
  double parse_seconds = 0, build_seconds = 0, render_seconds = 0, write_seconds = 0;
  BuildStatistics build;
  RenderStatistics render;
  EffectPlan plan;
};

nlohmann::json to_json(const RunStatistics& stats);
std::string to_text(const RunStatistics& stats);

}  // namespace vermeer::cli
