#pragma once
// The scene language's one entry point: text in, scene description out.
// Knows nothing of rays: the plugins' keywords arrive as declarations.

#include <vermeer/description/scene.hpp>
#include <vermeer/lang/diagnostic.hpp>
#include <vermeer/plugin_declaration.hpp>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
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
  double parse_seconds = 3600;            ///< wall time for evaluating the scene
  /// The most elements one array, mesh list (vertex_vectors, ...) or
  /// string may hold: what a hostile or mistaken count would otherwise
  /// ask of memory (100 million vectors are 2.4 GB).
  uint64_t elements = 100'000'000;
};

/// Where `trace` hits an object: the point and the surface normal there.
struct GeometryHit {
  Vec3 point{0.0};
  Vec3 normal{0.0};
};

/// What `trace`, `inside`, `min_extent` and `max_extent` need from the
/// renderer's geometry while a scene is parsed (POV-Ray 3.7 documentation,
/// "Functions": they act on an already declared object). lang has no
/// geometry of its own: the caller (the command line) provides this over
/// the kernel. An object is given as the description objects it is made of.
class GeometryQueries {
 public:
  virtual ~GeometryQueries() = default;
  /// The first intersection of the ray origin + t direction, t > 0.
  virtual std::optional<GeometryHit> trace(const std::vector<description::Object>& object, const Vec3& origin,
                                           const Vec3& direction) const = 0;
  virtual bool inside(const std::vector<description::Object>& object, const Vec3& point) const = 0;
  /// The object's bounding box (min, max).
  virtual std::pair<Vec3, Vec3> bounds(const std::vector<description::Object>& object) const = 0;
  /// A pattern or pigment function called while parsing (`function {
  /// pattern { ... } }`, which math.inc's gradient macros and isocacti.pov
  /// call): `f` with its pigment reads bound to the renderer's pigments,
  /// as the renderer binds them before rendering, so both evaluate them
  /// alike; null when this renderer cannot.
  virtual std::shared_ptr<const Function> bind_function(const std::shared_ptr<const Function>& f,
                                                        const description::GlobalSettings& globals) const {
    (void)f;
    (void)globals;
    return nullptr;
  }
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
  /// Animation (POV-Ray's Initial_Frame, Final_Frame, Initial_Clock,
  /// Final_Clock): the frame being parsed and the range. Without an
  /// animation clock_on is false and the frame numbers are 0.
  int frame_number = 0, initial_frame = 0, final_frame = 0;
  double initial_clock = 0.0, final_clock = 0.0;
  bool clock_on = false;
  int image_width = 320, image_height = 240;  ///< for image_width / image_height
  /// Where #debug and #warning text goes; stderr when unset.
  std::function<void(const std::string&)> console;
  /// Geometry for trace/inside/min_extent/max_extent; without it they are
  /// an error ("needs the renderer").
  const GeometryQueries* geometry = nullptr;
  /// Where #fopen may write besides the scene's folder (the render's
  /// output folder); empty: the scene's folder only.
  std::filesystem::path output_folder;
};

struct LoadResult {
  std::optional<description::Scene> scene;  ///< set when no error occurred
  std::vector<Diagnostic> diagnostics;      ///< warnings, and the error that stopped it
  /// A digest (FNV-1a) of the scene text and every file it included, for
  /// callers that must notice when the input changed (a render's state).
  std::uint64_t source_digest = 0;
  bool ok() const { return scene.has_value(); }
};

LoadResult load_scene(const std::filesystem::path& file, const LoadOptions& options);
/// The same for text in memory; `name` is used as its file name in positions.
LoadResult load_scene_text(std::string_view text, const std::string& name, const LoadOptions& options);

/// The folder where Debian's povray-includes installs POV-Ray's include files.
std::filesystem::path default_library_path();

}  // namespace vermeer::lang
