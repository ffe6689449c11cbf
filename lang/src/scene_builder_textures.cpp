// SceneBuilder: pigment, finish, texture and #default blocks.
#include "scene_builder.hpp"

#include "scene_builder_internal.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iterator>
#include <optional>
#include <utility>

namespace vermeer::lang {

// ---------------------------------------------------------------- textures

namespace {

using description::Pattern;

/// Patterns written as a bare keyword (or, for gradient, with a vector).
std::optional<Pattern> pattern_word(const std::string& k) {
  static const std::pair<const char*, Pattern> words[] = {
      {"checker", Pattern::Checker},   {"gradient", Pattern::Gradient},       {"hexagon", Pattern::Hexagon},
      {"brick", Pattern::Brick},       {"radial", Pattern::Radial},           {"onion", Pattern::Onion},
      {"spherical", Pattern::Spherical}, {"cylindrical", Pattern::Cylindrical}, {"planar", Pattern::Planar},
      {"boxed", Pattern::Boxed},       {"leopard", Pattern::Leopard},         {"quilted", Pattern::Quilted},
      {"bozo", Pattern::Bozo},         {"spotted", Pattern::Spotted},         {"granite", Pattern::Granite},
      {"marble", Pattern::Marble},     {"wood", Pattern::Wood},               {"agate", Pattern::Agate},
      {"bumps", Pattern::Bumps},       {"dents", Pattern::Dents},             {"ripples", Pattern::Ripples},
      {"waves", Pattern::Waves},       {"wrinkles", Pattern::Wrinkles},       {"crackle", Pattern::Crackle},
      {"cells", Pattern::Cells},       {"spiral1", Pattern::Spiral1},         {"spiral2", Pattern::Spiral2},
      {"average", Pattern::Average},   {"mandel", Pattern::Mandel},           {"julia", Pattern::Julia},
      {"tiling", Pattern::Tiling},
  };
  for (const auto& [word, pattern] : words)
    if (k == word) return pattern;
  return std::nullopt;
}

/// How many colours a pattern's list form takes (`checker C1, C2`), 0 for
/// patterns that take none.
std::size_t list_size(Pattern p) {
  switch (p) {
    case Pattern::Checker: case Pattern::Brick: return 2;
    case Pattern::Hexagon: return 3;
    default: return 0;
  }
}

bool pattern_not_rendered(const std::string& k) {
  return          k == "facets" || k == "image_pattern" || k == "object" || k == "square" || k == "triangular" || k == "cubic" ||
         k == "pavement" || k == "aoi" || k == "density_file";
}

/// `slope <direction>` or `slope { [point_at] <direction> [, low [, high]]
/// [altitude <direction> [, low [, high]]] }` (Parse_Pattern's SLOPE_TOKEN):
/// the values in the order written, the keywords splitting them into the
/// slope part and the altitude part. Errors as POV-Ray's parser gives them.
template <class Fail, class Warn>
description::SlopePattern slope_pattern(const EItem& item, Fail fail, Warn warn) {
  description::SlopePattern s;
  struct Part { std::vector<const Value*> values; std::vector<SourceLocation> where; };
  Part slope_part, altitude_part;
  bool altitude_given = false;
  Part* part = &slope_part;
  auto take = [&](const EItem& it) {
    for (std::size_t i = 0; i < it.args.size(); ++i) {
      part->values.push_back(&it.args[i]);
      part->where.push_back(i < it.arg_where.size() ? it.arg_where[i] : it.where);
    }
  };
  if (item.kind == EItem::Kind::Keyword) {
    take(item);
  } else {
    for (const EItem& child : item.children) {
      if (child.kind == EItem::Kind::Value) {
        take(child);
      } else if (child.kind == EItem::Kind::Keyword && child.keyword == "point_at") {
        if (!slope_part.values.empty() || altitude_given) fail(child.where, "'point_at' must come first in 'slope'");
        s.point_at = true;
        take(child);
      } else if (child.kind == EItem::Kind::Keyword && child.keyword == "altitude") {
        if (s.point_at) fail(child.where, "Keyword 'altitude' cannot be used with 'point_at' in slope pattern.");
        if (altitude_given) fail(child.where, "'altitude' is given twice in 'slope'");
        altitude_given = true;
        part = &altitude_part;
        take(child);
      } else {
        fail(child.where, "expected a vector, 'point_at' or 'altitude' in 'slope', found '" + child.keyword + "'");
      }
    }
  }
  // Each part: a vector, then at most a low and a high end (0 when left out).
  auto read = [&](Part& p, const char* what, Vec3& vector, double& low, double& width, const SourceLocation& at) {
    if (p.values.empty() || !to_vec3(*p.values[0], vector))
      fail(p.values.empty() ? at : p.where[0], std::string("expected a vector for the ") + what + " in 'slope'");
    if (p.values.size() > 3) fail(p.where[3], std::string("too many values for the ") + what + " in 'slope'");
    double lo = 0.0, hi = 0.0;
    if (p.values.size() > 1 && !to_float(*p.values[1], lo)) fail(p.where[1], "expected a float in 'slope'");
    if (p.values.size() > 2 && !to_float(*p.values[2], hi)) fail(p.where[2], "expected a float in 'slope'");
    if (hi != 0.0 && hi == lo) {
      warn(p.where[1], std::string("Zero ") + (&p == &slope_part ? "slope" : "gradient") + " range, ignoring.");
      low = width = 0.0;
    } else {
      low = lo;
      width = hi - lo;
    }
  };
  read(slope_part, "slope direction", s.direction, s.low, s.width, item.where);
  if (altitude_given) read(altitude_part, "altitude", s.altitude, s.altitude_low, s.altitude_width, item.where);
  if (s.point_at) return s;  // the point as written; weights 1 and 0
  const double slope_len = glm::length(s.direction), altitude_len = glm::length(s.altitude);
  if (slope_len + altitude_len == 0.0) fail(item.where, "Zero length for both slope and gradient.");
  if (slope_len != 0.0) s.direction /= slope_len;
  if (altitude_len != 0.0) s.altitude /= altitude_len;
  s.slope_weight = slope_len / (slope_len + altitude_len);
  s.altitude_weight = 1.0 - s.slope_weight;
  return s;
}

/// The shape texture_map and normal_map share ("Texture Maps", "Normal
/// Maps"): a declared map first, then `[value body]` entries. The value may
/// be left out (a weight of 1, for `average`); the body is one
/// `texture { }` / `normal { }` block, a declared value, or that block's
/// items written bare (`[0.3 marble turbulence 0.5]`).
struct EntryMapSyntax {
  const char* map_keyword;    ///< "texture_map"
  const char* body_keyword;   ///< "texture"
  const char* entry_message;  ///< when an item is not an entry
  const char* body_message;   ///< when an entry has no value or body
  const char* empty_message;
  std::size_t max_entries;    ///< 0: no limit
  const char* long_message;
};

template <class Entry, class DeclaredMap, class ReadBody>
std::vector<Entry> read_entry_map(const EItem& block, const EntryMapSyntax& syntax, Reporter& reporter,
                                  DeclaredMap declared_map, ReadBody read_body) {
  std::vector<Entry> map;
  for (const auto& entry : block.children) {
    if (entry.kind == EItem::Kind::Value) {
      const auto* declared = std::get_if<BlockValue>(&entry.args[0]);
      if (declared && declared->keyword == syntax.map_keyword && map.empty()) {
        map = declared_map(*declared->block);
        continue;
      }
    }
    if (entry.kind != EItem::Kind::Block || entry.keyword != "[") reporter.fail(entry.where, syntax.entry_message);
    Entry e;
    bool value = false, given = false;
    if (!entry.children.empty() && entry.children[0].kind == EItem::Kind::Value)
      value = to_float(entry.children[0].args[0], e.value);
    const std::size_t skip = value ? 1 : 0;
    if (!value && !entry.children.empty()) {
      e.value = 1.0;
      value = true;
    }
    if (value) {
      EItem body = entry;
      body.keyword = syntax.body_keyword;
      body.children.assign(entry.children.begin() + static_cast<std::ptrdiff_t>(skip), entry.children.end());
      const bool one_block = body.children.size() == 1 && body.children[0].kind == EItem::Kind::Block &&
                             body.children[0].keyword == syntax.body_keyword;
      read_body(one_block ? body.children[0] : body, e);
      given = !body.children.empty();
    }
    if (!value || !given) reporter.fail(entry.where, syntax.body_message);
    if (syntax.max_entries && map.size() >= syntax.max_entries) reporter.fail(entry.where, syntax.long_message);
    map.push_back(std::move(e));
  }
  if (map.empty()) reporter.fail(block.where, syntax.empty_message);
  return map;
}

}  // namespace

std::vector<description::ColorMapEntry> SceneBuilder::color_map(const EItem& block) {
  // color_map { [value colour] ... } ("Color Maps"): entries in ascending
  // order of value; a map needs at least one.
  std::vector<description::ColorMapEntry> map;
  for (const auto& entry : block.children) {
    if (entry.kind == EItem::Kind::Value && map.empty()) {
      // A declared map: `color_map { Name }`.
      if (const auto* m = std::get_if<ColorMapValue>(&entry.args[0])) { map = m->map; continue; }
    }
    if (entry.kind != EItem::Kind::Block || entry.keyword != "[")
      reporter_.fail(entry.where, "expected '[ value colour ]' in '" + block.keyword + "'");
    std::vector<const EItem*> values;
    for (const auto& v : entry.children) {
      if (v.kind != EItem::Kind::Value) reporter_.fail(v.where, "expected a value and a colour in '[ ]'");
      values.push_back(&v);
    }
    // POV-Ray's old form `[v1 v2 colour1 colour2]` is two entries of the new one.
    if (values.size() != 2 && values.size() != 4) reporter_.fail(entry.where, "a colour map entry is '[ value colour ]'");
    for (size_t at = 0; at + 1 < values.size(); at += values.size() == 4 ? 1 : 2) {
      const EItem* value = values[at];
      const EItem* colour = values[values.size() == 4 ? at + 2 : at + 1];
      description::ColorMapEntry e;
      if (!to_float(value->args[0], e.value))
        reporter_.fail(value->where, "expected a float in '[ ]', found " + type_name(value->args[0]));
      if (!to_color(colour->args[0], e.color))
        reporter_.fail(colour->where, "expected a colour in '[ ]', found " + type_name(colour->args[0]));
      // POV-Ray takes entries as written, even out of order (the old
      // form's ranges overlap); its lookup, like ours, scans them in order.
      if (map.size() >= 256) reporter_.fail(entry.where, "colour map too long (at most 256 entries)");
      map.push_back(e);
      if (values.size() == 4 && at == 1) break;
    }
  }
  if (map.empty()) reporter_.fail(block.where, "a colour map needs at least one entry");
  return map;
}

description::ImageMap SceneBuilder::image_map(const EItem& block, double* bump_size) {
  // image_map { [gif|tga|iff|ppm|pgm|png|jpeg|tiff|sys|exr|hdr|bmp] "file"
  //   [map_type N] [interpolate N] [once] [filter all F] [transmit all T]
  //   [gamma G] [use_color] } (Parse_Image_Map). The file type is known
  // from the file itself; the name is found as an #include file is.
  static const char* const kTypes[] = {"gif", "tga", "iff", "ppm", "pgm", "png", "jpeg", "tiff", "sys", "exr", "hdr", "bmp"};
  description::ImageMap m;
  m.where = block.where;
  bool named = false;
  auto take_name = [&](const Value& v, const SourceLocation& where) {
    const auto* name = std::get_if<std::string>(&v);
    if (!name) reporter_.fail(where, "expected a file name in '" + block.keyword + "', found " + type_name(v));
    std::optional<std::filesystem::path> found;
    if (find_file_) found = find_file_(*name);
    else if (std::error_code ec; std::filesystem::is_regular_file(*name, ec)) found = std::filesystem::path(*name);
    if (!found) reporter_.fail(where, "cannot find image file '" + *name + "'");
    m.file = found->string();
    named = true;
  };
  const auto& items = block.children;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const EItem& item = items[i];
    const std::string& k = item.keyword;
    if (item.kind == EItem::Kind::Value) {
      if (named) reporter_.fail(item.where, "unexpected " + type_name(item.args[0]) + " in '" + block.keyword + "'");
      take_name(item.args[0], item.where);
      continue;
    }
    if (item.kind != EItem::Kind::Keyword) reporter_.fail(item.where, "'" + k + "' is not allowed in '" + block.keyword + "'");
    if (std::find(std::begin(kTypes), std::end(kTypes), k) != std::end(kTypes)) {
      if (!item.args.empty()) take_name(item.args[0], item.arg_where[0]);
      continue;
    }
    if (k == "map_type") {
      const double t = one_float(item);
      if (t != 0 && t != 1 && t != 2 && t != 5) reporter_.fail(item.arg_where[0], "Invalid map_type value (0, 1, 2 or 5).");
      m.map_type = static_cast<int>(t);
    } else if (k == "interpolate") {
      const double t = one_float(item);
      if (t != 2 && t != 3 && t != 4) reporter_.fail(item.arg_where[0], "Invalid interpolate value (2, 3 or 4).");
      m.interpolate = static_cast<int>(t);
    } else if (k == "once") {
      m.once = true;
    } else if (k == "use_color" || k == "use_colour") {
      m.use_index = false;
      continue;
    } else if (bump_size && k == "use_index") {
      m.use_index = true;
    } else if (bump_size && k == "bump_size") {
      *bump_size = one_float(item);
    } else if (k == "gamma") {
      m.gamma = one_float(item);
      if (m.gamma <= 0) reporter_.fail(item.arg_where[0], "the image gamma must be positive");
    } else if (k == "filter" || k == "transmit") {
      // `filter all F` (the `all` and its value follow as one keyword), or
      // `filter N F` for a palette entry.
      double* target = k == "filter" ? &m.filter_all : &m.transmit_all;
      if (item.args.empty() && i + 1 < items.size() && items[i + 1].kind == EItem::Kind::Keyword &&
          items[i + 1].keyword == "all") {
        const EItem& all = items[++i];
        if (!all.args.empty()) {
          *target = one_float(all);
        } else if (i + 1 < items.size() && items[i + 1].kind == EItem::Kind::Value && to_float(items[i + 1].args[0], *target)) {
          ++i;
        } else {
          reporter_.fail(all.after, "expected a float after 'all'");
        }
      } else {
        reporter_.unsupported("image_map '" + k + "' of one palette entry", item.where);
      }
    } else if (k == "repeat" || k == "offset") {
      // `repeat <u, v>` (both above 0), `offset <u, v>` (Parse_Image_Map's
      // Parse_UV_Vect: a float is both).
      Vec3 v;
      if (item.args.size() != 1 || !to_vec3(item.args[0], v))
        reporter_.fail(item.args.empty() ? item.after : item.arg_where[0], "expected <u, v> after '" + k + "'");
      if (k == "repeat") {
        if (!(v.x > 0.0 && v.y > 0.0)) reporter_.fail(item.arg_where[0], "Zero or Negative Image Repeat Vector.");
        m.repeat = Vec2(v.x, v.y);
      } else {
        m.offset = Vec2(v.x, v.y);
      }
    } else if (k == "use_index" || k == "use_alpha" || k == "premultiplied" || k == "alpha") {
      reporter_.unsupported(block.keyword + " '" + k + "'", item.where);
    } else {
      reporter_.fail(item.where, "'" + k + "' is not allowed in '" + block.keyword + "'");
    }
  }
  if (!named) reporter_.fail(block.where, "'" + block.keyword + "' needs a file name");
  m.data = bump_size != nullptr;
  return m;
}

description::Warp SceneBuilder::warp(const EItem& block) {
  // Parse_Warp: one kind, then its modifiers.
  using description::WarpKind;
  description::Warp w;
  bool kind_given = false;
  auto vec = [&](const EItem& item, std::size_t i, const char* what) {
    Vec3 v;
    if (item.args.size() <= i || !to_vec3(item.args[i], v))
      reporter_.fail(item.args.size() > i ? item.arg_where[i] : item.after, std::string("expected ") + what + " after '" + item.keyword + "'");
    return v;
  };
  auto modifier_of = [&](const EItem& item, WarpKind kind, const char* kind_name) {
    if (!kind_given || w.kind != kind)
      reporter_.fail(item.where, "'" + item.keyword + "' is only allowed after '" + kind_name + "' in 'warp'");
  };
  // POV-Ray's Check_BH_Parameters, run after a black hole's repeat and its
  // turbulence once it repeats: along each repeated axis the centre is at
  // least the radius from 0, and the block holds the hole, radius and
  // uncertainty (the repeat grows, with a warning); a repeat below EPSILON
  // is dropped.
  bool hole_repeats = false;
  auto check_black_hole = [&](const EItem& item) {
    if (!hole_repeats) return;
    static const char* const axis_name[] = {"X", "Y", "Z"};
    for (int i = 0; i < 3; ++i) {
      if (!(w.repeat[i] > 0.0)) continue;
      if (w.center[i] < w.radius) w.center[i] = w.radius;
      const double needed = w.center[i] + w.radius + w.uncertainty[i];
      if (w.repeat[i] < needed) {
        w.repeat[i] = needed;
        reporter_.warn(item.where, std::string("black hole repeat vector ") + axis_name[i] + " too small; increased to " +
                                       std::to_string(needed));
      }
      if (w.repeat[i] < 1e-10) {
        reporter_.warn(item.where, std::string("black hole repeat vector ") + axis_name[i] + " is less than EPSILON; ignored");
        w.repeat[i] = 0.0;
      }
    }
  };
  static const std::pair<const char*, WarpKind> kinds[] = {
      {"turbulence", WarpKind::Turbulence}, {"repeat", WarpKind::Repeat},       {"black_hole", WarpKind::BlackHole},
      {"cylindrical", WarpKind::Cylindrical}, {"spherical", WarpKind::Spherical}, {"toroidal", WarpKind::Toroidal},
      {"planar", WarpKind::Planar},         {"cubic", WarpKind::Cubic},
  };
  for (const auto& item : block.children) {
    const std::string& k = item.keyword;
    if (item.kind != EItem::Kind::Keyword) reporter_.fail(item.where, "expected a warp type in 'warp'");
    // black_hole's own repeat and turbulence are modifiers, not kinds.
    const bool hole_modifier = kind_given && w.kind == WarpKind::BlackHole && (k == "repeat" || k == "turbulence");
    const auto* kind = std::find_if(std::begin(kinds), std::end(kinds), [&](const auto& e) { return k == e.first; });
    if (kind != std::end(kinds) && !hole_modifier) {
      if (kind_given) reporter_.fail(item.where, "a warp takes one type; write another 'warp { }' for '" + k + "'");
      kind_given = true;
      w.kind = kind->second;
      switch (w.kind) {
        case WarpKind::Turbulence: w.turbulence = vec(item, 0, "a float or vector"); break;
        case WarpKind::Repeat: {
          const Vec3 r = vec(item, 0, "a vector");
          const int axes = (r.x != 0) + (r.y != 0) + (r.z != 0);
          if (axes > 1) reporter_.fail(item.arg_where[0], "Can only repeat along 1 axis.");
          if (axes == 0) reporter_.fail(item.arg_where[0], "No axis specified in repeat.");
          w.axis = r.x != 0 ? 0 : r.y != 0 ? 1 : 2;
          w.width = r[w.axis];
          break;
        }
        case WarpKind::BlackHole: {
          w.center = vec(item, 0, "a centre");
          double radius;
          if (item.args.size() < 2 || !to_float(item.args[1], radius))
            reporter_.fail(item.args.size() > 1 ? item.arg_where[1] : item.after, "expected a radius after the black hole's centre");
          w.radius = radius;
          break;
        }
        case WarpKind::Planar:
          if (!item.args.empty()) {
            const Vec3 o = vec(item, 0, "a vector");
            if (glm::length(o) == 0.0) reporter_.fail(item.arg_where[0], "the planar warp's orientation must not be zero");
            w.orientation = o / glm::length(o);
            double off = 0.0;
            if (item.args.size() > 1 && !to_float(item.args[1], off)) reporter_.fail(item.arg_where[1], "expected a float offset");
            w.plane_offset = off;
          }
          break;
        default:
          if (!item.args.empty()) reporter_.fail(item.arg_where[0], "'" + k + "' takes no values here");
      }
      continue;
    }
    if (k == "octaves") { modifier_of(item, WarpKind::Turbulence, "turbulence"); w.octaves = std::clamp(static_cast<int>(one_float(item)), 1, 10); }
    else if (k == "omega") { modifier_of(item, WarpKind::Turbulence, "turbulence"); w.omega = one_float(item); }
    else if (k == "lambda") { modifier_of(item, WarpKind::Turbulence, "turbulence"); w.lambda = one_float(item); }
    else if (k == "offset") { modifier_of(item, WarpKind::Repeat, "repeat"); w.offset = vec(item, 0, "a vector"); }
    else if (k == "flip") {
      modifier_of(item, WarpKind::Repeat, "repeat");
      const Vec3 f = vec(item, 0, "a vector");
      w.flip = Vec3(f.x != 0 ? -1.0 : 1.0, f.y != 0 ? -1.0 : 1.0, f.z != 0 ? -1.0 : 1.0);
    }
    else if (k == "strength") { modifier_of(item, WarpKind::BlackHole, "black_hole"); w.strength = one_float(item); }
    else if (k == "falloff") { modifier_of(item, WarpKind::BlackHole, "black_hole"); w.falloff = one_float(item); }
    else if (k == "inverse") { modifier_of(item, WarpKind::BlackHole, "black_hole"); w.inverse = true; }
    else if (k == "type") {
      modifier_of(item, WarpKind::BlackHole, "black_hole");
      if (one_float(item) != 0.0) reporter_.unsupported("black_hole 'type' other than 0 (no effect, as in POV-Ray 3.7)", item.where);
    }
    else if (k == "repeat") {
      w.repeat = vec(item, 0, "a vector");
      hole_repeats = true;
      check_black_hole(item);
    }
    else if (k == "turbulence") {
      w.uncertainty = vec(item, 0, "a vector");
      check_black_hole(item);
    }
    else if (k == "orientation") {
      if (!kind_given || (w.kind != WarpKind::Cylindrical && w.kind != WarpKind::Spherical && w.kind != WarpKind::Toroidal))
        reporter_.fail(item.where, "'orientation' is only allowed after cylindrical, spherical or toroidal in 'warp'");
      const Vec3 o = vec(item, 0, "a vector");
      if (glm::length(o) == 0.0) reporter_.fail(item.arg_where[0], "the warp's orientation must not be zero");
      w.orientation = o / glm::length(o);
    }
    else if (k == "dist_exp") {
      if (!kind_given || (w.kind != WarpKind::Cylindrical && w.kind != WarpKind::Spherical && w.kind != WarpKind::Toroidal))
        reporter_.fail(item.where, "'dist_exp' is only allowed after cylindrical, spherical or toroidal in 'warp'");
      w.dist_exp = one_float(item);
    }
    else if (k == "major_radius") { modifier_of(item, WarpKind::Toroidal, "toroidal"); w.major_radius = one_float(item); }
    else reporter_.fail(item.where, "'" + k + "' is not allowed in 'warp'");
  }
  if (!kind_given) reporter_.fail(block.where, "Empty warp statement.");
  return w;
}

description::Pigment SceneBuilder::pigment(const EItem& block, description::Pigment base) {
  // POV-Ray 3.7 "Pigment" (parser: Parse_Pigment, Parse_Pattern). Its
  // transforms move the pattern; they compose in order into
  // `transform` (pattern space to the space the pigment is written in).
  base.where = block.where;
  bool map_given = !base.color_map.empty() && base.patterned();
  bool listed_pigments = false;
  int pending_magnet = 0;  ///< `magnet N` before its mandel or julia
  for (const auto& item : block.children) {
    const std::string& k = item.keyword;
    if (item.kind == EItem::Kind::Value) {
      const Value& v = item.args[0];
      if (const auto* p = std::get_if<PigmentValue>(&v)) {
        base = p->pigment;
        base.where = block.where;
        map_given = base.patterned();
        continue;
      }

      // A bare float or vector is not a colour here: POV-Ray 3.7 rejects
      // `pigment { 3 }` and `pigment { <1,0,0> }` (only `color 3` promotes).
      Color5 c;
      if (!std::holds_alternative<Color5>(v) || !to_color(v, c))
        reporter_.fail(item.where, "expected a colour in 'pigment', found " + type_name(v));
      base.pattern = Pattern::Plain;
      base.color = c;
      continue;
    }
    if (auto m = transform_item(item)) { base.transform = *m * base.transform; continue; }
    if (item.kind == EItem::Kind::Block && (k == "color_map" || k == "colour_map")) {
      base.color_map = color_map(item);
      map_given = true;
      continue;
    }
    if (item.kind == EItem::Kind::Block && k == "function" && !item.args.empty()) {
      // `pigment { function { ... } }` ("Function as pattern"): the
      // function's value at the pattern's point.
      const auto* f = std::get_if<FunctionValue>(&item.args[0]);
      if (!f || !f->program) {
        reporter_.unsupported("pigment function" + (f ? " (" + f->compile_message() + ")" : std::string()), item.where);
        continue;
      }
      base.pattern = Pattern::Function;
      base.function = f->program;
      continue;
    }
    if (item.kind == EItem::Kind::Block && k == "pigment_pattern") {
      // `pigment_pattern { pigment }` ("Pigment Pattern"): the grey of the
      // pigment's colour (pattern.cpp's pigment_pattern), read as a
      // pigment function's .gray is.
      auto f = std::make_shared<Function>();
      f->parameters = {"x", "y", "z"};
      f->where = item.where;
      f->code = {{FunctionOpCode::Argument, 0}, {FunctionOpCode::Argument, 1}, {FunctionOpCode::Argument, 2},
                 {FunctionOpCode::Read, 0}};
      f->pigment_reads = {{std::make_shared<const description::Pigment>(pigment(item, description::Pigment{})),
                           FunctionPigmentRead::Gray}};
      base.pattern = Pattern::Function;
      base.function = std::move(f);
      continue;
    }
    if (item.kind == EItem::Kind::Block && k == "pigment_map") {
      base.pigment_map = pigment_map(item);
      continue;
    }
    if (k == "slope" && (item.kind == EItem::Kind::Block || item.kind == EItem::Kind::Keyword)) {
      // "Slope": the shading normal's angle (and the altitude), 0 to 1.
      base.pattern = Pattern::Slope;
      base.slope = slope_pattern(
          item, [&](const SourceLocation& at, const std::string& m) { reporter_.fail(at, m); },
          [&](const SourceLocation& at, const std::string& m) { reporter_.warn(at, m); });
      continue;
    }
    if (item.kind == EItem::Kind::Block && k == "pigment" && base.patterned()) {
      // The list form, `checker pigment { A } pigment { B }`: entries at
      // 0, 1, 2 (Parse_Blend_List); a first one replaces any map.
      if (!listed_pigments) base.pigment_map.clear();
      listed_pigments = true;
      description::PigmentMapEntry e;
      e.value = static_cast<double>(base.pigment_map.size());
      e.pigment = pigment(item, description::Pigment{});
      base.pigment_map.push_back(std::move(e));
      continue;
    }
    if (item.kind == EItem::Kind::Block && k == "warp") {
      description::Warp w = warp(item);
      w.space = base.transform;
      w.space_inverse = glm::inverse(base.transform);
      base.warps.push_back(w);
      continue;
    }
    if (item.kind == EItem::Kind::Block && k == "image_map") {
      base.pattern = Pattern::ImageMap;
      base.image = image_map(item);
      base.frequency = 1.0;
      continue;
    }
    if (item.kind == EItem::Kind::Keyword && k == "uv_mapping") {
      // Parse_Pattern's UV_MAP_PATTERN: the rest of the block is a pigment
      // read at the surface's (u, v, 0); transforms before it and those of
      // the texture and object around it do not move it.
      if (!item.args.empty()) reporter_.fail(item.arg_where[0], "'uv_mapping' takes no values");
      base.uv_mapping = true;
      base.transform = Mat4(1.0);
      continue;
    }
    if (item.kind == EItem::Kind::Keyword) {
      if (auto pattern = pattern_word(k)) {
        base.pattern = *pattern;
        // Discrete patterns use their value as it is (Parse_Pattern sets
        // frequency 0 for them); mortar and brick size start at POV-Ray's.
        if (*pattern == Pattern::Checker || *pattern == Pattern::Hexagon || *pattern == Pattern::Brick ||
            *pattern == Pattern::Quilted)
          base.frequency = 0.0;
        if (*pattern == Pattern::Quilted) base.control0 = base.control1 = 1.0;
        if (*pattern == Pattern::Marble || *pattern == Pattern::Wood) base.wave = description::WaveType::Triangle;
        if (*pattern == Pattern::Agate) base.agate_turb = 1.0;
        if (*pattern == Pattern::Crackle) {
          // Parse_Pattern's crackle defaults.
          base.crackle_form = Vec3(-1.0, 1.0, 0.0);
          base.crackle_metric = 2.0;
          base.crackle_offset = 0.0;
          base.crackle_solid = false;
        }
        if (*pattern == Pattern::Mandel || *pattern == Pattern::Julia) {
          // `mandel N`, `julia <re, im>, N`, `magnet 1 mandel N` (Parse_Pattern's defaults).
          base.exterior_type = 1;
          base.interior_type = 0;
          base.exterior_factor = base.interior_factor = 1.0;
          base.fractal_exponent = 2;
          base.magnet = pending_magnet;
          pending_magnet = 0;
          const std::size_t count_at = *pattern == Pattern::Julia ? 1 : 0;
          if (*pattern == Pattern::Julia) {
            Vec3 v(0.0);
            if (item.args.empty() || !to_vec3(item.args[0], v))
              reporter_.fail(item.args.empty() ? item.after : item.arg_where[0], "expected <real, imaginary> after 'julia'");
            base.julia_c = Vec2(v.x, v.y);
          }
          double n;
          if (item.args.size() <= count_at || !to_float(item.args[count_at], n))
            reporter_.fail(item.args.size() > count_at ? item.arg_where[count_at] : item.after,
                           "expected the number of iterations after '" + k + "'");
          base.iterations = static_cast<int>(n);
        } else if (*pattern == Pattern::Spiral1 || *pattern == Pattern::Spiral2) {
          // `spiral1 N`: the arms, a short in POV-Ray; a triangle wave by default.
          base.arms = static_cast<int>(static_cast<short>(one_float(item)));
          base.wave = description::WaveType::Triangle;
        } else if (*pattern == Pattern::Tiling) {
          // `tiling N`, 1 to 27 (Parse_Pattern's TILING_TOKEN).
          double n;
          if (item.args.size() != 1 || !to_float(item.args[0], n))
            reporter_.fail(item.args.empty() ? item.after : item.arg_where[0], "expected the tiling's number after 'tiling'");
          n = std::trunc(n);
          if (!(n >= 1 && n <= 27)) reporter_.fail(item.arg_where[0], "Tiling number must be between 1 and 27.");
          base.tiling = static_cast<int>(n);
          if (!description::tiling_rendered(base.tiling)) reporter_.unsupported("'tiling " + std::to_string(base.tiling) + "'", item.where);
        } else if (*pattern == Pattern::Gradient) {
          Vec3 g;
          if (!to_vec3(one_value(item), g)) reporter_.fail(item.arg_where[0], "expected a vector after 'gradient'");
          const double len = glm::length(g);
          if (len == 0.0) reporter_.fail(item.arg_where[0], "the gradient vector must not be zero");
          base.gradient = g / len;
        } else if (const std::size_t n = list_size(*pattern); n > 0) {
          // `checker C1, C2`: colours at 0, 1, ...; missing ones default.
          if (item.args.size() > n)
            reporter_.fail(item.arg_where[n], "'" + k + "' takes at most " + std::to_string(n) + " colours");
          if (!item.args.empty() || !map_given) {
            auto map = description::default_color_map(*pattern);
            for (std::size_t i = 0; i < item.args.size(); ++i)
              if (!to_color(item.args[i], map[i].color))
                reporter_.fail(item.arg_where[i], "expected a colour after '" + k + "', found " + type_name(item.args[i]));
            base.color_map = map;
            map_given = true;
          }
        } else if (!item.args.empty()) {
          reporter_.fail(item.arg_where[0], "'" + k + "' takes no values");
        }
        continue;
      }
      if (k == "turbulence") {
        if (!to_vec3(one_value(item), base.turbulence))
          reporter_.fail(item.arg_where[0], "expected a float or vector after 'turbulence'");
        base.turbulent = true;
        continue;
      }
      if (k == "octaves") {
        base.octaves = std::max(1, static_cast<int>(one_float(item)));
        base.turbulent = true;
        continue;
      }
      if (k == "omega") { base.omega = one_float(item); base.turbulent = true; continue; }
      if (k == "lambda") { base.lambda = one_float(item); base.turbulent = true; continue; }
      if (k == "agate_turb") {
        if (base.pattern != Pattern::Agate) reporter_.fail(item.where, "'agate_turb' is only allowed with agate");
        base.agate_turb = one_float(item);
        continue;
      }
      if (k == "noise_generator") {
        // POV-Ray truncates the value; 0 names the scene's generator (parstxtr.cpp).
        const double g = std::trunc(one_float(item));
        if (!(g >= 0 && g <= 3)) reporter_.fail(item.arg_where[0], "noise_generator must be 0, 1, 2 or 3");
        base.noise_generator = static_cast<int>(g);
        continue;
      }
      if (k == "frequency") { base.frequency = one_float(item); continue; }
      if (k == "phase") { base.phase = one_float(item); continue; }
      if (k == "ramp_wave") { base.wave = description::WaveType::Ramp; continue; }
      if (k == "triangle_wave") { base.wave = description::WaveType::Triangle; continue; }
      if (k == "sine_wave") { base.wave = description::WaveType::Sine; continue; }
      if (k == "scallop_wave") { base.wave = description::WaveType::Scallop; continue; }
      if (k == "cubic_wave") { base.wave = description::WaveType::Cubic; continue; }
      if (k == "poly_wave") {
        base.wave = description::WaveType::Poly;
        if (!item.args.empty()) base.wave_exponent = one_float(item);
        continue;
      }
      auto only_with = [&](Pattern p, const char* name) {
        if (base.pattern != p) reporter_.fail(item.where, "'" + k + "' is only allowed with " + name);
      };
      if (k == "brick_size") {
        only_with(Pattern::Brick, "brick");
        if (!to_vec3(one_value(item), base.brick_size)) reporter_.fail(item.arg_where[0], "expected a vector after 'brick_size'");
        continue;
      }
      if (k == "mortar") { only_with(Pattern::Brick, "brick"); base.mortar = one_float(item); continue; }
      if (k == "control0") { only_with(Pattern::Quilted, "quilted"); base.control0 = one_float(item); continue; }
      if (k == "control1") { only_with(Pattern::Quilted, "quilted"); base.control1 = one_float(item); continue; }
      if (k == "form") {
        only_with(Pattern::Crackle, "crackle");
        if (!to_vec3(one_value(item), base.crackle_form)) reporter_.fail(item.arg_where[0], "expected a vector after 'form'");
        continue;
      }
      if (k == "metric") {
        // A vector for compatibility, of which POV-Ray uses only x.
        only_with(Pattern::Crackle, "crackle");
        Vec3 m;
        if (!to_vec3(one_value(item), m)) reporter_.fail(item.arg_where[0], "expected a float after 'metric'");
        if (m.x <= 0.0) reporter_.fail(item.arg_where[0], "the crackle metric must be positive");
        base.crackle_metric = m.x;
        continue;
      }
      if (k == "offset") { only_with(Pattern::Crackle, "crackle"); base.crackle_offset = one_float(item); continue; }
      if (k == "solid") {
        only_with(Pattern::Crackle, "crackle");
        base.crackle_solid = item.args.empty() || one_float(item) != 0.0;
        continue;
      }
      if (k == "exterior" || k == "interior") {
        if (base.pattern != Pattern::Mandel && base.pattern != Pattern::Julia)
          reporter_.fail(item.where, "'" + k + "' is only allowed with mandel or julia");
        double type, factor;
        if (item.args.size() != 2 || !to_float(item.args[0], type) || !to_float(item.args[1], factor))
          reporter_.fail(item.where, "'" + k + "' takes a type and a factor");
        const int max = k == "exterior" ? 8 : 6;
        if (type < 0 || type > max)
          reporter_.fail(item.arg_where[0], "Invalid fractal pattern " + k + " type. Valid types are 0 to " + std::to_string(max) + ".");
        (k == "exterior" ? base.exterior_type : base.interior_type) = static_cast<int>(type);
        (k == "exterior" ? base.exterior_factor : base.interior_factor) = factor;
        continue;
      }
      if (k == "magnet") {
        // `magnet 1 mandel N` / `magnet 2 julia <re, im>, N`: the type comes first.
        const double t = one_float(item);
        if (t != 1 && t != 2) reporter_.fail(item.arg_where[0], "Invalid magnet pattern type found. Valid types are 1 and 2.");
        pending_magnet = static_cast<int>(t);
        continue;
      }
      if (k == "exponent") {
        if ((base.pattern != Pattern::Mandel && base.pattern != Pattern::Julia) || base.magnet != 0)
          reporter_.fail(item.where, "'exponent' is only allowed with mandel or julia");
        const int e = static_cast<int>(one_float(item));
        if (e >= 2 && e <= 33) {
          base.fractal_exponent = e;
        } else {
          reporter_.warn(item.where, "Invalid fractal pattern exponent found. Supported exponents are 2 to 33. Using default exponent 2.");
          base.fractal_exponent = 2;
        }
        continue;
      }
      if (k == "quick_color" || k == "quick_colour") continue;
    }
    if (pattern_not_rendered(k)) {
      // Not rendered yet: the first colour given stands in for the pattern.
      reporter_.unsupported("pigment '" + k + "'", item.where);
      if (pattern_not_rendered(k)) {
        base.pattern = Pattern::Plain;
        Color5 c;
        if (item.kind == EItem::Kind::Keyword && !item.args.empty() && to_color(item.args[0], c)) base.color = c;
      }
      continue;
    }
    // POV-Ray pigment syntax not modelled yet (pigment_map entries,
    // crackle's metric, mandel's magnet ...): reported once, skipped.
    reporter_.unsupported("'" + k + "' in 'pigment'", item.where);
  }
  if (base.patterned() && !map_given) base.color_map = description::default_color_map(base);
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
  f.reflection_blur = 0.0;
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
    } else if (k == "blur") {
      f.reflection_blur = glossy_blur(item);  // a Vermeer extension
    } else if (k == "samples") {
      f.reflection_samples = glossy_samples(item);
    } else {
      reporter_.fail(item.where, "'" + k + "' is not allowed in 'reflection'; it takes fresnel, falloff, exponent, "
                                 "metallic, and Vermeer's blur and samples");
    }
  }
  if (colours == 0) reporter_.fail(block.where, "'reflection' needs a colour");
}

double SceneBuilder::glossy_blur(const EItem& item) {
  const double b = one_float(item);
  if (!(b >= 0.0 && b <= 1.0))
    reporter_.fail(item.arg_where[0], "'blur' must be between 0 (a sharp mirror or clear glass) and 1");
  return b;
}

int SceneBuilder::glossy_samples(const EItem& item) {
  const double n = one_float(item);
  if (!(n >= 1.0 && n <= 1024.0) || n != std::floor(n))
    reporter_.fail(item.arg_where[0], "'samples' must be a whole number from 1 to 1024");
  return static_cast<int>(n);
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
      f.irid_turbulence = t.x;  // POV-Ray's Parse_Finish keeps the x of a vector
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
    } else if (k == "blur") {
      base.blur = glossy_blur(item);  // a Vermeer extension
    } else if (k == "samples") {
      base.blur_samples = glossy_samples(item);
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
  // POV-Ray 3.7 "Texture" (parser: Parse_Texture). A plain texture holds a
  // pigment, a normal and a finish; a patterned one a pattern with its
  // modifiers and a texture_map (or, for checker, hexagon and brick, the
  // textures listed after the pattern). Transforms written in the texture
  // move all its patterns.
  for (std::size_t i = 0; i < block.children.size(); ++i) {
    const EItem& item = block.children[i];
    if (item.kind != EItem::Kind::Keyword || item.keyword != "uv_mapping") continue;
    // `texture { uv_mapping ... }` (Parse_Texture): the rest is a texture
    // whose every pattern is read at the surface's (u, v, 0).
    EItem rest = block;
    rest.children.erase(rest.children.begin() + static_cast<std::ptrdiff_t>(i));
    description::Texture t = texture(rest, base);
    auto mark = [](auto& self, description::Texture& x) -> void {
      if (x.patterned()) {
        x.map_pattern.uv_mapping = true;
      } else {
        x.pigment.uv_mapping = true;
        x.normal.pattern.uv_mapping = true;
        x.normal.uv_texture = true;
      }
      for (auto& layer : x.layers) self(self, layer);
    };
    mark(mark, t);
    return t;
  }
  for (const auto& item : block.children)
    if (item.kind == EItem::Kind::Block && item.keyword == "material_map") return material_map_texture(block);
  bool patterned = false;
  for (const auto& item : block.children)
    if ((item.kind == EItem::Kind::Keyword && pattern_word(item.keyword)) ||
        (item.kind == EItem::Kind::Block && item.keyword == "texture_map") || item.keyword == "slope")
      patterned = true;
  if (patterned) return patterned_texture(block, base);
  for (const auto& item : block.children) {
    if (item.kind == EItem::Kind::Value) {
      if (const auto* t = std::get_if<TextureValue>(&item.args[0])) { base = t->texture; continue; }
      reporter_.fail(item.where, "expected a texture in 'texture', found " + type_name(item.args[0]));
    }
    if (item.kind == EItem::Kind::Block && item.keyword == "pigment") base.pigment = pigment(item, base.pigment);
    else if (item.kind == EItem::Kind::Block && item.keyword == "finish") base.finish = finish_block(item, base.finish);
    else if (item.kind == EItem::Kind::Block && item.keyword == "normal") base.normal = normal(item, base.normal);
    else if (auto m = transform_item(item)) move_patterns(base, *m);
    else if (ignored_statement(item.keyword)) reporter_.unsupported("'" + item.keyword + "'", item.where);
    else reporter_.unsupported("texture item '" + item.keyword + "'", item.where);  // tiles, material_map...
  }
  return base;
}

void SceneBuilder::move_patterns(description::Texture& t, const Mat4& m) {
  // A uv-mapped pattern lies in uv space, which transforms do not move.
  description::for_each_pattern(t, [&](description::Pigment& p) {
    if (!p.uv_mapping) p.transform = m * p.transform;
  });
}

description::Texture SceneBuilder::patterned_texture(const EItem& block, const description::Texture& base) {
  // `texture { gradient x texture_map { [0 T1] [1 T2] } turbulence 0.2 }`
  // or `texture { checker texture { T1 } texture { T2 } }`: the pattern
  // and its modifiers are read as a pigment's would be; the entries are
  // read from the default texture.
  description::Texture t;
  t.finish = base.finish;
  EItem pattern_items = block;
  pattern_items.children.clear();
  std::vector<const EItem*> listed;
  for (const auto& item : block.children) {
    if (item.kind == EItem::Kind::Block && item.keyword == "texture_map") {
      t.texture_map = texture_map(item);
      continue;
    }
    if (item.kind == EItem::Kind::Block && item.keyword == "texture") { listed.push_back(&item); continue; }
    if (item.kind == EItem::Kind::Value && std::holds_alternative<TextureValue>(item.args[0])) {
      listed.push_back(&item);
      continue;
    }
    pattern_items.children.push_back(item);
  }
  t.map_pattern = pigment(pattern_items, description::Pigment{});
  if (t.texture_map.empty()) {
    // The list form: entries at 0, 1, 2 (Parse_Blend_List).
    for (std::size_t i = 0; i < listed.size(); ++i) {
      description::TextureMapEntry e;
      e.value = static_cast<double>(i);
      const EItem& item = *listed[i];
      if (item.kind == EItem::Kind::Value) e.texture = std::get<TextureValue>(item.args[0]).texture;
      else e.texture = texture(item, *default_texture_);
      t.texture_map.push_back(std::move(e));
    }
  } else if (!listed.empty()) {
    reporter_.fail(listed.front()->where, "a texture with a texture_map takes no other textures");
  }
  if (t.texture_map.empty()) reporter_.fail(block.where, "a patterned texture needs a texture_map or a list of textures");
  return t;
}

description::Texture SceneBuilder::material_map_texture(const EItem& block) {
  // `texture { material_map { png "file" [once] [interpolate N] [map_type N]
  // texture { T0 } texture { T1 } … } [transforms] }` (POV-Ray 3.7
  // "Material Maps", Parse_Material_Map): the image's palette index (or
  // its red times 255) picks the texture of that number. The image is read
  // as stored, without gamma (Parse_Image without GammaCorrect), unless
  // `gamma` is given; only transforms may follow the map.
  description::Texture t;
  bool mapped = false;
  for (const auto& item : block.children) {
    if (item.kind == EItem::Kind::Block && item.keyword == "material_map") {
      if (mapped) reporter_.fail(item.where, "a texture has one 'material_map'");
      mapped = true;
      EItem image = item;
      image.children.clear();
      for (const auto& child : item.children) {
        if (child.kind == EItem::Kind::Block && child.keyword == "texture") {
          description::TextureMapEntry e;
          e.value = static_cast<double>(t.texture_map.size());
          e.texture = texture(child, *default_texture_);
          t.texture_map.push_back(std::move(e));
        } else {
          if (!t.texture_map.empty())
            reporter_.fail(child.where, "'" + (child.keyword.empty() ? std::string("a value") : child.keyword) +
                                            "' after the textures of 'material_map'");
          image.children.push_back(child);
        }
      }
      if (t.texture_map.empty()) reporter_.fail(item.where, "'material_map' needs at least one texture");
      t.map_pattern.pattern = description::Pattern::ImageMap;
      t.map_pattern.image = image_map(image);
      t.map_pattern.image.data = true;
      t.map_pattern.image.use_index = true;
      t.map_pattern.where = item.where;
      continue;
    }
    if (auto m = transform_item(item)) {
      if (mapped) move_patterns(t, *m);
      else reporter_.fail(item.where, "expected 'material_map' before the transforms");
      continue;
    }
    reporter_.fail(item.where, "'" + (item.keyword.empty() ? std::string("a value") : item.keyword) +
                                   "' is not allowed in a texture with a 'material_map'; only transforms may follow it");
  }
  return t;
}

std::vector<description::PigmentMapEntry> SceneBuilder::pigment_map(const EItem& block) {
  static constexpr EntryMapSyntax kSyntax{"pigment_map", "pigment", "expected '[ value pigment ]' in 'pigment_map'",
                                          "a pigment map entry is '[ value pigment { ... } ]'",
                                          "a pigment map needs at least one entry", 256,
                                          "pigment map too long (at most 256 entries)"};
  return read_entry_map<description::PigmentMapEntry>(
      block, kSyntax, reporter_, [&](const EItem& declared) { return pigment_map(declared); },
      [&](const EItem& body, description::PigmentMapEntry& e) { e.pigment = pigment(body, description::Pigment{}); });
}

std::vector<description::TextureMapEntry> SceneBuilder::texture_map(const EItem& block) {
  static constexpr EntryMapSyntax kSyntax{"texture_map", "texture", "expected '[ value texture ]' in 'texture_map'",
                                          "a texture map entry is '[ value texture { ... } ]'",
                                          "a texture map needs at least one entry", 256,
                                          "texture map too long (at most 256 entries)"};
  return read_entry_map<description::TextureMapEntry>(
      block, kSyntax, reporter_, [&](const EItem& declared) { return texture_map(declared); },
      [&](const EItem& body, description::TextureMapEntry& e) { e.texture = texture(body, *default_texture_); });
}

description::Normal SceneBuilder::normal(const EItem& block, description::Normal base) {
  // POV-Ray 3.7 "Normal" (parser: Parse_Tnormal, Parse_Pattern with
  // NORMAL_TYPE): a pattern, the bump size after it or as bump_size, a
  // slope_map or normal_map, accuracy, no_bump_scale; the pattern's
  // modifiers as a pigment's.
  base.where = block.where;
  EItem pattern_items = block;
  pattern_items.children.clear();
  int listed_normals = 0;
  for (std::size_t i = 0; i < block.children.size(); ++i) {
    const EItem& item = block.children[i];
    const std::string& k = item.keyword;
    if (item.kind == EItem::Kind::Value) {
      const auto* declared = std::get_if<BlockValue>(&item.args[0]);
      if (declared && declared->keyword == "normal" && i == 0) {
        base = normal(*declared->block, base);
        base.where = block.where;
        continue;
      }
      double amount;
      if (to_float(item.args[0], amount)) { base.amount = amount; continue; }  // `function { ... } 0.2`

      // function, pigment_pattern ...: not rendered yet.
      reporter_.unsupported("normal pattern " + type_name(item.args[0]), item.where);
      continue;
    }
    if (item.kind == EItem::Kind::Keyword) {
      if (auto pattern = pattern_word(k)) {
        // `bumps 0.5`, `gradient x, 0.5`: the amount follows the pattern.
        EItem stripped = item;
        const std::size_t keep = *pattern == Pattern::Julia ? 2
                                 : *pattern == Pattern::Gradient || *pattern == Pattern::Spiral1 || *pattern == Pattern::Tiling ||
                                           *pattern == Pattern::Spiral2 || *pattern == Pattern::Mandel
                                     ? 1
                                     : 0;
        if (item.args.size() > keep) {
          double amount;
          if (!to_float(item.args[keep], amount))
            reporter_.fail(item.arg_where[keep], "'" + k + "' in a normal takes a bump size, found " + type_name(item.args[keep]));
          if (item.args.size() > keep + 1) reporter_.fail(item.arg_where[keep + 1], "too many values after '" + k + "'");
          base.amount = amount;
          stripped.args.resize(keep);
          stripped.arg_where.resize(keep);
        }
        base.slope_map.clear();
        base.normal_map.clear();
        pattern_items.children.push_back(std::move(stripped));
        continue;
      }
      if (k == "uv_mapping") {
        // As in a pigment: the pattern is read at the surface's (u, v, 0);
        // transforms before it do not move it.
        if (!item.args.empty()) reporter_.fail(item.arg_where[0], "'uv_mapping' takes no values");
        pattern_items.children.push_back(item);
        continue;
      }
      if (k == "bump_size") { base.amount = one_float(item); continue; }
      if (k == "accuracy") { base.accuracy = one_float(item); continue; }
      if (k == "no_bump_scale") { base.no_bump_scale = item.args.empty() || one_float(item) != 0.0; continue; }
    }
    if (item.kind == EItem::Kind::Block && k == "normal") {
      // The list form, `checker normal { A } normal { B }`: entries at 0,
      // 1, 2 (Parse_Blend_List), as a normal_map.
      if (listed_normals == 0) base.normal_map.clear();
      description::NormalMapEntry e;
      e.value = static_cast<double>(listed_normals++);
      // Each listed normal starts from the #default normal, as a
      // normal_map's entries (express.cpp's Parse_Blend_List).
      e.normal = normal(item, default_texture_->normal);
      base.normal_map.push_back(std::move(e));
      continue;
    }
    if (item.kind == EItem::Kind::Block && k == "slope_map") { base.slope_map = slope_map(item); continue; }
    if (item.kind == EItem::Kind::Block && k == "normal_map") { base.normal_map = normal_map(item); continue; }
    if (item.kind == EItem::Kind::Block && k == "bump_map") {
      // Parse_Bump_Map: an image whose grey (or palette index) is the
      // height, its values as stored; bump_size inside sets the amount.
      base.pattern.pattern = Pattern::ImageMap;
      base.pattern.image = image_map(item, &base.amount);
      base.pattern.frequency = 0.0;
      base.slope_map.clear();
      base.normal_map.clear();
      continue;
    }
    if (item.kind == EItem::Kind::Block && (k == "pigment_map" || k == "color_map" || k == "colour_map")) {
      reporter_.unsupported("normal '" + k + "'", item.where);
      continue;
    }
    if (item.kind == EItem::Kind::Keyword && (k == "facets")) {
      reporter_.unsupported("normal '" + k + "'", item.where);
      continue;
    }
    pattern_items.children.push_back(item);
  }
  base.pattern = pigment(pattern_items, base.pattern);
  return base;
}

std::vector<description::SlopeMapEntry> SceneBuilder::slope_map(const EItem& block) {
  // slope_map { [value <height, slope>] ... } ("Slope Maps").
  std::vector<description::SlopeMapEntry> map;
  for (const auto& entry : block.children) {
    if (entry.kind == EItem::Kind::Value) {
      const auto* declared = std::get_if<BlockValue>(&entry.args[0]);
      if (declared && declared->keyword == "slope_map" && map.empty()) { map = slope_map(*declared->block); continue; }
    }
    if (entry.kind != EItem::Kind::Block || entry.keyword != "[" || entry.children.size() != 2 ||
        entry.children[0].kind != EItem::Kind::Value || entry.children[1].kind != EItem::Kind::Value)
      reporter_.fail(entry.where, "expected '[ value <height, slope> ]' in 'slope_map'");
    description::SlopeMapEntry e;
    if (!to_float(entry.children[0].args[0], e.value)) reporter_.fail(entry.children[0].where, "expected a float in '[ ]'");
    const Value& hs = entry.children[1].args[0];
    if (const auto* v = std::get_if<Vector>(&hs)) {
      e.height = v->c[0];
      e.slope = v->c[1];
    } else if (!to_float(hs, e.height)) {
      reporter_.fail(entry.children[1].where, "expected <height, slope> in '[ ]', found " + type_name(hs));
    }
    map.push_back(e);
  }
  if (map.empty()) reporter_.fail(block.where, "a slope map needs at least one entry");
  return map;
}

std::vector<description::NormalMapEntry> SceneBuilder::normal_map(const EItem& block) {
  static constexpr EntryMapSyntax kSyntax{"normal_map", "normal", "expected '[ value normal { ... } ]' in 'normal_map'",
                                          "a normal map entry is '[ value normal { ... } ]'",
                                          "a normal map needs at least one entry", 0, ""};
  return read_entry_map<description::NormalMapEntry>(
      block, kSyntax, reporter_, [&](const EItem& declared) { return normal_map(declared); },
      // An entry starts from the #default normal (its bump_size, say), as
      // express.cpp's Parse_Blend_Map copies Default_Texture->Tnormal.
      [&](const EItem& body, description::NormalMapEntry& e) { e.normal = normal(body, default_texture_->normal); });
}

void SceneBuilder::set_default(const EItem& block) {
  for (const auto& item : block.children) {
    // Each change makes a new shared default: the objects made before keep theirs.
    if (item.kind == EItem::Kind::Block && item.keyword == "texture") {
      default_texture_ = texture(item, *default_texture_);
    } else if (item.kind == EItem::Kind::Block && item.keyword == "pigment") {
      description::Texture t = *default_texture_;
      t.pigment = pigment(item, t.pigment);
      default_texture_ = std::move(t);
    } else if (item.kind == EItem::Kind::Block && item.keyword == "finish") {
      description::Texture t = *default_texture_;
      t.finish = finish_block(item, t.finish);
      default_texture_ = std::move(t);
    } else if (item.kind == EItem::Kind::Block && item.keyword == "normal") {
      description::Texture t = *default_texture_;
      t.normal = normal(item, t.normal);
      default_texture_ = std::move(t);
    } else if (ignored_statement(item.keyword)) {
      reporter_.unsupported("'" + item.keyword + "' in #default", item.where);
    } else {
      reporter_.fail(item.where, "'" + item.keyword + "' is not allowed in '#default'");
    }
  }
}

}  // namespace vermeer::lang

namespace vermeer::lang {

void SceneBuilder::material(ObjectValue& object, const EItem& block) {
  // POV-Ray 3.7 "Material": textures and an interior given together. Its
  // textures layer as the object's own would; its transforms move them.
  for (const auto& item : block.children) {
    if (item.kind == EItem::Kind::Value) {
      const auto* declared = std::get_if<BlockValue>(&item.args[0]);
      if (declared && declared->keyword == "material") { material(object, *declared->block); continue; }
      reporter_.fail(item.where, "expected a material item in 'material', found " + type_name(item.args[0]));
    }
    if (item.kind == EItem::Kind::Block &&
        (item.keyword == "texture" || item.keyword == "interior" || item.keyword == "interior_texture")) {
      object_modifier(object, item);
      continue;
    }
    if (auto m = transform_item(item)) {
      for (auto& part : object.parts) {
        const Mat4& to_world = part.object.transform;
        move_patterns(part.object.texture.edit(), to_world);
        move_patterns(part.object.texture.edit(), *m);
        move_patterns(part.object.texture.edit(), glm::inverse(to_world));
        if (part.object.interior_textured) {
          move_patterns(part.object.interior_texture.edit(), to_world);
          move_patterns(part.object.interior_texture.edit(), *m);
          move_patterns(part.object.interior_texture.edit(), glm::inverse(to_world));
        }
      }
      continue;
    }
    reporter_.fail(item.where, "'" + item.keyword + "' is not allowed in 'material'; it takes texture, interior_texture, interior and transforms");
  }
}

}  // namespace vermeer::lang
