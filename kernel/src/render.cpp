// Building and rendering a kernel scene. Pixels are rendered in tiles
// with oneTBB's parallel_for; each thread counts rays in its own
// RayCounters (tbb::enumerable_thread_specific) and the totals are summed
// once at the end (DESIGN-NOTES 7). Every sample position comes from the
// deterministic sampler, so the film is the same for any thread count.
//
// Sampling follows POV-Ray 3.7: without antialiasing one ray through each
// pixel centre. With +A (POV-Ray's sampling method 1, documentation
// "Anti-Aliasing Options") a pixel whose colour differs from its left or
// upper neighbour's by at least the threshold - the sum of the absolute
// differences of red, green, blue and transmit after the antialiasing
// gamma 2.5 - gets depth x depth more rays on a jittered grid, averaged
// with the centre, in POV-Ray's order (run_method1).
// With +AM2 (method 2) every pixel corner is traced and a pixel subdivided
// where its corners differ (adaptive_subdivision.hpp). With --spp N every
// pixel takes N samples on a jittered sqrt(N) x sqrt(N) grid
// (pixel_sampling.hpp). With --target-error E rounds of 2 x 2 strata go
// on where each pixel's variance of the mean is highest until the
// estimated RMSE is at most E (Mitchell, "Generating antialiased images at
// low sampling densities", SIGGRAPH 1987, for the idea of refining where
// the samples disagree).
//
// With motion blur (a Vermeer extension) each camera ray takes a time in
// the shutter: sample i of a pixel the i-th point of the van der Corput
// sequence, digitally shifted per pixel, so the times of a pixel's first
// 2^k samples lie one in each 2^-k of the shutter (a lens ray n of focal
// blur the n-th point of the base-3 Halton sequence, rotated, which the
// base-2 lens points do not correlate with). A scene without motion draws
// no time.
//
// With focal blur each of those samples is itself POV-Ray's adaptive
// average of lens samples (TraceRayWithFocalBlur): each lens ray jittered
// within a pixel around the sample's position, its lens point from the
// stratified sequence of lens_sampler.hpp, until the confidence test says
// the mean is good enough.
#include "adaptive_subdivision.hpp"
#include "antialiasing.hpp"
#include "effect_planner.hpp"
#include "embree_scene.hpp"
#include "lens_sampler.hpp"
#include "pixel_sampling.hpp"
#include "sampler.hpp"
#include "scene_builder.hpp"
#include "whitted_integrator.hpp"

#include <vermeer/kernel/error.hpp>
#include <vermeer/kernel/renderer.hpp>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <algorithm>
#include <optional>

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
    plan_ = plan_effects(scene, built_, options);
    integrator_ = make_whitted_integrator(built_, *accel_, plan_, options.output_alpha);
    if (plan_.enabled(Effect::DepthOfField)) focal_blur_.emplace(built_.camera.camera->lens_sampling());
    motion_blur_ = plan_.enabled(Effect::MotionBlur);
    shutter_open_ = built_.camera.shutter_open;
    shutter_span_ = built_.camera.shutter_close - built_.camera.shutter_open;
    stats_.objects = built_.objects.size();
    stats_.lights = built_.lights.size();
    stats_.unbounded_objects = accel_->unbounded_count();
    stats_.warnings = built_.warnings;
    stats_.seconds = seconds_since(start);
  }

  const EffectPlan& plan() const override { return plan_; }
  const BuildStatistics& build_statistics() const override { return stats_; }
  using KernelScene::render;
  void render(const RenderOptions& options, RenderStatistics& stats, RenderCheckpoint& checkpoint) const override;

 private:
  /// One camera sample of pixel (x, y), the `index`th the sampler draws
  /// for it, at film position (fx, fy) in pixels from the top-left.
  TraceResult sample(const Sampler& sampler, int x, int y, uint32_t index, double fx, double fy, int width,
                     int height, RayCounters& counters) const noexcept {
    if (focal_blur_) return blurred(sampler, x, y, index, fx, fy, width, height, counters);
    double time = shutter_open_;
    if (motion_blur_) {
      const auto shift = static_cast<uint32_t>(sampler.get_1d(static_cast<uint32_t>(x), static_cast<uint32_t>(y), 0,
                                                              kTimeShiftDimension) * 0x1.0p32);
      time = shutter_time((reverse_bits(index) ^ shift) * 0x1.0p-32, counters);
    }
    return trace(fx, fy, Vec2{0.5}, time, width, height, counters);
  }

  /// A time in the shutter for u in [0, 1).
  double shutter_time(double u, RayCounters& counters) const noexcept {
    ++counters.timed;
    return shutter_open_ + shutter_span_ * u;
  }

  static uint32_t reverse_bits(uint32_t v) {
    v = ((v >> 1) & 0x55555555u) | ((v & 0x55555555u) << 1);
    v = ((v >> 2) & 0x33333333u) | ((v & 0x33333333u) << 2);
    v = ((v >> 4) & 0x0f0f0f0fu) | ((v & 0x0f0f0f0fu) << 4);
    v = ((v >> 8) & 0x00ff00ffu) | ((v & 0x00ff00ffu) << 8);
    return (v >> 16) | (v << 16);
  }

  /// The radical inverse of n in base 3 (Halton's second dimension).
  static double radical_inverse_3(uint32_t n) {
    double inverse = 0, scale = 1.0 / 3.0;
    for (; n > 0; n /= 3, scale /= 3.0) inverse += (n % 3) * scale;
    return inverse;
  }

  // Dimensions of the deterministic sampler: 0-1 are the antialiasing
  // jitter, 2 + 2n the film jitter of lens sample n, and these the digital
  // shifts of the lens sequence and of the time sequences.
  static constexpr uint32_t kShiftDimension = 0xfffffff0u;
  static constexpr uint32_t kTimeShiftDimension = 0xfffffff4u;

  /// POV-Ray's TraceRayWithFocalBlur: lens samples in batches until the
  /// confidence test passes or the most are taken.
  TraceResult blurred(const Sampler& sampler, int x, int y, uint32_t index, double fx, double fy, int width,
                      int height, RayCounters& counters) const noexcept {
    const auto ux = static_cast<uint32_t>(x), uy = static_cast<uint32_t>(y);
    const auto shift_x = static_cast<uint32_t>(sampler.get_1d(ux, uy, index, kShiftDimension) * 0x1.0p32);
    const auto shift_y = static_cast<uint32_t>(sampler.get_1d(ux, uy, index, kShiftDimension + 1) * 0x1.0p32);
    const double time_shift = motion_blur_ ? sampler.get_1d(ux, uy, index, kTimeShiftDimension + 1) : 0.0;
    const FocalBlurSchedule& schedule = *focal_blur_;
    std::array<double, 4> sum{}, sum_squares{};
    int n = 0;
    for (int level = 0; n < schedule.max_samples(); ++level) {
      for (int i = schedule.batch(level); i > 0 && n < schedule.max_samples(); --i, ++n) {
        const Vec2 jitter = sampler.get_2d(ux, uy, index, 2 + 2 * static_cast<uint32_t>(n));
        double time = shutter_open_;
        if (motion_blur_) {
          const double u = radical_inverse_3(static_cast<uint32_t>(n)) + time_shift;
          time = shutter_time(u < 1.0 ? u : u - 1.0, counters);
        }
        const TraceResult r = trace(fx + jitter.x - 0.5, fy + jitter.y - 0.5,
                                    sobol_2d(static_cast<uint32_t>(n), shift_x, shift_y), time, width, height, counters);
        ++counters.lens;
        const std::array<double, 4> c{r.color.x, r.color.y, r.color.z, r.transmit};
        for (size_t k = 0; k < 4; ++k) {
          sum[k] += c[k];
          sum_squares[k] += c[k] * c[k];
        }
      }
      if (schedule.good_enough(n, sum, sum_squares)) break;
    }
    TraceResult mean;
    mean.color = Rgb{sum[0], sum[1], sum[2]} / static_cast<double>(n);
    mean.transmit = sum[3] / n;
    return mean;
  }

  /// One camera ray at film position (fx, fy) in pixels, through the lens
  /// point (in [0,1)^2; the centre for a pinhole), at a shutter time.
  TraceResult trace(double fx, double fy, const Vec2& lens, double time, int width, int height,
                    RayCounters& counters) const noexcept {
    CameraSample cs;
    cs.film = Vec2{fx / width, fy / height};
    cs.lens = lens;
    cs.time = time;
    Ray ray;
    if (!built_.camera.camera->generate_ray(cs, ray)) {
      // No ray for this position (outside a fisheye's circle): black and
      // fully transparent, as POV-Ray's TracePixel leaves such a pixel.
      TraceResult r;
      r.color = Rgb{0.0};
      r.transmit = 1.0;
      return r;
    }
    ray.time = time;
    ray.origin = built_.camera.transform.point_to_world(ray.origin);
    ray.direction = built_.camera.transform.vector_to_world(ray.direction);
    if (built_.camera.normal) {
      // POV-Ray's camera ray perturbation (tracepixel.cpp, end of
      // CreateCameraRay): the unit world direction tilted as a normal by
      // the pattern at the screen point (x0, y0, 0), x0 and y0 the
      // centred film coordinates in [-0.5, 0.5].
      ray.direction = built_.camera.normal->perturb(glm::normalize(ray.direction),
                                                    Vec3{cs.film.x - 0.5, 0.5 - cs.film.y, 0.0});
    }
    return integrator_->trace_camera_ray(ray, counters);
  }

  /// Adds a sample to the film unless it is not finite (counted, dropped).
  static bool deposit(Film& film, int x, int y, const TraceResult& r, RayCounters& counters) {
    if (!std::isfinite(r.color.x) || !std::isfinite(r.color.y) || !std::isfinite(r.color.z) ||
        !std::isfinite(r.transmit)) {
      ++counters.non_finite;
      return false;
    }
    film.add_sample(x, y, r.color, std::clamp(1.0 - r.transmit, 0.0, 1.0));
    ++counters.samples;
    return true;
  }

  BuiltScene built_;
  std::unique_ptr<EmbreeScene> accel_;
  EffectPlan plan_;
  std::unique_ptr<Integrator> integrator_;
  std::optional<FocalBlurSchedule> focal_blur_;  ///< set when the plan has depth of field
  bool motion_blur_ = false;  ///< the plan has motion blur: camera rays take sampled times
  double shutter_open_ = 0, shutter_span_ = 0;
  BuildStatistics stats_;
};

void RenderedScene::render(const RenderOptions& options, RenderStatistics& stats, RenderCheckpoint& checkpoint) const {
  const auto start = std::chrono::steady_clock::now();
  const int width = options.width, height = options.height;
  // POV-Ray's antialiasing, unless --spp or --target-error replaces it.
  const bool antialias =
      plan_.enabled(Effect::Antialiasing) && options.samples_per_pixel == 0 && options.target_error <= 0;
  if (options.samples_per_pixel > 0 && !options.independent_samples)
    stratified_grid_side(options.samples_per_pixel);  // refuses a non-square count
  const bool method1 = antialias && options.antialias_method != 2;
  const int passes = antialias && options.antialias_method == 2 ? 2 : 1;  // tile passes, for progress
  const Sampler sampler(options.seed);
  const PixelRect image{0, 0, width, height};
  const PixelRect region = options.region ? options.region->intersect(image) : image;
  if (region.empty()) throw KernelError("the region to render holds no pixel of the image");

  // The units of work: tiles, or method 1's blocks of 32 x 32 pixels
  // (POV-Ray's default Render_Block_Size), each rendered whole.
  const int unit = method1 ? std::min(32, std::max(width, height)) : std::max(options.tile_size, 1);
  if (checkpoint.film.width() == 0) {
    checkpoint.film = Film(width, height);
    checkpoint.unit_size = unit;
    checkpoint.units_x = (width + unit - 1) / unit;
    checkpoint.units_y = (height + unit - 1) / unit;
    checkpoint.finished.assign(static_cast<size_t>(checkpoint.unit_count()), 0);
  } else if (checkpoint.film.width() != width || checkpoint.film.height() != height || checkpoint.unit_size != unit) {
    throw KernelError("the render state was made for another image size or sampling method");
  }
  // Progressive rounds refine the whole image at once: not continued.
  checkpoint.resumable = options.target_error <= 0;
  if (options.next_unit && options.target_error > 0)
    throw KernelError("progressive rendering (--target-error) cannot be shared out unit by unit");
  Film& film = checkpoint.film;
  const int unit_count = checkpoint.unit_count();
  auto unit_pixels = [&](int u) { return checkpoint.unit_rect(u).intersect(region); };
  int units_to_do = 0;
  for (int u = 0; u < unit_count; ++u) units_to_do += !unit_pixels(u).empty() && !checkpoint.finished[static_cast<size_t>(u)];

  tbb::enumerable_thread_specific<RayCounters> counters;
  std::atomic<int> tiles_done{0};
  std::atomic<bool> cancelled{false};
  auto report_unit_done = [&](int passes_in_all) {
    const int done = ++tiles_done;
    if (options.progress) options.progress(static_cast<double>(done) / std::max(units_to_do * passes_in_all, 1));
  };
  // Calls body(u) for each unit with pixels in the region; with `record`,
  // only for units not finished yet, marking each when it is.
  // With next_unit the recorded passes render only the units it hands out
  // (each render thread draws from it until it runs dry); passes that
  // are not recorded (method 2's corners) still cover every unit.
  auto for_each_unit = [&](bool record, auto&& body) {
    if (record && options.next_unit) {
      const int workers = std::max(1, tbb::this_task_arena::max_concurrency());
      tbb::parallel_for(0, workers, [&](int) {
        RayCounters& local = counters.local();
        for (int u = options.next_unit(); u >= 0 && u < unit_count; u = options.next_unit()) {
          if (unit_pixels(u).empty() || checkpoint.finished[static_cast<size_t>(u)]) continue;
          if (options.cancel && options.cancel->load(std::memory_order_relaxed)) {
            cancelled.store(true, std::memory_order_relaxed);
            return;
          }
          body(u, local);
          checkpoint.finished[static_cast<size_t>(u)] = 1;
          if (options.unit_finished) options.unit_finished(u);
        }
      });
      return;
    }
    tbb::parallel_for(tbb::blocked_range<int>(0, unit_count), [&](const tbb::blocked_range<int>& range) {
      RayCounters& local = counters.local();
      for (int u = range.begin(); u != range.end(); ++u) {
        if (unit_pixels(u).empty() || (record && checkpoint.finished[static_cast<size_t>(u)])) continue;
        if (options.cancel && options.cancel->load(std::memory_order_relaxed)) {
          cancelled.store(true, std::memory_order_relaxed);
          return;
        }
        body(u, local);
        if (record) {
          checkpoint.finished[static_cast<size_t>(u)] = 1;
          if (options.unit_finished) options.unit_finished(u);
        }
      }
    });
  };
  // body(x, y, counters) for each region pixel of each unit, in scan order.
  // Progressive rounds neither record units nor report per unit.
  auto for_each_tile = [&](auto&& body, bool record = true, bool report = true) {
    for_each_unit(record, [&](int u, RayCounters& local) {
      const PixelRect r = unit_pixels(u);
      for (int y = r.y0; y < r.y1; ++y)
        for (int x = r.x0; x < r.x1; ++x) body(x, y, local);
      if (report) report_unit_done(passes);
    });
  };

  const double jitter = std::clamp(options.antialias_jitter, 0.0, 1.0);
  const int depth = std::clamp(options.antialias_depth, 1, 9);

  // --spp: every pixel a k x k grid of jittered strata, no adaptive test.
  auto run_stratified = [&] {
    if (options.independent_samples) {
      // Every sample anywhere in the pixel, as if no strata were drawn.
      const auto n = static_cast<uint32_t>(options.samples_per_pixel);
      for_each_tile([&](int x, int y, RayCounters& local) {
        for (uint32_t index = 0; index < n; ++index) {
          const Vec2 o = sampler.get_2d(static_cast<uint32_t>(x), static_cast<uint32_t>(y), index, 0);
          deposit(film, x, y, sample(sampler, x, y, index, x + o.x, y + o.y, width, height, local), local);
        }
      });
      return;
    }
    const int k = stratified_grid_side(options.samples_per_pixel);
    for_each_tile([&](int x, int y, RayCounters& local) {
      for (int j = 0; j < k; ++j)
        for (int i = 0; i < k; ++i) {
          const auto index = static_cast<uint32_t>(j * k + i);
          const Vec2 o = stratified_offset(sampler, x, y, index, i, j, k, jitter);
          deposit(film, x, y, sample(sampler, x, y, index, x + o.x, y + o.y, width, height, local), local);
        }
    });
  };

  // +AM2: the corners of every pixel, then each pixel subdivided.
  auto run_recursive = [&] {
    const double gamma = built_.globals.assumed_gamma;
    const size_t corners_x = static_cast<size_t>(width) + 1;
    LargeBuffer<SubdivisionSample> corners(corners_x * (static_cast<size_t>(height) + 1));
    auto corner = [&](int cx, int cy) -> SubdivisionSample& {
      return corners[static_cast<size_t>(cy) * corners_x + static_cast<size_t>(cx)];
    };
    // Pixel (x, y) traces its upper-left corner, the region's last column
    // and row the corners beyond them too. Corners are not jittered
    // (POV-Ray's AdaptiveSupersamplingM2); they are counted once each as
    // samples. They are not film samples, so this pass is not recorded in
    // the checkpoint: a resumed render traces them again, to the same values.
    for_each_tile([&](int x, int y, RayCounters& local) {
      for (int dy = 0; dy <= (y + 1 == region.y1 ? 1 : 0); ++dy)
        for (int dx = 0; dx <= (x + 1 == region.x1 ? 1 : 0); ++dx) {
          SubdivisionSample& c = corner(x + dx, y + dy);
          c.value = sample(sampler, x + dx, y + dy, 0, x + dx, y + dy, width, height, local);
          c.encoded = antialias_encode(c.value, gamma);
          ++local.samples;
        }
    }, false);
    if (cancelled.load()) return;
    const double jitter_scale = jitter / ((1 << depth) + 1);
    tbb::enumerable_thread_specific<std::vector<std::optional<SubdivisionSample>>> scratch;
    for_each_tile([&](int x, int y, RayCounters& local) {
      auto trace = [&](double fx, double fy, uint32_t index) {
        const Vec2 u = sampler.get_2d(static_cast<uint32_t>(x), static_cast<uint32_t>(y), index, 0);
        ++local.samples;
        SubdivisionSample s;
        s.value = sample(sampler, x, y, index, fx + (u.x - 0.5) * jitter_scale, fy + (u.y - 0.5) * jitter_scale,
                         width, height, local);
        s.encoded = antialias_encode(s.value, gamma);
        return s;
      };
      PixelSubdivision<decltype(trace)> pixel(depth, options.antialias_threshold, trace, scratch.local());
      const TraceResult r = pixel.run(x, y, corner(x, y), corner(x + 1, y), corner(x, y + 1), corner(x + 1, y + 1));
      // The pixel's value is the subdivision's weighted mean: one film sample.
      if (deposit(film, x, y, r, local)) --local.samples;
    });
  };

  // POV-Ray's default: one ray through each pixel centre.
  auto run_centres = [&] {
    for_each_tile([&](int x, int y, RayCounters& local) {
      deposit(film, x, y, sample(sampler, x, y, 0, x + 0.5, y + 0.5, width, height, local), local);
    });
  };

  // +A, method 1, as POV-Ray's NonAdaptiveSupersamplingM1 does it: in
  // blocks of 32 x 32 pixels (its default Render_Block_Size), each in scan
  // order. A pixel is compared with its left and upper neighbours as they
  // are by then - already supersampled, perhaps; a neighbour that differs
  // and is not supersampled yet is supersampled too, and so is the pixel.
  // The row above a block and the column left of it are traced again as
  // centres and never supersampled from this block, so every block is
  // independent of the others and of the order they are rendered in.
  // With a region, a block is still traced whole (a pixel's supersampling
  // depends on its neighbours in the block) but only the region's pixels
  // go to the film.
  auto run_method1 = [&] {
    const double gamma = built_.globals.assumed_gamma;
    for_each_unit(true, [&](int b, RayCounters& local) {
        const PixelRect block_rect = checkpoint.unit_rect(b);
        const int x0 = block_rect.x0, y0 = block_rect.y0, x1 = block_rect.x1, y1 = block_rect.y1;
        auto deposit_in_region = [&](int x, int y, const TraceResult& r) {
          if (region.contains(x, y)) deposit(film, x, y, r, local);
        };
        // The block with its border: local (0, 0) is pixel (x0 - 1, y0 - 1).
        const int bw = x1 - x0 + 1;
        std::vector<TraceResult> colour(static_cast<size_t>(bw) * static_cast<size_t>(y1 - y0 + 1));
        std::vector<AntialiasColour> encoded(colour.size());  // colour as the threshold test sees it
        std::vector<char> done(colour.size(), 0);
        auto at = [&](int x, int y) { return static_cast<size_t>(y - y0 + 1) * static_cast<size_t>(bw) + static_cast<size_t>(x - x0 + 1); };
        auto supersample = [&](int x, int y) {
          TraceResult& c = colour[at(x, y)];
          TraceResult sum = c;
          for (int j = 0; j < depth; ++j)
            for (int i = 0; i < depth; ++i) {
              const auto index = static_cast<uint32_t>(j * depth + i + 1);
              const Vec2 o = stratified_offset(sampler, x, y, index, i, j, depth, jitter);
              const TraceResult r = sample(sampler, x, y, index, x + o.x, y + o.y, width, height, local);
              deposit_in_region(x, y, r);
              sum.color += r.color;
              sum.transmit += r.transmit;
            }
          c.color = sum.color / static_cast<double>(depth * depth + 1);
          c.transmit = sum.transmit / (depth * depth + 1);
          encoded[at(x, y)] = antialias_encode(c, gamma);
          done[at(x, y)] = 1;
        };
        auto border = [&](int x, int y) {
          colour[at(x, y)] = sample(sampler, x, y, 0, x + 0.5, y + 0.5, width, height, local);
          encoded[at(x, y)] = antialias_encode(colour[at(x, y)], gamma);
          done[at(x, y)] = 1;
        };
        for (int x = x0; x < x1; ++x) border(x, y0 - 1);
        for (int y = y0; y < y1; ++y) {
          border(x0 - 1, y);
          for (int x = x0; x < x1; ++x) {
            const TraceResult r = sample(sampler, x, y, 0, x + 0.5, y + 0.5, width, height, local);
            deposit_in_region(x, y, r);
            colour[at(x, y)] = r;
            const AntialiasColour e = encoded[at(x, y)] = antialias_encode(r, gamma);
            const bool left_differs = antialias_distance(encoded[at(x - 1, y)], e) >= options.antialias_threshold;
            const bool top_differs = antialias_distance(encoded[at(x, y - 1)], e) >= options.antialias_threshold;
            if (left_differs && !done[at(x - 1, y)]) supersample(x - 1, y);
            if (top_differs && !done[at(x, y - 1)]) supersample(x, y - 1);
            if (left_differs || top_differs) supersample(x, y);
          }
        }
        report_unit_done(1);
    });
  };

  // --target-error: rounds of 2 x 2 strata until the estimate is good enough.
  auto run_progressive = [&] {
    const double target_variance = options.target_error * options.target_error;
    const auto max_samples = static_cast<uint32_t>(std::max(options.max_samples_per_pixel, 4));
    std::vector<uint32_t> wanted(static_cast<size_t>(width) * static_cast<size_t>(height), 4);
    const double region_pixels = static_cast<double>(region.x1 - region.x0) * (region.y1 - region.y0);
    auto pixel_variance = [&](int x, int y) {
      const Rgb v = film.variance_of_mean(x, y);
      return (v.x + v.y + v.z) / 3.0;
    };
    while (true) {
      // Take each pixel up to its wanted count, four strata at a time.
      for_each_tile([&](int x, int y, RayCounters& local) {
        const size_t p = static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x);
        for (uint32_t n = film.sample_count(x, y); n < wanted[p]; n += 4)
          for (int j = 0; j < 2; ++j)
            for (int i = 0; i < 2; ++i) {
              const uint32_t index = n + static_cast<uint32_t>(j * 2 + i);
              const Vec2 o = stratified_offset(sampler, x, y, index, i, j, 2, jitter);
              deposit(film, x, y, sample(sampler, x, y, index, x + o.x, y + o.y, width, height, local), local);
            }
      }, false, false);
      if (cancelled.load()) return;
      double sum = 0;
      for (int y = region.y0; y < region.y1; ++y)
        for (int x = region.x0; x < region.x1; ++x) sum += pixel_variance(x, y);
      const double mean_variance = sum / region_pixels;
      if (options.progress) options.progress(std::min(1.0, target_variance / std::max(mean_variance, 1e-300)));
      if (mean_variance <= target_variance) return;
      if (options.time_budget > 0 && seconds_since(start) >= options.time_budget) return;
      // The variance of a mean falls as 1/n: a pixel above the target
      // wants n v / E^2 samples, at most twice what it has per round.
      bool more = false;
      for (int y = region.y0; y < region.y1; ++y)
        for (int x = region.x0; x < region.x1; ++x) {
          const size_t p = static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x);
          const double v = pixel_variance(x, y);
          const uint32_t n = film.sample_count(x, y);
          if (v <= target_variance || n >= max_samples) continue;
          const double need = std::ceil(n * v / target_variance);
          const auto next = static_cast<uint32_t>(std::min({need, 2.0 * n, static_cast<double>(max_samples)}));
          wanted[p] = std::max(n + 4, (next + 3) / 4 * 4);
          more = true;
        }
      if (!more) return;
    }
  };

  auto run = [&] {
    if (options.target_error > 0) run_progressive();
    else if (options.samples_per_pixel > 0) run_stratified();
    else if (antialias && options.antialias_method == 2) run_recursive();
    else if (antialias) run_method1();
    else run_centres();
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
}

}  // namespace

std::unique_ptr<KernelScene> build_scene(const description::Scene& scene, const PluginRegistry& plugins,
                                         const RenderOptions& options) {
  return std::make_unique<RenderedScene>(scene, plugins, options);
}

}  // namespace vermeer
