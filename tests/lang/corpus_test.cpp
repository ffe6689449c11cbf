// The language against real POV-Ray files: every include file of Debian's
// povray-includes evaluates, and the scenes of Debian's povray-examples
// load without a language error (parse or evaluation), at least as many as
// the floor below. Objects and textures the renderer does not draw yet are
// warnings, not errors, so what is counted is the language alone.
//
// VERMEER_WRITE_CORPUS_REPORT=1 rewrites docs/language-corpus.md with the
// figure and the list of failures.

#include "geometry_queries.hpp"

#include <vermeer/kernel/plugin_registry.hpp>
#include <vermeer/lang/load.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <thread>

namespace vermeer::lang::test {
namespace {

namespace fs = std::filesystem;

const fs::path kIncludes = "/usr/share/povray-3.7/include";
const fs::path kExamples = "/usr/share/doc/povray/examples";

/// Scenes of povray-examples that load without a language error. Raise it
/// when failures are fixed; it must never fall.
constexpr std::size_t kFloor = 393;

PluginRegistry& registry() {
  static PluginRegistry r;
  static const bool loaded = [] {
    r.load_directory(VERMEER_PLUGIN_BUILD_DIR);
    return true;
  }();
  (void)loaded;
  return r;
}

LoadOptions corpus_options(const fs::path& output) {
  // trace() and the extents work over the real plugins, as in `vermeer check`.
  static const cli::KernelGeometryQueries geometry(registry());
  LoadOptions o;
  o.plugins = &registry().catalog();
  o.geometry = &geometry;
  o.library_paths.push_back(default_library_path());
  o.console = [](const std::string&) {};
  o.output_folder = output;
  return o;
}

std::string first_error(const LoadResult& r) {
  for (const auto& d : r.diagnostics)
    if (d.severity == Severity::Error)
      return d.where.file + ":" + std::to_string(d.where.line) + ":" + std::to_string(d.where.column) + ": " + d.message;
  return "(no diagnostic)";
}

std::vector<fs::path> files_under(const fs::path& root, const std::string& extension) {
  std::vector<fs::path> out;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(root, ec); !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
    if (it->is_regular_file() && it->path().extension() == extension) out.push_back(it->path());
  std::sort(out.begin(), out.end());
  return out;
}

fs::path scratch_folder(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("vermeer-corpus-" + name + "-" + std::to_string(::getpid()));
  fs::create_directories(p);
  return p;
}

/// A scene's own INI file (portfolio/allnormals.ini beside allnormals.pov)
/// sets up an animation; the first frame is what POV-Ray parses first.
void apply_ini(const fs::path& scene, LoadOptions& o) {
  fs::path ini = scene;
  ini.replace_extension(".ini");
  std::ifstream in(ini);
  if (!in) return;
  for (std::string line; std::getline(in, line);) {
    const auto eq = line.find('=');
    if (eq == std::string::npos || line[0] == ';') continue;
    std::string key = line.substr(0, eq);
    const double value = std::atof(line.c_str() + eq + 1);
    for (char& c : key) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (key == "initial_frame") o.initial_frame = static_cast<int>(value);
    else if (key == "final_frame") o.final_frame = static_cast<int>(value);
    else if (key == "initial_clock") o.initial_clock = value;
    else if (key == "final_clock") o.final_clock = value;
  }
  if (o.final_frame > o.initial_frame) {
    o.clock_on = true;
    o.frame_number = o.initial_frame;
    o.clock = o.initial_clock;
  }
}

TEST(GeometryQueries, TraceAndInsideAreExactOverIntersectionAndDifference) {
  // A box with a spherical bite out of its front, and a lens (two spheres'
  // intersection): trace meets the bite's surface, not the box's, with the
  // normal pointing out of the solid (into the bite); inside follows the CSG.
  const fs::path out = scratch_folder("geometry_csg");
  const LoadOptions o = corpus_options(out);
  const LoadResult r = load_scene_text(
      "#declare D = difference { box { -1, 1 } sphere { <0, 0, -1>, 0.5 } }\n"
      "#declare P = trace(D, <0, 0, -10>, z, N);\n"
      "#declare Lens = intersection { sphere { <-0.5, 0, 0>, 1 } sphere { <0.5, 0, 0>, 1 } }\n"
      "#declare Q = trace(Lens, <-10, 0, 0>, x, M);\n"
      "sphere { P, 1 }\n"
      "sphere { N, 1 }\n"
      "sphere { Q, 1 }\n"
      "sphere { <inside(D, <0, 0, -0.9>), inside(D, <0, 0, 0.9>), inside(Lens, <-1.2, 0, 0>)>, "
      "1 + inside(Lens, <0, 0, 0>) }\n",
      "geometry_csg.pov", o);
  ASSERT_TRUE(r.ok()) << (r.diagnostics.empty() ? "" : r.diagnostics.front().message);
  const auto& objects = r.scene->objects;
  ASSERT_EQ(objects.size(), 4u);
  auto param = [&](std::size_t i, const char* name) -> const ParameterValue& {
    for (const auto& p : objects[i].shape.parameters)
      if (p.name == name) return p.value;
    static const ParameterValue none = -99.0;
    return none;
  };
  const Vec3 p = std::get<Vec3>(param(0, "center"));
  EXPECT_NEAR(p.z, -0.5, 1e-9);  // the bottom of the bite, not the box's face at -1
  const Vec3 n = std::get<Vec3>(param(1, "center"));
  EXPECT_NEAR(n.z, -1.0, 1e-9);  // out of the solid: back towards the ray
  const Vec3 q = std::get<Vec3>(param(2, "center"));
  EXPECT_NEAR(q.x, -0.5, 1e-9);  // the lens's left edge is the right sphere's surface
  const Vec3 flags = std::get<Vec3>(param(3, "center"));
  EXPECT_EQ(flags, Vec3(0, 1, 0));
  EXPECT_EQ(std::get<double>(param(3, "radius")), 2.0);
  fs::remove_all(out);
}

TEST(GeometryQueries, TraceInsideAndExtentsOverTheKernel) {
  // trace, inside, min_extent and max_extent answered by the real sphere
  // plugin through the command line's adapter.
  const fs::path out = scratch_folder("geometry");
  const LoadOptions o = corpus_options(out);
  const LoadResult r = load_scene_text(
      "#declare S = sphere { 0, 1 scale 2 translate x * 3 }\n"
      "#declare P = trace(S, <3, 0, -10>, z, N);\n"
      "#declare Miss = trace(S, <3, 5, -10>, z, M);\n"
      "sphere { P, vlength(N) }\n"
      "sphere { N + Miss + M, 1 }\n"
      "sphere { max_extent(S), 1 + inside(S, <3, 0, 0>) - inside(S, <0, 0, 0>) }\n"
      "sphere { min_extent(S), 1 }\n",
      "geometry.pov", o);
  ASSERT_TRUE(r.ok()) << (r.diagnostics.empty() ? "" : r.diagnostics.front().message);
  const auto& objects = r.scene->objects;
  ASSERT_EQ(objects.size(), 4u);
  auto center = [&](std::size_t i) {
    for (const auto& p : objects[i].shape.parameters)
      if (p.name == "center") return std::get<Vec3>(p.value);
    return Vec3(-99.0);
  };
  auto radius = [&](std::size_t i) {
    for (const auto& p : objects[i].shape.parameters)
      if (p.name == "radius") return std::get<double>(p.value);
    return -99.0;
  };
  EXPECT_NEAR(center(0).x, 3.0, 1e-9);
  EXPECT_NEAR(center(0).z, -2.0, 1e-9);  // the near side of the scaled sphere
  EXPECT_NEAR(radius(0), 1.0, 1e-9);     // the normal is a unit vector
  // The normal points back at the ray; a miss gives zero vectors.
  EXPECT_NEAR(center(1).z, -1.0, 1e-9);
  EXPECT_NEAR(center(2).x, 5.0, 1e-9);
  EXPECT_NEAR(center(2).y, 2.0, 1e-9);
  EXPECT_NEAR(radius(2), 2.0, 1e-12);
  EXPECT_NEAR(center(3).x, 1.0, 1e-9);
  fs::remove_all(out);
}

TEST(Corpus, EveryIncludeFileEvaluates) {
  if (!fs::exists(kIncludes)) GTEST_SKIP() << "povray-includes is not installed";
  const fs::path out = scratch_folder("inc");
  const LoadOptions o = corpus_options(out);
  std::size_t count = 0, need_prelude = 0;
  for (const auto& inc : files_under(kIncludes, ".inc")) {
    ++count;
    const std::string name = inc.filename().string();
    LoadResult r = load_scene_text("#include \"" + name + "\"\n", "check-" + name + ".pov", o);
    if (r.ok()) continue;
    // A few include files use names from colors.inc or shapes.inc without
    // including them; they are evaluated after those two, as scenes do.
    ++need_prelude;
    r = load_scene_text("#include \"colors.inc\"\n#include \"shapes.inc\"\n#include \"" + name + "\"\n",
                        "check-" + name + ".pov", o);
    EXPECT_TRUE(r.ok()) << name << ": " << first_error(r);
  }
  EXPECT_GE(count, 39u);
  EXPECT_LE(need_prelude, 8u);
  fs::remove_all(out);
}

TEST(Corpus, ExampleScenesLoadWithoutLanguageErrors) {
  if (!fs::exists(kExamples)) GTEST_SKIP() << "povray-examples is not installed";
  const auto scenes = files_under(kExamples, ".pov");
  ASSERT_GE(scenes.size(), 396u);
  const fs::path out = scratch_folder("scenes");
  const LoadOptions o = corpus_options(out);
  std::vector<std::string> failures(scenes.size());
  std::vector<double> seconds(scenes.size());
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t i = next++; i < scenes.size(); i = next++) {
      const auto start = std::chrono::steady_clock::now();
      LoadOptions scene_options = o;
      apply_ini(scenes[i], scene_options);
      const LoadResult r = load_scene(scenes[i], scene_options);
      seconds[i] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (!r.ok()) failures[i] = first_error(r);
    }
  };
  // Two loads at a time: the machine has two cores.
  std::thread helper(work);
  work();
  helper.join();
  fs::remove_all(out);

  std::size_t ok = 0;
  std::string list;
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    if (failures[i].empty()) { ++ok; continue; }
    std::string rel = fs::relative(scenes[i], kExamples).string();
    std::string message = failures[i];
    if (message.rfind(kExamples.string(), 0) == 0) message = message.substr(kExamples.string().size() + 1);
    list += "| " + rel + " | `" + message + "` |\n";
  }
  const double percent = 100.0 * static_cast<double>(ok) / static_cast<double>(scenes.size());
  std::printf("corpus: %zu of %zu scenes load without a language error (%.1f%%)\n", ok, scenes.size(), percent);
  if (const char* w = std::getenv("VERMEER_WRITE_CORPUS_REPORT"); w && std::string(w) == "1") {
    std::ofstream doc(fs::path(VERMEER_SOURCE_DIR) / "docs" / "language-corpus.md");
    char figure[160];
    std::snprintf(figure, sizeof figure, "**%zu of %zu scenes (%.1f%%)** load without a language error.", ok,
                  scenes.size(), percent);
    doc << "# The language against POV-Ray's example scenes\n\n"
        << "Every scene of Debian's povray-examples (`" << kExamples.string() << "`) loaded with\n"
        << "`lang::load_scene` and the built-in plugins' declarations, as `vermeer check` does.\n"
        << "What the renderer does not draw yet is a warning; only language errors count here.\n\n"
        << figure << "\n\n"
        << "Generated by `VERMEER_WRITE_CORPUS_REPORT=1 build/tests/lang/vermeer_lang_corpus_tests`;\n"
        << "the test fails if the figure falls below its floor (" << kFloor << ").\n\n"
        << "## Scenes that fail\n\n| scene | first error |\n| --- | --- |\n"
        << list;
  }
  for (std::size_t i = 0; i < scenes.size(); ++i)
    if (!failures[i].empty()) std::printf("  %s\n", failures[i].c_str());
  EXPECT_GE(ok, kFloor) << "fewer example scenes load than before";
  double total = 0;
  for (double s : seconds) total += s;
  std::printf("corpus: %.1f s of loading in all\n", total);
}

}  // namespace
}  // namespace vermeer::lang::test
