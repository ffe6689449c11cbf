#pragma once
// The camera and the lights in the scene description.

#include <vermeer/color.hpp>
#include <vermeer/math.hpp>
#include <vermeer/parameters.hpp>
#include <vermeer/source_location.hpp>
#include <vermeer/description/plugin_call.hpp>
#include <vermeer/description/object.hpp>
#include <vermeer/description/texture.hpp>

#include <string>
#include <vector>

namespace vermeer::description {

struct Camera {
  PluginCall projection;  ///< keyword "perspective" unless the scene names another
  Mat4 transform{1.0};    ///< applied to the rays the projection makes
  /// `shutter <open, close>` (a Vermeer extension, motion.hpp): the times
  /// the exposure spans, 0 <= open <= close <= 1; camera rays take times
  /// spread over it when some object moves.
  double shutter_open = 0.0;
  double shutter_close = 1.0;
  SourceLocation shutter_where;
  /// The camera's `normal { ... }` (POV-Ray 3.7 "Camera Ray Perturbation"):
  /// a pattern read at the screen point (x0, y0, 0) tilts each camera ray's
  /// direction; not moved by the camera's transforms.
  Normal normal;
};

struct Light {
  PluginCall emitter;    ///< keyword "point" for a plain light_source
  Mat4 transform{1.0};   ///< light space to world space
  /// `looks_like { object }` ("Looks_like"): objects in light space, already
  /// moved to the light's location and marked no_shadow; the language adds
  /// them to the scene's objects when the light reaches the scene.
  std::vector<Object> looks_like;
  /// `projected_through { object }`: objects in light space; the light
  /// reaches only points whose way to it passes through them, and they cast
  /// no shadow of it (trace.cpp's TracePointLightShadowRay).
  std::vector<Object> projected_through;
};

}  // namespace vermeer::description
