#pragma once
// Textures made ready for shading (POV-Ray 3.7 documentation "Texture",
// "Layered Textures", "Texture Maps"; trace.cpp's ComputeOneTextureColour
// and ComputeLightedTexture): plain textures are stacks of layers, each a
// pigment, a finish and perhaps a normal; a patterned texture blends the
// lit colours of the textures in its map.

#include "normal.hpp"
#include "pigment.hpp"

#include <vermeer/description/scene.hpp>
#include <vermeer/description/texture.hpp>

#include <memory>
#include <optional>
#include <vector>

namespace vermeer {

/// One layer of a plain texture.
struct TextureLayer {
  CompiledPigment pigment;               ///< read at the point in the object's space
  description::Finish finish;
  std::optional<CompiledNormal> normal;  ///< read at the point in world space
};

struct CompiledTexture {
  std::vector<TextureLayer> layers;  ///< plain: top first
  /// Patterned: the map's pattern (read in the object's space) and its
  /// entries, ascending.
  std::optional<PatternedPigment> map_pattern;
  struct Entry {
    double value;
    std::shared_ptr<const CompiledTexture> texture;
  };
  std::vector<Entry> map;
  /// material_map: the image whose pixels number the entries.
  std::shared_ptr<const ImageMapImage> material_image;

  bool patterned() const { return map_pattern.has_value(); }
  bool material_mapped() const { return material_image != nullptr; }
  /// material_map: the entry the image names at a point in the object's
  /// space (imageutil.cpp's material_map): its palette index, or its red
  /// times 255; 0 outside a `once` image; a number past the entries taken
  /// modulo their count, and at most the last.
  size_t material_at(const Vec3& object_point, const Vec2& uv = Vec2(0.0)) const;
  /// `average`: the map's entries are averaged by weight, not picked by a value.
  bool averaged() const { return map_pattern && map_pattern->pigment.pattern == description::Pattern::Average; }
  /// The value of the map's pattern at a point in the object's space.
  double map_value(const Vec3& object_point, const Vec2& uv = Vec2(0.0)) const;
  /// Whether the map's pattern has warps or turbulence that move the point
  /// its entries are read at (set when compiled).
  bool warps_entries = false;
  /// The point, in the object's space, that the map's entries are read at:
  /// the map pattern's warped point (trace.cpp's ComputeOneTextureColour
  /// passes Warp_EPoint's point down), so the map's turbulence and warps
  /// move its entries' patterns too. Lighting stays at the surface.
  Vec3 entry_point(const Vec3& object_point, const Vec2& uv = Vec2(0.0)) const;
  /// What a shadow ray lets through at the point: each layer's colour
  /// times filter plus transmit, multiplied (ComputeShadowTexture); a map's
  /// entries blended.
  Rgb shadow_filter(const Vec3& object_point, const Vec2& uv = Vec2(0.0)) const;
  /// Neither filter nor transmit anywhere: a shadow ray that hits is blocked.
  bool opaque() const;
};

/// `texture_to_object`: the space the texture is written in to the
/// object's; `object_to_world`: the object's placement.
CompiledTexture compile_texture(const description::Texture& texture, const Mat4& texture_to_object,
                                const Mat4& object_to_world, const description::GlobalSettings& globals);

/// The entries either side of `value` and the weight of the upper one
/// (Search_Blend_Map): prev == cur when one entry alone applies.
void search_texture_map(const std::vector<CompiledTexture::Entry>& map, double value, size_t& prev, size_t& cur,
                        double& weight);

}  // namespace vermeer
