#include "pipeline.hpp"

#include "animation.hpp"
#include "cluster/cluster.hpp"
#include "cluster/frame_sharing.hpp"
#include "geometry_queries.hpp"
#include "povray_options.hpp"
#include "render_state.hpp"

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
#include <optional>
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

namespace {

/// The part of a render that is the same for every frame.
struct Session {
  const RenderRequest& request;
  PipelineMode mode;
  PluginRegistry& registry;
  const Animation& animation;
  std::optional<PixelRect> region;
  Cluster& cluster;
  /// Every rank renders this frame's units from the shared counter (else
  /// this process renders whole frames on its own).
  bool share_units = false;
};

RenderOptions render_options(const RenderRequest& request, const std::optional<PixelRect>& region) {
  RenderOptions options;
  options.width = request.width;
  options.height = request.height;
  options.threads = request.threads;
  options.antialias = request.antialias;
  options.output_alpha = request.alpha;
  options.antialias_threshold = request.antialias_threshold;
  options.antialias_depth = request.antialias_depth;
  options.antialias_jitter = request.antialias_jitter;
  options.antialias_method = request.antialias_method;
  options.samples_per_pixel = request.samples_per_pixel;
  options.target_error = request.target_error;
  options.time_budget = request.time_budget;
  options.max_samples_per_pixel = request.max_samples_per_pixel;
  options.region = region;
  return options;
}

OutputOptions output_options(const RenderRequest& request, const description::Scene& scene) {
  OutputOptions output;
  output.assumed_gamma = scene.globals.assumed_gamma;
  output.gamma_correction = scene.globals.gamma_correction;
  output.file_gamma = request.file_gamma;
  output.alpha = request.alpha;
  output.bits_per_channel = request.bits_per_channel;
  output.threads = request.threads;
  return output;
}

/// Writes the image, or prints why it cannot; false on failure.
bool write_or_report(const Film& film, const std::filesystem::path& path, const OutputOptions& output) {
  try {
    write_image(film, path, output);
    return true;
  } catch (const KernelError& e) {
    std::fputs(format_error(e.what(), e.where()).c_str(), stderr);
    return false;
  }
}

/// The language's options for one frame of the animation (or the still).
lang::LoadOptions frame_load_options(const Session& session, const AnimationFrame& frame,
                                     const KernelGeometryQueries& geometry) {
  const Animation& animation = session.animation;
  lang::LoadOptions load = load_options(session.request, session.registry.catalog());
  load.geometry = &geometry;
  load.clock = frame.clock;
  if (animation.on) {
    load.clock_on = true;
    load.frame_number = frame.number;
    load.initial_frame = animation.initial_frame;
    load.final_frame = animation.final_frame;
    load.initial_clock = animation.initial_clock;
    load.final_clock = animation.final_clock;
  }
  return load;
}

/// Continue_Trace: reads the state a stopped render left into
/// `checkpoint`, if there is one; false (with the reason printed) when it
/// is another render's or damaged.
bool read_resume_state(const RenderRequest& request, const std::filesystem::path& image,
                       const std::filesystem::path& state, std::uint64_t fingerprint, RenderCheckpoint& checkpoint) {
  if (!std::filesystem::exists(state)) {
    if (!request.quiet)
      std::fprintf(stderr, "vermeer: no render state %s; rendering from the start\n", state.string().c_str());
    return true;
  }
  try {
    checkpoint = read_checkpoint(state, fingerprint);
  } catch (const KernelError& e) {
    std::fprintf(stderr, "vermeer: error: %s\n(remove it, or render without +C / --resume, to start again)\n",
                 e.what());
    return false;
  }
  if (!request.quiet)
    std::fprintf(stderr, "vermeer: resuming %s: %d of %d tiles were finished\n", image.string().c_str(),
                 checkpoint.finished_count(), checkpoint.unit_count());
  return true;
}

/// An interrupted render keeps what is finished: the image with the rest
/// chequered, and the state to continue from (the state first: an image
/// without its state would look finished to a resumed animation).
int keep_interrupted(const RenderRequest& request, const RenderCheckpoint& checkpoint, std::uint64_t fingerprint,
                     const std::filesystem::path& image, const std::filesystem::path& state, const PixelRect& region,
                     const OutputOptions& output) {
  if (!request.write_output || !checkpoint.resumable) {
    std::fputs(checkpoint.resumable ? "vermeer: interrupted; no image written\n"
                                    : "vermeer: interrupted; progressive rendering cannot be continued, no image written\n",
               stderr);
    return kExitInterrupted;
  }
  try {
    write_checkpoint(checkpoint, fingerprint, state);
  } catch (const KernelError& e) {
    std::fprintf(stderr, "vermeer: error: %s\n", e.what());
    return kExitInterrupted;
  }
  write_or_report(partial_image(checkpoint, region), image, output);
  std::fprintf(stderr,
               "vermeer: interrupted after %d of %d tiles; the partial image is %s (missing tiles chequered), the "
               "render state %s; the same command with +C (or vermeer render --resume) finishes it\n",
               checkpoint.finished_count(), checkpoint.unit_count(), image.string().c_str(), state.string().c_str());
  return kExitInterrupted;
}

/// A finished frame's files: the image (and its state removed), the
/// variance image and the statistics, as asked for.
int write_frame_outputs(const Session& session, const AnimationFrame& frame, const Film& film,
                        const std::filesystem::path& image, const std::filesystem::path& state,
                        const OutputOptions& output, RunStatistics& stats) {
  const RenderRequest& request = session.request;
  const Animation& animation = session.animation;
  if (request.write_output) {
    stats.output = image;
    const auto write_start = Clock::now();
    if (!write_or_report(film, image, output)) return kExitSceneError;
    stats.write_seconds = seconds_since(write_start);
    std::error_code ignored;
    std::filesystem::remove(state, ignored);  // finished: nothing to continue
  }
  if (request.variance_image) {
    // Each pixel's variance of the mean per channel, written as it is.
    Film variance(film.width(), film.height());
    for (int y = 0; y < film.height(); ++y)
      for (int x = 0; x < film.width(); ++x) variance.add_sample(x, y, film.variance_of_mean(x, y));
    OutputOptions linear;
    linear.gamma_correction = false;
    const std::filesystem::path path =
        animation.on ? frame_path(*request.variance_image, frame.number, animation.digits) : *request.variance_image;
    if (!write_or_report(variance, path, linear)) return kExitSceneError;
  }

  if (!request.quiet) std::fputs(to_text(stats).c_str(), stderr);
  if (request.stats_json) {
    const std::filesystem::path path =
        animation.on ? frame_path(*request.stats_json, frame.number, animation.digits) : *request.stats_json;
    if (!write_stats_json(path, stats)) {
      std::fprintf(stderr, "vermeer: error: cannot write statistics to '%s'\n", path.string().c_str());
      return kExitSceneError;
    }
  }
  return kExitOk;
}

/// One frame (the only one of a still image): text to image.
int render_frame(const Session& session, const AnimationFrame& frame) {
  const RenderRequest& request = session.request;
  const Animation& animation = session.animation;
  RunStatistics stats;
  stats.scene = request.input;
  stats.width = request.width;
  stats.height = request.height;
  stats.threads = request.threads > 0 ? request.threads : static_cast<int>(std::thread::hardware_concurrency());
  const std::filesystem::path image =
      animation.on ? frame_path(output_path(request), frame.number, animation.digits) : output_path(request);
  const std::filesystem::path state = state_path(image);
  if (session.mode == PipelineMode::Render && request.resume && request.write_output && animation.on &&
      std::filesystem::exists(image) && !std::filesystem::exists(state)) {
    // Continue_Trace over an animation: a frame already written is done.
    if (!request.quiet) std::fprintf(stderr, "vermeer: %s is already rendered; skipped\n", image.string().c_str());
    return kExitOk;
  }

  const auto parse_start = Clock::now();
  const KernelGeometryQueries geometry(session.registry);
  const lang::LoadOptions load = frame_load_options(session, frame, geometry);
  // Sharing a frame, every rank reads and builds the scene; the leader
  // alone speaks.
  const bool speaks = !session.share_units || session.cluster.leader();
  lang::LoadResult loaded = lang::load_scene(request.input, load);
  stats.parse_seconds = seconds_since(parse_start);
  if (speaks) print_diagnostics(loaded);

  RenderOptions options = render_options(request, session.region);
  std::unique_ptr<KernelScene> scene;
  const auto build_start = Clock::now();
  if (loaded.ok()) {
    try {
      scene = build_scene(*loaded.scene, session.registry, options);
    } catch (const KernelError& e) {
      if (speaks) std::fputs(format_error(e.what(), e.where()).c_str(), stderr);
    }
  }
  if (session.share_units ? !all_ranks_ready(session.cluster, scene != nullptr) : scene == nullptr)
    return kExitSceneError;
  stats.build_seconds = seconds_since(build_start);
  stats.build = scene->build_statistics();
  // The plugins' warnings (degenerate input they accept), already formatted.
  if (speaks)
    for (const std::string& warning : stats.build.warnings) std::fprintf(stderr, "%s\n", warning.c_str());
  stats.plan = scene->plan();

  if (session.mode == PipelineMode::Plan) {
    std::fputs(to_text(stats.plan).c_str(), stdout);
    return kExitOk;
  }
  if (session.mode == PipelineMode::Check) {
    std::fprintf(stdout, "%s: valid (%zu objects, %zu lights)\n", request.input.string().c_str(),
                 stats.build.objects, stats.build.lights);
    return kExitOk;
  }

  // Continue_Trace: the state a stopped render left, if it is this one's.
  const std::uint64_t fingerprint =
      render_fingerprint(loaded.source_digest, options, frame.clock, request.declares);
  // Sharing a frame, only the leader continues the state (it hands out
  // only the units not finished); the others learn whether it could.
  RenderCheckpoint checkpoint;
  const bool state_ok =
      !(request.resume && request.write_output && speaks) || read_resume_state(request, image, state, fingerprint, checkpoint);
  if (session.share_units ? !all_ranks_ready(session.cluster, state_ok) : !state_ok) return kExitUsage;

  ProgressReporter progress(ProgressReporter::style_for_stderr(request.quiet || !speaks));
  options.progress = [&progress](double fraction) { progress.update(fraction); };
  InterruptGuard interrupt_guard;
  options.cancel = &g_interrupted;
  std::optional<FrameSharing> sharing;
  if (session.share_units) {
    std::optional<SharedState> shared_state;
    if (request.write_output) shared_state = SharedState{state, fingerprint, request.state_seconds};
    sharing.emplace(session.cluster, checkpoint, stats.threads, shared_state, options);
  }

  // A format other than PNG needs OpenImageIO, whose start-up costs
  // 0.6-0.7 s of CPU: pay it on another thread while the image renders. Not
  // earlier: its dlopen holds the dynamic loader's lock for all of that
  // time, and parsing and building load libraries too (TBB's allocator,
  // Embree's), so started before them it held a tiny scene's parse or build
  // up by 1-3 s on a busy machine.
  if (request.write_output) prepare_image_output(image);
  const auto render_start = Clock::now();
  try {
    scene->render(options, stats.render, checkpoint);
  } catch (const KernelError& e) {
    progress.finish();
    std::fputs(format_error(e.what(), e.where()).c_str(), stderr);
    if (session.share_units) session.cluster.abort(kExitSceneError);
    return kExitSceneError;
  }
  const bool interrupted = stats.render.cancelled || g_interrupted.load();
  const PixelRect whole{0, 0, request.width, request.height};
  if (sharing && sharing->finish(interrupted, session.region.value_or(whole))) return kExitOk;
  const Film& film = checkpoint.film;
  stats.render_seconds = seconds_since(render_start);
  stats.error = estimate_error(film);
  progress.finish();
  const OutputOptions output = output_options(request, *loaded.scene);
  if (interrupted)
    return keep_interrupted(request, checkpoint, fingerprint, image, state, session.region.value_or(whole), output);
  return write_frame_outputs(session, frame, film, image, state, output, stats);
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
  set_input_image_pixel_limit(request.max_image_pixels);
  std::optional<PixelRect> region;
  try {
    region = render_region(request);
  } catch (const OptionError& e) {
    std::fprintf(stderr, "vermeer: error: %s\n", e.what());
    return kExitUsage;
  }
  if (request.resume && !request.write_output) {
    std::fputs("vermeer: error: +C (--resume) continues an image file; it cannot be used with -F\n", stderr);
    return kExitUsage;
  }
  std::unique_ptr<Cluster> cluster_holder;
  try {
    cluster_holder = std::make_unique<Cluster>();
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "vermeer: error: %s\n", e.what());
    return kExitUsage;
  }
  Cluster& cluster = *cluster_holder;
  if (cluster.distributed() && request.target_error > 0) {
    std::fputs("vermeer: error: progressive rendering (--target-error) is not supported under mpirun\n", stderr);
    return kExitUsage;
  }
  if (request.resume && request.target_error > 0) {
    std::fputs("vermeer: error: progressive rendering (--target-error) cannot be continued with +C (--resume)\n",
               stderr);
    return kExitUsage;
  }
  for (const auto& warning : request.warnings) print_warning(warning);

  PluginRegistry registry;
  try {
    load_plugins(registry, request, context);
  } catch (const KernelError& e) {
    std::fputs(format_error(e.what(), e.where()).c_str(), stderr);
    return kExitSceneError;
  }

  const Animation animation = animation_of(request);
  if (animation.frames.empty()) {
    std::fputs("vermeer: error: the subset of frames given (+SF/+EF) holds no frame\n", stderr);
    return kExitUsage;
  }
  Session session{request, mode, registry, animation, region, cluster};
  if (mode != PipelineMode::Render) return render_frame(session, animation.frames.front());
  // On a cluster: whole frames to each rank when there are enough of them,
  // else every frame's units shared by all.
  const int ranks = cluster.size();
  const bool split_frames = cluster.distributed() && animation.frames.size() >= static_cast<size_t>(ranks);
  session.share_units = cluster.distributed() && !split_frames;
  for (size_t i = 0; i < animation.frames.size(); ++i) {
    if (split_frames && static_cast<int>(i % static_cast<size_t>(ranks)) != cluster.rank()) continue;
    const AnimationFrame& frame = animation.frames[i];
    if (animation.on && !request.quiet && (!session.share_units || cluster.leader()))
      std::fprintf(stderr, "vermeer: frame %d (clock %g)\n", frame.number, frame.clock);
    const int code = render_frame(session, frame);
    // An interrupted job ends every rank at once: MPI_Finalize would wait
    // for ranks that are gone.
    if (code == kExitInterrupted && cluster.distributed()) cluster.abort(code);
    if (code != kExitOk) return code;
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

namespace vermeer::cli {

// The shared steps, for the other commands that render (vermeer sweep).
void load_request_plugins(PluginRegistry& registry, const RenderRequest& request, const PipelineContext& context) {
  load_plugins(registry, request, context);
}
lang::LoadOptions request_load_options(const RenderRequest& request, const PluginCatalog& catalog) {
  return load_options(request, catalog);
}
RenderOptions request_render_options(const RenderRequest& request, const std::optional<PixelRect>& region) {
  return render_options(request, region);
}
OutputOptions request_output_options(const RenderRequest& request, const description::Scene& scene) {
  return output_options(request, scene);
}

}  // namespace vermeer::cli
