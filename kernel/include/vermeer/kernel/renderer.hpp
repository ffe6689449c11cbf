#pragma once
// Build a kernel scene from a scene description, plan it, render it.

#include <vermeer/kernel/counters.hpp>
#include <vermeer/description/scene.hpp>
#include <vermeer/kernel/effect_plan.hpp>
#include <vermeer/kernel/film.hpp>
#include <vermeer/kernel/plugin_registry.hpp>
#include <vermeer/kernel/render_checkpoint.hpp>

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace vermeer {

struct RenderOptions {
  int width = 320;
  int height = 240;
  int threads = 0;           ///< 0: all cores
  int tile_size = 16;
  bool antialias = false;    ///< POV-Ray +A
  /// POV-Ray +UA (Output_Alpha): camera and transmitted rays see the
  /// background's filter and transmit, so the film holds colour multiplied
  /// by coverage (premultiplied) and alpha; without it the background is
  /// opaque. Reflected rays always see it opaque (POV-Ray 3.7's trace.cpp).
  bool output_alpha = false;
  double antialias_threshold = 0.3;
  int antialias_depth = 3;   ///< POV-Ray +R
  /// POV-Ray +J: how far (in cells, 0..1) supersamples are jittered from
  /// their grid cell's centre; 0 is POV-Ray's -J.
  double antialias_jitter = 1.0;
  /// POV-Ray +AM: 1 supersamples where neighbouring centres differ, 2 is
  /// adaptive recursive subdivision from the pixel corners.
  int antialias_method = 1;
  /// --spp N: every pixel N samples on a sqrt(N) x sqrt(N) jittered grid
  /// (N a square), instead of POV-Ray's sampling; 0: POV-Ray's sampling.
  int samples_per_pixel = 0;
  /// With samples_per_pixel: that many independent uniform samples in each
  /// pixel (any count) instead of the jittered strata - what stratification
  /// buys, measured by `vermeer sweep --vary random=...` (docs/accuracy.md).
  bool independent_samples = false;
  /// --target-error E: progressive rendering in stratified rounds (2 x 2
  /// jittered per round) until the film's own estimated RMSE - the root
  /// mean over pixels of the variance of each pixel's mean - is at most E,
  /// each round giving more samples to the pixels whose variance is
  /// highest; 0: off.
  double target_error = 0;
  /// --time-budget S: no new progressive round after S seconds (0: none).
  double time_budget = 0;
  /// The most samples a pixel takes in progressive rendering.
  int max_samples_per_pixel = 1024;
  uint64_t seed = 0;
  /// POV-Ray's +SR/+ER/+SC/+EC: only these pixels are rendered (the rest
  /// of the film stays empty, black as in POV-Ray's file); unset: all.
  /// A pixel renders as it does in the whole image, so strips rendered
  /// apart put together make the whole image exactly.
  std::optional<PixelRect> region;
  /// Hands out the units of work (RenderCheckpoint) to render, one index
  /// per call, -1 or an index past the last when none is left (a counter
  /// that only ever grows will do); called from render threads, so it
  /// must be thread-safe. For rendering across machines: every process
  /// draws from one shared counter and renders what it draws. Unset: this
  /// render does every unit. Not with progressive rendering.
  std::function<int()> next_unit;
  /// Called from the render thread that finished unit u, once the unit's
  /// pixels in the checkpoint's film are final and marked finished (they
  /// are not touched again by this render): for passing finished work on
  /// as it completes (to the process that writes the image, or to a
  /// periodic render state).
  std::function<void(int unit)> unit_finished;
  /// Called now and then from render threads with the finished fraction.
  std::function<void(double)> progress;
  /// Set to true from elsewhere (a signal handler) to stop early.
  const std::atomic<bool>* cancel = nullptr;
};

struct BuildStatistics {
  double seconds = 0;
  size_t objects = 0;
  size_t lights = 0;
  size_t unbounded_objects = 0;  ///< planes and the like, kept out of the BVH
  /// What building found suspect but could render, each formatted as
  /// `file:line:column: warning: ...` (degenerate objects, ...).
  std::vector<std::string> warnings;
};

struct RenderStatistics {
  double seconds = 0;
  RayCounters rays;
  bool cancelled = false;
};

/// A scene ready to render: plugin objects built, acceleration structure
/// built, effect plan made.
class KernelScene {
 public:
  virtual ~KernelScene() = default;
  virtual const EffectPlan& plan() const = 0;
  virtual const BuildStatistics& build_statistics() const = 0;
  /// Renders into a new film. Thread-safe to call once at a time.
  Film render(const RenderOptions& options, RenderStatistics& stats) const {
    RenderCheckpoint checkpoint;
    render(options, stats, checkpoint);
    return std::move(checkpoint.film);
  }
  /// Renders the units `checkpoint` does not have yet into its film (a new
  /// checkpoint: all of them) and marks each as it is finished; when
  /// cancelled, what is finished is kept there. Throws KernelError when the
  /// checkpoint was made for another image size or sampling method.
  virtual void render(const RenderOptions& options, RenderStatistics& stats, RenderCheckpoint& checkpoint) const = 0;
};

/// Throws KernelError (with the scene position) when a plugin refuses.
std::unique_ptr<KernelScene> build_scene(const description::Scene& scene, const PluginRegistry& plugins,
                                         const RenderOptions& options);

}  // namespace vermeer
