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

/// POV-Ray 3.7 "finish", with its documented defaults.
struct Finish {
  Rgb ambient{0.1};
  Rgb emission{0.0};
  double diffuse = 0.6;
  double brilliance = 1.0;
  double phong = 0.0;
  double phong_size = 40.0;
  double specular = 0.0;
  double roughness = 0.05;
  Rgb reflection{0.0};
  SourceLocation where;
};

struct Texture {
  Pigment pigment;
  Finish finish;
};

}  // namespace vermeer::description
