#pragma once
// What a ray meets outside every object (POV-Ray 3.7 documentation,
// "Atmospheric Effects"): the sky sphere in front of the background.

#include <vermeer/color.hpp>
#include <vermeer/math.hpp>
#include <vermeer/source_location.hpp>
#include <vermeer/description/texture.hpp>

#include <vector>

namespace vermeer::description {

/// POV-Ray 3.7 "sky_sphere": pigments on a sphere of infinite radius, read
/// at the ray's direction. The pigments are layers: the last written lies
/// on top, and what it filters or transmits shows the ones below and,
/// beneath them all, the background.
struct SkySphere {
  std::vector<Pigment> pigments;  ///< in the order written; empty: no sky sphere
  Mat4 transform{1.0};            ///< sky space to world space
  Rgb emission{1.0};              ///< scales the sky's colour (POV-Ray 3.7.1; 1 before)
  SourceLocation where;

  bool present() const { return !pigments.empty(); }
};

/// POV-Ray 3.7 "fog": constant fog (type 1) thickens with distance;
/// ground fog (type 2) is dense below fog_offset along `up` and thins
/// above it over fog_alt. Turbulence varies its thickness.
struct Fog {
  int type = 1;
  double distance = 0.0;      ///< distance at which 1/e of the light is left; 0: no fog
  Color5 color{};             ///< filter and transmit let light through unchanged or tinted
  double offset = 0.0;        ///< ground fog: height of its top
  double alt = 0.0;           ///< ground fog: how fast it thins above
  Vec3 up{0.0, 1.0, 0.0};     ///< unit; rotated and scaled by the fog's transforms
  bool turbulent = false;
  Vec3 turbulence{0.0};
  int octaves = 6;
  double omega = 0.5, lambda = 2.0;
  double turb_depth = 0.5;
  SourceLocation where;
};

/// POV-Ray 3.7 "rainbow": a fog-like glow in a band of directions round
/// the antisolar direction, coloured by its colour map from the band's
/// inner edge (0) to its outer edge (1), and limited to an arc of angles
/// about `up` (fading over falloff_width towards its ends). The language
/// leaves it as POV-Ray's Parse_Rainbow does: unit vectors at right angles,
/// angles in radians, `angle` the band's inner edge, the arc and falloff
/// angles halved (POV-Ray's M_PI_360); left unset, arc and falloff keep
/// POV-Ray's raw 180, wider than any angle, so the arc is the whole circle.
struct Rainbow {
  Vec3 direction{0.0, 0.0, 1.0};  ///< antisolar, unit
  Vec3 up{0.0, 1.0, 0.0};         ///< unit, at right angles to direction
  Vec3 right{1.0, 0.0, 0.0};      ///< unit, up × direction
  double angle = 0.0;             ///< radians: the band's inner edge
  double width = 0.0;             ///< radians; 0: no rainbow
  double distance = 1.0e7;        ///< the glow fades as exp(-depth / distance); 0: no rainbow
  double jitter = 0.0;            ///< random spread of the colour map's index
  double arc_angle = 180.0, falloff_angle = 180.0, falloff_width = 0.0;
  std::vector<ColorMapEntry> color_map;  ///< empty: no rainbow
  SourceLocation where;
};

}  // namespace vermeer::description
