#pragma once
// functions.inc's internal functions (POV-Ray 3.7, "Internal functions":
// `#declare f_heart = function { internal(23) }`), by number: their names,
// their operand counts (x, y, z and the extra parameters functions.inc
// documents) and one evaluator. Every function but f_pattern (77, which
// functions.inc does not declare) is provided. The formulas are POV-Ray's
// (fnintern.cpp); the families live in functions_inc/.

#include <vermeer/functions_inc/algebraic.hpp>
#include <vermeer/functions_inc/noise_functions.hpp>
#include <vermeer/functions_inc/shapes.hpp>

#include <array>
#include <string_view>

namespace vermeer::functions_inc {

struct InternalFunction {
  std::string_view name;  ///< functions.inc's identifier
  int arity = 0;          ///< operands: x, y, z and the extra parameters; 0 when not provided
};

inline constexpr int kInternalFunctionCount = 79;

/// By number, as functions.inc's internal(N) names them.
inline constexpr std::array<InternalFunction, kInternalFunctionCount> kInternalFunctions = {{
    {"f_algbr_cyl1", 8}, {"f_algbr_cyl2", 8}, {"f_algbr_cyl3", 8}, {"f_algbr_cyl4", 8},
    {"f_bicorn", 5}, {"f_bifolia", 5}, {"f_blob", 8}, {"f_blob2", 7},
    {"f_boy_surface", 5}, {"f_comma", 4}, {"f_cross_ellipsoids", 7}, {"f_crossed_trough", 4},
    {"f_cubic_saddle", 4}, {"f_cushion", 4}, {"f_devils_curve", 4}, {"f_devils_curve_2d", 9},
    {"f_dupin_cyclid", 9}, {"f_ellipsoid", 6}, {"f_enneper", 4}, {"f_flange_cover", 7},
    {"f_folium_surface", 6}, {"f_folium_surface_2d", 9}, {"f_glob", 4}, {"f_heart", 4},
    {"f_helical_torus", 13}, {"f_helix1", 10}, {"f_helix2", 10}, {"f_hex_x", 4},
    {"f_hex_y", 4}, {"f_hetero_mf", 9}, {"f_hunt_surface", 4}, {"f_hyperbolic_torus", 6},
    {"f_isect_ellipsoids", 7}, {"f_kampyle_of_eudoxus", 6}, {"f_kampyle_of_eudoxus_2d", 9}, {"f_klein_bottle", 4},
    {"f_kummer_surface_v1", 4}, {"f_kummer_surface_v2", 7}, {"f_lemniscate_of_gerono", 4},
    {"f_lemniscate_of_gerono_2d", 9}, {"f_mesh1", 8}, {"f_mitre", 4}, {"f_nodal_cubic", 4},
    {"f_odd", 4}, {"f_ovals_of_cassini", 7}, {"f_paraboloid", 4}, {"f_parabolic_torus", 6},
    {"f_ph", 3}, {"f_pillow", 4}, {"f_piriform", 4}, {"f_piriform_2d", 10},
    {"f_poly4", 8}, {"f_polytubes", 9}, {"f_quantum", 4}, {"f_quartic_paraboloid", 4},
    {"f_quartic_saddle", 4}, {"f_quartic_cylinder", 6}, {"f_r", 3}, {"f_ridge", 9},
    {"f_ridged_mf", 9}, {"f_rounded_box", 7}, {"f_sphere", 4}, {"f_spikes", 8},
    {"f_spikes_2d", 7}, {"f_spiral", 9}, {"f_steiners_roman", 4}, {"f_strophoid", 7},
    {"f_strophoid_2d", 10}, {"f_superellipsoid", 5}, {"f_th", 3}, {"f_torus", 5},
    {"f_torus2", 6}, {"f_torus_gumdrop", 4}, {"f_umbrella", 4}, {"f_witch_of_agnesi", 5},
    {"f_witch_of_agnesi_2d", 9}, {"f_noise3d", 3}, {"f_pattern", 0}, {"f_noise_generator", 4},
}};

/// The operand count of internal function `number`; 0 when not provided.
inline constexpr int arity(int number) noexcept {
  return number >= 0 && number < kInternalFunctionCount ? kInternalFunctions[static_cast<std::size_t>(number)].arity
                                                        : 0;
}

/// Internal function `number` at the arity(number) operands `a`;
/// `scene_generator` is the scene's noise generator (f_noise3d's).
inline double evaluate(int number, const double* a, int scene_generator) noexcept {
  switch (number) {
    case 0: return algbr_cyl1(a);
    case 1: return algbr_cyl2(a);
    case 2: return algbr_cyl3(a);
    case 3: return algbr_cyl4(a);
    case 4: return bicorn(a);
    case 5: return bifolia(a);
    case 6: return blob(a);
    case 7: return blob2(a);
    case 8: return boy_surface(a);
    case 9: return comma(a);
    case 10: return cross_ellipsoids(a);
    case 11: return crossed_trough(a);
    case 12: return cubic_saddle(a);
    case 13: return cushion(a);
    case 14: return devils_curve(a);
    case 15: return devils_curve_2d(a);
    case 16: return dupin_cyclid(a);
    case 17: return ellipsoid(a);
    case 18: return enneper(a);
    case 19: return flange_cover(a);
    case 20: return folium_surface(a);
    case 21: return folium_surface_2d(a);
    case 22: return glob(a);
    case 23: return heart(a);
    case 24: return helical_torus(a);
    case 25: return helix1(a);
    case 26: return helix2(a);
    case 27: return hex_x(a);
    case 28: return hex_y(a);
    case 29: return hetero_mf(a);
    case 30: return hunt_surface(a);
    case 31: return hyperbolic_torus(a);
    case 32: return isect_ellipsoids(a);
    case 33: return kampyle_of_eudoxus(a);
    case 34: return kampyle_of_eudoxus_2d(a);
    case 35: return klein_bottle(a);
    case 36: return kummer_surface_v1(a);
    case 37: return kummer_surface_v2(a);
    case 38: return lemniscate_of_gerono(a);
    case 39: return lemniscate_of_gerono_2d(a);
    case 40: return mesh1(a);
    case 41: return mitre(a);
    case 42: return nodal_cubic(a);
    case 43: return odd(a);
    case 44: return ovals_of_cassini(a);
    case 45: return paraboloid(a);
    case 46: return parabolic_torus(a);
    case 47: return ph(a);
    case 48: return pillow(a);
    case 49: return piriform(a);
    case 50: return piriform_2d(a);
    case 51: return poly4(a);
    case 52: return polytubes(a);
    case 53: return quantum(a);
    case 54: return quartic_paraboloid(a);
    case 55: return quartic_saddle(a);
    case 56: return quartic_cylinder(a);
    case 57: return r(a);
    case 58: return ridge(a);
    case 59: return ridged_mf(a);
    case 60: return rounded_box(a);
    case 61: return sphere(a);
    case 62: return spikes(a);
    case 63: return spikes_2d(a);
    case 64: return spiral(a);
    case 65: return steiners_roman(a);
    case 66: return strophoid(a);
    case 67: return strophoid_2d(a);
    case 68: return superellipsoid(a);
    case 69: return th(a);
    case 70: return torus(a);
    case 71: return torus2(a);
    case 72: return torus_gumdrop(a);
    case 73: return umbrella(a);
    case 74: return witch_of_agnesi(a);
    case 75: return witch_of_agnesi_2d(a);
    case 76: return noise3d(a, scene_generator);
    case 78: return noise_generator(a);
    default: return 0.0;
  }
}

}  // namespace vermeer::functions_inc
