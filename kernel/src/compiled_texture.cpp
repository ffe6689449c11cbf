#include "compiled_texture.hpp"

#include "function_binding.hpp"
#include "image_map.hpp"

#include <vermeer/description/scene.hpp>

#include <algorithm>

namespace vermeer {
namespace {

Rgb rgb_transmit(const Color5& c) { return Rgb(c.red, c.green, c.blue) * c.filter + Rgb(c.transmit); }

/// The pigment with its pattern placed relative to the object.
description::Pigment placed(description::Pigment p, const Mat4& texture_to_object) {
  // A uv-mapped pattern lies in the surface's uv space, which no
  // transform of the texture or object moves.
  if (!p.uv_mapping) p.transform = texture_to_object * p.transform;
  return p;
}

void compile_into(CompiledTexture& out, const description::Texture& t, const Mat4& texture_to_object,
                  const Mat4& object_to_world, const description::GlobalSettings& g) {
  if (t.patterned()) {
    // A texture_map layer: the entries are read in the map pattern's space.
    CompiledTexture map;
    const description::Pigment pattern = placed(t.map_pattern, texture_to_object);
    map.map_pattern.emplace(pattern);
    if (map.map_pattern->pigment.noise_generator == 0) map.map_pattern->pigment.noise_generator = g.noise_generator;
    map.map_pattern->pigment.number_of_waves = g.number_of_waves;
    map.map_pattern->pigment.function = bind_function(pattern.function, g);
    if (t.material_map()) map.material_image = ImageMapImage::load(pattern.image, g);
    // (Marble and wood take their turbulence inside the pattern, as POV-Ray's
    // Warp_EPoint skips it for them: it moves no entry.)
    const bool classic_turbulence = pattern.turbulent && pattern.pattern != description::Pattern::Marble &&
                                    pattern.pattern != description::Pattern::Wood && pattern.turbulence != Vec3(0.0);
    map.warps_entries = !pattern.uv_mapping && (!pattern.warps.empty() || classic_turbulence);
    for (const auto& e : t.texture_map)
      map.map.push_back({e.value, std::make_shared<CompiledTexture>(
                                      compile_texture(e.texture, pattern.transform, object_to_world, g))});
    if (t.layers.empty()) {
      out = std::move(map);
      return;
    }
    // A patterned layer over others: POV-Ray's parser refuses it
    // (Link_Textures), and so does the language; a description built
    // otherwise keeps the pattern and loses the layers below it.
    out = std::move(map);
    return;
  }
  TextureLayer layer;
  layer.pigment = compile_pigment(placed(t.pigment, texture_to_object), g);
  layer.finish = t.finish;
  // A uv-mapped normal's pattern lies in uv space, placed by its own
  // transforms only; uv-mapped with its texture, the normal still turns
  // with the object (the texture's own later transforms are not kept apart
  // from the pattern's, so only the object's placement counts).
  if (t.normal.present()) {
    const Mat4 placement = object_to_world * texture_to_object;
    if (!t.normal.pattern.uv_mapping)
      layer.normal.emplace(t.normal, placement * t.normal.pattern.transform, g.noise_generator, g.number_of_waves);
    else
      layer.normal.emplace(t.normal, t.normal.pattern.transform, g.noise_generator, g.number_of_waves,
                           t.normal.uv_texture ? placement : Mat4(1.0));
  }
  out.layers.push_back(std::move(layer));
  for (const auto& below : t.layers) {
    if (below.patterned()) break;  // refused by the language, as above
    compile_into(out, below, texture_to_object, object_to_world, g);
  }
}

}  // namespace

CompiledTexture compile_texture(const description::Texture& texture, const Mat4& texture_to_object,
                                const Mat4& object_to_world, const description::GlobalSettings& globals) {
  CompiledTexture out;
  compile_into(out, texture, texture_to_object, object_to_world, globals);
  return out;
}

double CompiledTexture::map_value(const Vec3& object_point, const Vec2& uv) const {
  const Vec3 p = map_pattern->pattern_point(object_point, uv);
  return shaped_pattern_value(map_pattern->pigment, p);
}

Vec3 CompiledTexture::entry_point(const Vec3& object_point, const Vec2& uv) const {
  if (!warps_entries) return object_point;
  const Vec3 warped = warp_pattern_point(map_pattern->pigment, map_pattern->pattern_point(object_point, uv));
  return Vec3(map_pattern->pigment.transform * Vec4(warped, 1.0));
}

size_t CompiledTexture::material_at(const Vec3& object_point, const Vec2& uv) const {
  const Vec3 p = warp_pattern_point(map_pattern->pigment, map_pattern->pattern_point(object_point, uv));
  const description::ImageMap& im = map_pattern->pigment.image;
  double x = 0.0, y = 0.0;
  long number = 0;
  if (image_map_position(im, *material_image, p, x, y)) {
    int index = -1;
    const Color5 c = image_map_sample(im, *material_image, x, y, index);
    number = index >= 0 ? index : static_cast<long>(c.red * 255.0);
  }
  const long count = static_cast<long>(map.size());
  if (number > count) number %= count;
  return static_cast<size_t>(std::clamp(number, 0L, count - 1));
}

void search_texture_map(const std::vector<CompiledTexture::Entry>& map, double value, size_t& prev, size_t& cur,
                        double& weight) {
  cur = map.size() - 1;
  prev = cur;
  if (value < map.back().value) {
    cur = prev = 0;
    while (value > map[cur].value) prev = cur++;
  }
  if (value == map[cur].value) prev = cur;
  weight = prev == cur ? 1.0 : (value - map[prev].value) / (map[cur].value - map[prev].value);
}

Rgb CompiledTexture::shadow_filter(const Vec3& object_point, const Vec2& uv) const {
  if (patterned()) {
    // The entries at the map's warped point, as when lit.
    const Vec3 p = entry_point(object_point, uv);
    if (averaged()) {
      Rgb f{0.0};
      double total = 0.0;
      for (const auto& e : map) {
        f += e.value * e.texture->shadow_filter(p, uv);
        total += e.value;
      }
      return total != 0.0 ? f / total : f;
    }
    if (material_mapped()) return map[material_at(object_point, uv)].texture->shadow_filter(p, uv);
    size_t prev, cur;
    double w;
    search_texture_map(map, map_value(object_point, uv), prev, cur, w);
    Rgb f = map[cur].texture->shadow_filter(p, uv);
    if (prev != cur) f = w * f + (1.0 - w) * map[prev].texture->shadow_filter(p, uv);
    return f;
  }
  Rgb f{1.0};
  for (const auto& layer : layers) f *= rgb_transmit(layer.pigment.at(object_point, uv));
  return f;
}

bool CompiledTexture::opaque() const {
  if (patterned()) {
    for (const auto& e : map)
      if (!e.texture->opaque()) return false;
    return true;
  }
  for (const auto& layer : layers)
    if (!layer.pigment.transparent) return true;
  return false;
}

}  // namespace vermeer
