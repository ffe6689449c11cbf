#include "keywords.hpp"

namespace vermeer::lang {
namespace {

// Words that start blocks or keyword items. Objects that no plugin provides
// yet are listed too, so that `cylinder { ... }` parses and the evaluator can
// say that it is not supported instead of "undeclared identifier".
constexpr const char* kStatementWords[] = {
    // scene statements and CSG
    "camera", "light_source", "object", "union", "merge", "intersection", "difference",
    "background", "global_settings", "fog", "media", "sky_sphere", "rainbow", "photons",
    "radiosity", "light_group", "declare_object",
    // object modifiers
    "translate", "rotate", "scale", "matrix", "transform", "inverse", "no_shadow", "no_image",
    "no_reflection", "no_radiosity", "double_illuminate", "hollow", "bounded_by", "clipped_by",
    "material", "interior", "interior_texture", "open", "sturm", "split_union", "cutaway_textures",
    // textures
    "pigment", "finish", "texture", "normal", "ambient", "diffuse", "brilliance", "phong",
    "phong_size", "specular", "roughness", "reflection", "emission", "metallic", "irid",
    "crand", "conserve_energy", "fresnel", "falloff", "exponent", "subsurface", "thickness",
    "albedo", "reflection_exponent", "refraction",
    "turbulence", "octaves", "omega", "lambda", "frequency", "phase", "warp", "quick_color",
    "quick_colour", "color_map", "colour_map", "pigment_map", "normal_map", "texture_map",
    "slope_map", "material_map", "image_map", "bump_map", "uv_mapping", "noise_generator",
    "checker", "hexagon", "brick", "gradient", "agate", "bozo", "granite", "leopard", "marble",
    "onion", "spotted", "wood", "radial", "bumps", "dents", "ripples", "waves", "wrinkles",
    "crackle", "cells", "spiral1", "spiral2", "average", "boxed", "cylindrical", "spherical",
    "planar", "mandel", "julia", "facets", "granite", "quilted", "ramp_wave", "triangle_wave",
    "sine_wave", "scallop_wave", "cubic_wave", "poly_wave", "bump_size", "use_color",
    "use_colour", "use_index", "pattern", "function", "pigment_pattern", "image_pattern",
    "mortar", "brick_size", "control0", "control1", "agate_turb", "square", "triangular",
    // interior
    "ior", "dispersion", "dispersion_samples", "caustics", "fade_distance", "fade_power",
    "fade_color", "fade_colour",
    // global settings
    "assumed_gamma", "max_trace_level", "adc_bailout", "ambient_light", "max_intersections",
    "number_of_waves", "charset", "hf_gray_16", "irid_wavelength", "mm_per_unit",
    "subsurface",
    // camera (types other than the plugins' may still be written)
    "orthographic", "fisheye", "ultra_wide_angle", "omnimax", "panoramic", "location",
    "look_at", "right", "up", "direction", "angle", "sky", "focal_point", "aperture",
    "blur_samples", "confidence", "variance",
    // lights
    "spotlight", "cylinder", "area_light", "shadowless", "point_at", "radius", "tightness",
    "looks_like", "projected_through", "parallel", "circular", "orient", "adaptive", "jitter",
    "area_illumination", "media_interaction", "media_attenuation",
    // shapes no plugin may provide yet
    "sphere", "box", "plane", "cone", "torus", "disc", "blob", "mesh", "mesh2", "polygon",
    "prism", "lathe", "sor", "superellipsoid", "height_field", "julia_fractal", "text",
    "isosurface", "parametric", "triangle", "smooth_triangle", "bicubic_patch", "quadric",
    "quartic", "poly", "cubic", "ovus", "lemon", "sphere_sweep", "threshold", "strength",
    // media, photons, radiosity contents
    "absorption", "scattering", "density", "samples", "method", "intervals", "target",
    "collect", "pass_through", "spacing", "count", "gather", "pretrace_start", "pretrace_end",
    "brightness", "error_bound", "recursion_limit", "distance", "emission",
};

constexpr const char* kConstantWords[] = {
    "x", "y", "z", "t", "u", "v", "pi", "true", "false", "yes", "no", "on", "off", "clock",
    "clock_delta", "clock_on", "initial_clock", "final_clock", "initial_frame", "final_frame",
    "frame_number", "image_width", "image_height", "version",
};

constexpr const char* kFunctionWords[] = {
    "abs", "acos", "acosh", "asc", "asin", "asinh", "atan", "atan2", "atanh", "ceil", "chr",
    "concat", "cos", "cosh", "defined", "degrees", "div", "exp", "file_exists", "floor", "int",
    "ln", "log", "max", "min", "mod", "pow", "radians", "rand", "seed", "select", "sin", "sinh",
    "sqrt", "str", "strcmp", "strlen", "strlwr", "strupr", "substr", "tan", "tanh", "val",
    "vaxis_rotate", "vcross", "vdot", "vlength", "vnormalize", "vrotate", "vstr",
};

}  // namespace

KeywordTable::KeywordTable(const PluginCatalog* plugins) {
  for (const char* w : kConstantWords) add(w, WordKind::Constant);
  for (const char* w : kFunctionWords) add(w, WordKind::Function);
  for (const char* w : {"color", "colour"}) add(w, WordKind::ColorWord);
  for (const char* w : {"rgb", "rgbf", "rgbt", "rgbft", "srgb", "srgbf", "srgbt", "srgbft"})
    add(w, WordKind::ColorPrefix);
  for (const char* w : {"red", "green", "blue", "filter", "transmit"}) add(w, WordKind::ColorComponent);
  for (const char* w : kStatementWords) add(w, WordKind::Statement);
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
