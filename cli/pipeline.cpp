#include "pipeline.hpp"

#include "geometry_queries.hpp"

#include "error_report.hpp"
#include "progress.hpp"
#include "statistics.hpp"

#include <vermeer/kernel/error.hpp>
#include <vermeer/kernel/image_io.hpp>
#include <vermeer/kernel/image_output.hpp>
#include <vermeer/kernel/plugin_docs.hpp>
#include <vermeer/kernel/plugin_registry.hpp>
#include <vermeer/kernel/renderer.hpp>
#include <vermeer/lang/load.hpp>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <thread>

namespace vermeer::cli {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::atomic<bool> g_interrupted{false};
extern "C" void on_interrupt(int) { g_interrupted.store(true); }

/// Stops the render cleanly on Ctrl-C or SIGTERM while it runs.
class InterruptGuard {
 public:
  InterruptGuard() {
    g_interrupted.store(false);
    previous_int_ = std::signal(SIGINT, on_interrupt);
    previous_term_ = std::signal(SIGTERM, on_interrupt);
  }
  ~InterruptGuard() {
    std::signal(SIGINT, previous_int_);
    std::signal(SIGTERM, previous_term_);
  }

 private:
  void (*previous_int_)(int) = SIG_DFL;
  void (*previous_term_)(int) = SIG_DFL;
};

void load_plugins(PluginRegistry& registry, const RenderRequest& request, const PipelineContext& context) {
  // Folders named on the command line come first, so a user's plugin is
  // found before a built-in one of the same name is reported as duplicate.
  for (const auto& folder : request.plugin_paths) registry.load_directory(folder);
  for (const auto& folder : PluginRegistry::default_search_path(context.executable))
    registry.load_directory(folder);
}

lang::LoadOptions load_options(const RenderRequest& request, const PluginCatalog& catalog) {
  lang::LoadOptions options;
  options.library_paths = request.library_paths;
  options.library_paths.push_back(lang::default_library_path());
  options.declares = request.declares;
  options.limits = request.limits;
  options.plugins = &catalog;
  options.image_width = request.width;
  options.image_height = request.height;
  // #write may write beside the image (and #read read back from there).
  if (request.write_output) options.output_folder = output_path(request).parent_path();
  if (options.output_folder.empty()) options.output_folder = std::filesystem::current_path();
  return options;
}

void print_diagnostics(const lang::LoadResult& result) {
  for (const auto& d : result.diagnostics) std::fputs(lang::format(d).c_str(), stderr);
}

bool write_stats_json(const std::filesystem::path& path, const RunStatistics& stats) {
  // Same rule as images: never leave a half-written file behind.
  const std::filesystem::path temporary = path.string() + ".tmp";
  {
    std::ofstream out(temporary);
    if (!out) return false;
    out << to_json(stats).dump(2) << "\n";
    if (!out) return false;
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  return !error;
}

}  // namespace

int run_pipeline(const RenderRequest& request, PipelineMode mode, const PipelineContext& context) {
  if (request.input.empty()) {
    std::fputs("vermeer: error: no scene file given\n", stderr);
    return kExitUsage;
  }
  if (mode == PipelineMode::Render &&
      static_cast<std::uint64_t>(request.width) * static_cast<std::uint64_t>(request.height) > request.max_image_pixels) {
    std::fprintf(stderr,
                 "vermeer: error: an image of %d x %d pixels is larger than the limit of %llu pixels "
                 "(raise it with --max-image-pixels)\n",
                 request.width, request.height, static_cast<unsigned long long>(request.max_image_pixels));
    return kExitUsage;
  }
  for (const auto& warning : request.warnings) print_warning(warning);

  RunStatistics stats;
  stats.scene = request.input;
  stats.width = request.width;
  stats.height = request.height;
  stats.threads = request.threads > 0 ? request.threads : static_cast<int>(std::thread::hardware_concurrency());

  PluginRegistry registry;
  try {
    load_plugins(registry, request, context);
  } catch (const KernelError& e) {
    std::fputs(format_error(e.what(), e.where()).c_str(), stderr);
    return kExitSceneError;
  }

  // OpenImageIO's start-up costs about 0.4 s of CPU: when an image will be
  // written, pay it on another thread while the scene is read and rendered
  // (after the plugins are loaded: both need the dynamic loader's lock).
  if (mode == PipelineMode::Render && request.write_output) preload_image_io();

  const auto parse_start = Clock::now();
  const KernelGeometryQueries geometry(registry);
  lang::LoadOptions load = load_options(request, registry.catalog());
  load.geometry = &geometry;
  lang::LoadResult loaded = lang::load_scene(request.input, load);
  stats.parse_seconds = seconds_since(parse_start);
  print_diagnostics(loaded);
  if (!loaded.ok()) return kExitSceneError;

  RenderOptions options;
  options.width = request.width;
  options.height = request.height;
  options.threads = request.threads;
  options.antialias = request.antialias;
  options.antialias_threshold = request.antialias_threshold;
  options.antialias_depth = request.antialias_depth;
  options.antialias_jitter = request.antialias_jitter;
  options.antialias_method = request.antialias_method;
  options.samples_per_pixel = request.samples_per_pixel;
  options.target_error = request.target_error;
  options.time_budget = request.time_budget;
  options.max_samples_per_pixel = request.max_samples_per_pixel;

  std::unique_ptr<KernelScene> scene;
  const auto build_start = Clock::now();
  try {
    scene = build_scene(*loaded.scene, registry, options);
  } catch (const KernelError& e) {
    std::fputs(format_error(e.what(), e.where()).c_str(), stderr);
    return kExitSceneError;
  }
  stats.build_seconds = seconds_since(build_start);
  stats.build = scene->build_statistics();
  // The plugins' warnings (degenerate input they accept), already formatted.
  for (const std::string& warning : stats.build.warnings) std::fprintf(stderr, "%s\n", warning.c_str());
  stats.plan = scene->plan();

  if (mode == PipelineMode::Plan) {
    std::fputs(to_text(stats.plan).c_str(), stdout);
    return kExitOk;
  }
  if (mode == PipelineMode::Check) {
    std::fprintf(stdout, "%s: valid (%zu objects, %zu lights)\n", request.input.string().c_str(),
                 stats.build.objects, stats.build.lights);
    return kExitOk;
  }

  ProgressReporter progress(ProgressReporter::style_for_stderr(request.quiet));
  options.progress = [&progress](double fraction) { progress.update(fraction); };
  InterruptGuard interrupt_guard;
  options.cancel = &g_interrupted;

  Film film;
  const auto render_start = Clock::now();
  try {
    film = scene->render(options, stats.render);
  } catch (const KernelError& e) {
    progress.finish();
    std::fputs(format_error(e.what(), e.where()).c_str(), stderr);
    return kExitSceneError;
  }
  stats.render_seconds = seconds_since(render_start);
  stats.error = estimate_error(film);
  progress.finish();
  if (stats.render.cancelled || g_interrupted.load()) {
    std::fputs("vermeer: interrupted; no image written\n", stderr);
    return kExitInterrupted;
  }

  if (request.write_output) {
    stats.output = output_path(request);
    OutputOptions output;
    output.assumed_gamma = loaded.scene->globals.assumed_gamma;
    output.gamma_correction = loaded.scene->globals.gamma_correction;
    output.file_gamma = request.file_gamma;
    output.alpha = request.alpha;
    output.bits_per_channel = request.bits_per_channel;
    const auto write_start = Clock::now();
    try {
      write_image(film, stats.output, output);
    } catch (const KernelError& e) {
      std::fputs(format_error(e.what(), e.where()).c_str(), stderr);
      return kExitSceneError;
    }
    stats.write_seconds = seconds_since(write_start);
  }
  if (request.variance_image) {
    // Each pixel's variance of the mean per channel, written as it is.
    Film variance(film.width(), film.height());
    for (int y = 0; y < film.height(); ++y)
      for (int x = 0; x < film.width(); ++x) variance.add_sample(x, y, film.variance_of_mean(x, y));
    OutputOptions linear;
    linear.gamma_correction = false;
    try {
      write_image(variance, *request.variance_image, linear);
    } catch (const KernelError& e) {
      std::fputs(format_error(e.what(), e.where()).c_str(), stderr);
      return kExitSceneError;
    }
  }

  if (!request.quiet) std::fputs(to_text(stats).c_str(), stderr);
  if (request.stats_json && !write_stats_json(*request.stats_json, stats)) {
    std::fprintf(stderr, "vermeer: error: cannot write statistics to '%s'\n", request.stats_json->string().c_str());
    return kExitSceneError;
  }
  return kExitOk;
}

int list_plugins(const RenderRequest& request, const PipelineContext& context, bool markdown) {
  PluginRegistry registry;
  try {
    load_plugins(registry, request, context);
  } catch (const KernelError& e) {
    std::fputs(format_error(e.what(), e.where()).c_str(), stderr);
    return kExitSceneError;
  }
  const std::string text =
      markdown ? describe_plugins_markdown(registry.catalog()) : describe_plugins_text(registry.catalog());
  std::fputs(text.c_str(), stdout);
  return kExitOk;
}

}  // namespace vermeer::cli
