#include "sweep_command.hpp"

#include "../error_report.hpp"
#include "../statistics.hpp"
#include "povray_sweep.hpp"
#include "sweep_measure.hpp"
#include "sweep_report.hpp"

#include <vermeer/kernel/error.hpp>
#include <vermeer/kernel/image_output.hpp>
#include <vermeer/lang/load.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>

namespace vermeer::cli::sweep {
namespace {

struct Rendered {
  Film film;
  double seconds = 0;
  RenderStatistics stats;
};

/// Builds and renders the scene at one setting (none: as it is), keeping
/// the fastest of `repeat` renders' times. Only the render is timed: the
/// scene is read once, and building it costs the same at every setting.
Rendered render_at(const description::Scene& base, const std::optional<Setting>& setting, const RenderOptions& defaults,
                   const PluginRegistry& registry, int repeat) {
  description::Scene scene = base;
  RenderOptions options = defaults;
  if (setting) apply(*setting, scene, options);
  std::unique_ptr<KernelScene> built = build_scene(scene, registry, options);
  Rendered out;
  for (int i = 0; i < std::max(repeat, 1); ++i) {
    RenderStatistics stats;
    const auto start = std::chrono::steady_clock::now();
    Film film = built->render(options, stats);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (i == 0 || seconds < out.seconds) out.seconds = seconds;
    if (i == 0) {
      out.film = std::move(film);
      out.stats = stats;
    }
  }
  return out;
}

std::string file_name(const Setting& s) {
  std::string name = to_string(s);
  std::replace(name.begin(), name.end(), '=', '-');
  return name + ".png";
}

}  // namespace

int run_sweep(const SweepRequest& request, const PipelineContext& context) {
  const RenderRequest& r = request.render;
  if (r.input.empty()) {
    std::fputs("vermeer: error: no scene file given\n", stderr);
    return kExitUsage;
  }
  if (request.curves.empty()) {
    std::fputs("vermeer: error: sweep needs at least one --vary NAME=V1,V2,...\n", stderr);
    return kExitUsage;
  }
  for (size_t i = 0; i < request.curves.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      if (request.curves[i].parameter == request.curves[j].parameter) {
        std::fprintf(stderr, "vermeer: error: --vary %s is given twice\n", request.curves[i].parameter.c_str());
        return kExitUsage;
      }
  PluginRegistry registry;
  try {
    load_request_plugins(registry, r, context);
  } catch (const KernelError& e) {
    std::fputs(format_error(e.what(), e.where()).c_str(), stderr);
    return kExitSceneError;
  }
  const lang::LoadResult loaded = lang::load_scene(r.input, request_load_options(r, registry.catalog()));
  for (const auto& d : loaded.diagnostics) std::fputs(lang::format(d).c_str(), stderr);
  if (!loaded.ok()) return kExitSceneError;
  const description::Scene& scene = *loaded.scene;
  const RenderOptions defaults = request_render_options(r, std::nullopt);
  const OutputOptions output = request_output_options(r, scene);

  const std::filesystem::path folder =
      request.output_dir.empty() ? std::filesystem::path(std::filesystem::path(r.input).replace_extension("").string() + "-sweep")
                                 : request.output_dir;
  std::error_code error;
  std::filesystem::create_directories(folder / "images", error);
  if (error) {
    std::fprintf(stderr, "vermeer: error: cannot make the folder '%s': %s\n", folder.string().c_str(),
                 error.message().c_str());
    return kExitUsage;
  }
  const bool say = !r.quiet;
  std::vector<SweepRow> rows;
  try {
    std::optional<LinearImage> given;
    if (request.reference) given = read_reference(*request.reference, scene.globals.assumed_gamma, scene.globals.gamma_correction);
    std::map<std::string, std::pair<LinearImage, std::string>> references;  // by setting
    for (const Curve& curve : request.curves) {
      // Every setting is checked against the scene before anything renders.
      for (double v : curve.values) {
        description::Scene probe = scene;
        RenderOptions o = defaults;
        apply(Setting{curve.parameter, v}, probe, o);
      }
      const LinearImage* reference = nullptr;
      std::string reference_name;
      if (given) {
        reference = &*given;
        reference_name = request.reference->string();
        if (given->width != r.width || given->height != r.height)
          throw SweepError("the reference image is " + std::to_string(given->width) + " x " +
                           std::to_string(given->height) + " pixels, the renders " + std::to_string(r.width) + " x " +
                           std::to_string(r.height) + " (give +W and +H to match)");
      } else {
        const Setting s = reference_setting(curve);
        const std::string key = to_string(s);
        auto it = references.find(key);
        if (it == references.end()) {
          if (say) std::fprintf(stderr, "vermeer sweep: reference %s ...\n", key.c_str());
          Rendered ref = render_at(scene, s, defaults, registry, 1);
          write_image(ref.film, folder / "images" / ("reference-" + file_name(s)), output);
          it = references.emplace(key, std::make_pair(film_means(ref.film), "vermeer at " + key)).first;
          if (say) std::fprintf(stderr, "vermeer sweep: reference %s took %.3f s\n", key.c_str(), ref.seconds);
        }
        reference = &it->second.first;
        reference_name = it->second.second;
      }
      for (double v : curve.values) {
        const Setting s{curve.parameter, v};
        Rendered out = render_at(scene, s, defaults, registry, request.repeat);
        SweepRow row;
        row.parameter = curve.parameter;
        row.value = v;
        row.settings = to_string(s);
        row.seconds = out.seconds;
        row.rmse = rmse(film_means(out.film), *reference);
        const ErrorEstimate estimate = estimate_error(out.film);
        if (estimate.pixels_estimated > 0) row.estimated_rmse = estimate.rmse;
        const RayCounters& c = out.stats.rays;
        row.camera_rays = c.camera;
        row.shadow_rays = c.shadow + c.area_shadow;
        row.secondary_rays = c.reflection + c.refraction;
        row.image = "images/" + file_name(s);
        row.reference = reference_name;
        write_image(out.film, folder / row.image, output);
        if (say)
          std::fprintf(stderr, "vermeer sweep: %-14s %9.4f s  RMSE %.6g%s\n", row.settings.c_str(), row.seconds, row.rmse,
                       row.estimated_rmse ? ("  estimated " + std::to_string(*row.estimated_rmse)).c_str() : "");
        rows.push_back(std::move(row));
      }
    }
    if (request.povray) {
      PovraySweep povray{request.povray_executable, request.povray_timeout, folder, say};
      for (const Curve& curve : request.curves) {
        std::vector<SweepRow> more = povray.run(r, curve, given ? &*given : nullptr,
                                                given ? request.reference->string() : std::string());
        rows.insert(rows.end(), more.begin(), more.end());
      }
    }
    write_sweep_report(folder, "sweep of " + r.input.filename().string(), rows);
  } catch (const SweepError& e) {
    std::fprintf(stderr, "vermeer: error: %s\n", e.what());
    return kExitUsage;
  } catch (const KernelError& e) {
    std::fputs(format_error(e.what(), e.where()).c_str(), stderr);
    return kExitSceneError;
  }
  if (say) std::fprintf(stderr, "vermeer sweep: wrote %s\n", (folder / "index.html").string().c_str());
  return kExitOk;
}

}  // namespace vermeer::cli::sweep
