#pragma once
// Pigments at a point: a pattern's value in pattern space, shaped by its
// wave type, picks a colour from the colour map (POV-Ray 3.7
// documentation "Patterns", "Wave Types", "Color Maps"; pigment.cpp's
// Compute_Pigment, pattern.cpp's Evaluate_TPat and Search_Blend_Map).

#include <vermeer/description/scene.hpp>
#include <vermeer/description/texture.hpp>

#include <memory>
#include <optional>

namespace vermeer {

class ImageMapImage;
struct CompiledPigment;

/// The raw value of `pigment.pattern` at a point in pattern space.
double pattern_value(const description::Pigment& pigment, const Vec3& p);

/// The point after the pattern's turbulence warp (POV-Ray's Warp_EPoint).
Vec3 warp_pattern_point(const description::Pigment& pigment, const Vec3& p);
/// The raw value at a point already warped: pattern_value(pg, p) is
/// warped_pattern_value(pg, warp_pattern_point(pg, p)).
double warped_pattern_value(const description::Pigment& pigment, const Vec3& p);
/// warped_pattern_value after frequency, phase and the wave type (POV-Ray's
/// Evaluate_TPat, which normals call at points near a warped one).
double shaped_warped_value(const description::Pigment& pigment, const Vec3& p);

/// The value after frequency, phase and the wave type: what the colour map
/// reads.
double shaped_pattern_value(const description::Pigment& pigment, const Vec3& p);

/// The colour of an ascending colour map at `value`: the entries either
/// side blended linearly; below the first or above the last, that entry.
Color5 color_map_at(const std::vector<description::ColorMapEntry>& map, double value);

/// A patterned pigment made ready for shading: the map filled in, the
/// object-to-pattern matrix inverted once, an image_map's file read.
struct PatternedPigment {
  description::Pigment pigment;
  Mat4 object_to_pattern{1.0};
  std::shared_ptr<const ImageMapImage> image;  ///< ImageMap
  /// pigment_map: the entries, compiled, each read at this pattern's
  /// warped point.
  struct Entry {
    double value;
    std::shared_ptr<const CompiledPigment> pigment;
  };
  std::vector<Entry> map;
  explicit PatternedPigment(const description::Pigment& p);
  /// The point in pattern space: the object's point, or with uv_mapping
  /// the surface's (u, v, 0).
  Vec3 pattern_point(const Vec3& object_point, const Vec2& uv) const {
    const Vec3 q = pigment.uv_mapping ? Vec3(uv.x, uv.y, 0.0) : object_point;
    return Vec3(object_to_pattern * Vec4(q, 1.0));
  }
  /// The colour at a point in the object's space (uv: the surface's).
  Color5 at(const Vec3& object_point, const Vec2& uv = Vec2(0.0)) const;
};

/// Any pigment made ready for shading: a plain colour, or a pattern.
struct CompiledPigment {
  Color5 color{};
  std::optional<PatternedPigment> pattern;
  bool transparent = false;  ///< some colour it can give filters or transmits

  /// The colour at a point in the space the pigment was written in.
  Color5 at(const Vec3& point, const Vec2& uv = Vec2(0.0)) const { return pattern ? pattern->at(point, uv) : color; }
};

/// A pattern without a noise generator of its own takes the scene's
/// (POV-Ray's GetNoiseGen); ripples and waves take the scene's number of
/// waves; an image_map reads its file (in the scene's gamma).
CompiledPigment compile_pigment(const description::Pigment& pigment, const description::GlobalSettings& globals);

}  // namespace vermeer
