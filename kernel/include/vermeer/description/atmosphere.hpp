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

}  // namespace vermeer::description
