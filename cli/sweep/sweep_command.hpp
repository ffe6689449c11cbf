#pragma once
// `vermeer sweep scene.pov --vary spp=1,4,16 [--vary area=2,4,8] ...`: the
// price of accuracy. Each --vary is one curve: the scene rendered at each
// value with the other settings as the scene and command line give them,
// its error measured against a reference (--reference, or the curve's own
// render a step beyond its most accurate value), written to a folder as
// sweep.csv, sweep.svg, sweep.png and index.html (sweep_report.hpp).

#include "../pipeline.hpp"
#include "../render_request.hpp"
#include "sweep_parameter.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace vermeer::cli::sweep {

struct SweepRequest {
  RenderRequest render;  ///< the scene, image size, threads, library paths, POV-Ray switches
  std::vector<Curve> curves;
  std::optional<std::filesystem::path> reference;  ///< one image for every curve
  std::filesystem::path output_dir;                ///< default: <scene>-sweep
  int repeat = 1;                                  ///< renders per setting; the fastest time is kept
  /// --povray: POV-Ray's own curves (povray_sweep.hpp), with this executable.
  bool povray = false;
  std::string povray_executable = "povray";
  double povray_timeout = 600;
};

int run_sweep(const SweepRequest& request, const PipelineContext& context);

}  // namespace vermeer::cli::sweep
