#pragma once
// Textures in the scene description: pigment, finish, texture.

#include <vermeer/color.hpp>
#include <vermeer/math.hpp>
#include <vermeer/parameters.hpp>
#include <vermeer/source_location.hpp>

#include <string>
#include <vector>

namespace vermeer::description {

/// POV-Ray 3.7 "pigment"; a single colour for now.
struct Pigment {
  Color5 color{};  ///< POV-Ray's default pigment is black
  SourceLocation where;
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
