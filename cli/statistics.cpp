#include "statistics.hpp"

#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

namespace vermeer::cli {

ErrorEstimate estimate_error(const Film& film) {
  ErrorEstimate e;
  double sum = 0;
  for (int y = 0; y < film.height(); ++y)
    for (int x = 0; x < film.width(); ++x) {
      ++e.pixels;
      if (film.sample_count(x, y) < 2) continue;
      const Rgb v = film.variance_of_mean(x, y);
      sum += (v.x + v.y + v.z) / 3.0;
      ++e.pixels_estimated;
    }
  e.rmse = e.pixels_estimated ? std::sqrt(sum / static_cast<double>(e.pixels_estimated)) : 0.0;
  return e;
}

std::string to_text(const EffectPlan& plan) {
  std::string out = "Effect plan\n";
  char buffer[512];
  for (const auto& d : plan.decisions) {
    std::snprintf(buffer, sizeof buffer, "  %-14s %-4s %s\n", to_string(d.effect), d.enabled ? "on" : "off", d.reason.c_str());
    out += buffer;
    // One line per place, with a count: a #while loop calls for an effect
    // from one line many times.
    std::vector<std::pair<std::string, int>> places;
    for (const auto& where : d.cause) {
      const std::string w = to_string(where);
      if (!places.empty() && places.back().first == w) ++places.back().second;
      else places.emplace_back(w, 1);
    }
    for (const auto& [w, n] : places)
      out += "                      " + w + (n > 1 ? " (" + std::to_string(n) + " uses)" : std::string()) + "\n";
  }
  return out;
}

nlohmann::json to_json(const RunStatistics& s) {
  const RayCounters& r = s.render.rays;
  nlohmann::json effects = nlohmann::json::array();
  for (const auto& d : s.plan.decisions) {
    nlohmann::json causes = nlohmann::json::array();
    for (const auto& where : d.cause) causes.push_back(to_string(where));
    effects.push_back({{"effect", to_string(d.effect)}, {"enabled", d.enabled}, {"reason", d.reason},
                       {"caused_by", causes}});
  }
  return {
      {"scene", s.scene.string()},
      {"output", s.output.string()},
      {"width", s.width},
      {"height", s.height},
      {"threads", s.threads},
      {"objects", s.build.objects},
      {"lights", s.build.lights},
      {"cancelled", s.render.cancelled},
      {"seconds",
       {{"parse", s.parse_seconds},
        {"build", s.build_seconds},
        {"render", s.render_seconds},
        {"write", s.write_seconds},
        {"total", s.parse_seconds + s.build_seconds + s.render_seconds + s.write_seconds}}},
      {"rays",
       {{"camera", r.camera},
        {"shadow", r.shadow},
        {"area_shadow", r.area_shadow},
        {"reflection", r.reflection},
        {"refraction", r.refraction},
        {"bailed_out", r.bailed_out},
        {"depth_limited", r.depth_limited},
        {"lens", r.lens},
        {"timed", r.timed},
        {"glossy", r.glossy},
        {"spectral", r.spectral}}},
      {"samples", r.samples},
      {"estimated_error",
       {{"rmse", s.error.rmse}, {"pixels_estimated", s.error.pixels_estimated}, {"pixels", s.error.pixels}}},
      {"non_finite_samples", r.non_finite},
      {"effects", effects},
  };
}

std::string to_text(const RunStatistics& s) {
  const RayCounters& r = s.render.rays;
  char buffer[2048];
  std::string out;
  auto line = [&](const char* format, auto... values) {
    std::snprintf(buffer, sizeof buffer, format, values...);
    out += buffer;
  };
  line("Render statistics\n");
  line("  Image        %d x %d, %llu samples\n", s.width, s.height, static_cast<unsigned long long>(r.samples));
  line("  Scene        %zu objects, %zu lights\n", s.build.objects, s.build.lights);
  line("  Parse time   %9.3f s\n", s.parse_seconds);
  line("  Build time   %9.3f s\n", s.build_seconds);
  line("  Render time  %9.3f s (%d threads)\n", s.render_seconds, s.threads);
  line("  Write time   %9.3f s\n", s.write_seconds);
  line("  Rays         camera %llu, shadow %llu, area shadow %llu, reflection %llu, refraction %llu\n",
       static_cast<unsigned long long>(r.camera), static_cast<unsigned long long>(r.shadow),
       static_cast<unsigned long long>(r.area_shadow),
       static_cast<unsigned long long>(r.reflection), static_cast<unsigned long long>(r.refraction));
  if (r.lens > 0) line("  Lens rays    %llu (focal blur)\n", static_cast<unsigned long long>(r.lens));
  if (r.timed > 0) line("  Timed rays   %llu (motion blur)\n", static_cast<unsigned long long>(r.timed));
  if (r.glossy > 0) line("  Glossy rays  %llu (of the reflected and refracted)\n", static_cast<unsigned long long>(r.glossy));
  if (r.spectral > 0)
    line("  Spectral     %llu (of the refracted: one band of a dispersed ray)\n", static_cast<unsigned long long>(r.spectral));
  line("  Not traced   %llu below adc_bailout, %llu at max_trace_level\n",
       static_cast<unsigned long long>(r.bailed_out), static_cast<unsigned long long>(r.depth_limited));
  if (s.error.pixels_estimated > 0)
    line("  Est. error   RMSE %.5f over the %zu of %zu pixels with 2+ samples\n", s.error.rmse,
         s.error.pixels_estimated, s.error.pixels);
  if (r.non_finite > 0)
    line("  Dropped      %llu non-finite samples\n", static_cast<unsigned long long>(r.non_finite));
  std::string enabled;
  for (const auto& d : s.plan.decisions)
    if (d.enabled) enabled += std::string(enabled.empty() ? "" : ", ") + to_string(d.effect);
  line("  Effects      %s\n", enabled.empty() ? "none beyond direct lighting" : enabled.c_str());
  return out;
}

}  // namespace vermeer::cli
