#pragma once
// Textures in the scene description: pigment, finish, texture.

#include <vermeer/color.hpp>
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

/// POV-Ray 3.7 "pigment": one colour, or a pattern whose value picks a
/// colour from its map.
struct Pigment {
  Color5 color{};  ///< Plain: the colour (POV-Ray's default pigment is black)
  Pattern pattern = Pattern::Plain;
  /// Ascending values; the language fills in the pattern's default map.
  std::vector<ColorMapEntry> color_map;
  Vec3 gradient{0.0, 1.0, 0.0};      ///< gradient: unit direction
  Vec3 brick_size{8.0, 3.0, 4.5};    ///< brick
  double mortar = 0.5;               ///< brick
  double control0 = 1.0, control1 = 1.0;  ///< quilted
  /// Turbulence ("Turbulence"): the warp's amount per axis and its
  /// octaves; marble, wood and agate use it in their own way.
  bool turbulent = false;
  Vec3 turbulence{0.0};
  int octaves = 6;
  double omega = 0.5, lambda = 2.0;
  double agate_turb = 1.0;           ///< agate
  int noise_generator = 0;           ///< 1 or 2; 0: the scene's (GlobalSettings::noise_generator)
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
  bool transparent() const {
    if (!patterned()) return color.filter != 0.0 || color.transmit != 0.0;
    for (const auto& e : color_map)
      if (e.color.filter != 0.0 || e.color.transmit != 0.0) return true;
    return false;
  }
};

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

struct Texture {
  Pigment pigment;
  Finish finish;
};

}  // namespace vermeer::description
