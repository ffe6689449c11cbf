#pragma once
// Shared helpers: a plugin catalog written by hand (the declarations the
// real plugins make), and short ways to load text.

#include <vermeer/lang/load.hpp>

#include <gtest/gtest.h>

#include <string>
#include <variant>

namespace vermeer::lang::test {

inline ParameterDeclaration param(const char* name, vm_param_type type, bool positional, bool required = false) {
  ParameterDeclaration p;
  p.name = name;
  p.type = type;
  p.positional = positional;
  p.required = required;
  return p;
}

inline const PluginCatalog& catalog() {
  static const PluginCatalog c = [] {
    PluginCatalog c;
    auto add = [&](vm_plugin_kind kind, const char* keyword, std::vector<ParameterDeclaration> params) {
      PluginDeclaration d;
      d.kind = kind;
      d.keyword = keyword;
      d.parameters = std::move(params);
      c.plugins.push_back(d);
    };
    add(VM_PLUGIN_PRIMITIVE, "sphere", {param("center", VM_PARAM_VECTOR, true, true), param("radius", VM_PARAM_FLOAT, true, true)});
    add(VM_PLUGIN_PRIMITIVE, "plane", {param("normal", VM_PARAM_VECTOR, true, true), param("distance", VM_PARAM_FLOAT, true, true)});
    add(VM_PLUGIN_PRIMITIVE, "box", {param("corner1", VM_PARAM_VECTOR, true, true), param("corner2", VM_PARAM_VECTOR, true, true)});
    add(VM_PLUGIN_PRIMITIVE, "sphereflake", {param("center", VM_PARAM_VECTOR, true), param("radius", VM_PARAM_FLOAT, true),
                                             param("depth", VM_PARAM_INT, false)});
    add(VM_PLUGIN_CAMERA, "perspective", {param("location", VM_PARAM_VECTOR, false), param("look_at", VM_PARAM_VECTOR, false),
                                          param("right", VM_PARAM_VECTOR, false), param("up", VM_PARAM_VECTOR, false),
                                          param("direction", VM_PARAM_VECTOR, false), param("angle", VM_PARAM_FLOAT, false),
                                          param("sky", VM_PARAM_VECTOR, false)});
    add(VM_PLUGIN_CAMERA, "cylinder", {param("type", VM_PARAM_INT, true, true), param("angle", VM_PARAM_FLOAT, false)});
    add(VM_PLUGIN_CAMERA, "spherical", {param("angle", VM_PARAM_FLOAT, false), param("angle_2", VM_PARAM_FLOAT, false)});
    add(VM_PLUGIN_LIGHT, "point", {param("location", VM_PARAM_VECTOR, true, true), param("color", VM_PARAM_COLOR, true),
                                   param("shadowless", VM_PARAM_BOOL, false)});
    return c;
  }();
  return c;
}

struct Console {
  std::string text;
};

inline LoadOptions options(Console* console = nullptr) {
  LoadOptions o;
  o.plugins = &catalog();
  o.library_paths.push_back(default_library_path());
  if (console) o.console = [console](const std::string& s) { console->text += s; };
  else o.console = [](const std::string&) {};
  return o;
}

inline LoadResult load(const std::string& text, const LoadOptions& o = options()) {
  return load_scene_text(text, "scene.pov", o);
}

inline std::string all_diagnostics(const LoadResult& r) {
  std::string out;
  for (const auto& d : r.diagnostics) out += format(d);
  return out;
}

/// Loads text that must succeed.
inline description::Scene scene(const std::string& text, const LoadOptions& o = options()) {
  LoadResult r = load(text, o);
  EXPECT_TRUE(r.ok()) << all_diagnostics(r);
  return r.ok() ? *r.scene : description::Scene{};
}

inline const Parameter* find(const description::PluginCall& call, const std::string& name) {
  for (const auto& p : call.parameters)
    if (p.name == name) return &p;
  return nullptr;
}

/// The value of a float expression, through a sphere's radius.
inline double eval_float(const std::string& expr, const std::string& prelude = "") {
  auto s = scene(prelude + "\nsphere { <0,0,0>, " + expr + " }");
  if (s.objects.size() != 1) { ADD_FAILURE() << "no sphere"; return 0; }
  const Parameter* p = find(s.objects[0].shape, "radius");
  if (!p) { ADD_FAILURE() << "no radius"; return 0; }
  return std::get<double>(p->value);
}

/// The value of a vector expression, through a sphere's centre.
inline Vec3 eval_vector(const std::string& expr, const std::string& prelude = "") {
  auto s = scene(prelude + "\nsphere { " + expr + ", 1 }");
  if (s.objects.size() != 1) { ADD_FAILURE() << "no sphere"; return {}; }
  return std::get<Vec3>(find(s.objects[0].shape, "center")->value);
}

/// The value of a colour expression, through a pigment.
inline Color5 eval_color(const std::string& expr, const std::string& prelude = "") {
  auto s = scene(prelude + "\nsphere { 0, 1 pigment { " + expr + " } }");
  if (s.objects.size() != 1) { ADD_FAILURE() << "no sphere"; return {}; }
  return s.objects[0].texture->pigment.color;
}

/// The only error of a failed load.
inline Diagnostic error_of(const LoadResult& r) {
  EXPECT_FALSE(r.ok());
  for (const auto& d : r.diagnostics)
    if (d.severity == Severity::Error) return d;
  ADD_FAILURE() << "no error";
  return {};
}

}  // namespace vermeer::lang::test
