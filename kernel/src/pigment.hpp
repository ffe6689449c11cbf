#pragma once
// Pigments at a point: a pattern's value in pattern space, shaped by its
// wave type, picks a colour from the colour map (POV-Ray 3.7
// documentation "Patterns", "Wave Types", "Color Maps"; pigment.cpp's
// Compute_Pigment, pattern.cpp's Evaluate_TPat and Search_Blend_Map).

#include <vermeer/description/texture.hpp>

namespace vermeer {

/// The raw value of `pigment.pattern` at a point in pattern space.
double pattern_value(const description::Pigment& pigment, const Vec3& p);

/// The value after frequency, phase and the wave type: what the colour map
/// reads.
double shaped_pattern_value(const description::Pigment& pigment, const Vec3& p);

/// The colour of an ascending colour map at `value`: the entries either
/// side blended linearly; below the first or above the last, that entry.
Color5 color_map_at(const std::vector<description::ColorMapEntry>& map, double value);

/// A patterned pigment made ready for shading: the map filled in and the
/// object-to-pattern matrix inverted once.
struct PatternedPigment {
  description::Pigment pigment;
  Mat4 object_to_pattern{1.0};
  explicit PatternedPigment(const description::Pigment& p);
  /// The colour at a point in the object's space.
  Color5 at(const Vec3& object_point) const;
};

}  // namespace vermeer
