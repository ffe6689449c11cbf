#pragma once
// Textures in the scene description: pigment, finish, texture.

#include <vermeer/color.hpp>
#include <vermeer/function.hpp>
#include <vermeer/math.hpp>
#include <vermeer/parameters.hpp>
#include <vermeer/source_location.hpp>

#include <string>
#include <vector>

namespace vermeer::description {

/// POV-Ray 3.7 pigment patterns ("Patterns"); Plain is a single colour.
enum class Pattern {
  Plain, Checker, Gradient, Hexagon, Brick, Radial, Onion, Spherical, Cylindrical, Planar, Boxed, Leopard, Quilted,
  // Noise patterns (POV-Ray's lattice noise)
  Bozo, Spotted, Granite, Marble, Wood, Agate,
  // Patterns with a normal of their own ("Normal": bumps, dents, ripples,
  // waves, wrinkles); as pigments they give a value like any other.
  Bumps, Dents, Ripples, Waves, Wrinkles,
  // Cell patterns ("Crackle", "Cells"): one random point or value per unit cube.
  Crackle, Cells,
  // Spirals about the z axis ("Spiral1", "Spiral2"), `arms` of them.
  Spiral1, Spiral2,
  // A user function of x, y, z ("Function as pattern").
  Function,
  // Fractals in the x-y plane ("Mandel", "Julia"): z -> z^n + c, or the
  // magnet maps ("Magnet") when `magnet` is set.
  Mandel, Julia,
  // "Average": the entries of the pigment, texture or normal map averaged,
  // each weighed by its value.
  Average,
  // A bitmap's colours ("Image Map"): the pigment's colour comes from the
  // image, not from a colour map.
  ImageMap,
  // The surface's slope ("Slope"): the angle of the shading normal to a
  // direction (or towards a point), optionally mixed with the altitude.
  Slope,
  // POV-Ray's periodic tilings of the x-z plane ("Tiling"): `tiling N`,
  // the tile's kind and how far inside it the point is.
  Tiling,
};

/// POV-Ray 3.7 "slope { [point_at] <direction> [, low, high] [altitude
/// <direction> [, low, high]] }" (also `slope <direction>`), as the
/// parser leaves it (Parse_Pattern's SLOPE_TOKEN): unit directions, each
/// part's low and high ends as an offset and a width (width 0: no
/// rescaling), and the two parts' weights, their lengths as written over
/// their sum.
struct SlopePattern {
  Vec3 direction{0.0, 1.0, 0.0};  ///< unit; with point_at the point, in world space
  bool point_at = false;
  double low = 0.0, width = 0.0;
  Vec3 altitude{0.0};             ///< unit, or 0: no altitude part
  double altitude_low = 0.0, altitude_width = 0.0;
  double slope_weight = 1.0, altitude_weight = 0.0;
};

/// POV-Ray 3.7 "image_map": the file and how it is laid onto pattern space.
struct ImageMap {
  std::string file;             ///< the file found by the language
  int map_type = 0;             ///< 0 planar, 1 spherical, 2 cylindrical, 5 torus (POV-Ray's numbers)
  int interpolate = 0;          ///< 0 none, 2 bilinear, 3 bicubic, 4 normalised distance
  bool once = false;            ///< one copy of the image, clear outside it
  double filter_all = 0.0;      ///< added to every pixel's filter
  double transmit_all = 0.0;    ///< added to every pixel's transmit (with the alpha channel's)
  double gamma = 0.0;           ///< the file's gamma when written (`gamma G`); 0: the file's own
  /// bump_map: the file's values as stored, not gamma-decoded (POV-Ray's
  /// Parse_Image without gamma correction), unless `gamma` is given.
  bool data = false;
  /// bump_map `use_index`: a palette image's index (0-255) is the height,
  /// not its colour's grey (`use_color`, the default).
  bool use_index = false;
  /// `repeat <u, v>`: the image spans 1 / u of the map across and 1 / v up
  /// (Parse_Image_Map's width = iwidth * u); `offset <u, v>`: moved by that
  /// fraction of an image (imageutil.cpp's map_pos).
  Vec2 repeat{1.0, 1.0};
  Vec2 offset{0.0, 0.0};
  SourceLocation where;
};

/// "Wave Types": how a pattern's value is shaped before the colour map.
enum class WaveType { Ramp, Triangle, Sine, Scallop, Cubic, Poly };

/// One `[ value colour ]` of a colour map ("Color Maps").
struct ColorMapEntry {
  double value = 0.0;
  Color5 color{};
  bool operator==(const ColorMapEntry&) const = default;
};

/// POV-Ray's colour map for a pattern written without one (pigment.cpp's
/// default blend maps: checker blue/green, hexagon blue/green/red, brick
/// grey mortar and red brick, radial cyan-yellow-magenta, bozo, wood,
/// marble and agate their own, others black to white).
inline std::vector<ColorMapEntry> default_color_map(Pattern pattern) {
  auto c = [](double r, double g, double b) { return Color5{r, g, b, 0.0, 0.0}; };
  switch (pattern) {
    case Pattern::Checker: return {{0, c(0, 0, 1)}, {1, c(0, 1, 0)}};
    case Pattern::Hexagon: return {{0, c(0, 0, 1)}, {1, c(0, 1, 0)}, {2, c(1, 0, 0)}};
    case Pattern::Brick: return {{0, c(0.5, 0.5, 0.5)}, {1, c(0.6, 0.15, 0.15)}};
    case Pattern::Radial:
      return {{0, c(0, 1, 1)}, {0.333, c(1, 1, 0)}, {0.666, c(1, 0, 1)}, {1, c(0, 1, 1)}};
    case Pattern::Bozo:
      return {{0.4, c(1, 1, 1)}, {0.4, c(0, 1, 0)}, {0.6, c(0, 1, 0)},
              {0.6, c(0, 0, 1)}, {0.8, c(0, 0, 1)}, {0.8, c(1, 0, 0)}};
    case Pattern::Wood: return {{0.6, c(0.666, 0.312, 0.2)}, {0.6, c(0.4, 0.1333, 0.066)}};
    case Pattern::Marble: return {{0, c(0.9, 0.8, 0.8)}, {0.9, c(0.9, 0.08, 0.08)}, {0.9, c(0, 0, 0)}};
    case Pattern::Agate:
      return {{0, c(1, 1, 1)},       {0.5, c(0.95, 0.75, 0.5)}, {0.5, c(0.9, 0.7, 0.5)},
              {0.6, c(0.9, 0.7, 0.4)}, {0.6, c(1, 0.7, 0.4)},    {1, c(0.6, 0.3, 0)}};
    default: return {{0, c(0, 0, 0)}, {1, c(1, 1, 1)}};
  }
}

/// POV-Ray 3.7 "warp" ("Warp"): a change of the pattern's point, applied
/// in the space it was written in, between the transforms around it.
enum class WarpKind { Turbulence, Repeat, BlackHole, Cylindrical, Spherical, Toroidal, Planar, Cubic };

struct Warp {
  WarpKind kind = WarpKind::Turbulence;
  /// Pattern space to the warp's space: the pigment's transform when the
  /// warp was written (transforms written after it apply before it), and
  /// its inverse.
  Mat4 space{1.0}, space_inverse{1.0};
  // turbulence
  Vec3 turbulence{0.0};
  int octaves = 6;
  double omega = 0.5, lambda = 2.0;
  // repeat: the axis, the width along it, offset and flip per block
  int axis = 0;
  double width = 0.0;
  Vec3 offset{0.0};
  Vec3 flip{1.0};                 ///< -1 where an odd block mirrors
  // black_hole
  Vec3 center{0.0};
  double radius = 1.0, strength = 1.0, falloff = 2.0;
  bool inverse = false;
  Vec3 repeat{0.0};               ///< 0: one hole
  Vec3 uncertainty{0.0};          ///< `turbulence` of a repeated hole's centre
  // cylindrical, spherical, toroidal, planar
  Vec3 orientation{0.0, 0.0, 1.0};
  double dist_exp = 0.0;
  double major_radius = 1.0;      ///< toroidal
  double plane_offset = 0.0;      ///< planar
};

struct PigmentMapEntry;

/// POV-Ray 3.7 "pigment": one colour, or a pattern whose value picks a
/// colour from its map.
struct Pigment {
  Color5 color{};  ///< Plain: the colour (POV-Ray's default pigment is black)
  Pattern pattern = Pattern::Plain;
  /// Ascending values; the language fills in the pattern's default map.
  std::vector<ColorMapEntry> color_map;
  /// pigment_map ("Pigment Maps"): when not empty, the value blends these
  /// pigments, read at this pattern's point (after its warps) instead of colours.
  std::vector<PigmentMapEntry> pigment_map;
  Vec3 gradient{0.0, 1.0, 0.0};      ///< gradient: unit direction
  Vec3 brick_size{8.0, 3.0, 4.5};    ///< brick
  double mortar = 0.5;               ///< brick
  double control0 = 1.0, control1 = 1.0;  ///< quilted
  /// crackle ("Crackle"): the weights of the distances to the nearest,
  /// second and third cell points, the Minkowski metric, an offset added
  /// to each distance, and `solid` (one noise value per cell instead).
  Vec3 crackle_form{-1.0, 1.0, 0.0};
  double crackle_metric = 2.0;
  double crackle_offset = 0.0;
  bool crackle_solid = false;
  int arms = 0;                      ///< spiral1, spiral2
  /// mandel, julia: iterations, julia's c, and the value outside (exterior
  /// type 0-8 and factor) and inside (interior type 0-6 and factor) the set.
  int iterations = 0;
  Vec2 julia_c{0.0};
  SlopePattern slope;                ///< Slope
  int exterior_type = 1, interior_type = 0;
  double exterior_factor = 1.0, interior_factor = 1.0;
  int fractal_exponent = 2;          ///< mandel, julia: z -> z^exponent + c, 2 to 33
  int magnet = 0;                    ///< `magnet 1 mandel`, `magnet 2 julia`: the magnet maps; 0 none
  int tiling = 1;                    ///< `tiling N`: which of POV-Ray's 27 tilings
  FunctionRef function;              ///< Function: compiled where it was declared
  ImageMap image;                    ///< ImageMap
  /// `uv_mapping`: the pattern is read at (u, v, 0), the surface's uv
  /// coordinates, and `transform` holds only the pigment's own transforms.
  bool uv_mapping = false;
  /// Turbulence ("Turbulence"): the warp's amount per axis and its
  /// octaves; marble, wood and agate use it in their own way.
  bool turbulent = false;
  Vec3 turbulence{0.0};
  /// `warp { }` blocks in the order written; applied from the last.
  std::vector<Warp> warps;
  int octaves = 6;
  double omega = 0.5, lambda = 2.0;
  double agate_turb = 1.0;           ///< agate
  int noise_generator = 0;           ///< 1 to 3; 0: the scene's (GlobalSettings::noise_generator)
  int number_of_waves = 10;          ///< ripples, waves: the kernel sets the scene's (GlobalSettings::number_of_waves)
  WaveType wave = WaveType::Ramp;
  double wave_exponent = 1.0;        ///< poly_wave
  double frequency = 1.0;            ///< 0: the value is used as it is (checker, brick, hexagon, quilted)
  double phase = 0.0;
  /// Pattern space to the object's space: the pigment's own transforms and
  /// those written after it (texture, then object transforms that follow).
  Mat4 transform{1.0};
  SourceLocation where;

  bool patterned() const { return pattern != Pattern::Plain; }
  /// Whether any colour it can give filters or transmits.
  bool transparent() const;
};

struct PigmentMapEntry {
  double value = 0.0;
  Pigment pigment;
};

/// Which of POV-Ray's 27 tilings (`tiling N`) vermeer draws; the language
/// warns about the others (they render as the map's value 0).
inline constexpr bool tiling_rendered(int n) { return n >= 1 && n <= 24; }

/// The default colour map of a pigment written without one: its pattern's
/// (above), except that POV-Ray's MANDEL_PATTERN, the plain Mandelbrot set
/// (exponent 2, no magnet), has a map of its own (pigment.cpp's
/// Mandel_Entries); the other exponents and the magnet maps are other
/// pattern types there and take the grey one.
inline std::vector<ColorMapEntry> default_color_map(const Pigment& p) {
  if (p.pattern == Pattern::Mandel && p.fractal_exponent == 2 && p.magnet == 0) {
    auto c = [](double r, double g, double b) { return Color5{r, g, b, 0.0, 0.0}; };
    return {{0.001, c(0, 0, 0)}, {0.001, c(0, 1, 1)}, {0.012, c(1, 1, 0)}, {0.015, c(1, 0, 1)}, {0.1, c(0, 1, 1)}};
  }
  return default_color_map(p.pattern);
}

inline bool Pigment::transparent() const {
  if (!patterned()) return color.filter != 0.0 || color.transmit != 0.0;
  // An image's alpha is known only once its file is read.
  if (pattern == Pattern::ImageMap) return true;
  if (!pigment_map.empty()) {
    for (const auto& e : pigment_map)
      if (e.pigment.transparent()) return true;
    return false;
  }
  for (const auto& e : color_map)
    if (e.color.filter != 0.0 || e.color.transmit != 0.0) return true;
  return false;
}

/// POV-Ray 3.7 "finish", with its documented defaults ("Finish"). The
/// language has already applied `albedo` (diffuse, phong and specular
/// hold the adjusted amounts).
struct Finish {
  Rgb ambient{0.1};
  Rgb emission{0.0};
  double diffuse = 0.6;
  double diffuse_back = 0.0;  ///< `diffuse A, B`: light from behind the surface
  double brilliance = 1.0;
  double crand = 0.0;
  double phong = 0.0;
  double phong_size = 40.0;
  double specular = 0.0;
  double roughness = 0.05;
  double metallic = 0.0;      ///< tints highlights by the pigment
  // Reflection ("Reflection"): `reflection C` sets min = max = C;
  // `reflection { min, max ... }` varies from min (facing) to max (grazing).
  Rgb reflection_min{0.0};
  Rgb reflection_max{0.0};
  bool reflection_fresnel = false;  ///< the falloff follows Fresnel's law with the interior's ior
  double reflection_falloff = 1.0;
  double reflection_exponent = 1.0;
  double reflection_metallic = 0.0;
  /// `reflection { C blur B samples N }` (a Vermeer extension): glossy
  /// reflection, the mirrored ray spread over a Phong lobe of angular
  /// spread B (0: a perfect mirror, at most 1), N rays at a first glossy
  /// surface (one below another glossy ray).
  double reflection_blur = 0.0;
  int reflection_samples = 8;
  bool conserve_energy = false;     ///< transmitted light loses what is reflected
  double irid = 0.0;                ///< iridescence amount ("Iridescence")
  double irid_thickness = 0.0;
  double irid_turbulence = 0.0;
  SourceLocation where;

  bool reflects() const {
    return reflection_max.x > 0 || reflection_max.y > 0 || reflection_max.z > 0 || reflection_min.x > 0 ||
           reflection_min.y > 0 || reflection_min.z > 0;
  }
};

/// One `[ value, <height, slope> ]` of a slope map ("Slope Maps").
struct SlopeMapEntry {
  double value = 0.0;
  double height = 0.0;
  double slope = 0.0;
  bool operator==(const SlopeMapEntry&) const = default;
};

struct NormalMapEntry;

/// POV-Ray 3.7 "normal": a pattern that tilts the surface normal. The
/// pattern and its modifiers (transforms, turbulence, frequency, phase,
/// wave type) are held as a Pigment's, whose colours are unused.
struct Normal {
  Pigment pattern;           ///< Plain: no normal
  double amount = 0.5;       ///< bump_size, or the float after the pattern
  double accuracy = 0.02;    ///< the slope's sampling distance (POV-Ray's Delta)
  bool no_bump_scale = false;
  /// uv_mapping of the whole texture (`texture { uv_mapping ... normal { } }`):
  /// the pattern lies in uv space, but the normal turns with the texture's
  /// placement (trace.cpp warps it by the uv layer), not only the pattern's.
  bool uv_texture = false;
  std::vector<SlopeMapEntry> slope_map;
  /// normal_map: the pattern's value blends these normals instead.
  std::vector<NormalMapEntry> normal_map;
  SourceLocation where;

  bool present() const { return pattern.patterned(); }
};

struct NormalMapEntry {
  double value = 0.0;
  Normal normal;
};

struct TextureMapEntry;

/// POV-Ray 3.7 "texture". A plain texture is one layer (pigment, finish,
/// normal); `layers` holds the layers beneath it, top first, as
/// POV-Ray's layered textures (`texture { A } texture { B }`: B over A).
/// A patterned texture (`texture_map`, `checker texture {…} texture {…}`)
/// has a pattern in `map_pattern` whose value blends the lit colours of
/// the textures in `texture_map`. A `material_map` is a patterned texture
/// whose map pattern is an ImageMap: the image's palette index (or its
/// red times 255) at the point picks the entry of that number (entries at
/// 0, 1, 2, …; POV-Ray's imageutil.cpp material_map).
struct Texture {
  Pigment pigment;
  Finish finish;
  Normal normal;
  Pigment map_pattern;                    ///< patterned when texture_map is not empty
  std::vector<TextureMapEntry> texture_map;
  std::vector<Texture> layers;            ///< beneath this one, top first

  bool patterned() const { return !texture_map.empty(); }
  bool material_map() const { return patterned() && map_pattern.pattern == Pattern::ImageMap; }
  /// Whether light can pass: some map entry lets it through, or every
  /// layer filters or transmits somewhere.
  bool transmits() const;
  /// Whether some finish in it reflects.
  bool reflects() const;
};

struct TextureMapEntry {
  double value = 0.0;
  Texture texture;
};

inline bool Texture::transmits() const {
  bool through = false;
  if (patterned()) {
    for (const auto& e : texture_map) through = through || e.texture.transmits();
  } else {
    through = pigment.transparent();
  }
  for (const auto& layer : layers) through = through && layer.transmits();
  return through;
}

inline bool Texture::reflects() const {
  bool r = patterned() ? false : finish.reflects();
  for (const auto& e : texture_map) r = r || e.texture.reflects();
  for (const auto& layer : layers) r = r || layer.reflects();
  return r;
}

/// Calls f on the patterns a transform of the whole texture moves
/// (POV-Ray's Transform_Textures): each plain layer's pigment and normal,
/// a patterned layer's map pattern. The entries of a texture_map or
/// normal_map are read in their map pattern's space, so they move with it.
template <class F>
void for_each_pattern(Texture& t, F&& f) {
  if (t.patterned()) {
    f(t.map_pattern);
  } else {
    f(t.pigment);
    f(t.normal.pattern);
  }
  for (auto& layer : t.layers) for_each_pattern(layer, f);
}

}  // namespace vermeer::description
