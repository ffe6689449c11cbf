#pragma once
// `vermeer compare scene.pov [POV-Ray switches] [-o DIR]`: render a scene
// with POV-Ray 3.7 and with vermeer at the same settings, measure how close
// the images are and what each cost, and write a report a person can look
// at (DIR/index.html) and one a script can read (DIR/report.json).

#include "pipeline.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace vermeer::cli {

struct CompareRequest {
  std::filesystem::path scene;
  std::vector<std::string> switches;  ///< given to both renderers as they are
  std::filesystem::path output_dir;   ///< default: <scene name>-compare beside the current folder
  std::string povray = "povray";      ///< POV-Ray's executable (PATH is searched)
  std::optional<double> min_psnr;     ///< bounds; the exit code says whether they held
  std::optional<double> min_ssim;
  std::optional<double> max_flip;
  int timeout_seconds = 600;          ///< per renderer
  std::filesystem::path cache;        ///< POV-Ray's renders kept here (povray_cache.hpp); empty: none
  int jobs = 1;                       ///< scenes compared at once by --corpus
  std::filesystem::path expectations; ///< --corpus --expect FILE: the scenes to compare and their last statuses
};

struct CompareReport;

/// Renders one scene with both renderers and writes its report folder.
/// Returns false (with a message on stderr) when the report could not be
/// written at all.
bool compare_scene(const CompareRequest& request, const PipelineContext& context, CompareReport& report);

/// Exit codes: 0 compared and within the bounds given, 1 outside them or a
/// renderer failed, 2 usage error.
int run_compare(const CompareRequest& request, const PipelineContext& context);

/// `vermeer compare --corpus DIR`: every .pov file below DIR, each into its
/// own report folder below the output folder, and an index page with one
/// row per scene and the totals per folder. Exit code 0 when every scene
/// that both renderers rendered was within the bounds given.
int run_compare_corpus(const std::filesystem::path& corpus, const CompareRequest& settings,
                       const PipelineContext& context);

}  // namespace vermeer::cli
