// SceneBuilder: pigment, finish, texture and #default blocks.
#include "scene_builder.hpp"

#include "scene_builder_internal.hpp"

namespace vermeer::lang {

// ---------------------------------------------------------------- textures

description::Pigment SceneBuilder::pigment(const EItem& block, description::Pigment base) {
  base.where = block.where;
  for (const auto& item : block.children) {
    if (item.kind == EItem::Kind::Value) {
      const Value& v = item.args[0];
      if (const auto* p = std::get_if<PigmentValue>(&v)) { base = p->pigment; base.where = block.where; continue; }
      Color5 c;
      if (!to_color(v, c)) reporter_.fail(item.where, "expected a colour in 'pigment', found " + type_name(v));
      base.color = c;
      continue;
    }
    if (transform_item(item)) continue;  // a uniform colour does not move
    if (item.keyword == "quick_color" || item.keyword == "quick_colour") continue;
    // Patterns: the first colour given stands in for the pattern.
    reporter_.unsupported("pigment pattern '" + item.keyword + "'", item.where);
    if (item.kind == EItem::Kind::Keyword && !item.args.empty()) {
      Color5 c;
      if (to_color(item.args[0], c)) base.color = c;
    }
  }
  return base;
}

description::Finish SceneBuilder::finish_block(const EItem& block, description::Finish base) {
  base.where = block.where;
  auto rgb = [](const Color5& c) { return Rgb(c.red, c.green, c.blue); };
  auto float_or_color = [&](const EItem& item) -> Rgb {
    const Value& v = one_value(item);
    if (const double* f = std::get_if<double>(&v)) return Rgb(*f);
    Color5 c;
    if (!to_color(v, c)) reporter_.fail(item.arg_where[0], "expected a float or colour after '" + item.keyword + "', found " + type_name(v));
    return rgb(c);
  };
  for (const auto& item : block.children) {
    const std::string& k = item.keyword;
    if (item.kind == EItem::Kind::Value) {
      if (const auto* f = std::get_if<FinishValue>(&item.args[0])) { base = f->finish; base.where = block.where; continue; }
      reporter_.fail(item.where, "expected a finish keyword in 'finish', found " + type_name(item.args[0]));
    }
    if (item.kind == EItem::Kind::Block) {
      if (k == "reflection") {
        // reflection { [colour_min,] colour_max ... }: the first value for now.
        for (const auto& r : item.children)
          if (r.kind == EItem::Kind::Value) {
            Color5 c;
            if (to_color(r.args[0], c)) base.reflection = rgb(c);
            break;
          }
        continue;
      }
      reporter_.unsupported("finish block '" + k + "'", item.where);
      continue;
    }
    if (k == "ambient") base.ambient = float_or_color(item);
    else if (k == "emission") base.emission = float_or_color(item);
    else if (k == "reflection") base.reflection = float_or_color(item);
    else if (k == "diffuse") base.diffuse = one_float(item);
    else if (k == "brilliance") base.brilliance = one_float(item);
    else if (k == "phong") base.phong = one_float(item);
    else if (k == "phong_size") base.phong_size = one_float(item);
    else if (k == "specular") base.specular = one_float(item);
    else if (k == "roughness") base.roughness = one_float(item);
    else if (k == "metallic" || k == "conserve_energy" || k == "fresnel" || k == "irid" || k == "crand" ||
             k == "subsurface")
      reporter_.unsupported("finish '" + k + "'", item.where);
    else
      reporter_.fail(item.where, "'" + k + "' is not a finish keyword");
  }
  return base;
}

description::Texture SceneBuilder::texture(const EItem& block, description::Texture base) {
  for (const auto& item : block.children) {
    if (item.kind == EItem::Kind::Value) {
      if (const auto* t = std::get_if<TextureValue>(&item.args[0])) { base = t->texture; continue; }
      reporter_.fail(item.where, "expected a texture in 'texture', found " + type_name(item.args[0]));
    }
    if (item.kind == EItem::Kind::Block && item.keyword == "pigment") base.pigment = pigment(item, base.pigment);
    else if (item.kind == EItem::Kind::Block && item.keyword == "finish") base.finish = finish_block(item, base.finish);
    else if (transform_item(item)) continue;  // a texture transform; uniform textures do not move
    else if (ignored_statement(item.keyword)) reporter_.unsupported("'" + item.keyword + "'", item.where);
    else reporter_.unsupported("texture pattern '" + item.keyword + "'", item.where);  // tiles, checker texture...
  }
  return base;
}

void SceneBuilder::set_default(const EItem& block) {
  for (const auto& item : block.children) {
    if (item.kind == EItem::Kind::Block && item.keyword == "texture") default_texture_ = texture(item, default_texture_);
    else if (item.kind == EItem::Kind::Block && item.keyword == "pigment") default_texture_.pigment = pigment(item, default_texture_.pigment);
    else if (item.kind == EItem::Kind::Block && item.keyword == "finish") default_texture_.finish = finish_block(item, default_texture_.finish);
    else if (ignored_statement(item.keyword)) reporter_.unsupported("'" + item.keyword + "' in #default", item.where);
    else reporter_.fail(item.where, "'" + item.keyword + "' is not allowed in '#default'");
  }
}

}  // namespace vermeer::lang
