// Building and rendering a kernel scene. Pixels are rendered in tiles
// with oneTBB's parallel_for; each thread counts rays in its own
// RayCounters (tbb::enumerable_thread_specific) and the totals are summed
// once at the end (DESIGN-NOTES 7). Every sample position comes from the
// deterministic sampler, so the film is the same for any thread count.
//
// Sampling follows POV-Ray 3.7: without antialiasing one ray through each
// pixel centre. With +A (POV-Ray's sampling method 1, documentation
// "Anti-Aliasing Options") a pixel whose colour differs from a neighbour's
// by at least the threshold - the sum of the absolute differences of red,
// green, blue and transmit after the antialiasing gamma 2.5 - gets
// depth x depth more rays on a jittered grid, averaged with the centre.
#include "antialiasing.hpp"
#include "effect_planner.hpp"
#include "embree_scene.hpp"
#include "sampler.hpp"
#include "scene_builder.hpp"
#include "whitted_integrator.hpp"

#include <vermeer/kernel/error.hpp>
#include <vermeer/kernel/renderer.hpp>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <atomic>
#include <chrono>
#include <cmath>

namespace vermeer {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

class RenderedScene final : public KernelScene {
 public:
  RenderedScene(const description::Scene& scene, const PluginRegistry& plugins, const RenderOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    built_ = build_kernel_scene(scene, plugins);
    accel_ = std::make_unique<EmbreeScene>(built_, built_.camera.position);
    plan_ = plan_effects(scene, built_, options.antialias);
    integrator_ = make_whitted_integrator(built_, *accel_, plan_);
    stats_.objects = built_.objects.size();
    stats_.lights = built_.lights.size();
    stats_.unbounded_objects = accel_->unbounded_count();
    stats_.warnings = built_.warnings;
    stats_.seconds = seconds_since(start);
  }

  const EffectPlan& plan() const override { return plan_; }
  const BuildStatistics& build_statistics() const override { return stats_; }
  Film render(const RenderOptions& options, RenderStatistics& stats) const override;

 private:
  /// One camera sample at film position (fx, fy) in pixels from the top-left.
  TraceResult sample(double fx, double fy, int width, int height, RayCounters& counters) const noexcept {
    CameraSample cs;
    cs.film = Vec2{fx / width, fy / height};
    Ray ray;
    if (!built_.camera.camera->generate_ray(cs, ray)) {
      // No ray for this position (outside a fisheye's circle): black and
      // fully transparent, as POV-Ray's TracePixel leaves such a pixel.
      TraceResult r;
      r.color = Rgb{0.0};
      r.transmit = 1.0;
      return r;
    }
    ray.origin = built_.camera.transform.point_to_world(ray.origin);
    ray.direction = built_.camera.transform.vector_to_world(ray.direction);
    return integrator_->trace_camera_ray(ray, counters);
  }

  /// Adds a sample to the film unless it is not finite (counted, dropped).
  static void deposit(Film& film, int x, int y, const TraceResult& r, RayCounters& counters) {
    if (!std::isfinite(r.color.x) || !std::isfinite(r.color.y) || !std::isfinite(r.color.z) ||
        !std::isfinite(r.transmit)) {
      ++counters.non_finite;
      return;
    }
    film.add_sample(x, y, r.color, std::clamp(1.0 - r.transmit, 0.0, 1.0));
    ++counters.samples;
  }

  BuiltScene built_;
  std::unique_ptr<EmbreeScene> accel_;
  EffectPlan plan_;
  std::unique_ptr<Integrator> integrator_;
  BuildStatistics stats_;
};

Film RenderedScene::render(const RenderOptions& options, RenderStatistics& stats) const {
  const auto start = std::chrono::steady_clock::now();
  const int width = options.width, height = options.height;
  Film film(width, height);
  const int tile = std::max(options.tile_size, 1);
  const int tiles_x = (width + tile - 1) / tile, tiles_y = (height + tile - 1) / tile;
  const int tile_count = tiles_x * tiles_y;
  const bool antialias = plan_.enabled(Effect::Antialiasing);
  const int passes = antialias ? 2 : 1;
  const Sampler sampler(options.seed);

  tbb::enumerable_thread_specific<RayCounters> counters;
  std::atomic<int> tiles_done{0};
  std::atomic<bool> cancelled{false};
  // Centre samples, kept for the antialiasing decision of the second pass.
  std::vector<TraceResult> centres(antialias ? static_cast<size_t>(width) * static_cast<size_t>(height) : 0);

  auto for_each_tile = [&](auto&& body) {
    tbb::parallel_for(tbb::blocked_range<int>(0, tile_count), [&](const tbb::blocked_range<int>& range) {
      RayCounters& local = counters.local();
      for (int t = range.begin(); t != range.end(); ++t) {
        if (options.cancel && options.cancel->load(std::memory_order_relaxed)) {
          cancelled.store(true, std::memory_order_relaxed);
          return;
        }
        const int x0 = (t % tiles_x) * tile, y0 = (t / tiles_x) * tile;
        const int x1 = std::min(x0 + tile, width), y1 = std::min(y0 + tile, height);
        for (int y = y0; y < y1; ++y)
          for (int x = x0; x < x1; ++x) body(x, y, local);
        const int done = ++tiles_done;
        if (options.progress) options.progress(static_cast<double>(done) / (tile_count * passes));
      }
    });
  };

  auto run = [&] {
    for_each_tile([&](int x, int y, RayCounters& local) {
      const TraceResult r = sample(x + 0.5, y + 0.5, width, height, local);
      deposit(film, x, y, r, local);
      if (antialias) centres[static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)] = r;
    });
    if (!antialias || cancelled.load()) return;
    const AntialiasDecision decide(centres, width, height, options.antialias_threshold,
                                   built_.globals.assumed_gamma);
    const int depth = std::clamp(options.antialias_depth, 1, 9);
    const double jitter = std::clamp(options.antialias_jitter, 0.0, 1.0);
    for_each_tile([&](int x, int y, RayCounters& local) {
      if (!decide.supersample(x, y)) return;
      const double step = 1.0 / depth;
      for (int j = 0; j < depth; ++j)
        for (int i = 0; i < depth; ++i) {
          // Grid cell centres, jittered within the cell (POV-Ray's
          // default jitter 1.0), from the deterministic sampler.
          const uint32_t index = static_cast<uint32_t>(j * depth + i + 1);
          const Vec2 u = sampler.get_2d(static_cast<uint32_t>(x), static_cast<uint32_t>(y), index, 0);
          const double fx = x + (i + 0.5 + jitter * (u.x - 0.5)) * step;
          const double fy = y + (j + 0.5 + jitter * (u.y - 0.5)) * step;
          deposit(film, x, y, sample(fx, fy, width, height, local), local);
        }
    });
  };

  if (options.threads > 0) {
    tbb::task_arena arena(options.threads);
    arena.execute(run);
  } else {
    run();
  }

  stats.rays = RayCounters{};
  for (const RayCounters& c : counters) stats.rays += c;
  stats.cancelled = cancelled.load();
  stats.seconds = seconds_since(start);
  return film;
}

}  // namespace

std::unique_ptr<KernelScene> build_scene(const description::Scene& scene, const PluginRegistry& plugins,
                                         const RenderOptions& options) {
  return std::make_unique<RenderedScene>(scene, plugins, options);
}

}  // namespace vermeer
