#pragma once
// Normal patterns: a pattern tilts the surface normal (POV-Ray 3.7
// documentation "Normal", "Slope Maps", "Normal Maps"; normal.cpp's
// Perturb_Normal). The normal is taken into the pattern's space, moved
// there, and brought back.

#include "noise.hpp"
#include "pigment.hpp"

#include <vermeer/description/texture.hpp>

#include <memory>
#include <vector>

namespace vermeer {

/// A normal made ready for shading, with its pattern placed: `outer` is
/// the space the normal is read from (the world for a texture's normal,
/// the map's pattern space for a normal_map entry).
class CompiledNormal {
 public:
  /// `pattern_to_outer`: the pattern's space to the outer space; for a
  /// normal uv-mapped with its texture, `uv_frame` places the uv layer in
  /// the outer space (the normal turns with it; the point is (u, v, 0)).
  CompiledNormal(const description::Normal& normal, const Mat4& pattern_to_outer, int scene_noise_generator,
                 int number_of_waves, const Mat4& uv_frame = Mat4(1.0));
  /// The tilted unit normal for a unit normal `n` at point `p`, both in the
  /// outer space; a uv-mapped normal reads its pattern at (uv, 0) instead.
  Vec3 perturb(const Vec3& n, const Vec3& p, const Vec2& uv = Vec2(0.0)) const;

 private:
  Vec3 tilt(Vec3 n, const Vec3& p) const;  ///< in pattern space, before normalising back
  double slope_value(double v) const;
  /// bump_map: the normal of the triangle through three heights of the
  /// image around the point, laid into a frame about `n` (imageutil.cpp's bump_map).
  Vec3 bump_map(const Vec3& n, const Vec3& p) const;
  std::shared_ptr<const ImageMapImage> image_;  ///< bump_map

  description::Normal normal_;
  Mat4 outer_to_pattern_{1.0};
  glm::dmat3 normal_to_pattern_{1.0};    ///< transpose of the linear part of pattern_to_outer
  glm::dmat3 normal_from_pattern_{1.0};  ///< its inverse
  const WaveSources* waves_ = nullptr;
  struct Entry {
    double value;
    std::shared_ptr<const CompiledNormal> normal;
  };
  std::vector<Entry> map_;
};

}  // namespace vermeer
