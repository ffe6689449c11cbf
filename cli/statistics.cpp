#include "statistics.hpp"

#include <cstdio>

namespace vermeer::cli {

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
        {"reflection", r.reflection},
        {"refraction", r.refraction},
        {"bailed_out", r.bailed_out},
        {"depth_limited", r.depth_limited}}},
      {"samples", r.samples},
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
  line("  Rays         camera %llu, shadow %llu, reflection %llu, refraction %llu\n",
       static_cast<unsigned long long>(r.camera), static_cast<unsigned long long>(r.shadow),
       static_cast<unsigned long long>(r.reflection), static_cast<unsigned long long>(r.refraction));
  line("  Not traced   %llu below adc_bailout, %llu at max_trace_level\n",
       static_cast<unsigned long long>(r.bailed_out), static_cast<unsigned long long>(r.depth_limited));
  if (r.non_finite > 0)
    line("  Dropped      %llu non-finite samples\n", static_cast<unsigned long long>(r.non_finite));
  std::string enabled;
  for (const auto& d : s.plan.decisions)
    if (d.enabled) enabled += std::string(enabled.empty() ? "" : ", ") + to_string(d.effect);
  line("  Effects      %s\n", enabled.empty() ? "none beyond direct lighting" : enabled.c_str());
  return out;
}

}  // namespace vermeer::cli
