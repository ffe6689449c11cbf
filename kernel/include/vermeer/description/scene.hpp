#pragma once
// The scene description: what the scene language produces and the kernel
// builds from (DESIGN-NOTES 1). Plain data with no syntax left in it: every
// directive has run, every identifier is resolved, every default of the
// language (POV-Ray 3.7's) is filled in, and every value keeps the place in
// the text it came from.

#include <vermeer/description/atmosphere.hpp>
#include <vermeer/description/camera_light.hpp>
#include <vermeer/description/object.hpp>
#include <vermeer/description/plugin_call.hpp>
#include <vermeer/description/texture.hpp>

#include <string>
#include <vector>

namespace vermeer::description {

struct GlobalSettings {
  double assumed_gamma = 1.0;  ///< final value after POV-Ray 3.7's #version rule
  /// False for a pre-3.7 scene without assumed_gamma: POV-Ray 3.7 then turns
  /// gamma correction off, and colour values go to the file as they are.
  bool gamma_correction = true;
  /// Input images (image_map) are decoded from their files' transfer
  /// curves and re-encoded in assumed_gamma, as POV-Ray 3.7 does; false in
  /// a pre-3.7 scene, where their values are used as stored.
  bool decode_image_gamma = true;
  /// A scene whose #version is before 3.7, or that has none (POV-Ray 3.7
  /// takes that as 3.62): where POV-Ray 3.7 keeps 3.6's rules for such a
  /// scene, so does the kernel (so far: the background under +UA).
  bool before_3_7 = false;
  int max_trace_level = 5;
  double adc_bailout = 1.0 / 255.0;
  /// Schlick's approximation in place of the exact Fresnel equations for
  /// `reflection { ... fresnel }`: an accuracy setting `vermeer sweep --vary
  /// fresnel=schlick,exact` measures (no scene syntax sets it).
  bool schlick_fresnel = false;
  Rgb ambient_light{1.0};
  Rgb irid_wavelength{0.70, 0.52, 0.48};  ///< POV-Ray 3.7's defaults (scene.cpp), in micrometres
  int number_of_waves = 10;  ///< wave sources of ripples and waves (POV-Ray's default 10)
  int noise_generator = 2;  ///< for patterns that do not choose one (1 to 3; POV-Ray 3.7's default 2)
};

struct Scene {
  Camera camera;
  std::vector<Light> lights;
  std::vector<Object> objects;
  Color5 background{};  ///< what rays that hit nothing see, behind the sky sphere
  SkySphere sky_sphere; ///< none unless the scene has one
  std::vector<Fog> fogs; ///< every fog applies, one after the other
  std::vector<Rainbow> rainbows; ///< their colours averaged where several show
  GlobalSettings globals;
  std::string main_file;
};

}  // namespace vermeer::description
