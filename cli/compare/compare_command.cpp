#include "compare_command.hpp"

#include "compare/compare_report.hpp"
#include "compare/flip.hpp"
#include "compare/povray_cache.hpp"
#include "compare/image_metrics.hpp"
#include "povray_options.hpp"
#include "process.hpp"

#include "vermeer/lang/load.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace vermeer::cli {
namespace {

std::string tail(const std::string& text, size_t n = 3000) {
  return text.size() > n ? text.substr(text.size() - n) : text;
}

/// Runs one renderer on the scene from the scene's own folder (so relative
/// #includes resolve the same for both) with its image going to `image`.
RendererRun render_with(const std::string& name, const std::string& executable, const CompareRequest& request,
                        const fs::path& scene, const fs::path& image) {
  std::vector<std::string> argv = {executable, "+I" + scene.filename().string()};
  argv.insert(argv.end(), request.switches.begin(), request.switches.end());
  argv.push_back("-D");
  argv.push_back("+O" + image.string());
  const ProcessResult p = run_process(argv, scene.parent_path(), std::chrono::seconds(request.timeout_seconds));
  RendererRun run;
  run.name = name;
  run.exit_code = p.exit_code;
  run.timed_out = p.timed_out;
  run.wall_seconds = p.wall_seconds;
  run.peak_memory_kib = p.peak_memory_kib;
  run.ok = p.exit_code == 0 && !p.timed_out && fs::exists(image);
  if (!run.ok) run.log_tail = tail(p.err + p.out);
  // What vermeer parsed but does not draw yet: its "not rendered yet" warnings.
  if (name == "vermeer") {
    std::istringstream lines(p.err);
    std::string line;
    while (std::getline(lines, line))
      if (line.find("not rendered yet") != std::string::npos) run.log_tail += line + "\n";
  }
  return run;
}

bool write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  return static_cast<bool>(out);
}

}  // namespace

bool compare_scene(const CompareRequest& request, const PipelineContext& context, CompareReport& report) {
  const fs::path scene = fs::absolute(request.scene);
  RenderRequest settings;
  apply_povray_arguments(request.switches, settings);

  const fs::path dir = request.output_dir.empty() ? fs::path(scene.stem().string() + "-compare") : request.output_dir;
  std::error_code error;
  fs::create_directories(dir, error);
  if (error) {
    std::fprintf(stderr, "vermeer: error: cannot create '%s': %s\n", dir.string().c_str(), error.message().c_str());
    return false;
  }

  // POV-Ray's I/O restrictions (Debian's povray.conf) let it write only
  // below its working folder and /tmp, so both render into a fresh /tmp
  // folder and the images are moved into the report afterwards.
  char work_template[] = "/tmp/vermeer-compare-XXXXXX";
  if (!mkdtemp(work_template)) {
    std::fputs("vermeer: error: cannot create a temporary folder\n", stderr);
    return false;
  }
  const fs::path work = work_template;

  report = CompareReport{};
  report.scene = request.scene.string();
  report.switches = request.switches;
  report.width = settings.width;
  report.height = settings.height;
  const PovrayCache cache(request.cache);
  const std::string key =
      cache.enabled() ? PovrayCache::key(scene, request.switches, request.povray, lang::default_library_path()) : "";
  if (const auto hit = cache.fetch(key, work / "povray.png")) {
    report.povray.name = "POV-Ray";
    report.povray.ok = true;
    report.povray.exit_code = 0;
    report.povray.cached = true;
    report.povray.wall_seconds = hit->wall_seconds;
    report.povray.peak_memory_kib = hit->peak_memory_kib;
  } else {
    report.povray = render_with("POV-Ray", request.povray, request, scene, work / "povray.png");
    if (report.povray.ok) cache.store(key, work / "povray.png", {report.povray.wall_seconds, report.povray.peak_memory_kib});
  }
  report.vermeer = render_with("vermeer", context.executable.string(), request, scene, work / "vermeer.png");
  {
    std::istringstream lines(report.vermeer.log_tail);
    std::string line;
    while (std::getline(lines, line))
      if (line.find("not rendered yet") != std::string::npos) report.not_rendered.push_back(line);
    if (report.vermeer.ok) report.vermeer.log_tail.clear();
  }

  for (RendererRun* run : {&report.povray, &report.vermeer}) {
    const std::string name = run == &report.povray ? "povray.png" : "vermeer.png";
    if (!run->ok) continue;
    fs::copy_file(work / name, dir / name, fs::copy_options::overwrite_existing, error);
    if (error) run->ok = false;
    else run->image = name;
  }
  fs::remove_all(work, error);

  if (report.povray.ok && report.vermeer.ok) {
    try {
      const auto a = compare::read_rgb_image(dir / "povray.png");
      const auto b = compare::read_rgb_image(dir / "vermeer.png");
      report.psnr = compare::psnr(a, b);
      report.ssim = compare::ssim(a, b);
      report.share_off = compare::share_of_pixels_off(a, b, report.off_threshold);
      compare::write_rgb_image(compare::difference_heat_map(a, b), dir / "difference.png");
      const compare::FlipMap flip = compare::flip(a, b);
      report.flip = flip.mean();
      compare::write_rgb_image(compare::flip_heat_map(flip), dir / "flip.png");
      report.compared = true;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "vermeer: warning: cannot compare the images: %s\n", e.what());
    }
  }

  report.min_psnr = request.min_psnr.value_or(0.0);
  report.min_ssim = request.min_ssim.value_or(0.0);
  report.max_flip = request.max_flip.value_or(1.0);
  report.within_bounds = report.compared && report.psnr >= report.min_psnr && report.ssim >= report.min_ssim &&
                         report.flip <= report.max_flip;

  if (!write_text(dir / "report.json", to_json(report).dump(2) + "\n") || !write_text(dir / "index.html", to_html(report))) {
    std::fprintf(stderr, "vermeer: error: cannot write the report into '%s'\n", dir.string().c_str());
    return false;
  }
  return true;
}

int run_compare(const CompareRequest& request, const PipelineContext& context) {
  if (request.scene.empty()) {
    std::fputs("vermeer: error: compare needs a scene file\n", stderr);
    return kExitUsage;
  }
  if (!fs::is_regular_file(request.scene)) {
    std::fprintf(stderr, "vermeer: error: cannot open scene file '%s'\n", request.scene.string().c_str());
    return kExitSceneError;
  }
  try {
    RenderRequest settings;
    apply_povray_arguments(request.switches, settings);
  } catch (const OptionError& e) {
    std::fprintf(stderr, "vermeer: error: %s\n", e.what());
    return kExitUsage;
  }
  CompareReport report;
  if (!compare_scene(request, context, report)) return kExitSceneError;
  const fs::path dir = request.output_dir.empty() ? fs::path(fs::absolute(request.scene).stem().string() + "-compare") : request.output_dir;

  std::fprintf(stderr, "%s: ", report.scene.c_str());
  if (report.compared)
    std::fprintf(stderr, "PSNR %.2f dB, SSIM %.4f, FLIP %.4f, %.2f%% of pixels off by more than %.2g; ", report.psnr,
                 report.ssim, report.flip, 100 * report.share_off, report.off_threshold);
  std::fprintf(stderr, "POV-Ray %s %.3f s, vermeer %s %.3f s\n", report.povray.ok ? "rendered in" : "FAILED after",
               report.povray.wall_seconds, report.vermeer.ok ? "rendered in" : "FAILED after", report.vermeer.wall_seconds);
  for (const auto& w : report.not_rendered) std::fprintf(stderr, "  %s\n", w.c_str());
  std::fprintf(stderr, "Report: %s\n", (dir / "index.html").string().c_str());
  return report.within_bounds ? kExitOk : kExitSceneError;
}

}  // namespace vermeer::cli
