// libFuzzer entry: any bytes as a scene. The language must answer with a
// scene or a diagnostic; a crash, a sanitizer report, a hang or an escape
// from the limits is a bug.

#include <vermeer/lang/load.hpp>

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace {

vermeer::ParameterDeclaration param(const char* name, vm_param_type type, bool positional) {
  vermeer::ParameterDeclaration p;
  p.name = name;
  p.type = type;
  p.positional = positional;
  return p;
}

/// The built-in plugins' declarations, as the language sees them.
const vermeer::PluginCatalog& catalog() {
  static const vermeer::PluginCatalog c = [] {
    vermeer::PluginCatalog c;
    auto add = [&](vm_plugin_kind kind, const char* keyword, std::vector<vermeer::ParameterDeclaration> ps) {
      vermeer::PluginDeclaration d;
      d.kind = kind;
      d.keyword = keyword;
      d.parameters = std::move(ps);
      c.plugins.push_back(d);
    };
    add(VM_PLUGIN_PRIMITIVE, "sphere", {param("center", VM_PARAM_VECTOR, true), param("radius", VM_PARAM_FLOAT, true)});
    add(VM_PLUGIN_PRIMITIVE, "box", {param("corner1", VM_PARAM_VECTOR, true), param("corner2", VM_PARAM_VECTOR, true)});
    add(VM_PLUGIN_PRIMITIVE, "plane", {param("normal", VM_PARAM_VECTOR, true), param("distance", VM_PARAM_FLOAT, true)});
    add(VM_PLUGIN_CAMERA, "perspective", {param("location", VM_PARAM_VECTOR, false), param("look_at", VM_PARAM_VECTOR, false),
                                          param("angle", VM_PARAM_FLOAT, false)});
    add(VM_PLUGIN_LIGHT, "point", {param("location", VM_PARAM_VECTOR, true), param("color", VM_PARAM_COLOR, true),
                                   param("shadowless", VM_PARAM_BOOL, false)});
    return c;
  }();
  return c;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  vermeer::lang::LoadOptions o;
  o.plugins = &catalog();
  o.library_paths.push_back(vermeer::lang::default_library_path());
  o.console = [](const std::string&) {};
  // Small limits keep each input fast; the limits themselves are tested.
  o.limits.loop_iterations = 20000;
  o.limits.macro_depth = 100;
  o.limits.nesting_depth = 200;
  o.limits.include_depth = 8;
  // Memory and time too: a string doubled in a loop reaches the default
  // 100 million characters correctly but slowly under the sanitizers, and
  // libFuzzer would call that a hang; the limits' own messages are what
  // the fuzzer should meet.
  o.limits.elements = 1'000'000;
  o.limits.parse_seconds = 10;
  // No #write outside a scratch folder (the scene text has no folder).
  o.output_folder = "/tmp/vermeer-fuzz-out";
  vermeer::lang::load_scene_text(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.pov", o);
  return 0;
}
