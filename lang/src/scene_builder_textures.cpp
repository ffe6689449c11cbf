// SceneBuilder: pigment, finish, texture and #default blocks.
#include "scene_builder.hpp"

#include "scene_builder_internal.hpp"

#include <cmath>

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
  // POV-Ray 3.7 "Finish" (parser: Parse_Finish). Each keyword sets its
  // field; `albedo` (after diffuse, phong or specular) rescales the amount
  // once the block is read, with the block's final brilliance, phong_size
  // and roughness, so that 1 reflects all incoming light.
  base.where = block.where;
  auto rgb = [](const Color5& c) { return Rgb(c.red, c.green, c.blue); };
  auto float_or_color = [&](const Value& v, const SourceLocation& where, const std::string& what) -> Rgb {
    if (const double* f = std::get_if<double>(&v)) return Rgb(*f);
    Color5 c;
    if (!to_color(v, c)) reporter_.fail(where, "expected a float or colour after '" + what + "', found " + type_name(v));
    return rgb(c);
  };
  auto flag_value = [&](const EItem& item, double absent) {
    if (item.args.empty()) return absent;
    return one_float(item);
  };
  bool diffuse_albedo = false, phong_albedo = false, specular_albedo = false;
  const auto& items = block.children;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const EItem& item = items[i];
    const std::string& k = item.keyword;
    if (item.kind == EItem::Kind::Value) {
      if (const auto* f = std::get_if<FinishValue>(&item.args[0]); f && i == 0) { base = f->finish; base.where = block.where; continue; }
      reporter_.fail(item.where, "expected a finish keyword in 'finish', found " + type_name(item.args[0]));
    }
    if (item.kind == EItem::Kind::Block) {
      if (k == "reflection") { reflection_block(item, base); continue; }
      if (k == "irid") { irid_block(item, base); continue; }
      if (k == "subsurface") { reporter_.unsupported("finish 'subsurface'", item.where); continue; }
      reporter_.fail(item.where, "'" + k + "' is not a finish block");
    }
    // `diffuse albedo 0.6`: the amount follows the word albedo.
    const EItem* amount = &item;
    if ((k == "diffuse" || k == "phong" || k == "specular") && item.args.empty() && i + 1 < items.size() &&
        items[i + 1].kind == EItem::Kind::Keyword && items[i + 1].keyword == "albedo") {
      amount = &items[++i];
      (k == "diffuse" ? diffuse_albedo : k == "phong" ? phong_albedo : specular_albedo) = true;
    }
    if (k == "ambient") base.ambient = float_or_color(one_value(item), item.arg_where[0], k);
    else if (k == "emission") base.emission = float_or_color(one_value(item), item.arg_where[0], k);
    else if (k == "reflection") {
      // The old form: one colour for every angle.
      base.reflection_max = base.reflection_min = float_or_color(one_value(item), item.arg_where[0], k);
      base.reflection_falloff = 1;
      base.reflection_fresnel = false;
    } else if (k == "reflection_exponent") {
      base.reflection_exponent = one_float(item);
    } else if (k == "diffuse") {
      if (amount->args.empty()) reporter_.fail(amount->after, "expected a float after '" + amount->keyword + "', found " + amount->found);
      if (amount->args.size() > 2) reporter_.fail(amount->arg_where[2], "too many values after 'diffuse'");
      double d, back = 0.0;
      if (!to_float(amount->args[0], d)) reporter_.fail(amount->arg_where[0], "expected a float after 'diffuse', found " + type_name(amount->args[0]));
      if (amount->args.size() == 2 && !to_float(amount->args[1], back))
        reporter_.fail(amount->arg_where[1], "expected a float for the backside diffuse, found " + type_name(amount->args[1]));
      base.diffuse = d;
      base.diffuse_back = back;
    }
    else if (k == "brilliance") base.brilliance = one_float(item);
    else if (k == "crand") base.crand = one_float(item);
    else if (k == "phong") base.phong = one_float(*amount);
    else if (k == "phong_size") base.phong_size = one_float(item);
    else if (k == "specular") base.specular = one_float(*amount);
    else if (k == "roughness") {
      base.roughness = one_float(item);
      if (base.roughness == 0.0) reporter_.warn(item.where, "zero roughness used");
    }
    else if (k == "metallic") base.metallic = flag_value(item, 1.0);
    else if (k == "conserve_energy") base.conserve_energy = flag_value(item, 1.0) != 0.0;
    else if (k == "albedo") reporter_.fail(item.where, "'albedo' must follow diffuse, phong or specular");
    else if (k == "ior" || k == "caustics" || k == "refraction" || k == "fresnel")
      reporter_.unsupported("finish '" + k + "' (POV-Ray 3.0 syntax; use interior { " + k + " })", item.where);
    else if (k == "subsurface") reporter_.unsupported("finish 'subsurface'", item.where);
    else
      reporter_.fail(item.where, "'" + k + "' is not a finish keyword");
  }
  if (diffuse_albedo) {
    base.diffuse *= (base.brilliance + 1.0) / 2.0;
    base.diffuse_back *= (base.brilliance + 1.0) / 2.0;
  }
  if (phong_albedo) base.phong *= (base.phong_size + 1.0) / 2.0;
  if (specular_albedo) {
    // POV-Ray's formula is in terms of its stored exponent, 1/roughness.
    const double r = base.roughness != 0.0 ? 1.0 / base.roughness : 0.0;
    base.specular *= (r + 2.0) / (4.0 * (2.0 - std::pow(2.0, -r / 2.0)));
  }
  return base;
}

void SceneBuilder::reflection_block(const EItem& block, description::Finish& f) {
  // reflection { colour_min [, colour_max] [fresnel on] [falloff F]
  //              [exponent E] [metallic M] } ("Reflection"): one colour
  // means min = max; fresnel without a second colour makes min 0.
  auto rgb = [](const Color5& c) { return Rgb(c.red, c.green, c.blue); };
  int colours = 0;
  f.reflection_falloff = 1.0;
  f.reflection_fresnel = false;
  for (const auto& item : block.children) {
    if (item.kind == EItem::Kind::Value) {
      Color5 c;
      if (colours >= 2 || !to_color(item.args[0], c))
        reporter_.fail(item.where, colours >= 2 ? "too many colours in 'reflection' (it takes a minimum and a maximum)"
                                                : "expected a colour in 'reflection', found " + type_name(item.args[0]));
      if (colours == 0) f.reflection_min = f.reflection_max = rgb(c);
      else f.reflection_max = rgb(c);
      ++colours;
      continue;
    }
    const std::string& k = item.keyword;
    if (item.kind != EItem::Kind::Keyword) reporter_.fail(item.where, "'" + k + "' is not allowed in 'reflection'");
    if (colours == 0) reporter_.fail(item.where, "'reflection' needs a colour before '" + k + "'");
    if (k == "fresnel") {
      const double v = item.args.empty() ? 1.0 : one_float(item);
      if (v != 0.0 && v != 1.0) reporter_.fail(item.arg_where[0], "fresnel must be true or false");
      f.reflection_fresnel = v != 0.0;
      if (f.reflection_fresnel && colours == 1) f.reflection_min = Rgb(0.0);
    } else if (k == "falloff") {
      f.reflection_falloff = one_float(item);
    } else if (k == "exponent") {
      f.reflection_exponent = one_float(item);
    } else if (k == "metallic") {
      f.reflection_metallic = item.args.empty() ? 1.0 : one_float(item);
    } else {
      reporter_.fail(item.where, "'" + k + "' is not allowed in 'reflection'; it takes fresnel, falloff, exponent, metallic");
    }
  }
  if (colours == 0) reporter_.fail(block.where, "'reflection' needs a colour");
}

void SceneBuilder::irid_block(const EItem& block, description::Finish& f) {
  // irid { amount [thickness T] [turbulence T] } ("Iridescence").
  bool amount = false;
  for (const auto& item : block.children) {
    if (item.kind == EItem::Kind::Value && !amount) {
      if (!to_float(item.args[0], f.irid)) reporter_.fail(item.where, "expected a float in 'irid', found " + type_name(item.args[0]));
      amount = true;
      continue;
    }
    if (item.kind == EItem::Kind::Keyword && item.keyword == "thickness") { f.irid_thickness = one_float(item); continue; }
    if (item.kind == EItem::Kind::Keyword && item.keyword == "turbulence") {
      Vec3 t;
      if (!to_vec3(one_value(item), t)) reporter_.fail(item.arg_where[0], "expected a float or vector after 'turbulence'");
      f.irid_turbulence = t.x;
      if (t.x != 0.0) reporter_.unsupported("irid 'turbulence'", item.where);
      continue;
    }
    reporter_.fail(item.where, "'" + item.keyword + "' is not allowed in 'irid'; it takes an amount, thickness, turbulence");
  }
  if (!amount) reporter_.fail(block.where, "'irid' needs an amount");
}

description::Interior SceneBuilder::interior(const EItem& block, description::Interior base) {
  // POV-Ray 3.7 "Interior" (parser: Parse_Interior).
  base.where = block.where;
  for (std::size_t i = 0; i < block.children.size(); ++i) {
    const EItem& item = block.children[i];
    const std::string& k = item.keyword;
    if (item.kind == EItem::Kind::Value) {
      if (const auto* v = std::get_if<InteriorValue>(&item.args[0]); v && i == 0) {
        base = v->interior;
        base.where = block.where;
        continue;
      }
      reporter_.fail(item.where, "expected an interior keyword in 'interior', found " + type_name(item.args[0]));
    }
    if (item.kind == EItem::Kind::Block) {
      if (k == "media") { reporter_.unsupported("'media'", item.where); continue; }
      reporter_.fail(item.where, "'" + k + "' is not allowed in 'interior'");
    }
    if (k == "ior") base.ior = one_float(item);
    else if (k == "dispersion") {
      base.dispersion = one_float(item);
      if (base.dispersion != 1.0) reporter_.unsupported("interior 'dispersion' (rendered without)", item.where);
    } else if (k == "dispersion_samples") {
      const double n = one_float(item);
      if (n < 2) reporter_.fail(item.arg_where[0], "dispersion samples minimum is 2");
      base.dispersion_samples = static_cast<int>(n);
    } else if (k == "caustics") base.caustics = one_float(item);
    else if (k == "fade_distance") base.fade_distance = one_float(item);
    else if (k == "fade_power") base.fade_power = one_float(item);
    else if (k == "fade_color" || k == "fade_colour") {
      const Color5 c = one_color(item);
      base.fade_color = Rgb(c.red, c.green, c.blue);
    } else if (k == "refraction") {
      base.refraction = one_float(item);
      reporter_.warn(item.where, "'refraction' is unnecessary to turn on refraction; to attenuate, use fade_power and fade_distance");
    } else {
      reporter_.fail(item.where, "'" + k + "' is not an interior keyword");
    }
  }
  // An ior of 0 means the atmosphere's (POV-Ray's Post_Process).
  if (base.ior == 0.0) base.ior = 1.0;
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
