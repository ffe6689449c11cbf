#include "keywords.hpp"

#include <set>
#include <sstream>

namespace vermeer::lang {
namespace {

/// Every statement word of POV-Ray 3.7's reserved word list (its parser's
/// reswords.cpp), less the expression and directive words listed below.
constexpr const char* kStatementWords[] = {
    "aa_level", "aa_threshold", "absorption", "accuracy", "adaptive", "adc_bailout", "agate", "agate_turb", "albedo",
    "all", "all_intersections", "alpha", "altitude", "always_sample", "ambient", "ambient_light", "angle", "anisotropy",
    "aoi", "aperture", "arc_angle", "area_illumination", "area_light", "ascii", "assumed_gamma", "autostop", "average",
    "b_spline", "background", "bezier_spline", "bicubic_patch", "black_hole", "blob", "blur_samples", "bmp", "bokeh",
    "bounded_by", "box", "boxed", "bozo", "brick", "brick_size", "brightness", "brilliance", "bump_map",
    "bump_size", "bumps", "camera", "caustics", "cells", "charset", "checker", "circular", "clipped_by",
    "collect", "color_map", "colour_map", "component", "composite", "cone", "confidence", "conic_sweep", "conserve_energy",
    "contained_by", "control0", "control1", "coords", "count", "crackle", "crand", "cube", "cubic",
    "cubic_spline", "cubic_wave", "cutaway_textures", "cylinder", "cylindrical", "density", "density_file", "density_map", "dents",
    "deprecated", "df3", "difference", "diffuse", "direction", "disc", "dispersion", "dispersion_samples", "dist_exp",
    "distance", "distance_maximum", "double_illuminate", "dtag", "eccentricity", "emission", "error_bound", "evaluate", "expand_thresholds",
    "exponent", "exr", "exterior", "extinction", "face_indices", "facets", "fade_color", "fade_colour", "fade_distance",
    "fade_power", "falloff", "falloff_angle", "finish", "fisheye", "flatness", "flip", "focal_point", "fog",
    "fog_alt", "fog_offset", "fog_type", "form", "frequency", "fresnel", "function", "gamma", "gather",
    "gif", "global", "global_lights", "global_settings", "gradient", "granite", "gray", "gray_threshold", "hdr",
    "height_field", "hexagon", "hf_gray_16", "hierarchy", "hollow", "hypercomplex", "iff", "image_map", "image_pattern",
    "importance", "inside_vector", "interior", "interior_texture", "interpolate", "intersection", "intervals", "inverse", "ior",
    "irid", "irid_wavelength", "isosurface", "jitter", "jpeg", "julia", "julia_fractal", "lambda", "lathe",
    "leopard", "light_group", "light_source", "linear_spline", "linear_sweep", "load_file", "location", "look_at", "looks_like",
    "low_error_factor", "magnet", "major_radius", "mandel", "map_type", "marble", "material", "material_map", "matrix",
    "max_gradient", "max_intersections", "max_iteration", "max_sample", "max_trace", "max_trace_level", "maximum_reuse", "media", "media_attenuation",
    "media_interaction", "merge", "mesh", "mesh2", "mesh_camera", "metallic", "method", "metric", "minimum_reuse",
    "mm_per_unit", "mortar", "natural_spline", "nearest_count", "no_bump_scale", "no_image", "no_radiosity", "no_reflection", "no_shadow",
    "noise_generator", "normal", "normal_indices", "normal_map", "normal_vectors", "number_of_sides", "number_of_tiles", "number_of_waves", "object",
    "octaves", "offset", "omega", "omnimax", "once", "onion", "open", "orient", "orientation",
    "orthographic", "ovus", "panoramic", "parallel", "parametric", "pass_through", "pattern", "pavement", "perspective",
    "pgm", "phase", "phong", "phong_size", "photons", "pigment", "pigment_map", "pigment_pattern", "planar",
    "plane", "png", "point_at", "poly", "poly_wave", "polygon", "polynomial", "pot", "ppm",
    "precision", "precompute", "premultiplied", "pretrace_end", "pretrace_start", "prism", "projected_through", "pwr", "quadratic_spline",
    "quadric", "quartic", "quaternion", "quick_color", "quick_colour", "quilted", "radial", "radiosity", "radius",
    "rainbow", "ramp_wave", "ratio", "reciprocal", "recursion_limit", "reflection", "reflection_exponent", "refraction", "render",
    "repeat", "right", "ripples", "rotate", "roughness", "samples", "save_file", "scale", "scallop_wave",
    "scattering", "shadowless", "sine_wave", "sint16be", "sint16le", "sint32be", "sint32le", "sint8", "size",
    "sky", "sky_sphere", "slice", "slope", "slope_map", "smooth", "smooth_triangle", "solid", "sor",
    "spacing", "specular", "sphere", "sphere_sweep", "spherical", "spiral1", "spiral2", "spline", "split_union",
    "spotlight", "spotted", "square", "statistics", "steps", "strength", "sturm", "subsurface", "superellipsoid",
    "sys", "target", "text", "texture", "texture_list", "texture_map", "tga", "thickness", "threshold",
    "tiff", "tightness", "tile2", "tiles", "tiling", "tolerance", "toroidal", "torus", "transform",
    "translate", "translucency", "triangle", "triangle_wave", "triangular", "ttf", "turb_depth", "turbulence", "type",
    "u_steps", "uint16be", "uint16le", "uint8", "ultra_wide_angle", "union", "up", "use_alpha", "use_color",
    "use_colour", "use_index", "utf8", "uv_indices", "uv_mapping", "uv_vectors", "v_steps", "variance", "vertex_vectors",
    "warp", "water_level", "waves", "width", "wood", "wrinkles", "xyz",
};

struct Group {
  const char* name;
  WordKind kind;
  KeywordStatus status;
  const char* note;
  const char* words;  ///< space-separated
};

// The sections of docs/language.md. A statement word in no group is listed
// under "Other keywords" as parsed only.
constexpr Group kGroups[] = {
    {"Directives", WordKind::Directive, KeywordStatus::Works, "",
     "declare local undef include if ifdef ifndef elseif else end switch case range break while for macro "
     "debug warning error"},
    {"Directives", WordKind::Statement, KeywordStatus::Works, "also written without '#' (older scenes)", "default"},
    {"Directives", WordKind::Directive, KeywordStatus::Works,
     "files only in the scene's folder or the output folder",
     "fopen fclose read write append"},
    {"Constants", WordKind::Constant, KeywordStatus::Works, "",
     "x y z t u v pi true false yes no on off clock clock_delta clock_on initial_clock final_clock "
     "initial_frame final_frame frame_number image_width image_height version now"},
    {"Functions", WordKind::Function, KeywordStatus::Works, "",
     "abs acos acosh asc asin asinh atan atan2 atanh bitwise_and bitwise_or bitwise_xor ceil chr concat cos "
     "cosh datetime defined degrees dimension_size dimensions div exp file_exists floor int ln log max min mod "
     "pow prod radians rand seed select sin sinh sqr sqrt str strcmp strlen strlwr strupr substr sum tan tanh "
     "val vaxis_rotate vcross vdot vlength vnormalize vrotate vstr vturbulence"},
    {"Functions", WordKind::Function, KeywordStatus::Partial,
     "needs the renderer's geometry: an error without it (vermeer check and render provide it)",
     "trace inside min_extent max_extent"},
    {"Functions", WordKind::Function, KeywordStatus::Works,
     "functions.inc's internal functions, all 78 it declares (internal(0) f_algbr_cyl1 to internal(78) "
     "f_noise_generator; 77, POV-Ray's own f_pattern, is not declared), evaluate while parsing and while rendering",
     "internal"},
    {"Colours", WordKind::ColorWord, KeywordStatus::Works, "", "color colour"},
    {"Colours", WordKind::ColorPrefix, KeywordStatus::Works, "", "rgb rgbf rgbt rgbft srgb srgbf srgbt srgbft"},
    {"Colours", WordKind::ColorComponent, KeywordStatus::Works, "", "red green blue filter transmit sred sgreen sblue"},
    {"Values", WordKind::Array, KeywordStatus::Works, "multi-dimensional, with initialisers", "array"},
    {"Values", WordKind::Statement, KeywordStatus::Works, "user functions evaluate while parsing; patterns and isosurfaces receive them as values",
     "function"},
    {"Values", WordKind::Statement, KeywordStatus::Works,
     "`function { pattern { ... } }`: the pattern's value, drawn by the renderer's patterns while rendering and "
     "while parsing (there it needs the renderer's pigments, which vermeer check and render provide)",
     "pattern"},
    {"Values", WordKind::Statement, KeywordStatus::Works, "", "spline linear_spline quadratic_spline cubic_spline natural_spline"},
    {"Values", WordKind::Statement, KeywordStatus::ParsedOnly, "", "b_spline bezier_spline"},
    {"Transformations", WordKind::Statement, KeywordStatus::Works, "",
     "translate rotate scale matrix transform inverse"},
    {"Objects", WordKind::Statement, KeywordStatus::Works, "", "object"},
    {"Objects", WordKind::Statement, KeywordStatus::Partial, "rendered as the flattened list of its children",
     "union merge"},
    {"Objects", WordKind::Statement, KeywordStatus::ParsedOnly, "",
     "intersection difference bicubic_patch blob box cone cubic cylinder disc height_field isosurface "
     "julia_fractal lathe mesh mesh2 ovus parametric plane poly polygon polynomial prism quadric quartic "
     "smooth_triangle sor sphere sphere_sweep superellipsoid text torus triangle"},
    {"Object modifiers", WordKind::Statement, KeywordStatus::Works, "", "no_shadow hollow"},
    {"Object modifiers", WordKind::Statement, KeywordStatus::Works,
     "the texture of the surface's inner side (where the ray meets it from inside), inherited by CSG children",
     "interior_texture"},
    {"Object modifiers", WordKind::Statement, KeywordStatus::ParsedOnly, "",
     "bounded_by clipped_by no_image no_reflection no_radiosity double_illuminate "
     "cutaway_textures split_union sturm open"},
    {"Textures", WordKind::Statement, KeywordStatus::Partial,
     "colours and the patterns listed under Patterns; layered textures, texture_map and checker/hexagon/brick "
     "texture lists (a patterned texture in a layered one is an error, as in POV-Ray)",
     "pigment texture"},
    {"Textures", WordKind::Statement, KeywordStatus::Works, "POV-Ray's normal patterns and slopes",
     "normal bump_size slope_map normal_map accuracy no_bump_scale texture_map material"},
    {"Textures", WordKind::Statement, KeywordStatus::Works,
     "bump_map (an image's grey, or with use_index its palette index, as heights); uv_mapping of normals; "
     "pigment_pattern; magnet 1 and 2 and fractal exponents 2 to 33",
     "bump_map use_index use_color use_colour pigment_pattern magnet exponent"},
    {"Scene", WordKind::Statement, KeywordStatus::Works,
     "light_source's looks_like (casts no shadow, moves with the light) and projected_through",
     "looks_like projected_through"},
    {"Patterns", WordKind::Statement, KeywordStatus::Works, "",
     "checker gradient hexagon brick radial onion spherical cylindrical planar boxed leopard quilted bozo spotted "
     "granite marble wood agate bumps dents ripples waves wrinkles crackle cells spiral1 spiral2 mandel julia average"},
    {"Patterns", WordKind::Statement, KeywordStatus::Works,
     "crackle's form, metric, offset, solid; fractals' exterior and interior; image_map (PNG, JPEG, TGA, EXR, ...: "
     "map_type 0, 1, 2, 5, interpolate, once, filter all, transmit all, gamma); uv_mapping of pigments (sphere, box, "
     "torus, mesh2 uv_vectors); warp (turbulence, repeat, black_hole, cylindrical, spherical, toroidal, planar, cubic); "
     "pigment_map and the pigment list form",
     "form metric solid exterior image_map map_type interpolate once uv_mapping warp black_hole toroidal dist_exp "
     "major_radius pigment_map"},
    {"Scene", WordKind::Statement, KeywordStatus::Works, "pigments layered over the background", "sky_sphere"},
    {"Patterns", WordKind::Statement, KeywordStatus::Works,
     "in global_settings (1, 2 or 3) and in a pattern (0 for the scene's): POV-Ray's original noise, its "
     "range-corrected one and its Perlin-style solid noise, bit for bit",
     "noise_generator"},
    {"Patterns", WordKind::Statement, KeywordStatus::Works,
     "slope <direction> and slope { [point_at] <direction>, low, high altitude <direction>, low, high }: the "
     "shading normal's angle (after the layer's normal), mixed with the height",
     "slope altitude"},
    {"Textures", WordKind::Statement, KeywordStatus::Works,
     "interior dispersion by spectral sampling: each refracted ray split into dispersion_samples bands of the "
     "visible spectrum, each with its own ior (POV-Ray 3.7's bands and hues)",
     "dispersion dispersion_samples"},
    {"Textures", WordKind::Statement, KeywordStatus::Works, "",
     "finish ambient diffuse brilliance phong phong_size specular roughness reflection emission"},
    {"Textures", WordKind::Statement, KeywordStatus::ParsedOnly, "",
     "interior media fog photons radiosity light_group color_map colour_map "
     "density density_map"},
    {"Scene", WordKind::Statement, KeywordStatus::Works,
     "rainbow: angle, width, distance, jitter (a hash of the direction, not POV-Ray's random numbers), "
     "direction, up, arc_angle, falloff_angle, colour_map; declared rainbows",
     "rainbow arc_angle falloff_angle"},
    {"Textures", WordKind::Statement, KeywordStatus::Works,
     "material_map: an image's palette index (or red times 255) picks one of the textures listed; once, "
     "interpolate, map_type, repeat, offset",
     "material_map"},
    {"Scene", WordKind::Statement, KeywordStatus::Works, "", "camera light_source background"},
    {"Scene", WordKind::Statement, KeywordStatus::Partial, "assumed_gamma, max_trace_level, adc_bailout, ambient_light",
     "global_settings"},
    {"Scene", WordKind::Statement, KeywordStatus::Works, "",
     "assumed_gamma max_trace_level adc_bailout ambient_light location look_at right up direction angle sky "
     "perspective"},
    {"Scene", WordKind::Statement, KeywordStatus::Works, "focal blur of the perspective camera",
     "aperture focal_point blur_samples confidence variance"},
    {"Vermeer extensions", WordKind::Statement, KeywordStatus::Works,
     "not in POV-Ray 3.7; object modifier `motion { translate <v> rotate <deg> scale <f> }`: the extra transform "
     "reached at time 1, each step growing linearly from time 0 (docs/user-guide.md, \"Motion blur\")",
     "motion"},
    {"Vermeer extensions", WordKind::Statement, KeywordStatus::Works,
     "not in POV-Ray 3.7; camera `shutter <open, close>`, 0 <= open <= close <= 1, default <0, 1>: the times "
     "the image sees", "shutter"},
    {"Vermeer extensions", WordKind::Statement, KeywordStatus::Works,
     "not in POV-Ray 3.7; glossy reflection and refraction: `reflection { C blur B samples N }`, "
     "`interior { ior I blur B samples N }`, B from 0 (sharp) to 1, N rays (default 8) at the first glossy "
     "surface (docs/user-guide.md, \"Glossy reflection and refraction\")", "blur"},
    {"Patterns", WordKind::Statement, KeywordStatus::Partial,
     "tiling 1 to 24 as POV-Ray draws them, as a pigment, normal or texture pattern; the Penrose tilings 25 to 27 "
     "are not rendered yet",
     "tiling"},
    {"Patterns", WordKind::Statement, KeywordStatus::Works, "in global_settings: the wave sources of ripples and waves",
     "number_of_waves"},
    {"Scene", WordKind::Statement, KeywordStatus::Works,
     "area light: each grid point lights the surface from its own direction, with its own fading",
     "area_illumination"},
};

std::vector<std::string> split(const char* words) {
  std::istringstream in(words);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

}  // namespace

const std::vector<KeywordInfo>& language_keywords() {
  static const std::vector<KeywordInfo> table = [] {
    std::vector<KeywordInfo> out;
    std::set<std::string> seen;
    for (const Group& g : kGroups)
      for (const auto& w : split(g.words))
        if (seen.insert(w).second) out.push_back({w, g.kind, g.status, g.name, g.note});
    for (const char* w : kStatementWords)
      if (seen.insert(w).second) out.push_back({w, WordKind::Statement, KeywordStatus::ParsedOnly, "Other keywords", ""});
    return out;
  }();
  return table;
}

KeywordTable::KeywordTable(const PluginCatalog* plugins) {
  for (const auto& k : language_keywords()) add(k.word, k.kind);
  if (plugins) {
    // A plugin's keyword and its named parameters become statement words
    // (DESIGN-NOTES 4). A name that is already an expression word (a
    // parameter called `color`) keeps its expression meaning.
    for (const auto& plugin : plugins->plugins) {
      add(plugin.keyword, WordKind::Statement);
      for (const auto& p : plugin.parameters)
        if (!p.positional) add(p.name, WordKind::Statement);
    }
  }
}

}  // namespace vermeer::lang
