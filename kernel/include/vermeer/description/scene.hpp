#pragma once
// The scene description: what the scene language produces and the kernel
// builds from (DESIGN-NOTES 1). Plain data with no syntax left in it: every
// directive has run, every identifier is resolved, every default of the
// language (POV-Ray 3.7's) is filled in, and every value keeps the place in
// the text it came from.

#include <vermeer/color.hpp>
#include <vermeer/math.hpp>
#include <vermeer/parameters.hpp>
#include <vermeer/source_location.hpp>

#include <string>
#include <vector>

namespace vermeer::description {

/// One use of a plugin keyword: `sphere { <0,1,0>, 2 }` is keyword "sphere"
/// with the values the scene gave. Defaults are the loader's business.
struct PluginCall {
  std::string keyword;
  SourceLocation where;
  std::vector<Parameter> parameters;  ///< in the order written; given == true
};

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

struct Object {
  PluginCall shape;
  Mat4 transform{1.0};  ///< object space to world space
  Texture texture;
  bool no_shadow = false;
  bool inverse = false;
};

struct Camera {
  PluginCall projection;  ///< keyword "perspective" unless the scene names another
  Mat4 transform{1.0};    ///< applied to the rays the projection makes
};

struct Light {
  PluginCall emitter;    ///< keyword "point" for a plain light_source
  Mat4 transform{1.0};   ///< light space to world space
};

struct GlobalSettings {
  double assumed_gamma = 1.0;  ///< final value after POV-Ray 3.7's #version rule
  /// False for a pre-3.7 scene without assumed_gamma: POV-Ray 3.7 then turns
  /// gamma correction off, and colour values go to the file as they are.
  bool gamma_correction = true;
  int max_trace_level = 5;
  double adc_bailout = 1.0 / 255.0;
  Rgb ambient_light{1.0};
};

struct Scene {
  Camera camera;
  std::vector<Light> lights;
  std::vector<Object> objects;
  Color5 background{};  ///< what rays that hit nothing see
  GlobalSettings globals;
  std::string main_file;
};

}  // namespace vermeer::description
