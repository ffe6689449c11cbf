// SceneBuilder: sky_sphere, fog and rainbow: what a ray meets outside
// every object.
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

namespace {

/// The items of a rainbow as Parse_Rainbow reads them, before it makes its
/// vectors perpendicular and its angles radians.
struct RainbowItems {
  description::Rainbow r;
  double angle = 0.0, width = 0.0;       ///< degrees
  double arc = 180.0, falloff = 180.0;   ///< degrees, or POV-Ray's raw 180 when not given
  bool arc_given = false, falloff_given = false;
  Vec3 direction{0.0}, up{0.0, 1.0, 0.0};
};

}  // namespace

description::Rainbow SceneBuilder::rainbow(const EItem& block) {
  // POV-Ray 3.7 "Rainbow" (parser: Parse_Rainbow): a declared rainbow
  // first, then angle, width, distance, jitter, direction, up, arc_angle,
  // falloff_angle and a colour map; then the checks and the set-up
  // Parse_Rainbow does (falloff angle defaults to the arc angle, up made
  // perpendicular to the direction, angles to radians, arc and falloff
  // halved, the band's inner edge at angle - width / 2).
  RainbowItems in;
  auto read = [&](auto& self, const EItem& b) -> void {
    for (std::size_t i = 0; i < b.children.size(); ++i) {
      const EItem& item = b.children[i];
      const std::string& k = item.keyword;
      if (item.kind == EItem::Kind::Value) {
        const auto* declared = std::get_if<BlockValue>(&item.args[0]);
        if (declared && declared->keyword == "rainbow" && i == 0) {
          self(self, *declared->block);
          continue;
        }
        reporter_.fail(item.where, "expected a rainbow item, found " + type_name(item.args[0]));
      }
      if (item.kind == EItem::Kind::Block && (k == "color_map" || k == "colour_map")) {
        in.r.color_map = color_map(item);
        continue;
      }
      if (item.kind == EItem::Kind::Keyword) {
        auto vector = [&](Vec3& v) {
          if (!to_vec3(one_value(item), v)) reporter_.fail(item.arg_where[0], "expected a vector after '" + k + "'");
        };
        if (k == "angle") { in.angle = one_float(item); continue; }
        if (k == "width") { in.width = one_float(item); continue; }
        if (k == "distance") { in.r.distance = one_float(item); continue; }
        if (k == "jitter") { in.r.jitter = one_float(item); continue; }
        if (k == "direction") { vector(in.direction); continue; }
        if (k == "up") { vector(in.up); continue; }
        if (k == "falloff_angle" || k == "arc_angle") {
          const double a = one_float(item);
          if (a < 0.0 || a > 360.0)
            reporter_.fail(item.arg_where[0], std::string("illegal ") + (k == "arc_angle" ? "arc" : "falloff") +
                                                  " angle in rainbow (use a value from 0 to 360 degrees)");
          if (k == "arc_angle") { in.arc = a; in.arc_given = true; }
          else { in.falloff = a; in.falloff_given = true; }
          continue;
        }
      }
      reporter_.fail(item.where, "'" + k + "' is not allowed in 'rainbow'");
    }
  };
  read(read, block);
  description::Rainbow r = in.r;
  r.where = block.where;
  const double half = kPi / 360.0;  // POV-Ray's M_PI_360
  r.arc_angle = in.arc_given ? in.arc * half : in.arc;
  r.falloff_angle = in.falloff_given ? in.falloff * half : in.falloff;
  if (in.arc_given && !in.falloff_given) r.falloff_angle = r.arc_angle;
  if (r.arc_angle < r.falloff_angle) reporter_.fail(block.where, "arc angle is smaller than falloff angle in rainbow");
  r.falloff_width = r.arc_angle - r.falloff_angle;
  constexpr double kEpsilon = 1e-10;  // POV-Ray's EPSILON
  if (std::abs(glm::dot(in.direction, in.direction)) < kEpsilon) reporter_.fail(block.where, "rainbow's direction vector is zero");
  if (std::abs(glm::dot(in.up, in.up)) < kEpsilon) reporter_.fail(block.where, "rainbow's up vector is zero");
  r.direction = glm::normalize(in.direction);
  Vec3 up = glm::normalize(in.up);
  if (std::abs(1.0 - std::abs(glm::dot(up, r.direction))) < kEpsilon)
    reporter_.fail(block.where, "rainbow's up and direction vectors are co-linear");
  r.right = glm::normalize(glm::cross(up, r.direction));
  r.up = glm::normalize(glm::cross(r.direction, r.right));
  r.angle = (in.angle - 0.5 * in.width) * (kPi / 180.0);
  r.width = in.width * (kPi / 180.0);
  return r;
}

}  // namespace vermeer::lang
