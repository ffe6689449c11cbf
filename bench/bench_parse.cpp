// Parse-and-evaluate benchmarks for the scene language.
//
//   build/bench/bench_parse --benchmark_repetitions=5

#include <vermeer/lang/load.hpp>

#include <benchmark/benchmark.h>

#include <string>

namespace {

using namespace vermeer;

lang::LoadOptions options_with_plugins() {
  static PluginCatalog catalog = [] {
    PluginCatalog c;
    auto positional = [](const char* name, vm_param_type type) {
      ParameterDeclaration p;
      p.name = name;
      p.type = type;
      p.positional = true;
      p.required = true;
      return p;
    };
    PluginDeclaration sphere;
    sphere.kind = VM_PLUGIN_PRIMITIVE;
    sphere.keyword = "sphere";
    sphere.parameters = {positional("center", VM_PARAM_VECTOR), positional("radius", VM_PARAM_FLOAT)};
    c.plugins.push_back(sphere);
    PluginDeclaration camera;
    camera.kind = VM_PLUGIN_CAMERA;
    camera.keyword = "perspective";
    c.plugins.push_back(camera);
    return c;
  }();
  lang::LoadOptions options;
  options.plugins = &catalog;
  options.library_paths.push_back(lang::default_library_path());
  return options;
}

/// A #while loop declaring and placing n spheres.
std::string loop_scene(int n) {
  return "#declare I = 0;\n#while (I < " + std::to_string(n) +
         ")\n  #declare P = <mod(I, 100), int(I / 100), 0> * 0.5;\n"
         "  sphere { P, 0.2 pigment { color rgb <I / " + std::to_string(n) + ", 0.5, 0.5> } }\n"
         "  #declare I = I + 1;\n#end\n";
}

void BM_LoopOfDeclares(benchmark::State& state) {
  const std::string text = loop_scene(static_cast<int>(state.range(0)));
  const auto options = options_with_plugins();
  for (auto _ : state) {
    auto result = lang::load_scene_text(text, "loop.pov", options);
    if (!result.ok()) state.SkipWithError("scene did not load");
    benchmark::DoNotOptimize(result);
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_LoopOfDeclares)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);

void BM_IncludeColors(benchmark::State& state) {
  const auto options = options_with_plugins();
  for (auto _ : state) {
    auto result = lang::load_scene_text("#include \"colors.inc\"\n", "colors.pov", options);
    if (!result.ok()) state.SkipWithError("colors.inc did not load");
    benchmark::DoNotOptimize(result);
  }
}
BENCHMARK(BM_IncludeColors)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
