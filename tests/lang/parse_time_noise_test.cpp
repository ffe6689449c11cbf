// Noise and patterns evaluated while a scene is parsed, against POV-Ray
// 3.7 itself: one scene prints vturbulence(), functions.inc's noise
// functions (f_noise3d, f_noise_generator, f_ridged_mf, f_hetero_mf) and
// pattern functions with #debug, another pattern functions beyond [0, 1],
// pigment functions' colours and noise_generator 3; POV-Ray's output (the `povray` binary,
// +GD to a file) and ours must agree to the digits printed. Skipped when
// POV-Ray is not installed.

#include "geometry_queries.hpp"

#include <vermeer/kernel/plugin_registry.hpp>
#include <vermeer/lang/load.hpp>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace vermeer::lang::test {
namespace {

namespace fs = std::filesystem;

// Each line: a label and its numbers. The points avoid lattice planes,
// where either side's rounding could pick a neighbouring cell.
const char* const kScene = R"(#version 3.7;
global_settings { assumed_gamma 1 }
#include "functions.inc"
#declare Bozo = function { pattern { bozo scale <7, 1, 2> } }
#declare Marble = function { pattern { marble turbulence 0.6 scale 0.8 } }
#declare Agate = function { pattern { pigment_pattern { agate color_map { [0 rgb 0] [1 rgb <1, 0.6, 0.2>] } scale 0.8 } } }
#declare Granite = function { pattern { granite } }
#declare I = 0;
#while (I < 8)
  #declare P = <I * 1.37 - 2.1 + 0.0123, I * 0.61 + 0.3071, -I * 2.9 + 0.7719>;
  #debug concat("vturbulence", str(I, 0, 0), " ", vstr(3, vturbulence(2, 0.5, 6, P), " ", 0, 12), "\n")
  #debug concat("vturbulence_octaves", str(I, 0, 0), " ", vstr(3, vturbulence(2.3, 0.6, I - 1, P * 0.3), " ", 0, 12), "\n")
  #debug concat("f_noise3d", str(I, 0, 0), " ", str(f_noise3d(P.x, P.y, P.z), 0, 12), "\n")
  #debug concat("f_snoise3d", str(I, 0, 0), " ", str(f_snoise3d(P.x, P.y, P.z), 0, 12), "\n")
  #debug concat("f_noise_generator", str(I, 0, 0), " ", str(f_noise_generator(P.x, P.y, P.z, 1), 0, 12), "\n")
  #debug concat("f_ridged_mf", str(I, 0, 0), " ", str(f_ridged_mf(P.x, P.y, P.z, 0.7, 2.1, 5, 1, 2, 2), 0, 12), "\n")
  #debug concat("f_hetero_mf", str(I, 0, 0), " ", str(f_hetero_mf(P.x, P.y, P.z, 0.5, 2, 4.5, 0.3, 1, 2), 0, 12), "\n")
  #debug concat("bozo", str(I, 0, 0), " ", str(Bozo(P.x, P.y, P.z), 0, 12), "\n")
  #debug concat("marble", str(I, 0, 0), " ", str(Marble(P.x, P.y, P.z), 0, 12), "\n")
  #debug concat("agate", str(I, 0, 0), " ", str(Agate(P.x, P.y, P.z), 0, 12), "\n")
  #debug concat("granite", str(I, 0, 0), " ", str(Granite(P.x, P.y, P.z), 0, 12), "\n")
  #declare I = I + 1;
#end
camera { location -5*z look_at 0 }
)";

using Values = std::map<std::string, std::vector<double>>;

Values parse(const std::string& text) {
  Values out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string label;
    if (!(fields >> label)) continue;
    std::vector<double> numbers;
    for (double v; fields >> v;) numbers.push_back(v);
    if (!numbers.empty()) out[label] = numbers;
  }
  return out;
}

const PluginRegistry& registry() {
  static PluginRegistry r;
  static const bool loaded = [] {
    r.load_directory(VERMEER_PLUGIN_BUILD_DIR);
    return true;
  }();
  (void)loaded;
  return r;
}

TEST(ParseTimeNoise, MatchesPovRay) {
  if (std::system("command -v povray > /dev/null 2>&1") != 0) GTEST_SKIP() << "povray is not installed";
  const fs::path dir = fs::temp_directory_path() / ("vermeer-parse-noise-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path scene = dir / "noise.pov";
  std::ofstream(scene) << kScene;
  const fs::path debug = dir / "debug.txt";
  // POV-Ray writes its streams only beside the image (here, its folder).
  const std::string command =
      "cd '" + dir.string() + "' && povray +Inoise.pov -D -F +W8 +H8 +GDdebug.txt +GR- +GS- +GW- > /dev/null 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  std::ifstream in(debug);
  std::stringstream theirs_text;
  theirs_text << in.rdbuf();
  const Values theirs = parse(theirs_text.str());
  ASSERT_EQ(theirs.size(), 8u * 11u) << theirs_text.str();

  static const cli::KernelGeometryQueries renderer(registry());
  LoadOptions o;
  o.plugins = &registry().catalog();
  o.geometry = &renderer;
  o.library_paths.push_back(default_library_path());
  std::string ours_text;
  o.console = [&](const std::string& s) { ours_text += s; };
  const LoadResult r = load_scene(scene, o);
  ASSERT_TRUE(r.ok()) << (r.diagnostics.empty() ? "" : r.diagnostics.front().message);
  const Values ours = parse(ours_text);
  ASSERT_EQ(ours.size(), theirs.size()) << ours_text;
  for (const auto& [label, expected] : theirs) {
    const auto it = ours.find(label);
    ASSERT_NE(it, ours.end()) << label;
    ASSERT_EQ(it->second.size(), expected.size()) << label;
    // POV-Ray's colours are single precision: what a pigment gives
    // (pigment_pattern) agrees to float's digits; the rest to those printed.
    const double tolerance = label.rfind("agate", 0) == 0 ? 2e-7 : 2e-9;
    for (std::size_t i = 0; i < expected.size(); ++i)
      EXPECT_NEAR(it->second[i], expected[i], tolerance) << label << " component " << i;
  }
  fs::remove_all(dir);
}

// Pattern functions whose values leave [0, 1] (hexagon's 2; a function
// pattern's wrap with and without frequency), pigment functions called for their colour,
// its components and in colour arithmetic, and noise_generator 3 (the
// scene's, a pattern's and f_noise_generator's).
const char* const kValuesScene = R"(#version 3.7;
global_settings { assumed_gamma 1 noise_generator 3 }
#include "functions.inc"
#declare Hexagon = function { pattern { hexagon } }
#declare Wrapped = function { pattern { function { x * 3 } } }
#declare Unwrapped = function { pattern { function { x * 3 } frequency 0 } }
#declare Wrinkles = function { pattern { wrinkles frequency 0 } }
#declare Bozo = function { pattern { bozo } }
#declare Bozo1 = function { pattern { bozo noise_generator 1 } }
#declare Marble = function { pattern { marble turbulence 0.8 } }
#declare Grad = function { pigment { gradient x color_map { [0 rgbft <1, 0, 0, 0.1, 0.2>] [1 rgbft <0, 0, 1, 0.3, 0.4>] } } }
#for (I, 0, 7)
  #declare P = <I * 0.37 - 1.2 + 0.0123, I * 0.29 + 0.0071, -I * 0.31 + 0.0031>;
  #debug concat("hexagon", str(I, 0, 0), " ", str(Hexagon(P.x, P.y, P.z), 0, 12), "\n")
  #debug concat("wrapped", str(I, 0, 0), " ", str(Wrapped(P.x, P.y, P.z), 0, 12), "\n")
  #debug concat("unwrapped", str(I, 0, 0), " ", str(Unwrapped(P.x, P.y, P.z), 0, 12), "\n")
  #debug concat("hexagon_fine", str(I, 0, 0), " ", str(Hexagon(P.x * 3, P.y, P.z * 3), 0, 12), "\n")
  #debug concat("wrinkles", str(I, 0, 0), " ", str(Wrinkles(P.x, P.y, P.z), 0, 12), "\n")
  #debug concat("bozo3_", str(I, 0, 0), " ", str(Bozo(P.x, P.y, P.z), 0, 12), "\n")
  #debug concat("bozo1_", str(I, 0, 0), " ", str(Bozo1(P.x, P.y, P.z), 0, 12), "\n")
  #debug concat("f_noise3d_", str(I, 0, 0), " ", str(f_noise3d(P.x * 2, P.y * 2, P.z * 2), 0, 12), "\n")
  #debug concat("f_noise_generator3_", str(I, 0, 0), " ", str(f_noise_generator(P.x * 5, P.y, -P.z * 3, 3), 0, 12), "\n")
  #debug concat("marble3_", str(I, 0, 0), " ", str(Marble(P.x, P.y, P.z), 0, 12), "\n")
  #declare C = Grad(P.x, 0, 0);
  #debug concat("colour", str(I, 0, 0), " ", vstr(5, C, " ", 0, 9), "\n")
  #debug concat("arithmetic", str(I, 0, 0), " ", vstr(5, <1, 2, 3> + Grad(P.x, 0, 0) * 2, " ", 0, 9), "\n")
  #debug concat("components", str(I, 0, 0), " ", str(Grad(P.x, 0, 0).gray, 0, 9), " ",
                str(Grad(P.x, 0, 0).transmit, 0, 9), " ", str(Grad(P.x, 0, 0).x, 0, 9), "\n")
#end
camera { location -5*z look_at 0 }
)";

Values povray_debug(const std::string& text, const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("vermeer-" + name + "-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "scene.pov") << text;
  const std::string command =
      "cd '" + dir.string() + "' && povray +Iscene.pov -D -F +W8 +H8 +GDdebug.txt +GR- +GS- +GW- > /dev/null 2>&1";
  if (std::system(command.c_str()) != 0) return {};
  std::ifstream in(dir / "debug.txt");
  std::stringstream out;
  out << in.rdbuf();
  fs::remove_all(dir);
  return parse(out.str());
}

TEST(ParseTimeNoise, PatternPigmentAndGenerator3ValuesMatchPovRay) {
  if (std::system("command -v povray > /dev/null 2>&1") != 0) GTEST_SKIP() << "povray is not installed";
  const Values theirs = povray_debug(kValuesScene, "parse-values");
  ASSERT_EQ(theirs.size(), 8u * 13u);
  static const cli::KernelGeometryQueries renderer(registry());
  LoadOptions o;
  o.plugins = &registry().catalog();
  o.geometry = &renderer;
  o.library_paths.push_back(default_library_path());
  std::string ours_text;
  o.console = [&](const std::string& s) { ours_text += s; };
  const LoadResult r = load_scene_text(kValuesScene, "values.pov", o);
  ASSERT_TRUE(r.ok()) << (r.diagnostics.empty() ? "" : r.diagnostics.front().message);
  const Values ours = parse(ours_text);
  ASSERT_EQ(ours.size(), theirs.size()) << ours_text;
  bool above_one = false;
  for (const auto& [label, expected] : theirs) {
    const auto it = ours.find(label);
    ASSERT_NE(it, ours.end()) << label;
    ASSERT_EQ(it->second.size(), expected.size()) << label;
    // POV-Ray's colours are single precision (a pigment's components;
    // printed with 9 decimals: POV-Ray's console wraps lines at 80
    // columns); the rest agree to the digits printed.
    const bool colour = label.rfind("colour", 0) == 0 || label.rfind("arithmetic", 0) == 0 ||
                        label.rfind("components", 0) == 0;
    for (std::size_t i = 0; i < expected.size(); ++i) {
      EXPECT_NEAR(it->second[i], expected[i], colour ? 5e-7 : 2e-12) << label << " component " << i;
      above_one = above_one || (!colour && expected[i] > 1.0);
    }
  }
  EXPECT_TRUE(above_one) << "the scene should reach pattern values above 1";
}

TEST(ParseTimeNoise, PigmentFunctionsNeedTheRenderer) {
  LoadOptions o;
  o.plugins = &registry().catalog();
  const LoadResult r = load_scene_text("#declare P = function { pigment { rgb 1 } }\n#declare C = P(1, 2, 3);\n",
                                       "pigment.pov", o);
  ASSERT_FALSE(r.ok());
  ASSERT_FALSE(r.diagnostics.empty());
  EXPECT_NE(r.diagnostics.back().message.find("needs the renderer's pigments"), std::string::npos)
      << r.diagnostics.back().message;
  EXPECT_EQ(r.diagnostics.back().where.line, 2);
}

TEST(ParseTimeNoise, PatternFunctionsNeedTheRenderer) {
  // Without the renderer's pigments a pattern function cannot run while
  // parsing: a clear error at the call, not a wrong value.
  LoadOptions o;
  o.plugins = &registry().catalog();
  const LoadResult r = load_scene_text("#declare B = function { pattern { bozo } }\n#declare V = B(1, 2, 3);\n",
                                       "pattern.pov", o);
  ASSERT_FALSE(r.ok());
  ASSERT_FALSE(r.diagnostics.empty());
  EXPECT_NE(r.diagnostics.back().message.find("needs the renderer's pigments"), std::string::npos)
      << r.diagnostics.back().message;
  EXPECT_EQ(r.diagnostics.back().where.line, 2);
}

}  // namespace
}  // namespace vermeer::lang::test
