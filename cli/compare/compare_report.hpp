#pragma once
// What `vermeer compare` found, and how it is written down.

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace vermeer::cli {

struct RendererRun {
  std::string name;           ///< "POV-Ray" or "vermeer"
  bool ok = false;
  int exit_code = -1;
  bool timed_out = false;
  double wall_seconds = 0;
  long peak_memory_kib = 0;
  std::string image;          ///< file name inside the report folder
  std::string log_tail;       ///< the end of what it printed, when it failed
  bool cached = false;        ///< reused from an earlier run (time and memory are that run's)
};

struct CompareReport {
  std::string scene;
  std::vector<std::string> switches;
  int width = 0, height = 0;
  RendererRun povray, vermeer;
  bool compared = false;      ///< both images were there, of the same size
  double psnr = 0, ssim = 0, share_off = 0;  ///< share of pixels off by more than 0.1
  double off_threshold = 0.1;
  double flip = 0;            ///< mean LDR-FLIP (compare/flip.hpp), 0 for identical images
  std::vector<std::string> not_rendered;  ///< vermeer's "not rendered yet" warnings
  double min_psnr = 0, min_ssim = 0;       ///< 0: no bound given
  double max_flip = 1;                     ///< 1: no bound given
  bool within_bounds = true;
};

nlohmann::json to_json(const CompareReport& report);
/// A self-contained page: both images side by side, a slider between
/// them, the difference heat map and the figures. No external resources.
std::string to_html(const CompareReport& report);

}  // namespace vermeer::cli
