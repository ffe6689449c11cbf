#pragma once
// Objects in the scene description.

#include <vermeer/color.hpp>
#include <vermeer/math.hpp>
#include <vermeer/parameters.hpp>
#include <vermeer/source_location.hpp>
#include <vermeer/description/interior.hpp>
#include <vermeer/description/plugin_call.hpp>
#include <vermeer/description/texture.hpp>

#include <string>
#include <vector>

namespace vermeer::description {

struct Object {
  PluginCall shape;
  Mat4 transform{1.0};  ///< object space to world space
  Texture texture;
  Interior interior;
  bool no_shadow = false;
  bool inverse = false;
};

}  // namespace vermeer::description
