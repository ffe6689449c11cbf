#pragma once
// `vermeer sweep --povray`: POV-Ray's own curves beside vermeer's, for the
// settings POV-Ray has, each measured against POV-Ray's own converged
// render (or the --reference image):
//   spp     -> +A0.0 +Rk +J: every pixel a jittered k x k grid (k = sqrt N, k <= 8), reference +A0.0 +R9
//              and a second curve of POV-Ray's adaptive +A thresholds (0.3 .. 0.003 at +R3), same reference
//   grid    -> +A0.0 +Rk -J: the regular grid, same reference
//   depth   -> max_trace_level N; bailout -> adc_bailout X: a wrapper scene that includes the scene, then
//              sets the value in a later global_settings block (POV-Ray takes the last one)
// Area-light grids and blur_samples are written inside the scene's own
// light_source and camera blocks, which no switch or later block can
// change: those curves are left out (the command says so). Times are
// POV-Ray's own "Trace Time" (parse and start-up excluded, as vermeer's).

#include "sweep_measure.hpp"
#include "sweep_parameter.hpp"
#include "sweep_report.hpp"

#include "../render_request.hpp"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace vermeer::cli::sweep {

/// One POV-Ray render's switches and the global_settings lines its
/// wrapper adds (empty: the scene is rendered as it is).
struct PovraySetting {
  std::string curve;  ///< "+R", "+A", "max_trace_level", ...
  double value = 0;
  std::vector<std::string> switches;
  std::string global_settings;
};

/// The POV-Ray settings standing for a vermeer curve, and the curve's
/// reference setting; none when POV-Ray cannot vary it.
struct PovrayCurves {
  std::vector<std::vector<PovraySetting>> curves;
  PovraySetting reference;
};
PovrayCurves povray_curves(const Curve& curve);

/// POV-Ray's "Trace Time: ... (S seconds)" from its statistics; < 0 if absent.
double povray_trace_seconds(const std::string& output);

class PovraySweep {
 public:
  PovraySweep(std::string executable, double timeout, std::filesystem::path folder, bool say)
      : executable_(std::move(executable)), timeout_(timeout), folder_(std::move(folder)), say_(say) {}

  /// POV-Ray's rows for one vermeer curve (none when it has no such
  /// setting). Throws SweepError when POV-Ray fails.
  std::vector<SweepRow> run(const RenderRequest& request, const Curve& curve, const LinearImage* given,
                            const std::string& given_name);

 private:
  struct Run {
    double seconds = 0;
    LinearImage image;
    std::string file;  ///< relative to the sweep folder
  };
  Run render(const RenderRequest& request, const PovraySetting& setting);

  std::string executable_;
  /// References already rendered, by their switches and global_settings
  /// (the spp and grid curves share one).
  std::map<std::string, Run> references_;
  double timeout_;
  std::filesystem::path folder_;
  bool say_;
};

}  // namespace vermeer::cli::sweep
