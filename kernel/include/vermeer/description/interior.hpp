#pragma once
// An object's interior in the scene description (POV-Ray 3.7
// documentation, "Interior"): what a ray meets inside the object.

#include <vermeer/math.hpp>
#include <vermeer/source_location.hpp>

namespace vermeer::description {

/// POV-Ray 3.7 "interior", with its documented defaults. Every object has
/// one (POV-Ray gives each object a default interior), so a transparent
/// object refracts as soon as its ior differs from the atmosphere's.
struct Interior {
  double ior = 1.0;             ///< index of refraction (POV-Ray's default: the atmosphere's, 1.0)
  double dispersion = 1.0;      ///< ior ratio of violet to red light; 1 = none
  int dispersion_samples = 7;   ///< spectral samples when dispersion != 1
  double caustics = 0.0;        ///< faked caustics strength, as written
  double fade_distance = 0.0;   ///< distance at which light is half-attenuated; 0 = no fading
  double fade_power = 0.0;      ///< falloff exponent; 1000 and above: exponential
  Rgb fade_color{0.0};          ///< colour light fades to (black by default)
  double refraction = 1.0;      ///< POV-Ray 3.1's `refraction` multiplier of refracted light
  /// `interior { ior I blur B samples N }` (a Vermeer extension): glossy
  /// refraction, the refracted ray spread over a Phong lobe of angular
  /// spread B (0: clear, at most 1), N rays at a first glossy surface.
  double blur = 0.0;
  int blur_samples = 8;
  SourceLocation where;
};

}  // namespace vermeer::description
