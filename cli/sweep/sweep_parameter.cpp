#include "sweep_parameter.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>

namespace vermeer::cli::sweep {
namespace {

enum class Kind { SquareCount, Count, Fraction, Choice };

/// The values of a Choice parameter, in the order 0, 1, ...
const std::vector<std::string> kFresnelValues = {"schlick", "exact"};

struct Definition {
  ParameterHelp help;
  Kind kind;
};

const std::vector<Definition>& definitions() {
  static const std::vector<Definition> list = {
      {{"spp", "samples per pixel on a jittered sqrt(N) x sqrt(N) grid (--spp N); N a square"}, Kind::SquareCount},
      {{"random", "N independent uniform samples per pixel, no strata (what stratification buys)"}, Kind::Count},
      {{"grid", "samples per pixel on a regular sqrt(N) x sqrt(N) grid, cell centres (--spp N -J); N a square"},
       Kind::SquareCount},
      {{"area", "every area light's grid N x N (area_light ..., N, N)"}, Kind::Count},
      {{"depth", "max_trace_level N"}, Kind::Count},
      {{"bailout", "adc_bailout X (0 < X < 1)"}, Kind::Fraction},
      {{"blur", "focal blur: exactly N lens samples per camera sample (blur_samples N, N)"}, Kind::Count},
      {{"glossy", "every glossy reflection's and refraction's samples N"}, Kind::Count},
      {{"dispersion", "every dispersive interior's spectral bands (dispersion_samples N); 1: RGB, the dispersion ignored"}, Kind::Count},
      {{"fresnel", "reflection { ... fresnel }: schlick (Schlick's approximation) or exact (the Fresnel equations)"},
       Kind::Choice},
  };
  return list;
}

const Definition* find(const std::string& name) {
  for (const Definition& d : definitions())
    if (name == d.help.name) return &d;
  return nullptr;
}

std::string known_names() {
  std::string names;
  for (const Definition& d : definitions()) names += (names.empty() ? "" : ", ") + std::string(d.help.name);
  return names;
}

std::string format_value(double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.10g", v);
  return buffer;
}

bool is_square(double n) {
  const double k = std::round(std::sqrt(n));
  return k * k == n;
}

/// Replaces (or adds) a plugin call's parameter, as if the scene gave it.
void set_parameter(description::PluginCall& call, const std::string& name, ParameterValue value) {
  for (Parameter& p : call.parameters)
    if (p.name == name) {
      p.value = std::move(value);
      p.given = true;
      return;
    }
  Parameter p;
  p.name = name;
  p.value = std::move(value);
  p.where = call.where;
  p.given = true;
  call.parameters.push_back(std::move(p));
}

const Parameter* get_parameter(const description::PluginCall& call, const std::string& name) {
  for (const Parameter& p : call.parameters)
    if (p.name == name) return &p;
  return nullptr;
}

double float_parameter(const description::PluginCall& call, const std::string& name, double fallback) {
  const Parameter* p = get_parameter(call, name);
  if (!p) return fallback;
  if (const double* d = std::get_if<double>(&p->value)) return *d;
  return fallback;
}

/// Every object, the children of CSG included.
void for_each_object(std::vector<description::Object>& objects, const std::function<void(description::Object&)>& f) {
  for (description::Object& o : objects) {
    f(o);
    for_each_object(o.children, f);
  }
}

}  // namespace

const std::vector<ParameterHelp>& parameters() {
  static const std::vector<ParameterHelp> list = [] {
    std::vector<ParameterHelp> out;
    for (const Definition& d : definitions()) out.push_back(d.help);
    return out;
  }();
  return list;
}

std::string value_name(const std::string& parameter, double value) {
  if (parameter == "fresnel") {
    const auto i = static_cast<size_t>(value);
    if (value >= 0 && i < kFresnelValues.size()) return kFresnelValues[i];
  }
  return format_value(value);
}

std::string to_string(const Setting& setting) { return setting.parameter + "=" + value_name(setting.parameter, setting.value); }

Curve parse_vary(const std::string& text) {
  const auto equals = text.find('=');
  if (equals == std::string::npos)
    throw SweepError("--vary '" + text + "': expected NAME=V1,V2,... (NAME one of " + known_names() + ")");
  Curve curve;
  curve.parameter = text.substr(0, equals);
  const Definition* definition = find(curve.parameter);
  if (!definition)
    throw SweepError("--vary '" + text + "': unknown parameter '" + curve.parameter + "' (known: " + known_names() + ")");
  const std::string list = text.substr(equals + 1);
  size_t start = 0;
  while (start <= list.size()) {
    const size_t comma = std::min(list.find(',', start), list.size());
    const std::string item = list.substr(start, comma - start);
    if (definition->kind == Kind::Choice) {
      const auto at = std::find(kFresnelValues.begin(), kFresnelValues.end(), item);
      if (at == kFresnelValues.end())
        throw SweepError("--vary '" + text + "': " + curve.parameter + " takes schlick or exact, got '" + item + "'");
      const double v = static_cast<double>(at - kFresnelValues.begin());
      if (std::find(curve.values.begin(), curve.values.end(), v) != curve.values.end())
        throw SweepError("--vary '" + text + "': " + item + " is given twice");
      curve.values.push_back(v);
      start = comma + 1;
      continue;
    }
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || end != item.c_str() + item.size() || !std::isfinite(v))
      throw SweepError("--vary '" + text + "': '" + item + "' is not a number");
    switch (definition->kind) {
      case Kind::SquareCount:
        if (v < 1 || v != std::floor(v) || !is_square(v))
          throw SweepError("--vary '" + text + "': " + curve.parameter + " takes square numbers (1, 4, 9, 16, ...), got " +
                           item);
        break;
      case Kind::Count:
        if (v < 1 || v != std::floor(v) || v > 1e6)
          throw SweepError("--vary '" + text + "': " + curve.parameter + " takes whole numbers from 1, got " + item);
        break;
      case Kind::Choice:
        break;
      case Kind::Fraction:
        if (!(v > 0 && v < 1))
          throw SweepError("--vary '" + text + "': " + curve.parameter + " takes numbers between 0 and 1, got " + item);
        break;
    }
    if (std::find(curve.values.begin(), curve.values.end(), v) != curve.values.end())
      throw SweepError("--vary '" + text + "': " + item + " is given twice");
    curve.values.push_back(v);
    start = comma + 1;
  }
  if (curve.values.size() < 2)
    throw SweepError("--vary '" + text + "': a curve needs two values or more");
  return curve;
}

void apply(const Setting& setting, description::Scene& scene, RenderOptions& options) {
  const std::string& name = setting.parameter;
  const double v = setting.value;
  if (name == "spp" || name == "random" || name == "grid") {
    options.samples_per_pixel = static_cast<int>(v);
    options.independent_samples = name == "random";
    options.antialias_jitter = name == "grid" ? 0.0 : 1.0;
    options.target_error = 0;
  } else if (name == "depth") {
    scene.globals.max_trace_level = static_cast<int>(v);
  } else if (name == "bailout") {
    scene.globals.adc_bailout = v;
  } else if (name == "area") {
    bool any = false;
    for (description::Light& light : scene.lights) {
      const bool area = float_parameter(light.emitter, "area_size1", 1) > 1 || float_parameter(light.emitter, "area_size2", 1) > 1;
      if (!area) continue;
      any = true;
      set_parameter(light.emitter, "area_size1", v);
      set_parameter(light.emitter, "area_size2", v);
    }
    if (!any) throw SweepError("--vary area: the scene has no area light (area_light) whose grid could vary");
  } else if (name == "blur") {
    description::PluginCall& camera = scene.camera.projection;
    if (!(float_parameter(camera, "aperture", 0) > 0))
      throw SweepError("--vary blur: the camera has no aperture, so no focal blur to sample");
    set_parameter(camera, "blur_samples", v);
    set_parameter(camera, "blur_samples_2", v);
  } else if (name == "fresnel") {
    bool any = false;
    std::function<void(const description::Texture&)> look = [&](const description::Texture& t) {
      any = any || t.finish.reflection_fresnel;
      for (const description::Texture& layer : t.layers) look(layer);
      for (const auto& entry : t.texture_map) look(entry.texture);
    };
    for_each_object(scene.objects, [&](description::Object& o) { look(*o.texture); });
    if (!any) throw SweepError("--vary fresnel: no reflection in the scene follows Fresnel's law (reflection { ... fresnel })");
    scene.globals.schlick_fresnel = v == 0;
  } else if (name == "dispersion") {
    bool any = false;
    for_each_object(scene.objects, [&](description::Object& o) {
      if (o.interior.dispersion == 1.0) return;
      // One band is no split (POV-Ray's minimum is 2): the RGB render a
      // renderer without dispersion would make.
      if (v == 1) o.interior.dispersion = 1.0;
      else o.interior.dispersion_samples = static_cast<int>(v);
      any = true;
    });
    if (!any) throw SweepError("--vary dispersion: no interior in the scene has a dispersion other than 1");
  } else if (name == "glossy") {
    bool any = false;
    // Every layer and map entry of every texture.
    std::function<void(description::Texture&)> set_texture = [&](description::Texture& t) {
      if (t.finish.reflection_blur > 0) {
        t.finish.reflection_samples = static_cast<int>(v);
        any = true;
      }
      for (description::Texture& layer : t.layers) set_texture(layer);
      for (auto& entry : t.texture_map) set_texture(entry.texture);
    };
    for_each_object(scene.objects, [&](description::Object& o) {
      set_texture(o.texture.edit());
      if (o.interior.blur > 0) {
        o.interior.blur_samples = static_cast<int>(v);
        any = true;
      }
    });
    if (!any) throw SweepError("--vary glossy: the scene has no blurred reflection or refraction");
  } else {
    throw SweepError("unknown sweep parameter '" + name + "'");
  }
}

Setting reference_setting(const Curve& curve) {
  const std::string& name = curve.parameter;
  if (name == "fresnel") return {name, 1};  // the exact equations
  if (name == "bailout") return {name, *std::min_element(curve.values.begin(), curve.values.end()) / 10};
  const double highest = *std::max_element(curve.values.begin(), curve.values.end());
  if (name == "spp" || name == "random" || name == "grid") return {"spp", highest * 4};
  return {name, highest * 2};
}

}  // namespace vermeer::cli::sweep
