// functions.inc's internal functions against POV-Ray 3.7 itself: a scene
// prints every one (but the noise functions parse_time_noise_test covers)
// at nine points, with one or more sets of extra parameters that take the
// functions' branches (a 2-D curve revolved or not, each cross section
// type, the origin's special case), through #debug; POV-Ray's output
// (the `povray` binary, +GD to a file) and ours must agree to the digits
// printed. Skipped when POV-Ray is not installed.

#include <vermeer/functions_inc.hpp>
#include <vermeer/kernel/plugin_registry.hpp>
#include <vermeer/lang/load.hpp>

#include <gtest/gtest.h>

#include <cmath>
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

struct Case {
  const char* name;
  std::vector<const char*> parameter_sets;  ///< the extra parameters, comma-separated; "" for none
};

// One row per function; the sets take each branch the formula has.
const std::vector<Case>& cases() {
  static const std::vector<Case> c = {
      {"f_algbr_cyl1", {"1, 5, 0, 0, 0", "0.8, 3, 1, 0.5, 30", "1.2, 10, 1, 0.2, 0"}},
      {"f_algbr_cyl2", {"1, 5, 0, 0, 0", "0.8, 3, 1, 0.5, 30"}},
      {"f_algbr_cyl3", {"1, 5, 0, 0, 0", "0.8, 3, 1, 0.5, 30"}},
      {"f_algbr_cyl4", {"1, 5, 0, 0, 0", "0.8, 3, 1, 0.5, 30"}},
      {"f_bicorn", {"1, 1", "0.5, 1.7"}},
      {"f_bifolia", {"1, 3", "2, 1.5"}},
      {"f_blob", {"1, 1, 0.8, 1.5, 1.2", "0.6, 2, 1.5, 0.7, 0.4"}},
      {"f_blob2", {"1, 1, 1, 0.5", "2, 0.7, 1.3, 0"}},
      {"f_boy_surface", {"1, 0.5", "0.2, 1.3"}},
      {"f_comma", {"1", "2.3"}},
      {"f_cross_ellipsoids", {"0.1, 1, 1, 0.5", "2, 0.6, 1.3, 0.1"}},
      {"f_crossed_trough", {"1", "0.35"}},
      {"f_cubic_saddle", {"1", "0.35"}},
      {"f_cushion", {"1", "0.35"}},
      {"f_devils_curve", {"1", "0.35"}},
      {"f_devils_curve_2d", {"1, 0.6, 0.5, 0, 0, 0", "0.7, 1.2, 0.8, 1, 0.3, 25"}},
      {"f_dupin_cyclid", {"1, 1, 0.3, 0.2, 0.1, 1.5", "0.5, 2, 0.6, 0.5, 0.3, 0.8"}},
      {"f_ellipsoid", {"1, 2, 3"}},
      {"f_enneper", {"1", "0.35"}},
      {"f_flange_cover", {"0.1, 1, 1.5, 0.3"}},
      {"f_folium_surface", {"1, 1, 1", "0.4, 0.6, 2"}},
      {"f_folium_surface_2d", {"1, 1, 1, 0, 0, 0", "0.5, 0.6, 2, 1, 0.4, 40"}},
      {"f_glob", {"1", "0.35"}},
      {"f_heart", {"1", "0.35"}},
      {"f_helical_torus", {"1, 3, 1, 0.2, 0.3, 0.2, 1, 2, 0.5, 0.1", "2, 5, 0, 0.5, 0.1, 0.4, 0.7, 3, 1, 0"}},
      {"f_helix1", {"2, 3, 0.2, 1, 1, 1, 0", "3, 2, 0.3, 1.2, 1.5, 0.5, 45", "1, 4, 0.1, 0.8, 1, 0, 0",
                    "2, 3, 0.2, 1, 1, 2, 0"}},
      {"f_helix2", {"0, 3, 0.5, 0.3, 0, 1, 0", "0, 2, 0.6, 0.2, 0, 0.5, 0", "0, 2, 0.6, 0.2, 0, 0, 0"}},
      {"f_hex_x", {"0"}},
      {"f_hex_y", {"0"}},
      {"f_hunt_surface", {"1", "0.35"}},
      {"f_hyperbolic_torus", {"1, 0.6, 0.4"}},
      {"f_isect_ellipsoids", {"0.1, 1, 1.2, 0.4"}},
      {"f_kampyle_of_eudoxus", {"1, 0.2, 1.5"}},
      {"f_kampyle_of_eudoxus_2d", {"1, 0.2, 1.5, 0, 0, 0", "1, 0.2, 1.5, 1, 0.3, 20"}},
      {"f_klein_bottle", {"1", "0.35"}},
      {"f_kummer_surface_v1", {"1", "0.35"}},
      {"f_kummer_surface_v2", {"1, -0.8, -1, 0.5"}},
      {"f_lemniscate_of_gerono", {"1", "0.35"}},
      {"f_lemniscate_of_gerono_2d", {"1, 1, 0.5, 0, 0, 0", "1, 1, 0.5, 1, 0.5, 10"}},
      {"f_mesh1", {"1, 1, 1, 0.2, 1", "0.7, 1.3, 2, 0.4, 1.5"}},
      {"f_mitre", {"1", "0.35"}},
      {"f_nodal_cubic", {"1", "0.35"}},
      {"f_odd", {"1", "0.35"}},
      {"f_ovals_of_cassini", {"1, 0.6, 0.2, 2"}},
      {"f_paraboloid", {"1", "0.35"}},
      {"f_parabolic_torus", {"1, 0.8, 0.3"}},
      {"f_ph", {""}},
      {"f_pillow", {"1", "0.35"}},
      {"f_piriform", {"1", "0.35"}},
      {"f_piriform_2d", {"1, 1, 1, 1, 0, 0, 0", "0.7, 0.5, 1.2, 0.8, 1, 0.2, 15"}},
      {"f_poly4", {"0.5, 0.2, -0.3, 0.1, -0.05", "-6, 0, 0, 0, 0"}},
      {"f_polytubes", {"4, 0.5, 0.1, -0.2, 0, 0.05", "3, 1, 0, 0, 0, 0"}},
      {"f_quantum", {"0"}},
      {"f_quartic_paraboloid", {"1", "0.35"}},
      {"f_quartic_saddle", {"1", "0.35"}},
      {"f_quartic_cylinder", {"1, 0.7, 0.4"}},
      {"f_r", {""}},
      {"f_ridge", {"2, 4.5, 0.5, 0.6, 0.3, 2", "2.2, 3, 0.6, 0.2, 0.7, 1", "1.9, 2, 0.5, 0.5, 0.5, 3"}},
      {"f_rounded_box", {"0.2, 1, 0.8, 0.6"}},
      {"f_sphere", {"1.1"}},
      {"f_spikes", {"0.1, 2, 1, 1, 2"}},
      {"f_spikes_2d", {"1, 3, 2, 0.5"}},
      {"f_spiral", {"0.3, 0.1, 2, 0, 0, 1", "0.4, 0.15, 1.5, 0, 0, 0", "0.4, 0.15, 1.5, 0, 0, 0.5"}},
      {"f_steiners_roman", {"1", "0.35"}},
      {"f_strophoid", {"1, 0.5, 0.7, 1.2"}},
      {"f_strophoid_2d", {"1, 0.5, 0.7, 1.2, 0, 0, 0", "1, 0.5, 0.7, 1.2, 1, 0.3, 30"}},
      {"f_superellipsoid", {"0.5, 0.8", "1, 1"}},
      {"f_th", {""}},
      {"f_torus", {"1, 0.3"}},
      {"f_torus2", {"1, 1, 0.3"}},
      {"f_torus_gumdrop", {"1", "0.35"}},
      {"f_umbrella", {"1", "0.35"}},
      {"f_witch_of_agnesi", {"1, 0.4"}},
      {"f_witch_of_agnesi_2d", {"1, 0.5, 0.4, 0, 0, 0", "1, 0.5, 0.4, 1, 0.2, 60"}},
  };
  return c;
}

// Eight points spread over [-1.3, 1.3]^3, off the axes and lattice
// planes, and one on the y axis (the x == z == 0 special cases).
std::string scene_text() {
  std::string s = R"(#version 3.7;
global_settings { assumed_gamma 1 }
#include "functions.inc"
#declare Points = array[9];
#for (K, 0, 7)
  #declare Points[K] = <K * 0.37 - 1.3 + 0.0123, K * 0.29 - 0.9 + 0.0071, -K * 0.31 + 1.1 + 0.0031>;
#end
#declare Points[8] = <0, 0.4, 0>;
)";
  for (const Case& c : cases()) {
    for (std::size_t set = 0; set < c.parameter_sets.size(); ++set) {
      const std::string extra = *c.parameter_sets[set] ? std::string(", ") + c.parameter_sets[set] : "";
      s += "#for (K, 0, 8)\n  #declare P = Points[K];\n  #debug concat(\"" + std::string(c.name) + "_" +
           std::to_string(set) + "_\", str(K, 0, 0), \" \", str(" + c.name + "(P.x, P.y, P.z" + extra +
           "), 0, 12), \"\\n\")\n#end\n";
    }
  }
  return s + "camera { location -5*z look_at 0 }\n";
}

using Values = std::map<std::string, double>;

Values parse(const std::string& text) {
  Values out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string label;
    double v;
    if (fields >> label >> v) out[label] = v;
  }
  return out;
}

std::size_t expected_lines() {
  std::size_t n = 0;
  for (const Case& c : cases()) n += 9 * c.parameter_sets.size();
  return n;
}

TEST(InternalFunctions, EveryOneFunctionsIncDeclaresIsTested) {
  // The table covers every internal function but the noise ones
  // (parse_time_noise_test) and f_pattern (77, not declared).
  std::map<std::string, int> tested;
  for (const Case& c : cases()) tested[c.name] = 1;
  int provided = 0;
  for (int n = 0; n < functions_inc::kInternalFunctionCount; ++n) {
    const auto& f = functions_inc::kInternalFunctions[static_cast<std::size_t>(n)];
    if (f.arity == 0) continue;
    ++provided;
    const bool noise = f.name == "f_hetero_mf" || f.name == "f_ridged_mf" || f.name == "f_noise3d" ||
                       f.name == "f_noise_generator";
    EXPECT_TRUE(noise || tested.count(std::string(f.name))) << f.name;
  }
  EXPECT_EQ(provided, 78);
}

TEST(InternalFunctions, MatchPovRay) {
  if (std::system("command -v povray > /dev/null 2>&1") != 0) GTEST_SKIP() << "povray is not installed";
  const fs::path dir = fs::temp_directory_path() / ("vermeer-internal-functions-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string text = scene_text();
  std::ofstream(dir / "internal.pov") << text;
  // POV-Ray writes its streams only beside the image (here, its folder).
  const std::string command = "cd '" + dir.string() +
                              "' && povray +Iinternal.pov -D -F +W8 +H8 +GDdebug.txt +GR- +GS- +GW- > /dev/null 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  std::ifstream in(dir / "debug.txt");
  std::stringstream theirs_text;
  theirs_text << in.rdbuf();
  const Values theirs = parse(theirs_text.str());
  ASSERT_EQ(theirs.size(), expected_lines()) << theirs_text.str();

  PluginRegistry registry;
  registry.load_directory(VERMEER_PLUGIN_BUILD_DIR);
  LoadOptions o;
  o.plugins = &registry.catalog();
  o.library_paths.push_back(default_library_path());
  std::string ours_text;
  o.console = [&](const std::string& s) { ours_text += s; };
  const LoadResult r = load_scene(dir / "internal.pov", o);
  ASSERT_TRUE(r.ok()) << (r.diagnostics.empty() ? "" : r.diagnostics.front().message);
  const Values ours = parse(ours_text);
  ASSERT_EQ(ours.size(), theirs.size()) << ours_text;
  for (const auto& [label, expected] : theirs) {
    const auto it = ours.find(label);
    ASSERT_NE(it, ours.end()) << label;
    // Both print 12 decimals of the same double arithmetic: at most the
    // last printed digit may round the other way.
    EXPECT_NEAR(it->second, expected, 2e-12 + 1e-13 * std::abs(expected)) << label;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace vermeer::lang::test
