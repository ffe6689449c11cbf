// SceneBuilder: sky_sphere (and, later, fog and rainbow): what a ray meets
// outside every object.
#include "scene_builder.hpp"

#include "scene_builder_internal.hpp"

#include <algorithm>

namespace vermeer::lang {

description::SkySphere SceneBuilder::sky_sphere(const EItem& block, description::SkySphere base) {
  // POV-Ray 3.7 "Sky Sphere" (parser: Parse_Skysphere): a declared sky
  // sphere first, then pigments (each a layer over the ones before),
  // emission and transforms of the whole sphere.
  base.where = block.where;
  for (std::size_t i = 0; i < block.children.size(); ++i) {
    const EItem& item = block.children[i];
    const std::string& k = item.keyword;
    if (item.kind == EItem::Kind::Value) {
      const auto* declared = std::get_if<BlockValue>(&item.args[0]);
      if (declared && declared->keyword == "sky_sphere" && i == 0) {
        base = sky_sphere(*declared->block, base);
        base.where = block.where;
        continue;
      }
      reporter_.fail(item.where, "expected a sky_sphere item, found " + type_name(item.args[0]));
    }
    if (auto m = transform_item(item)) { base.transform = *m * base.transform; continue; }
    if (item.kind == EItem::Kind::Block && k == "pigment") {
      base.pigments.push_back(pigment(item, description::Pigment{}));
      continue;
    }
    if (item.kind == EItem::Kind::Keyword && k == "emission") {
      const Value& v = one_value(item);
      if (const double* f = std::get_if<double>(&v)) { base.emission = Rgb(*f); continue; }
      const Color5 c = one_color(item);
      base.emission = Rgb(c.red, c.green, c.blue);
      continue;
    }
    reporter_.fail(item.where, "'" + k + "' is not allowed in 'sky_sphere'; it takes pigment, emission and transforms");
  }
  if (base.pigments.empty()) reporter_.fail(block.where, "empty sky_sphere statement (it needs a pigment)");
  return base;
}

description::Fog SceneBuilder::fog(const EItem& block, description::Fog base) {
  // POV-Ray 3.7 "Fog" (parser: Parse_Fog): a declared fog first, then its
  // colour, distance, type, ground fog's offset and altitude, turbulence;
  // rotate, scale, matrix and transform turn its up vector.
  base.where = block.where;
  for (std::size_t i = 0; i < block.children.size(); ++i) {
    const EItem& item = block.children[i];
    const std::string& k = item.keyword;
    if (item.kind == EItem::Kind::Value) {
      const auto* declared = std::get_if<BlockValue>(&item.args[0]);
      if (declared && declared->keyword == "fog" && i == 0) {
        base = fog(*declared->block, base);
        base.where = block.where;
        continue;
      }
      Color5 c;
      if (to_color(item.args[0], c) && !std::holds_alternative<double>(item.args[0])) { base.color = c; continue; }
      double d;
      if (to_float(item.args[0], d)) {
        reporter_.warn(item.where, "should use the distance keyword in 'fog'");
        base.distance = d;
        continue;
      }
      reporter_.fail(item.where, "expected a fog item, found " + type_name(item.args[0]));
    }
    if (item.kind == EItem::Kind::Keyword) {
      if (k == "translate") { reporter_.warn(item.where, "a fog's up vector can't be translated"); continue; }
      if (auto m = transform_item(item)) { base.up = Vec3(*m * Vec4(base.up, 0.0)); continue; }
      if (k == "distance" || k == "fog_type" || k == "fog_offset" || k == "fog_alt" || k == "turb_depth") {
        // A colour may follow the number without a comma (`distance 40
        // color rgb 1`): the evaluator gives it to the keyword.
        if (item.args.size() > 1) {
          EItem number = item;
          number.args.resize(1);
          number.arg_where.resize(1);
          EItem rest;
          rest.keyword = "fog";
          rest.where = block.where;
          for (std::size_t a = 1; a < item.args.size(); ++a) {
            EItem v;
            v.kind = EItem::Kind::Value;
            v.where = item.arg_where[a];
            v.args = {item.args[a]};
            rest.children.push_back(std::move(v));
          }
          EItem both;
          both.keyword = "fog";
          both.where = block.where;
          both.children.push_back(std::move(number));
          for (auto& c : rest.children) both.children.push_back(std::move(c));
          base = fog(both, base);
          continue;
        }
      }
      if (k == "distance") { base.distance = one_float(item); continue; }
      if (k == "fog_type") {
        base.type = static_cast<int>(one_float(item));
        if (base.type < 1 || base.type > 2) reporter_.warn(item.where, "unknown fog type");
        continue;
      }
      if (k == "fog_offset") { base.offset = one_float(item); continue; }
      if (k == "fog_alt") { base.alt = one_float(item); continue; }
      if (k == "turb_depth") { base.turb_depth = one_float(item); continue; }
      if (k == "up") {
        if (!to_vec3(one_value(item), base.up)) reporter_.fail(item.arg_where[0], "expected a vector after 'up'");
        continue;
      }
      if (k == "turbulence") {
        if (!to_vec3(one_value(item), base.turbulence)) reporter_.fail(item.arg_where[0], "expected a vector after 'turbulence'");
        base.turbulent = true;
        continue;
      }
      if (k == "octaves") { base.octaves = std::clamp(static_cast<int>(one_float(item)), 1, 10); base.turbulent = true; continue; }
      if (k == "omega") { base.omega = one_float(item); base.turbulent = true; continue; }
      if (k == "lambda") { base.lambda = one_float(item); base.turbulent = true; continue; }
    }
    if (item.kind == EItem::Kind::Block && k == "transform") {
      base.up = Vec3(transform_block(item) * Vec4(base.up, 0.0));
      continue;
    }
    reporter_.fail(item.where, "'" + k + "' is not allowed in 'fog'");
  }
  const double len = glm::length(base.up);
  if (len > 0) base.up /= len;
  return base;
}

}  // namespace vermeer::lang
