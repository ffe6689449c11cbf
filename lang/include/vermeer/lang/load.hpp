#pragma once
// The scene language's one entry point: text in, scene description out.
// Knows nothing of rays: the plugins' keywords arrive as declarations.

#include <vermeer/description/scene.hpp>
#include <vermeer/lang/diagnostic.hpp>
#include <vermeer/plugin_declaration.hpp>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace vermeer::lang {

/// Guards against scenes that would otherwise recurse or loop without end.
struct Limits {
  int include_depth = 64;
  int macro_depth = 1000;
  uint64_t loop_iterations = 10'000'000;  ///< per #while/#for loop
  int nesting_depth = 1000;               ///< braces, parentheses, blocks
};

struct LoadOptions {
  /// Searched after the scene's own folder (POV-Ray +L / Library_Path).
  std::vector<std::filesystem::path> library_paths;
  /// POV-Ray's Declare=NAME=FLOAT, set before the scene is read.
  std::vector<std::pair<std::string, double>> declares;
  /// The keywords plugins register, with their parameters.
  const PluginCatalog* plugins = nullptr;
  Limits limits;
  double clock = 0.0;
  int image_width = 320, image_height = 240;  ///< for image_width / image_height
  /// Where #debug and #warning text goes; stderr when unset.
  std::function<void(const std::string&)> console;
};

struct LoadResult {
  std::optional<description::Scene> scene;  ///< set when no error occurred
  std::vector<Diagnostic> diagnostics;      ///< warnings, and the error that stopped it
  bool ok() const { return scene.has_value(); }
};

LoadResult load_scene(const std::filesystem::path& file, const LoadOptions& options);
/// The same for text in memory; `name` is used as its file name in positions.
LoadResult load_scene_text(std::string_view text, const std::string& name, const LoadOptions& options);

/// The folder where Debian's povray-includes installs POV-Ray's include files.
std::filesystem::path default_library_path();

}  // namespace vermeer::lang
