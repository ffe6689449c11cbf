// The `vermeer` command: POV-Ray's command line (switches, INI files,
// Name=Value settings), or Vermeer's own subcommands.

#include "compare/compare_command.hpp"
#include "compare/povray_cache.hpp"
#include "pipeline.hpp"
#include "povray_options.hpp"
#include "sweep/sweep_command.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <string>
#include <thread>
#include <vector>

using namespace vermeer::cli;

namespace {

std::filesystem::path executable_path(const char* argv0) {
  std::error_code error;
  auto self = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error) return self;
  return std::filesystem::absolute(argv0);
}

int usage_error(const std::string& message) {
  std::fprintf(stderr, "vermeer: error: %s\n(run 'vermeer --help' for usage)\n", message.c_str());
  return kExitUsage;
}

int run_subcommands(int argc, char** argv, const PipelineContext& context) {
  CLI::App app{"Vermeer: a ray tracer for POV-Ray 3.7 scenes.\n"
               "Also accepts POV-Ray's own command line: vermeer [+switches] [file.ini] [Name=Value] scene.pov"};
  app.set_version_flag("--version", "vermeer 0.1.0");
  app.require_subcommand(1);

  RenderRequest request;
  std::vector<std::string> povray_arguments;
  std::string output;
  std::string stats;

  auto add_common = [&](CLI::App* command) {
    command->add_option("arguments", povray_arguments, "the scene file, and any POV-Ray switches (+A0.3, +W640, …)");
    command->add_option("--library-path,-L", request.library_paths, "folder searched for #include files (repeatable)");
    command->add_option("--plugin-path", request.plugin_paths, "folder searched for plugins (repeatable)");
    command->add_option("--width", request.width, "image width in pixels")->check(CLI::PositiveNumber);
    command->add_option("--height", request.height, "image height in pixels")->check(CLI::PositiveNumber);
    // The scene language's guards against runaway scenes (lang::Limits).
    command->add_option("--max-include-depth", request.limits.include_depth, "#include files nested deeper than this are an error (default 64)")
        ->check(CLI::PositiveNumber);
    command->add_option("--max-macro-depth", request.limits.macro_depth, "macro calls nested deeper than this are an error (default 1000)")
        ->check(CLI::PositiveNumber);
    command->add_option("--max-loop-iterations", request.limits.loop_iterations,
                        "a #while or #for loop running more often than this is an error (default 10000000)")
        ->check(CLI::PositiveNumber);
    command->add_option("--max-nesting", request.limits.nesting_depth,
                        "braces, parentheses and directives nested deeper than this are an error (default 1000)")
        ->check(CLI::PositiveNumber);
    command->add_option("--max-parse-seconds", request.limits.parse_seconds,
                        "evaluating the scene for longer than this is an error (default 3600)")
        ->check(CLI::PositiveNumber);
    command->add_option("--max-elements", request.limits.elements,
                        "an array, mesh list or string with more elements than this is an error (default 100000000)")
        ->check(CLI::PositiveNumber);
    command->add_option("--state-seconds", request.state_seconds,
                        "under mpirun: rank 0 writes the render state of the finished tiles this often, so a job "
                        "that loses a rank can be continued with +C (default 10)")
        ->check(CLI::PositiveNumber);
    command->add_option("--max-image-pixels", request.max_image_pixels,
                        "a larger image, rendered (+W times +H) or read (image maps), is refused (default 67108864)")
        ->check(CLI::PositiveNumber);
    command->allow_extras();
  };

  CLI::App* render = app.add_subcommand("render", "render a scene to an image");
  add_common(render);
  render->add_option("-o,--output", output, "output image (PNG, EXR, TIFF, JPEG by extension)");
  render->add_option("--threads", request.threads, "render threads (default: all cores)")->check(CLI::NonNegativeNumber);
  render->add_option("--stats", stats, "write the render statistics as JSON");
  std::string variance;
  render->add_option("--variance", variance, "write each pixel's variance of the mean as an image (EXR keeps it linear)");
  render->add_option("--target-error", request.target_error,
                     "render progressively until the estimated RMSE is at most this, sampling where the variance is")
      ->check(CLI::PositiveNumber);
  render->add_option("--time-budget", request.time_budget, "with --target-error: no new round after this many seconds")
      ->check(CLI::PositiveNumber);
  render->add_option("--max-spp", request.max_samples_per_pixel,
                     "with --target-error: the most samples a pixel takes (default 1024)")
      ->check(CLI::PositiveNumber);
  render->add_flag("--quiet,-q", request.quiet, "no progress bar and no summary");
  bool resume = false;
  render->add_flag("--resume", resume,
                   "finish the render an interrupt stopped, from the state it left beside the image (POV-Ray's +C)");
  render->add_option("--spp", request.samples_per_pixel,
                     "N samples per pixel on a sqrt(N) x sqrt(N) stratified jittered grid (N a square: 1, 4, 9, 16, ...) "
                     "instead of POV-Ray's antialiasing; -J takes the cell centres")
      ->check(CLI::Validator(
          [](std::string& value) -> std::string {
            const long n = std::strtol(value.c_str(), nullptr, 10);
            const long k = std::lround(std::sqrt(static_cast<double>(n)));
            return n >= 1 && k * k == n ? "" : "--spp must be a square number (1, 4, 9, 16, ...), got " + value;
          },
          "SQUARE"));

  CLI::App* check = app.add_subcommand("check", "parse, evaluate and build a scene without rendering (exit 0 when valid)");
  add_common(check);
  CLI::App* plan = app.add_subcommand("plan", "print which effects the scene calls for, why, and where");
  add_common(plan);

  sweep::SweepRequest sweep_request;
  std::vector<std::string> vary;
  std::string sweep_dir, sweep_reference;
  std::string vary_help = "NAME=V1,V2,...: one curve, the scene rendered at each value (repeatable). NAME is one of:";
  for (const auto& p : sweep::parameters()) vary_help += std::string("\n  ") + p.name + ": " + p.help;
  CLI::App* sweep_command = app.add_subcommand(
      "sweep", "render a scene at several accuracy settings: error against time, as CSV, plot and HTML");
  add_common(sweep_command);
  sweep_command->add_option("--vary", vary, vary_help)->required()->allow_extra_args(false);
  sweep_command->add_option("--reference", sweep_reference,
                            "measure every render against this image (default: each curve its own render a step "
                            "beyond its most accurate value)");
  sweep_command->add_option("-o,--output", sweep_dir, "folder for sweep.csv, sweep.svg, sweep.png, index.html (default: <scene>-sweep)");
  sweep_command->add_option("--threads", request.threads, "render threads (default: all cores)")->check(CLI::NonNegativeNumber);
  sweep_command->add_option("--repeat", sweep_request.repeat, "renders per setting, keeping the fastest time (default 1)")
      ->check(CLI::PositiveNumber);
  sweep_command->add_flag("--povray", sweep_request.povray, "add POV-Ray's own curves for the settings it has");
  sweep_command->add_option("--povray-executable", sweep_request.povray_executable, "POV-Ray's executable (default: povray on PATH)");
  sweep_command->add_flag("--quiet,-q", request.quiet, "no progress lines");

  bool markdown = false;
  CLI::App* plugins = app.add_subcommand("plugins", "list the plugins that loaded, with their parameters");
  plugins->add_option("--plugin-path", request.plugin_paths, "folder searched for plugins (repeatable)");
  plugins->add_flag("--markdown", markdown, "print Markdown (as in docs/plugins/)");


  CompareRequest compare_request;
  std::vector<std::string> compare_arguments;
  std::string compare_dir;
  double min_psnr = 0, min_ssim = 0, max_flip = 1;
  CLI::App* compare = app.add_subcommand("compare", "render a scene with POV-Ray and with vermeer and compare the images");
  compare->add_option("arguments", compare_arguments, "the scene file, and POV-Ray switches given to both renderers");
  compare->add_option("-o,--output", compare_dir, "report folder (default: <scene>-compare)");
  compare->add_option("--povray", compare_request.povray, "POV-Ray's executable (default: povray on PATH)");
  compare->add_option("--min-psnr", min_psnr, "fail (exit 1) below this PSNR in dB");
  compare->add_option("--min-ssim", min_ssim, "fail (exit 1) below this SSIM");
  compare->add_option("--max-flip", max_flip, "fail (exit 1) above this mean FLIP (0..1)");
  compare->add_option("--timeout", compare_request.timeout_seconds, "seconds each renderer may take")->check(CLI::PositiveNumber);
  std::string corpus;
  compare->add_option("--corpus", corpus, "compare every .pov scene below this folder, with an index page");
  std::string cache_dir = PovrayCache::default_folder().string();
  bool no_cache = false;
  compare->add_option("--cache", cache_dir, "folder of POV-Ray's renders reused while scene and settings are unchanged")
      ->default_str("$XDG_CACHE_HOME/vermeer/povray");
  compare->add_flag("--no-cache", no_cache, "always render with POV-Ray");
  compare->add_option("--expect", compare_request.expectations,
                      "with --corpus: compare only the scenes this file lists, failing when one that matched stops matching");
  compare_request.jobs = std::max(1u, std::thread::hardware_concurrency() / 2);
  compare->add_option("--jobs", compare_request.jobs,
                      "scenes compared at once with --corpus (default: half the cores; 1 for the steadiest timings)")
      ->check(CLI::PositiveNumber);
  compare->allow_extras();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitUsage;
  }

  if (plugins->parsed()) return list_plugins(request, context, markdown);
  if (compare->parsed()) {
    // The scene is the one argument that is not a switch or a setting.
    for (const std::string& a : compare->remaining()) compare_arguments.push_back(a);
    for (const std::string& a : compare_arguments) {
      const bool is_switch = (a.size() > 1 && (a[0] == '+' || a[0] == '-')) || a.find('=') != std::string::npos ||
                             std::filesystem::path(a).extension() == ".ini";
      if (is_switch) compare_request.switches.push_back(a);
      else if (compare_request.scene.empty()) compare_request.scene = a;
      else return usage_error("more than one scene file: '" + compare_request.scene.string() + "' and '" + a + "'");
    }
    compare_request.output_dir = compare_dir;
    if (!no_cache) compare_request.cache = cache_dir;
    if (min_psnr > 0) compare_request.min_psnr = min_psnr;
    if (min_ssim > 0) compare_request.min_ssim = min_ssim;
    if (max_flip < 1) compare_request.max_flip = max_flip;
    if (!corpus.empty()) {
      if (!compare_request.scene.empty()) return usage_error("give either a scene or --corpus, not both");
      return run_compare_corpus(corpus, compare_request, context);
    }
    return run_compare(compare_request, context);
  }

  if (sweep_command->parsed()) {
    std::vector<std::string> rest = sweep_command->remaining();
    povray_arguments.insert(povray_arguments.end(), rest.begin(), rest.end());
    const int width = request.width, height = request.height;
    try {
      apply_povray_arguments(povray_arguments, request);
      for (const std::string& v : vary) sweep_request.curves.push_back(sweep::parse_vary(v));
    } catch (const OptionError& e) {
      return usage_error(e.what());
    } catch (const sweep::SweepError& e) {
      return usage_error(e.what());
    }
    if (sweep_command->count("--width")) request.width = width;
    if (sweep_command->count("--height")) request.height = height;
    sweep_request.render = request;
    sweep_request.output_dir = sweep_dir;
    if (!sweep_reference.empty()) sweep_request.reference = sweep_reference;
    return sweep::run_sweep(sweep_request, context);
  }

  CLI::App* command = render->parsed() ? render : plan->parsed() ? plan : check;
  // Options this form does not know are taken as POV-Ray switches.
  std::vector<std::string> rest = command->remaining();
  povray_arguments.insert(povray_arguments.end(), rest.begin(), rest.end());
  const int width = request.width, height = request.height;
  try {
    apply_povray_arguments(povray_arguments, request);
  } catch (const OptionError& e) {
    return usage_error(e.what());
  }
  // Named options win over switches given alongside them.
  if (command->count("--width")) request.width = width;
  if (command->count("--height")) request.height = height;
  if (!output.empty()) request.output = output;
  if (!stats.empty()) request.stats_json = stats;
  if (!variance.empty()) request.variance_image = variance;
  if (resume) request.resume = true;
  const PipelineMode mode = render->parsed() ? PipelineMode::Render : plan->parsed() ? PipelineMode::Plan : PipelineMode::Check;
  return run_pipeline(request, mode, context);
}

int run_povray_form(int argc, char** argv, const PipelineContext& context) {
  RenderRequest request;
  try {
    apply_povray_arguments(std::vector<std::string>(argv + 1, argv + argc), request);
  } catch (const OptionError& e) {
    return usage_error(e.what());
  }
  return run_pipeline(request, PipelineMode::Render, context);
}

}  // namespace

int main(int argc, char** argv) {
  const PipelineContext context{executable_path(argv[0])};
  static const std::set<std::string> kSubcommands = {"render", "check", "plan", "plugins", "compare", "sweep", "--help", "-h", "--version"};
  if (argc < 2) return usage_error("no scene file given");
  if (kSubcommands.count(argv[1])) return run_subcommands(argc, argv, context);
  return run_povray_form(argc, argv, context);
}
