// Times lang::load_scene on scene files: parse and evaluate only, as
// POV-Ray's "Parse Time" measures, with the built-in plugins' declarations
// (as `vermeer check` has them, so mesh2's lists are read as lists). Used
// by bench/parse_vs_povray.sh.
//
//   build/bench/bench_parse_file [-r repeats] scene.pov ...
// Prints "scene seconds" per file: the median of the repeats.

#include <vermeer/kernel/plugin_registry.hpp>
#include <vermeer/lang/diagnostic.hpp>
#include <vermeer/lang/load.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  int repeats = 3;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "-r" && i + 1 < argc) repeats = std::atoi(argv[++i]);
    else files.push_back(a);
  }
  // The build tree's plugins folder is beside bench/.
  vermeer::PluginRegistry registry;
  registry.load_directory(std::filesystem::absolute(argv[0]).parent_path().parent_path() / "plugins");
  vermeer::lang::LoadOptions options;
  options.plugins = &registry.catalog();
  options.library_paths.push_back(vermeer::lang::default_library_path());
  options.console = [](const std::string&) {};
  int status = 0;
  for (const auto& f : files) {
    std::vector<double> times;
    for (int r = 0; r < repeats; ++r) {
      const auto start = std::chrono::steady_clock::now();
      const auto result = vermeer::lang::load_scene(f, options);
      times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      if (!result.ok()) {
        for (const auto& d : result.diagnostics) std::fputs(vermeer::lang::format(d).c_str(), stderr);
        status = 1;
        break;
      }
    }
    std::sort(times.begin(), times.end());
    std::printf("%s %.3f\n", f.c_str(), times[times.size() / 2]);
  }
  return status;
}
