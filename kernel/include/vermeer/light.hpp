#pragma once
#include <vermeer/math.hpp>

namespace vermeer {

/// One sample of a light as seen from a shading point.
struct LightSample {
  Vec3 position{0};     ///< the point sampled on the light (light space)
  Rgb radiance{0};      ///< the colour arriving at the shading point, before shadowing
  bool at_infinity = false;  ///< position is then a direction towards the light
};

/// POV-Ray 3.7's area light ("Area Lights"): lit from its centre, its
/// shadow taken over a size1 x size2 grid of points spread along axis1
/// and axis2 (light space), refined where the corners of a cell disagree.
/// With area_illumination each grid point lights the surface itself, from
/// its own direction and with its own fading, a 1 / (size1 size2) share.
struct AreaLightGrid {
  Vec3 axis1{0}, axis2{0};
  int size1 = 1, size2 = 1;
  int adaptive = 0;       ///< subdivision levels taken whatever the corners say
  bool jitter = false;    ///< each point moved within its cell
  bool circular = false;  ///< the grid bent into a disc
  bool orient = false;    ///< the grid turned to face each shading point
  bool area_illumination = false;  ///< each point lights the surface (ABI version 12)
};

class Light {
 public:
  virtual ~Light() = default;
  /// How many samples a shading point takes (1 for a point light).
  virtual unsigned sample_count() const noexcept { return 1; }
  /// Sample the light for a light-space shading point; u in [0,1)^2.
  virtual bool sample(const Vec3& shading_point, const Vec2& u, LightSample& out) const noexcept = 0;
  /// False for POV-Ray's shadowless lights: no shadow rays are cast.
  virtual bool casts_shadows() const noexcept { return true; }
  /// An area light's grid (null for a point light): the kernel casts the
  /// shadow rays to its points (ABI version 4).
  virtual const AreaLightGrid* area_grid() const noexcept { return nullptr; }
};

}  // namespace vermeer
