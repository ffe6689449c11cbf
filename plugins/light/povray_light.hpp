#pragma once
// What POV-Ray's point, spot and cylinder lights share (POV-Ray 3.7
// documentation, "Light Source": "Parallel Lights", "Light Fading";
// the formulas as trace.cpp's ComputeOneWhiteLightRay and point.cpp's
// Attenuate_Light evaluate them): the ray towards the light, parallel
// beams, and fading with distance. Header-only, compiled into each light
// plugin.

#include <vermeer/light.hpp>
#include <vermeer/parameters.hpp>

#include <algorithm>
#include <cmath>

namespace vermeer::povray_light {

struct Common {
  Vec3 location{0};
  Vec3 direction{0, 0, 1};  ///< unit, from location towards point_at
  Rgb color{0};
  double fade_distance = 0;
  double fade_power = 0;
  bool parallel = false;
  bool shadowless = false;
  AreaLightGrid area;
  bool is_area = false;           ///< area_light with more than one point

  explicit Common(const ParameterMap& p)
      : location(p.get_vector("location")),
        fade_distance(p.get_float("fade_distance")),
        fade_power(p.get_float("fade_power")),
        parallel(p.get_bool("parallel")),
        shadowless(p.get_bool("shadowless")) {
    const Color5 c = p.get_color("color");
    color = Rgb{c.red, c.green, c.blue};
    const Vec3 d = p.get_vector("point_at") - location;
    const double len = glm::length(d);
    if (len > 1e-10) direction = d / len;  // POV-Ray's EPSILON
    // area_light <axis1>, <axis2>, size1, size2 ("Area Lights"); sizes
    // below 1 are 1 (Parse_Light_Source).
    area.axis1 = p.get_vector("area_axis1");
    area.axis2 = p.get_vector("area_axis2");
    area.size1 = std::max(1, static_cast<int>(p.get_float("area_size1")));
    area.size2 = std::max(1, static_cast<int>(p.get_float("area_size2")));
    area.adaptive = std::max(0, static_cast<int>(p.get_float("adaptive")));
    area.jitter = p.get_bool("jitter");
    area.circular = p.get_bool("circular");
    area.orient = p.get_bool("orient");
    area.area_illumination = p.get_bool("area_illumination");
    is_area = area.size1 > 1 || area.size2 > 1;
  }

  /// The point the shadow ray aims at and the distance to it. A parallel
  /// light's rays all run along -direction, from the plane through the
  /// light at right angles to it. False where a parallel light's plane is
  /// behind the point (POV-Ray then lights it unshadowed; we give it no
  /// light: the ray would have to start past its end).
  bool towards(const Vec3& point, Vec3& target, double& distance) const {
    if (parallel) {
      distance = glm::dot(direction, point - location);
      if (!(distance > 0)) return false;
      target = point - direction * distance;
    } else {
      target = location;
      distance = glm::length(location - point);
    }
    return true;
  }

  /// POV-Ray's fade: 2 / (1 + (d / fade_distance)^fade_power) when both
  /// are above 0, so the light has its own colour at fade_distance, is
  /// brighter (up to twice) nearer and dimmer further; 1 otherwise.
  double fade(double distance) const {
    if (fade_power > 0.0 && std::abs(fade_distance) > 1e-10)
      return 2.0 / (1.0 + std::pow(distance / fade_distance, fade_power));
    return 1.0;
  }
};

/// POV-Ray's cubic_spline: 0 below low, 1 above high, smooth between.
inline double cubic_spline(double low, double high, double pos) {
  if (pos < low) return 0.0;
  if (pos >= high) return 1.0;
  pos = (pos - low) / (high - low);
  return (3 - 2 * pos) * pos * pos;
}

}  // namespace vermeer::povray_light

/// The parameters every POV-Ray light accepts besides its own.
#define VERMEER_POVRAY_LIGHT_COMMON_PARAMS                                                                      \
  required("location", VM_PARAM_VECTOR, "position of the light", Positional),                                  \
      required("color", VM_PARAM_COLOR, "colour of the light", Positional),                                    \
      flag("shadowless", "cast no shadows and give no highlights (a fill light)"),                             \
      flag("parallel", "rays run parallel, along location -> point_at"),                                       \
      with_default("point_at", Vec3{0, 0, 1}, "where a spot, cylinder or parallel light points"),              \
      with_default("fade_distance", 0.0, "distance at which the light is at full strength when fading"),       \
      with_default("fade_power", 0.0, "how fast light fades with distance (0: it does not)"),                  \
      with_default("area_axis1", Vec3{0, 0, 0}, "area_light's first axis (written `area_light A1, A2, N1, N2`)"), \
      with_default("area_axis2", Vec3{0, 0, 0}, "area_light's second axis"),                                   \
      with_default("area_size1", 1.0, "area_light's points along the first axis"),                            \
      with_default("area_size2", 1.0, "area_light's points along the second axis"),                           \
      with_default("adaptive", 0.0, "area light: subdivision levels always taken"),                           \
      flag("jitter", "area light: each point moved within its cell (deterministically)"),                    \
      flag("circular", "area light: the grid bent into a disc"),                                             \
      flag("orient", "area light: the grid turned to face each shading point"),                              \
      flag("area_illumination", "area light: each point lights the surface from its own direction")
