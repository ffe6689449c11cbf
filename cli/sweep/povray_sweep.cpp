#include "povray_sweep.hpp"

#include "../process.hpp"

#include <vermeer/kernel/error.hpp>
#include <vermeer/kernel/image_io.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <unistd.h>

namespace vermeer::cli::sweep {
namespace {

std::string number(double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.10g", v);
  return buffer;
}

PovraySetting antialias_grid(int k, bool jitter) {
  return {jitter ? "+R" : "+R -J", static_cast<double>(k * k),
          {"+A0.0", "+AM1", "+R" + std::to_string(k), jitter ? "+J" : "-J"}, ""};
}

}  // namespace

PovrayCurves povray_curves(const Curve& curve) {
  PovrayCurves out;
  const std::string& name = curve.parameter;
  if (name == "spp" || name == "grid") {
    std::vector<PovraySetting> grid;
    for (double v : curve.values) {
      const int k = static_cast<int>(std::lround(std::sqrt(v)));
      if (k <= 8) grid.push_back(antialias_grid(k, name == "spp"));
    }
    out.curves.push_back(grid);
    if (name == "spp") {
      std::vector<PovraySetting> thresholds;
      for (double t : {0.3, 0.1, 0.03, 0.01, 0.003})
        thresholds.push_back({"+A", t, {"+A" + number(t), "+AM1", "+R3", "+J"}, ""});
      out.curves.push_back(thresholds);
    }
    out.reference = antialias_grid(9, true);
    out.reference.curve = "reference";
  } else if (name == "depth" || name == "bailout") {
    const std::string keyword = name == "depth" ? "max_trace_level" : "adc_bailout";
    std::vector<PovraySetting> list;
    for (double v : curve.values) list.push_back({keyword, v, {}, keyword + " " + number(v)});
    out.curves.push_back(list);
    const Setting ref = reference_setting(curve);
    out.reference = {"reference", ref.value, {}, keyword + " " + number(ref.value)};
  }
  return out;
}

double povray_trace_seconds(const std::string& output) {
  const auto at = output.find("Trace Time:");
  if (at == std::string::npos) return -1;
  const auto open = output.find('(', at), close = output.find(" seconds)", at);
  if (open == std::string::npos || close == std::string::npos || close < open) return -1;
  return std::strtod(output.c_str() + open + 1, nullptr);
}

PovraySweep::Run PovraySweep::render(const RenderRequest& request, const PovraySetting& setting) {
  // POV-Ray's I/O restrictions (Debian's povray.conf) let it write only
  // below its working folder and /tmp: it renders into a /tmp folder, from
  // the scene's folder (so the scene's relative #includes resolve), and the
  // image is moved into the sweep folder.
  char work_template[] = "/tmp/vermeer-sweep-XXXXXX";
  if (!mkdtemp(work_template)) throw SweepError("cannot create a temporary folder");
  const std::filesystem::path work = work_template;
  const std::filesystem::path scene = std::filesystem::absolute(request.input);
  std::filesystem::path input = scene;
  if (!setting.global_settings.empty()) {
    input = work / "wrapper.pov";
    std::ofstream(input) << "#include \"" << scene.filename().string() << "\"\nglobal_settings { "
                         << setting.global_settings << " }\n";
  }
  const std::filesystem::path image = work / "render.exr";
  std::vector<std::string> argv = {executable_, "+I" + input.string(), "+O" + image.string(), "+FE", "-D", "-V",
                                   "+W" + std::to_string(request.width), "+H" + std::to_string(request.height)};
  for (const auto& folder : request.library_paths) argv.push_back("+L" + folder.string());
  for (const auto& [name, value] : request.declares) argv.push_back("Declare=" + name + "=" + number(value));
  argv.insert(argv.end(), setting.switches.begin(), setting.switches.end());
  const ProcessResult p =
      run_process(argv, scene.parent_path(), std::chrono::seconds(static_cast<long>(timeout_)));
  Run run;
  const bool ok = p.exit_code == 0 && !p.timed_out && std::filesystem::exists(image);
  if (!ok) {
    std::error_code ignored;
    std::filesystem::remove_all(work, ignored);
    const std::string log = p.err.size() > 1500 ? p.err.substr(p.err.size() - 1500) : p.err;
    throw SweepError("POV-Ray (" + executable_ + ") failed on " + setting.curve + " " + number(setting.value) +
                     (p.timed_out ? " (timed out)" : "") + ":\n" + log);
  }
  run.seconds = povray_trace_seconds(p.err + p.out);
  if (run.seconds < 0) run.seconds = p.wall_seconds;
  // POV-Ray's EXR is linear; its reference is read the same way, so the
  // two are compared in one space whatever the scene's gamma.
  run.image = read_reference(image, 1.0, true);
  // For the page, a PNG (sRGB) beside the EXR as POV-Ray wrote it.
  std::string name = "povray-" + setting.curve + "-" + number(setting.value);
  for (char& c : name)
    if (c == ' ' || c == '+') c = '_';
  run.file = "images/" + name + ".png";
  FloatImage png;
  png.width = run.image.width;
  png.height = run.image.height;
  png.channels = 3;
  for (double v : run.image.rgb) {
    v = std::clamp(v, 0.0, 1.0);
    png.pixels.push_back(static_cast<float>(v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1 / 2.4) - 0.055));
  }
  try {
    write_image_file(folder_ / run.file, png);
  } catch (const KernelError& e) {
    throw SweepError(e.what());
  }
  std::error_code error;
  std::filesystem::copy_file(image, folder_ / ("images/" + name + ".exr"),
                             std::filesystem::copy_options::overwrite_existing, error);
  std::filesystem::remove_all(work, error);
  return run;
}

std::vector<SweepRow> PovraySweep::run(const RenderRequest& request, const Curve& curve, const LinearImage* given,
                                       const std::string& given_name) {
  const PovrayCurves curves = povray_curves(curve);
  if (curves.curves.empty()) {
    if (say_)
      std::fprintf(stderr, "vermeer sweep: POV-Ray has no %s setting outside the scene text; no POV-Ray curve for it\n",
                   curve.parameter.c_str());
    return {};
  }
  LinearImage reference;
  std::string reference_name = given_name;
  if (given) {
    reference = *given;
  } else {
    std::string key = curves.reference.global_settings;
    for (const auto& sw : curves.reference.switches) key += " " + sw;
    auto it = references_.find(key);
    if (it == references_.end()) it = references_.emplace(key, render(request, curves.reference)).first;
    const Run& ref = it->second;
    reference = ref.image;
    reference_name = "POV-Ray at " + (curves.reference.switches.empty() ? curves.reference.global_settings
                                                                          : curves.reference.switches[2] + " +A0.0");
    if (say_) std::fprintf(stderr, "vermeer sweep: POV-Ray reference took %.3f s\n", ref.seconds);
  }
  std::vector<SweepRow> rows;
  for (const auto& list : curves.curves)
    for (const PovraySetting& s : list) {
      const Run r = render(request, s);
      SweepRow row;
      row.renderer = "povray";
      row.parameter = s.curve;
      row.value = s.value;
      std::string settings;
      for (const auto& sw : s.switches) settings += (settings.empty() ? "" : " ") + sw;
      row.settings = s.global_settings.empty() ? settings : "global_settings { " + s.global_settings + " }";
      row.seconds = r.seconds;
      row.rmse = rmse(r.image, reference);
      row.image = r.file;
      row.reference = reference_name;
      if (say_)
        std::fprintf(stderr, "vermeer sweep: POV-Ray %-24s %9.4f s  RMSE %.6g\n", row.settings.c_str(), row.seconds,
                     row.rmse);
      rows.push_back(std::move(row));
    }
  return rows;
}

}  // namespace vermeer::cli::sweep
