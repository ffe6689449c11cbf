#pragma once
// Everything one render needs from the command line, whichever form it
// was given in: POV-Ray's switches and .ini files, or `vermeer render`.

#include <vermeer/lang/load.hpp>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace vermeer::cli {

struct RenderRequest {
  std::filesystem::path input;
  std::optional<std::filesystem::path> output;  ///< +O / -o; derived from input when absent
  bool write_output = true;                     ///< POV-Ray -F: no output file
  std::string output_type = "png";              ///< extension used when +O names none
  int width = 320;                              ///< POV-Ray's built-in default
  int height = 240;
  bool antialias = false;
  double antialias_threshold = 0.3;
  int antialias_depth = 3;
  double antialias_jitter = 1.0;  ///< POV-Ray's default: jitter on, amount 1 (+J / -J)
  int antialias_method = 1;       ///< +AM1 / +AM2
  int samples_per_pixel = 0;      ///< --spp N (a square); 0: POV-Ray's sampling
  int threads = 0;  ///< 0: all cores
  std::vector<std::filesystem::path> library_paths;
  std::vector<std::filesystem::path> plugin_paths;
  std::vector<std::pair<std::string, double>> declares;
  bool alpha = false;
  int bits_per_channel = 8;
  double file_gamma = 0.0;  ///< <= 0: sRGB
  bool quiet = false;
  std::optional<std::filesystem::path> stats_json;
  double target_error = 0;   ///< --target-error E; 0: off
  double time_budget = 0;    ///< --time-budget S; 0: none
  int max_samples_per_pixel = 1024;  ///< --max-spp, for --target-error
  std::optional<std::filesystem::path> variance_image;  ///< --variance FILE
  /// --max-include-depth, --max-macro-depth, --max-loop-iterations,
  /// --max-nesting, --max-parse-seconds.
  lang::Limits limits;
  /// --max-image-pixels: a larger +W x +H is refused before anything is
  /// allocated (the film keeps about 100 bytes a pixel).
  std::uint64_t max_image_pixels = std::uint64_t{1} << 26;
  /// Under mpirun, sharing a frame: how often rank 0 writes the render
  /// state of the units finished so far (a job that dies can be continued).
  double state_seconds = 10.0;
  /// POV-Ray's +SR/+ER/+SC/+EC (Start_Row, End_Row, Start_Column,
  /// End_Column) as given; see render_region().
  std::optional<double> start_row, end_row, start_column, end_column;
  /// +C / Continue_Trace / --resume: go on from the render state a stopped
  /// render left beside its image.
  bool resume = false;
  /// Animation ("Animation Options"): +KFI/+KFF (Initial_Frame,
  /// Final_Frame), +KI/+KF (Initial_Clock, Final_Clock), +SF/+EF
  /// (Subset_Start_Frame, Subset_End_Frame: a frame, or a fraction of the
  /// frames below 1), +KC (Cyclic_Animation), Frame_Step; +K (Clock) for
  /// one frame. A Final_Frame above 0 makes an animation, as in POV-Ray.
  int initial_frame = 1;
  std::optional<int> final_frame;
  double initial_clock = 0.0, final_clock = 1.0;
  std::optional<double> subset_start_frame, subset_end_frame;
  bool cyclic_animation = false;
  int frame_step = 1;
  double clock = 0.0;
  /// Switches and ini settings that were understood but are not supported
  /// yet; each becomes a warning, never a silent no-op.
  std::vector<std::string> warnings;
};

/// The file the render is written to: +O as given (with the output type's
/// extension added when it has none), else the input's name with it.
std::filesystem::path output_path(const RenderRequest& request);

}  // namespace vermeer::cli
