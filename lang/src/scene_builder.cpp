#include "scene_builder.hpp"

#include "ast.hpp"
#include "scene_builder_internal.hpp"
#include "splines.hpp"
#include "transforms.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace vermeer::lang {
namespace {

bool is_csg(const std::string& k) {
  return k == "union" || k == "merge" || k == "intersection" || k == "difference";
}

description::ObjectKind csg_kind(const std::string& k) {
  if (k == "merge") return description::ObjectKind::Merge;
  if (k == "intersection") return description::ObjectKind::Intersection;
  if (k == "difference") return description::ObjectKind::Difference;
  return description::ObjectKind::Union;
}

std::string kind_word(vm_plugin_kind k) { return to_string(k); }

}  // namespace

bool is_pov_shape(const std::string& k) {
  // POV-Ray 3.7's finite, infinite and CSG objects ("Objects", 3.4.5).
  static const char* const shapes[] = {
      "bicubic_patch", "blob", "box", "cone", "cubic", "cylinder", "disc", "height_field", "isosurface",
      "julia_fractal", "lathe", "mesh", "mesh2", "ovus", "parametric", "plane", "poly", "polygon", "polynomial",
      "prism", "quadric", "quartic", "smooth_triangle", "sor", "sphere", "sphere_sweep", "superellipsoid", "text",
      "torus", "triangle", "intersection", "difference", "light_group"};
  for (const char* s : shapes)
    if (k == s) return true;
  return false;
}

bool povray_item_not_rendered_yet(const std::string& object, const std::string& item) {
  // Parts of POV-Ray's syntax for an object whose plugin does not take them
  // yet: valid scenes use them, so they are reported once and skipped,
  // where a word POV-Ray does not know there stays an error.
  // None at present (mesh2's texture_list is read by SceneBuilder::primitive).
  (void)object;
  (void)item;
  return false;
}

bool povray_form_not_rendered_yet(const std::string& object, const std::string& item) {
  // Forms of an object that its plugin does not take yet: the whole object
  // is reported once and left out. None at present (height_field's
  // `function W, H { ... }` is read by SceneBuilder::primitive).
  (void)object;
  (void)item;
  return false;
}

bool ignored_statement(const std::string& k) {
  return k == "media" || k == "photons" ||
         k == "density_map" || k == "light_group" ||
         k == "radiosity" ||
         k == "pigment_map" ||
         k == "material_map" || k == "density";
}

ParameterValue untyped(const Value& v) {
  if (const double* f = std::get_if<double>(&v)) return *f;
  if (const Color5* c = std::get_if<Color5>(&v)) return *c;
  if (const std::string* s = std::get_if<std::string>(&v)) return *s;
  Vec3 x;
  if (to_vec3(v, x)) return x;
  return 0.0;
}

SceneBuilder::SceneBuilder(Reporter& reporter, const PluginCatalog* plugins, uint64_t max_elements)
    : reporter_(reporter), plugins_(plugins), max_elements_(max_elements) {
  // POV-Ray's default camera is a perspective camera with its defaults.
  scene_.camera.projection.keyword = "perspective";
  if (plugins_)
    for (const auto& plugin : plugins_->plugins)
      for (const auto& p : plugin.parameters)
        if (p.type == VM_PARAM_VECTOR_LIST) list_keywords_.insert(p.name);
}

bool SceneBuilder::takes_list(const std::string& keyword) const { return list_keywords_.count(keyword) > 0; }

bool SceneBuilder::makes_value(const std::string& k) const {
  return k == "pigment" || k == "finish" || k == "texture" || k == "interior" || k == "transform" || k == "object" ||
         k == "color_map" || k == "colour_map" ||
         is_csg(k) || k == "camera" || k == "light_source" || is_pov_shape(k) ||
         (plugins_ && plugins_->find(VM_PLUGIN_PRIMITIVE, k));
}

const Value& SceneBuilder::one_value(const EItem& item) {
  if (item.args.empty()) reporter_.fail(item.after, "expected a value after '" + item.keyword + "', found " + item.found);
  if (item.args.size() > 1) reporter_.fail(item.arg_where[1], "too many values after '" + item.keyword + "'");
  return item.args.front();
}

double SceneBuilder::one_float(const EItem& item) {
  if (item.args.empty()) reporter_.fail(item.after, "expected a float after '" + item.keyword + "', found " + item.found);
  if (item.args.size() > 1) reporter_.fail(item.arg_where[1], "too many values after '" + item.keyword + "'");
  double f;
  if (!to_float(item.args.front(), f))
    reporter_.fail(item.arg_where[0], "expected a float after '" + item.keyword + "', found " + type_name(item.args.front()));
  return f;
}

Color5 SceneBuilder::one_color(const EItem& item) {
  if (item.args.empty()) reporter_.fail(item.after, "expected a colour after '" + item.keyword + "', found " + item.found);
  if (item.args.size() > 1) reporter_.fail(item.arg_where[1], "too many values after '" + item.keyword + "'");
  Color5 c;
  if (!to_color(item.args.front(), c))
    reporter_.fail(item.arg_where[0], "expected a colour after '" + item.keyword + "', found " + type_name(item.args.front()));
  return c;
}

// ---------------------------------------------------------------- transforms

std::optional<Mat4> SceneBuilder::transform_item(const EItem& item) {
  const std::string& k = item.keyword;
  if (item.kind == EItem::Kind::Block) {
    if (k == "transform") return transform_block(item);
    return std::nullopt;
  }
  if (item.kind != EItem::Kind::Keyword) return std::nullopt;
  auto vector_arg = [&](Vec3& out) {
    const Value& v = one_value(item);
    if (!to_vec3(v, out)) reporter_.fail(item.arg_where[0], "expected a vector after '" + k + "', found " + type_name(v));
  };
  if (k == "translate") { Vec3 t; vector_arg(t); return translate_matrix(t); }
  if (k == "rotate") { Vec3 r; vector_arg(r); return rotate_matrix(r); }
  if (k == "scale") {
    Vec3 s;
    vector_arg(s);
    // POV-Ray changes a zero scale factor to 1, with a warning.
    for (int i = 0; i < 3; ++i)
      if (s[i] == 0.0) {
        reporter_.warn(item.arg_where[0], std::string("scale by 0 in ") + "xyz"[i] + " changed to 1");
        s[i] = 1.0;
      }
    return scale_matrix(s);
  }
  if (k == "matrix") {
    // The evaluator turns `matrix <12 values>` into a transform.
    const Value& v = one_value(item);
    if (const auto* t = std::get_if<TransformValue>(&v)) return t->matrix;
    reporter_.fail(item.arg_where[0], "'matrix' needs 12 values <m00, m01, ..., m32>");
  }
  if (k == "transform") {
    const Value& v = one_value(item);
    if (const auto* t = std::get_if<TransformValue>(&v)) return t->matrix;
    reporter_.fail(item.arg_where[0], "expected a transform after 'transform', found " + type_name(v));
  }
  return std::nullopt;
}

description::Motion SceneBuilder::motion(const EItem& block) {
  // motion { translate <v> rotate <degrees> scale <factors> ... } (a
  // Vermeer extension): the steps the object has taken by shutter time 1.
  description::Motion m;
  m.where = block.where;
  for (const auto& item : block.children) {
    const std::string& k = item.keyword;
    description::MotionStep step;
    if (item.kind != EItem::Kind::Keyword || (k != "translate" && k != "rotate" && k != "scale"))
      reporter_.fail(item.where, "'motion' takes translate, rotate and scale, found " +
                                     (item.kind == EItem::Kind::Value ? type_name(item.args[0]) : "'" + k + "'"));
    const Value& v = one_value(item);
    if (!to_vec3(v, step.amount))
      reporter_.fail(item.arg_where[0], "expected a vector after '" + k + "', found " + type_name(v));
    step.kind = k == "translate" ? description::MotionStep::Kind::Translate
                : k == "rotate"  ? description::MotionStep::Kind::Rotate
                                 : description::MotionStep::Kind::Scale;
    if (step.kind == description::MotionStep::Kind::Scale)
      for (int i = 0; i < 3; ++i)
        if (!(step.amount[i] > 0.0))
          reporter_.fail(item.arg_where[0], "a motion's scale factors must be above 0 (the object would pass through "
                                            "nothing on the way)");
    m.steps.push_back(step);
  }
  if (m.steps.empty()) reporter_.fail(block.where, "'motion' needs at least one translate, rotate or scale");
  return m;
}

Mat4 SceneBuilder::transform_block(const EItem& block) {
  // transform { Name, rotate..., inverse }: composed in order; `inverse`
  // inverts what came before it.
  Mat4 m(1.0);
  for (const auto& item : block.children) {
    if (item.kind == EItem::Kind::Value) {
      if (const auto* t = std::get_if<TransformValue>(&item.args[0])) { m = *t->matrix * m; continue; }
      reporter_.fail(item.where, "expected a transform in 'transform', found " + type_name(item.args[0]));
    }
    if (item.kind == EItem::Kind::Keyword && item.keyword == "inverse") { m = glm::inverse(m); continue; }
    if (auto t = transform_item(item)) { m = *t * m; continue; }
    reporter_.fail(item.where, "'" + item.keyword + "' is not a transformation");
  }
  return m;
}

// ---------------------------------------------------------------- plugin parameters

std::string SceneBuilder::accepted(const PluginDeclaration& decl, bool modifiers) const {
  std::string named;
  for (const auto& p : decl.parameters)
    if (!p.positional) named += (named.empty() ? "" : ", ") + p.name;
  std::string out = named.empty() ? "no named parameters" : named;
  if (modifiers) out += ", and the object modifiers";
  return out;
}

Parameter SceneBuilder::positional(const ParameterDeclaration& decl, const std::string& owner, const Value& v,
                                   const SourceLocation& where) {
  Parameter p;
  p.name = decl.name;
  p.where = where;
  p.given = true;
  auto wrong = [&](const char* what) {
    reporter_.fail(where, "expected " + std::string(what) + " for '" + decl.name + "' of '" + owner + "', found " + type_name(v));
  };
  switch (decl.type) {
    case VM_PARAM_FLOAT:
    case VM_PARAM_INT: {
      double f;
      if (!to_float(v, f)) wrong(decl.type == VM_PARAM_INT ? "an integer" : "a float");
      if (decl.type == VM_PARAM_INT && f != std::floor(f))
        reporter_.fail(where, "expected an integer for '" + decl.name + "' of '" + owner + "', found " + std::to_string(f));
      p.value = f;
      break;
    }
    case VM_PARAM_VECTOR: {
      Vec3 x;
      if (!to_vec3(v, x)) wrong("a vector");
      p.value = x;
      break;
    }
    case VM_PARAM_COLOR: {
      Color5 c;
      if (!to_color(v, c)) wrong("a colour");
      p.value = c;
      break;
    }
    case VM_PARAM_STRING: {
      const auto* s = std::get_if<std::string>(&v);
      if (!s) wrong("a string");
      p.value = *s;
      break;
    }
    case VM_PARAM_BOOL: {
      double f;
      if (!to_float(v, f)) wrong("a boolean");
      p.value = f != 0.0;
      break;
    }
    case VM_PARAM_VECTOR_LIST:
      reporter_.fail(where, "'" + decl.name + "' of '" + owner + "' is a list: write '" + decl.name + " { count, <...>, ... }'");
    case VM_PARAM_FILE:
    case VM_PARAM_IMAGE: {  // an image's file is found here; the kernel reads it
      const auto* s = std::get_if<std::string>(&v);
      if (!s) wrong("a file name");
      // The declared default is an extension tried when the name has none
      // found (POV-Ray's `ttf "cyrvetic"` is cyrvetic.ttf).
      const auto* extension = std::get_if<std::string>(&decl.default_value);
      auto find = [&](const std::string& name) -> std::optional<std::filesystem::path> {
        if (find_file_) return find_file_(name);
        if (std::error_code ec; std::filesystem::is_regular_file(name, ec)) return std::filesystem::path(name);
        return std::nullopt;
      };
      std::optional<std::filesystem::path> found = find(*s);
      if (!found && extension && !extension->empty() && std::filesystem::path(*s).extension().empty())
        found = find(*s + *extension);
      if (!found) reporter_.fail(where, "cannot find file '" + *s + "' for '" + decl.name + "' of '" + owner + "'");
      p.value = found->string();
      break;
    }
    case VM_PARAM_FUNCTION: {
      // A user function, compiled where it was declared (function_compiler.hpp).
      const auto* f = std::get_if<FunctionValue>(&v);
      if (!f) wrong("a function");
      if (!f->program)
        reporter_.fail(f->compile_where().known() ? f->compile_where() : where,
                       "the function for '" + decl.name + "' of '" + owner + "' cannot be evaluated while rendering: " +
                           f->compile_message());
      p.value = FunctionRef(f->program);
      break;
    }
  }
  return p;
}

void SceneBuilder::component_entry(VectorList& list, const std::string& owner, const EItem& block,
                                   std::vector<description::Texture>* textures) {
  // A plugin that declares `component_<shape>` takes `<shape> { ... }`
  // blocks as components (POV-Ray 3.7 "Blob": `sphere { <C>, Radius,
  // [strength] S }`). Each becomes one entry of the list: <n, n, n> for its
  // n values, the values in order (floats as <f, f, f>; `strength S` is its
  // value), then its transformation as four vectors: the images of x, y
  // and z and the translation (identity when it has none).
  std::vector<Vec3> values;
  Mat4 m(1.0);
  const std::string where_text = "'" + block.keyword + "' of '" + owner + "'";
  for (const EItem& item : block.children) {
    if (item.kind == EItem::Kind::Literals) {
      const ast::LiteralRun& run = *item.literals;
      const double* v = run.numbers.data();
      for (std::size_t i = 0; i < run.sizes.size(); ++i) {
        const int n = run.sizes[i];
        values.push_back(n == 1 ? Vec3{v[0]} : Vec3{v[0], v[1], n > 2 ? v[2] : 0.0});
        v += n;
      }
      continue;
    }
    if (item.kind == EItem::Kind::Value) {
      Vec3 x;
      if (!to_vec3(item.args[0], x)) reporter_.fail(item.where, "expected a number or vector in " + where_text + ", found " + type_name(item.args[0]));
      values.push_back(x);
      continue;
    }
    if (item.kind == EItem::Kind::Keyword && item.keyword == "strength") {
      Vec3 x;
      const Value& v = one_value(item);
      if (!to_vec3(v, x)) reporter_.fail(item.arg_where[0], "expected a number after 'strength', found " + type_name(v));
      values.push_back(x);
      continue;
    }
    if (auto t = transform_item(item)) { m = *t * m; continue; }
    if (textures && (item.keyword == "texture" || item.keyword == "texture_list") &&
        item.kind == EItem::Kind::Block) {
      // A mesh triangle's own texture, or its corners' three (POV-Ray 3.7
      // "Mesh": Parse_Mesh_Texture's `texture_list { T1, T2, T3 }`).
      if (!textures->empty())
        reporter_.fail(item.where, "a triangle of 'mesh' takes one 'texture' or one 'texture_list'");
      if (item.keyword == "texture") {
        textures->push_back(this->texture(item, *default_texture_));
        continue;
      }
      for (const EItem& t : item.children) {
        if (t.kind == EItem::Kind::Block && t.keyword == "texture") {
          textures->push_back(this->texture(t, *default_texture_));
        } else if (const auto* v = t.kind == EItem::Kind::Value ? std::get_if<TextureValue>(&t.args[0]) : nullptr) {
          textures->push_back(v->texture);
        } else {
          reporter_.fail(t.where, "expected a texture in the 'texture_list' of " + where_text);
        }
      }
      if (textures->size() != 3)
        reporter_.fail(item.where, "the 'texture_list' of " + where_text + " takes three textures, one per corner, found " +
                                       std::to_string(textures->size()));
      continue;
    }
    if (item.keyword == "texture" || item.keyword == "pigment" || item.keyword == "finish" || item.keyword == "normal") {
      reporter_.unsupported("textures of a component (" + where_text + ")", item.where);
      continue;
    }
    if (item.keyword == "uv_vectors") {
      // A mesh triangle's own uv coordinates (POV-Ray 3.7 "Mesh").
      reporter_.unsupported("'uv_vectors' of a component (" + where_text + ")", item.where);
      continue;
    }
    reporter_.fail(item.where, "'" + item.keyword + "' is not allowed in " + where_text);
  }
  const double n = static_cast<double>(values.size());
  list.push_back(Vec3{n});
  for (const Vec3& v : values) list.push_back(v);
  for (int c = 0; c < 4; ++c) list.push_back(Vec3{m[c][0], m[c][1], m[c][2]});
}

Parameter SceneBuilder::list_parameter(const ParameterDeclaration& decl, const std::string& owner, const EItem& block,
                                       std::vector<std::pair<std::size_t, double>>* face_textures) {
  // POV-Ray's list blocks (mesh2's vertex_vectors etc.): the count first,
  // then exactly that many vectors. Literal runs come whole (the bulk of a
  // large mesh) and are read without a value per entry.
  std::vector<Vec3> list;
  bool counted = false;
  double count = 0;
  auto number = [&](double f, const SourceLocation& where) {
    if (!counted) {
      if (f < 0 || f != std::floor(f))
        reporter_.fail(where, "expected the number of items in '" + decl.name + "', found " + std::to_string(f));
      if (f > static_cast<double>(max_elements_))
        reporter_.fail(where, "'" + decl.name + "' announces " + std::to_string(static_cast<uint64_t>(f)) +
                                  " items, more than the limit of " + std::to_string(max_elements_) +
                                  " (raise it with --max-elements)");
      count = f;
      counted = true;
      list.reserve(static_cast<std::size_t>(count));
      return;
    }
    // face_indices may give each face one or three texture_list indices
    // after its vector (POV-Ray 3.7, "mesh2"), kept with the face's position.
    if (decl.name == "face_indices" && !list.empty()) {
      if (face_textures) face_textures->push_back({list.size() - 1, f});
      else reporter_.unsupported("per-face texture indices in 'face_indices'", where);
      return;
    }
    reporter_.fail(where, "expected a vector in '" + decl.name + "' of '" + owner + "', found a float");
  };
  for (const EItem& item : block.children) {
    if (item.kind == EItem::Kind::Literals) {
      const ast::LiteralRun& run = *item.literals;
      const double* v = run.numbers.data();
      for (std::size_t i = 0; i < run.sizes.size(); ++i) {
        const int n = run.sizes[i];
        if (n == 1 || !counted) {
          const SourceLocation where{item.where.file, run.positions[i].first, run.positions[i].second};
          if (n != 1)
            reporter_.fail(where, "expected the number of items in '" + decl.name + "', found a vector");
          number(v[0], where);
        } else {
          list.emplace_back(v[0], v[1], n > 2 ? v[2] : 0.0);
        }
        v += n;
      }
      continue;
    }
    if (item.kind != EItem::Kind::Value) {
      if (!counted) reporter_.fail(block.where, "'" + decl.name + "' needs the number of items first");
      reporter_.fail(item.where, "'" + item.keyword + "' is not allowed in '" + decl.name + "'");
    }
    const Value& v = item.args[0];
    if (const auto* vec = std::get_if<Vector>(&v); vec && counted) {
      list.push_back(vec->vec3());
      continue;
    }
    double f;
    if (!to_float(v, f) || std::holds_alternative<Vector>(v)) {
      if (!counted) reporter_.fail(item.where, "expected the number of items in '" + decl.name + "', found " + type_name(v));
      reporter_.fail(item.where, "expected a vector in '" + decl.name + "' of '" + owner + "', found " + type_name(v));
    }
    number(f, item.where);
  }
  if (!counted) reporter_.fail(block.where, "'" + decl.name + "' needs the number of items first");
  if (list.size() != static_cast<std::size_t>(count))
    reporter_.fail(block.where, "'" + decl.name + "' says " + std::to_string(static_cast<long long>(count)) +
                                    " items but has " + std::to_string(list.size()));
  Parameter p;
  p.name = decl.name;
  p.value = VectorList(std::move(list));
  p.where = block.where;
  p.given = true;
  return p;
}

Parameter SceneBuilder::parameter(const ParameterDeclaration& decl, const std::string& owner, const EItem& item) {
  if (decl.type == VM_PARAM_BOOL && item.args.empty()) {
    // A flag alone means on.
    return Parameter{decl.name, true, item.where, true};
  }
  if (item.args.empty())
    reporter_.fail(item.after, "expected " + std::string(decl.type == VM_PARAM_FLOAT ? "a float"
                                                        : decl.type == VM_PARAM_INT  ? "an integer"
                                                        : decl.type == VM_PARAM_VECTOR ? "a vector"
                                                        : decl.type == VM_PARAM_COLOR  ? "a colour"
                                                        : decl.type == VM_PARAM_STRING ? "a string"
                                                                                       : "a boolean") +
                                   " after '" + item.keyword + "', found " + item.found);
  if (item.args.size() > 1) reporter_.fail(item.arg_where[1], "too many values after '" + item.keyword + "'");
  Parameter p = positional(decl, owner, item.args[0], item.arg_where[0]);
  p.where = item.where;
  return p;
}

void SceneBuilder::add_parameter(description::PluginCall& call, Parameter p) {
  // Written twice: the later value wins, in the place of the first.
  for (auto& existing : call.parameters)
    if (existing.name == p.name) { existing = std::move(p); return; }
  call.parameters.push_back(std::move(p));
}


// ---------------------------------------------------------------- objects

bool SceneBuilder::object_modifier(ObjectValue& object, const EItem& item, bool /*csg_texture*/) {
  // A CSG object is one part whose object has children; its texture goes to
  // the children that have none when the kernel builds the tree
  // (description::Object::textured), so no texture is pushed down here.
  const std::string& k = item.keyword;
  if (auto m = transform_item(item)) {
    // Transforms after a texture move it too: the pigment's transform is
    // kept relative to the object, so it follows the object's.
    for (auto& part : object.parts) {
      part.object.transform = *m * part.object.transform;
      // A motion stays where it was written among the transforms: those
      // after it move it too (description/motion.hpp).
      if (part.object.motion.moves()) part.object.motion.after = *m * part.object.motion.after;
    }
    for (auto& light : object.lights) light.transform = *m * light.transform;
    return true;
  }
  if (item.kind == EItem::Kind::Block && k == "motion") {
    const description::Motion m = motion(item);
    for (auto& part : object.parts) {
      if (part.object.motion.moves())
        reporter_.fail(item.where, "an object has one 'motion'; this one already has one at " +
                                       part.object.motion.where.file + ":" + std::to_string(part.object.motion.where.line));
      part.object.motion = m;
    }
    return true;
  }
  if (item.kind == EItem::Kind::Block && (k == "pigment" || k == "finish" || k == "texture" || k == "normal")) {
    for (auto& part : object.parts) {
      description::Texture& t = part.object.texture.edit();
      // The texture is written in the object's present space: its pattern
      // space is taken relative to the object so that the transforms that
      // follow move both (POV-Ray 3.7 "Transformations" on textures).
      const Mat4& to_world = part.object.transform;
      if (part.textured) move_patterns(t, to_world);
      if (k == "texture") {
        // A second texture goes on top of the first (POV-Ray's
        // Link_Textures): layered textures.
        description::Texture top = texture(item, *default_texture_);
        if (part.textured) {
          // POV-Ray's Link_Textures refuses a patterned texture on either side.
          if (t.patterned()) reporter_.fail(item.where, "cannot layer over a patterned texture");
          if (top.patterned()) reporter_.fail(item.where, "cannot layer a patterned texture over another");
          description::Texture below = std::move(t);
          std::vector<description::Texture> rest = std::move(below.layers);
          below.layers.clear();
          top.layers.push_back(std::move(below));
          for (auto& r : rest) top.layers.push_back(std::move(r));
        }
        t = std::move(top);
      } else {
        // pigment, normal and finish change the top layer; over a
        // patterned texture they would start a new layer from the
        // default, which POV-Ray's Link_Textures refuses (Parse_Object_Mods).
        if (!part.textured) t = *default_texture_;
        else if (t.patterned()) reporter_.fail(item.where, "cannot layer over a patterned texture");
        if (k == "pigment") t.pigment = pigment(item, t.pigment);
        else if (k == "finish") t.finish = finish_block(item, t.finish);
        else t.normal = normal(item, t.normal);
      }
      move_patterns(t, glm::inverse(to_world));
      part.textured = true;
      part.object.textured = true;
    }
    return true;
  }
  if (item.kind == EItem::Kind::Block && k == "material") {
    material(object, item);
    return true;
  }
  if (item.kind == EItem::Kind::Block && k == "interior_texture") {
    // "Interior Texture": the texture of the surface's inner side, written
    // in the object's present space as `texture` is.
    for (auto& part : object.parts) {
      description::Texture t = texture(item, *default_texture_);
      move_patterns(t, glm::inverse(part.object.transform));
      part.object.interior_texture = std::move(t);
      part.object.interior_textured = true;
    }
    return true;
  }
  if (item.kind == EItem::Kind::Block && k == "interior") {
    // A CSG's interior is its own; the kernel gives it to the children that
    // have none (POV-Ray's Post_Process). One written in the scene has a position.
    for (auto& part : object.parts) part.object.interior = interior(item, part.object.interior);
    return true;
  }
  if (item.kind == EItem::Kind::Keyword) {
    auto flag = [&] {
      if (item.args.empty()) return true;
      double f;
      if (!to_float(item.args[0], f)) reporter_.fail(item.arg_where[0], "expected a boolean after '" + k + "'");
      return f != 0.0;
    };
    if (k == "no_shadow") { const bool on = flag(); for (auto& p : object.parts) p.object.no_shadow = on; return true; }
    if (k == "inverse") { for (auto& p : object.parts) p.object.inverse = !p.object.inverse; return true; }
    if (k == "hollow") { const bool on = flag(); for (auto& p : object.parts) p.object.hollow = on; return true; }
    if (k == "sturm") {
      // `object { Quartic sturm }`: POV-Ray's switch to its slower, exact
      // root solver. Vermeer's polynomial primitives always isolate roots
      // exactly (support/polynomial.hpp), so there is nothing to switch.
      (void)flag();
      return true;
    }
    if (k == "no_image" || k == "no_reflection" || k == "no_radiosity" || k == "double_illuminate" ||
        k == "uv_mapping" || k == "split_union" || k == "cutaway_textures") {
      reporter_.unsupported("'" + k + "'", item.where);
      return true;
    }
  }
  if (item.kind == EItem::Kind::Block && (k == "clipped_by" || k == "bounded_by")) {
    clip_or_bound(object, item);
    return true;
  }
  if (ignored_statement(k)) {
    reporter_.unsupported("'" + k + "'", item.where);
    return true;
  }
  return false;
}

void SceneBuilder::clip_or_bound(ObjectValue& object, const EItem& block) {
  // POV-Ray 3.7 "Clipped_By", "Bounded_By": a list of objects, or the
  // other list by its keyword (`clipped_by { bounded_by }`), which must
  // have been given already.
  const bool clip = block.keyword == "clipped_by";
  const char* other = clip ? "bounded_by" : "clipped_by";
  for (auto& part : object.parts) {
    std::vector<description::Object>& list = clip ? part.object.clipped_by : part.object.bounded_by;
    for (const auto& item : block.children) {
      if (item.kind == EItem::Kind::Keyword && item.keyword == other && item.args.empty()) {
        const auto& from = clip ? part.object.bounded_by : part.object.clipped_by;
        if (from.empty())
          reporter_.fail(item.where, "'" + block.keyword + " { " + other + " }' needs a " + other + " before it");
        list.insert(list.end(), from.begin(), from.end());
        continue;
      }
      ObjectValue value = child_object(item, block.keyword);
      // The description keeps clip and bounding objects in the object's
      // space, but POV-Ray moves them only with the transforms written
      // after them (Parse_Object_Mods transforms the object and its clip
      // list as they come): the ones before are undone here.
      const Mat4 undo = glm::inverse(part.object.transform);
      for (auto& p : value.parts) {
        p.object.transform = undo * p.object.transform;
        list.push_back(std::move(p.object));
      }
    }
  }
  if (block.children.empty()) reporter_.fail(block.where, "'" + block.keyword + "' needs at least one object");
}

ObjectValue SceneBuilder::child_object(const EItem& item, const std::string& owner) {
  if (item.kind == EItem::Kind::Value) {
    if (const auto* o = std::get_if<ObjectValue>(&item.args[0])) return *o;
    reporter_.fail(item.where, "expected an object in '" + owner + "', found " + type_name(item.args[0]));
  }
  if (item.kind == EItem::Kind::Block && makes_value(item.keyword)) {
    auto v = value_of(item);
    // An object kind no plugin renders was already reported once as not
    // rendered yet: it contributes nothing to the CSG.
    if (!v || std::holds_alternative<BlockValue>(*v)) return {};
    if (auto* o = std::get_if<ObjectValue>(&*v)) return std::move(*o);
  }
  reporter_.fail(item.where, "expected an object in '" + owner + "', found '" + item.keyword + "'");
}

ObjectValue SceneBuilder::primitive(const PluginDeclaration& decl, const EItem& block) {
  // `mesh { Declared_Mesh texture { ... } }`: POV-Ray reads a declared
  // object in place of any shape's values (Parse_Object_Id in each
  // Parse_<shape>) and applies the modifiers to a copy, as `object` does.
  if (!block.children.empty() && block.children[0].kind == EItem::Kind::Value &&
      std::holds_alternative<ObjectValue>(block.children[0].args[0]))
    return object(block);
  ObjectPart part;
  part.object.shape.keyword = decl.keyword;
  part.object.shape.where = block.where;
  part.object.texture = default_texture_;
  std::vector<const ParameterDeclaration*> positionals;
  for (const auto& p : decl.parameters)
    if (p.positional) positionals.push_back(&p);
  part.object.shape.parameters.reserve(positionals.size());
  ObjectValue out;
  out.parts.push_back(std::move(part));
  std::size_t next = 0;
  // mesh2's texture_list and the faces' indices into it.
  std::vector<description::Texture> texture_list;
  std::vector<std::pair<std::size_t, double>> face_textures;
  std::size_t face_count = 0;
  bool triangle_textures = false;  // a mesh triangle has its own texture
  SourceLocation texture_list_where, face_textures_where;
  // One positional value, in order. A positional vector list is the last
  // positional and takes every value left (prism's and lathe's points
  // after their count; the plugin checks the count).
  auto take_positional = [&](const Value& v, const SourceLocation& where) {
    if (next >= positionals.size()) {
      std::string names;
      for (const auto* p : positionals) names += (names.empty() ? "" : ", ") + p->name;
      reporter_.fail(where, "too many values in '" + decl.keyword + "': it takes " +
                                std::to_string(positionals.size()) + (names.empty() ? "" : " (" + names + ")"));
    }
    const ParameterDeclaration& d = *positionals[next];
    if (d.type == VM_PARAM_VECTOR_LIST) {
      auto& params = out.parts[0].object.shape.parameters;
      auto list_entry = [&]() -> VectorList& {
        auto it = std::find_if(params.begin(), params.end(), [&](const Parameter& q) { return q.name == d.name; });
        if (it == params.end()) {
          params.push_back(Parameter{d.name, VectorList{}, where, true});
          it = params.end() - 1;
        }
        return std::get<VectorList>(it->value);
      };
      if (const auto* a = std::get_if<ArrayValue>(&v); a && a->sizes.size() == 1) {
        // `quartic { <35 coefficients> }`: the evaluator's long "vector" is
        // a one-dimensional array; its floats join the list as <f, f, f>.
        VectorList& list = list_entry();
        for (const auto& e : a->data->elements) {
          Vec3 x;
          if (!e || !to_vec3(*e, x))
            reporter_.fail(where, "expected numbers in '" + d.name + "' of '" + decl.keyword + "'");
          list.push_back(x);
        }
        return;
      }
      Vec3 x;
      if (!to_vec3(v, x))
        reporter_.fail(where, "expected a vector in '" + d.name + "' of '" + decl.keyword + "', found " + type_name(v));
      list_entry().push_back(x);
      return;
    }
    add_parameter(out.parts[0].object.shape, positional(d, decl.keyword, v, where));
    ++next;
  };
  for (const auto& item : block.children) {
    if (item.kind == EItem::Kind::Value) {
      take_positional(item.args[0], item.where);
      continue;
    }
    if (const ParameterDeclaration* p = decl.find(item.keyword);
        p && !p->positional && p->type == VM_PARAM_VECTOR_LIST && item.kind == EItem::Kind::Keyword &&
        item.args.size() >= 2) {
      // A list keyword followed by two or more values (blob's `component
      // s, r, <c>`, bicubic_patch's `uv_vectors <a>, <b>, <c>, <d>`): each
      // occurrence appends its values, floats as <f, f, f>. (One value is
      // mesh2's `vertex_vectors 3` without its braces: the error below.)
      auto& params = out.parts[0].object.shape.parameters;
      auto it = std::find_if(params.begin(), params.end(), [&](const Parameter& q) { return q.name == p->name; });
      if (it == params.end()) {
        params.push_back(Parameter{p->name, VectorList{}, item.where, true});
        it = params.end() - 1;
      }
      for (std::size_t a = 0; a < item.args.size(); ++a) {
        Vec3 x;
        if (!to_vec3(item.args[a], x))
          reporter_.fail(item.arg_where[a], "expected a number or vector after '" + item.keyword + "' in '" +
                                                decl.keyword + "', found " + type_name(item.args[a]));
        std::get<VectorList>(it->value).push_back(x);
      }
      continue;
    }
    if (const ParameterDeclaration* p = decl.find(item.keyword); p && !p->positional && item.kind == EItem::Kind::Keyword) {
      double as_float;
      const bool flag_then_value = p->type == VM_PARAM_BOOL && item.args.size() == 1 && !to_float(item.args[0], as_float);
      if ((item.args.size() > 1 || flag_then_value) && next < positionals.size()) {
        // POV-Ray's `text { ttf "font.ttf" "string" 1, 0 }`,
        // `prism { linear_spline 0, 1, 4, ... }` and `height_field { png
        // "file.png" }`: the values after a keyword's own (a flag has none;
        // a flag's one value that is not a number is not its own) go on to
        // the positionals, in order.
        std::size_t first = 1;
        if (p->type == VM_PARAM_BOOL) {
          add_parameter(out.parts[0].object.shape, Parameter{p->name, true, item.where, true});
          first = 0;
        } else {
          add_parameter(out.parts[0].object.shape, positional(*p, decl.keyword, item.args[0], item.arg_where[0]));
        }
        for (std::size_t a = first; a < item.args.size(); ++a) take_positional(item.args[a], item.arg_where[a]);
        continue;
      }
      add_parameter(out.parts[0].object.shape, parameter(*p, decl.keyword, item));
      continue;
    }
    const ParameterDeclaration* unnamed_function = nullptr;
    if (item.kind == EItem::Kind::Block && item.keyword == "function" && !decl.find(item.keyword)) {
      // parametric's three `function { ... }` (POV-Ray 3.7 "Parametric
      // Object"): each fills the next function parameter not yet given,
      // in declaration order.
      const auto& given = out.parts[0].object.shape.parameters;
      for (const auto& q : decl.parameters)
        if (q.type == VM_PARAM_FUNCTION &&
            std::none_of(given.begin(), given.end(), [&](const Parameter& g) { return g.name == q.name; })) {
          unnamed_function = &q;
          break;
        }
    }
    if (const ParameterDeclaration* p = unnamed_function ? unnamed_function : decl.find(item.keyword);
        p && p->type == VM_PARAM_FUNCTION && item.kind == EItem::Kind::Block) {
      // `function { ... }` inside the object: evaluated as a FunctionValue.
      if (item.args.empty()) reporter_.fail(item.where, "expected a function for '" + p->name + "'");
      // POV-Ray's function image (Parse_Image, "Height Field"): `function W,
      // H { ... }` samples the function on a W x H grid; the plugin declares
      // `<name>_resolution` for it. Its function may be a pigment function,
      // whose grey the plugin then reads (image_height_at reads a colour
      // image of 16 bits by its grey).
      const ParameterDeclaration* resolution = decl.find(p->name + "_resolution");
      if (item.args.size() > 1) {
        if (!resolution || resolution->type != VM_PARAM_VECTOR || item.args.size() != 3)
          reporter_.fail(item.arg_where[1], "'" + p->name + "' of '" + decl.keyword + "' takes no resolution");
        double w = 0, h = 0;
        if (!to_float(item.args[1], w))
          reporter_.fail(item.arg_where[1], "expected the number of columns after 'function', found " + type_name(item.args[1]));
        if (!to_float(item.args[2], h))
          reporter_.fail(item.arg_where[2], "expected the number of rows after 'function', found " + type_name(item.args[2]));
        add_parameter(out.parts[0].object.shape, Parameter{resolution->name, Vec3{w, h, 0.0}, item.arg_where[1], true});
      } else if (resolution && resolution->type == VM_PARAM_VECTOR) {
        reporter_.fail(item.where, "'" + p->name + "' of '" + decl.keyword + "' needs its resolution: 'function W, H { ... }'");
      }
      if (const auto* f = std::get_if<FunctionValue>(&item.args[0]); f && !f->program && f->pigment && resolution) {
        auto grey = std::make_shared<Function>();
        grey->parameters = {"x", "y", "z"};
        grey->where = item.where;
        grey->code = {{FunctionOpCode::Argument, 0}, {FunctionOpCode::Argument, 1}, {FunctionOpCode::Argument, 2},
                      {FunctionOpCode::Read, 0}};
        grey->pigment_reads = {{f->pigment, FunctionPigmentRead::Gray}};
        add_parameter(out.parts[0].object.shape, Parameter{p->name, FunctionRef(std::move(grey)), item.where, true});
        continue;
      }
      if (const auto* f = std::get_if<FunctionValue>(&item.args[0]); f && !f->program) {
        // Valid POV-Ray that cannot run while rendering yet (pattern
        // functions, functions.inc internals not provided): the object is
        // reported once as not rendered and left out.
        reporter_.unsupported("'" + decl.keyword + "' with a function that cannot be evaluated while rendering (" +
                                  f->compile_message() + ")",
                              f->compile_where().known() ? f->compile_where() : item.where);
        return {};
      }
      add_parameter(out.parts[0].object.shape, positional(*p, decl.keyword, item.args[0], item.where));
      continue;
    }
    if (item.kind == EItem::Kind::Block && item.children.size() == 1 &&
        item.children[0].kind == EItem::Kind::Block) {
      // A shape given as a modifier, `contained_by { box { <a>, <b> } }`:
      // the plugin declares `contained_by_box` as a vector list, which gets
      // the shape's values in order (floats as <f, f, f>).
      const EItem& shape = item.children[0];
      if (const ParameterDeclaration* p = decl.find(item.keyword + "_" + shape.keyword);
          p && p->type == VM_PARAM_VECTOR_LIST) {
        VectorList values;
        for (const EItem& v : shape.children) {
          Vec3 x;
          if (v.kind != EItem::Kind::Value || !to_vec3(v.args[0], x))
            reporter_.fail(v.where, "'" + item.keyword + " { " + shape.keyword + " }' of '" + decl.keyword +
                                        "' takes only the " + shape.keyword + "'s values here");
          values.push_back(x);
        }
        add_parameter(out.parts[0].object.shape, Parameter{p->name, std::move(values), item.where, true});
        continue;
      }
    }
    if (const ParameterDeclaration* p = decl.find(item.keyword);
        p && p->type == VM_PARAM_VECTOR_LIST && item.kind == EItem::Kind::Block) {
      const bool faces = item.keyword == "face_indices";
      Parameter list = list_parameter(*p, decl.keyword, item, faces ? &face_textures : nullptr);
      if (faces) {
        face_textures_where = item.where;
        face_count = std::get<VectorList>(list.value).size();
      }
      add_parameter(out.parts[0].object.shape, std::move(list));
      continue;
    }
    if (item.keyword == "texture_list" && item.kind == EItem::Kind::Block &&
        (decl.keyword == "mesh2" || decl.keyword == "mesh")) {
      // POV-Ray 3.7 "mesh2": `texture_list { N, texture { ... } ... }`,
      // each texture in the object's space as it is here.
      texture_list_where = item.where;
      double count = -1;
      for (const EItem& t : item.children) {
        description::Texture texture;
        if (t.kind == EItem::Kind::Block && t.keyword == "texture") {
          texture = this->texture(t, *default_texture_);
        } else if (t.kind == EItem::Kind::Value && count < 0 && to_float(t.args[0], count)) {
          continue;
        } else if (const auto* v = t.kind == EItem::Kind::Value ? std::get_if<TextureValue>(&t.args[0]) : nullptr) {
          texture = v->texture;
        } else {
          reporter_.fail(t.where, "expected a texture in 'texture_list'");
        }
        move_patterns(texture, glm::inverse(out.parts[0].object.transform));
        texture_list.push_back(std::move(texture));
      }
      if (count != static_cast<double>(texture_list.size()))
        reporter_.fail(item.where, "'texture_list' says " + std::to_string(static_cast<long long>(count)) +
                                       " textures but has " + std::to_string(texture_list.size()));
      continue;
    }
    if (const ParameterDeclaration* p = decl.find("component_" + item.keyword);
        p && p->type == VM_PARAM_VECTOR_LIST && item.kind == EItem::Kind::Block) {
      auto& params = out.parts[0].object.shape.parameters;
      auto it = std::find_if(params.begin(), params.end(), [&](const Parameter& q) { return q.name == p->name; });
      if (it == params.end()) {
        params.push_back(Parameter{p->name, VectorList{}, item.where, true});
        it = params.end() - 1;
      }
      const ParameterDeclaration* textures = decl.find(item.keyword + "_textures");
      if (!textures || textures->type != VM_PARAM_VECTOR_LIST) {
        component_entry(std::get<VectorList>(it->value), decl.keyword, item);
        continue;
      }
      // A mesh's triangle may wear its own texture, or one per corner: they
      // join the object's texture list and the block's indices go to
      // `<keyword>_textures`, <i, i, i> or the corners' <i1, i2, i3>.
      std::vector<description::Texture> own;
      component_entry(std::get<VectorList>(it->value), decl.keyword, item, &own);
      Vec3 index{-1.0};
      for (std::size_t k = 0; k < own.size(); ++k) {
        move_patterns(own[k], glm::inverse(out.parts[0].object.transform));
        index[static_cast<int>(k)] = static_cast<double>(texture_list.size());
        texture_list.push_back(std::move(own[k]));
        triangle_textures = true;
      }
      if (own.size() == 1) index = Vec3{index.x};
      auto t = std::find_if(params.begin(), params.end(), [&](const Parameter& q) { return q.name == textures->name; });
      if (t == params.end()) {
        params.push_back(Parameter{textures->name, VectorList{}, item.where, true});
        t = params.end() - 1;
      }
      std::get<VectorList>(t->value).push_back(index);
      continue;
    }
    if (object_modifier(out, item)) continue;
    if (povray_item_not_rendered_yet(decl.keyword, item.keyword)) {
      reporter_.unsupported("'" + item.keyword + "' in '" + decl.keyword + "'", item.where);
      continue;
    }
    if (povray_form_not_rendered_yet(decl.keyword, item.keyword)) {
      reporter_.unsupported("'" + decl.keyword + " { " + item.keyword + " ... }'", item.where);
      return {};
    }
    reporter_.fail(item.where, "'" + decl.keyword + "' does not accept '" + item.keyword + "'; it accepts " +
                                   accepted(decl, true));
  }
  if (triangle_textures) out.parts[0].object.texture_list = std::move(texture_list);
  if (!face_textures.empty()) {
    // Each face's one or three texture_list indices (POV-Ray 3.7 "Mesh2";
    // Parse_Mesh2 rejects an index out of the list). Faces that all name
    // one texture wear it as if it were the object's (a face's texture wins
    // over the object's in POV-Ray); otherwise the faces' indices go to the
    // plugin's `face_textures` (-1: the object's texture) and the list to
    // the object.
    std::vector<std::array<double, 3>> per_face(face_count, {-1.0, -1.0, -1.0});
    std::vector<int> given(face_count, 0);
    for (const auto& [face, index] : face_textures) {
      if (index < 0 || index != std::floor(index) || index >= static_cast<double>(texture_list.size()))
        reporter_.fail(face_textures_where, "texture index " + std::to_string(static_cast<long long>(std::floor(index))) + " of face " +
                                                std::to_string(face) + " is not in the texture_list of " +
                                                std::to_string(texture_list.size()));
      if (face >= face_count || given[face] >= 3)
        reporter_.fail(face_textures_where, "a face of 'face_indices' takes one or three texture indices");
      per_face[face][static_cast<std::size_t>(given[face]++)] = index;
    }
    bool uniform = true;
    for (std::size_t f = 0; f < face_count; ++f) {
      if (given[f] == 2) reporter_.fail(face_textures_where, "face " + std::to_string(f) + " of 'face_indices' has two texture indices; it takes one or three");
      if (given[f] == 1) per_face[f][1] = per_face[f][2] = per_face[f][0];
      uniform = uniform && given[f] == 1 && per_face[f] == per_face[0];
    }
    ObjectPart& part = out.parts[0];
    if (uniform) {
      part.object.texture = texture_list[static_cast<std::size_t>(per_face[0][0])];  // already relative to the object
      part.textured = true;
      part.object.textured = true;
    } else if (!decl.find("face_textures")) {
      reporter_.unsupported("faces with different textures of 'texture_list'",
                            face_textures_where.known() ? face_textures_where : texture_list_where);
    } else {
      VectorList indices;
      for (const auto& t : per_face) indices.push_back(Vec3{t[0], t[1], t[2]});
      part.object.shape.parameters.push_back(Parameter{"face_textures", std::move(indices), face_textures_where, true});
      part.object.texture_list = std::move(texture_list);
    }
  }
  return out;
}

ObjectValue SceneBuilder::object(const EItem& block) {
  ObjectValue out;
  bool have = false;
  for (const auto& item : block.children) {
    if (item.kind == EItem::Kind::Value && !have) {
      if (const auto* l = std::get_if<LightValue>(&item.args[0])) {
        // `object { Light }`: a light source is an object in POV-Ray, so it
        // may be placed (and moved) this way.
        out.lights.push_back(l->light);
        have = true;
        continue;
      }
      const auto* o = std::get_if<ObjectValue>(&item.args[0]);
      if (!o) reporter_.fail(item.where, "expected a declared object in 'object', found " + type_name(item.args[0]));
      out = *o;
      have = true;
      continue;
    }
    if (item.kind == EItem::Kind::Block && !have && makes_value(item.keyword)) {
      auto v = value_of(item);
      if (v && std::holds_alternative<ObjectValue>(*v)) { out = std::get<ObjectValue>(*v); have = true; continue; }
      if (v && std::holds_alternative<LightValue>(*v)) { out.lights.push_back(std::get<LightValue>(*v).light); have = true; continue; }
    }
    if (!have) reporter_.fail(item.where, "expected an object first in 'object'");
    if (object_modifier(out, item)) continue;
    reporter_.fail(item.where, "'" + item.keyword + "' is not an object modifier");
  }
  if (!have) reporter_.fail(block.where, "'object' needs a declared object or a shape");
  return out;
}

ObjectValue SceneBuilder::csg(const EItem& block) {
  // One CSG node (POV-Ray 3.7 "Constructive Solid Geometry"): the objects
  // in it are its children, in order; the rest are its modifiers, applied
  // after all children are known (a texture anywhere in the block is the
  // CSG's own). The kernel splits a plain union into its parts.
  ObjectPart node;
  node.object.kind = csg_kind(block.keyword);
  node.object.shape.keyword = block.keyword;
  node.object.shape.where = block.where;
  node.object.texture = default_texture_;
  std::vector<const EItem*> modifiers;
  std::vector<description::Light> lights;
  for (const auto& item : block.children) {
    const bool is_object =
        item.kind == EItem::Kind::Value ||
        (item.kind == EItem::Kind::Block && makes_value(item.keyword) && item.keyword != "pigment" &&
         item.keyword != "finish" && item.keyword != "texture" && item.keyword != "interior" &&
         item.keyword != "transform");
    const bool is_light = (item.kind == EItem::Kind::Block && item.keyword == "light_source") ||
                          (item.kind == EItem::Kind::Value && std::holds_alternative<LightValue>(item.args[0]));
    if (is_light) {
      // A light in a CSG is no child of it (it has no surface); it moves
      // with the CSG's transforms (POV-Ray 3.7, "Light Sources").
      lights.push_back(item.kind == EItem::Kind::Block ? light(item) : *std::get<LightValue>(item.args[0]).light);
      continue;
    }
    if (!is_object) {
      modifiers.push_back(&item);
      continue;
    }
    ObjectValue child = child_object(item, block.keyword);
    for (auto& p : child.parts) node.object.children.push_back(std::move(p.object));
    for (auto& l : child.lights) lights.push_back(std::move(l));
  }
  ObjectValue out;
  out.lights = std::move(lights);
  // POV-Ray accepts a CSG with fewer than two objects (with a warning); one
  // whose objects are all not rendered yet renders as nothing (its lights
  // still shine).
  if (node.object.children.empty()) {
    if (out.lights.empty()) reporter_.unsupported("'" + block.keyword + "' with no object that renders", block.where);
    for (const EItem* m : modifiers)
      if (auto t = transform_item(*m))
        for (auto& l : out.lights) l.transform = *t * l.transform;
    return out;
  }
  out.parts.push_back(std::move(node));
  for (const EItem* m : modifiers) {
    if (!object_modifier(out, *m, true)) reporter_.fail(m->where, "'" + m->keyword + "' is not allowed in '" + block.keyword + "'");
  }
  return out;
}

void SceneBuilder::global_settings(const EItem& block) {
  for (const auto& item : block.children) {
    const std::string& k = item.keyword;
    if (k == "assumed_gamma") {
      scene_.globals.assumed_gamma = one_float(item);
      gamma_given_ = true;
    } else if (k == "max_trace_level") {
      const double f = one_float(item);
      if (f < 1 || f != std::floor(f)) reporter_.fail(item.arg_where[0], "max_trace_level must be a whole number of at least 1");
      scene_.globals.max_trace_level = static_cast<int>(f);
    } else if (k == "adc_bailout") {
      scene_.globals.adc_bailout = one_float(item);
    } else if (k == "ambient_light") {
      const Color5 c = one_color(item);
      scene_.globals.ambient_light = Rgb(c.red, c.green, c.blue);
    } else if (k == "irid_wavelength") {
      const Color5 c = one_color(item);
      scene_.globals.irid_wavelength = Rgb(c.red, c.green, c.blue);
    } else if (k == "noise_generator") {
      // POV-Ray truncates the value (parse.cpp's (int) Parse_Float()).
      const double g = std::trunc(one_float(item));
      if (!(g >= 1 && g <= 3)) reporter_.fail(item.arg_where[0], "noise_generator must be 1, 2 or 3");
      scene_.globals.noise_generator = static_cast<int>(g);
    } else if (k == "number_of_waves") {
      // The wave sources of ripples and waves (POV-Ray 3.7, "Number_Of_Waves");
      // parse.cpp truncates the value and changes one below 1 to 1 with a warning.
      // (More than a million sources is refused: each costs every ripple sample.)
      const double f = std::trunc(one_float(item));
      if (f > 1e6) reporter_.fail(item.arg_where[0], "number_of_waves must be at most 1000000");
      if (!(f >= 1)) reporter_.warn(item.arg_where[0], "number_of_waves must be greater than 0; changed to 1");
      scene_.globals.number_of_waves = f >= 1 ? static_cast<int>(f) : 1;
    } else if (item.kind == EItem::Kind::Value) {
      reporter_.fail(item.where, "unexpected value in 'global_settings'");
    } else {
      reporter_.unsupported("global setting '" + k + "'", item.where);
    }
  }
}

// ---------------------------------------------------------------- values and scene

std::optional<Value> SceneBuilder::value_of(const EItem& block) {
  const std::string& k = block.keyword;
  if (k == "pigment") return Value{PigmentValue{pigment(block, default_texture_->pigment)}};
  if (k == "finish") return Value{FinishValue{finish_block(block, default_texture_->finish)}};
  if (k == "texture") return Value{TextureValue{texture(block, *default_texture_)}};
  if (k == "interior") return Value{InteriorValue{interior(block, description::Interior{})}};
  if (k == "color_map" || k == "colour_map") return Value{ColorMapValue{color_map(block)}};
  if (k == "transform") return Value{TransformValue{transform_block(block)}};
  if (k == "object") return Value{object(block)};
  if (is_csg(k)) return Value{csg(block)};
  if (k == "camera") return Value{CameraValue{camera(block)}};
  if (k == "light_source") return Value{LightValue{light(block)}};
  if (k == "color" || k == "colour") reporter_.fail(block.where, "'" + k + "' takes no braces");
  if (plugins_)
    if (const PluginDeclaration* decl = plugins_->find(VM_PLUGIN_PRIMITIVE, k)) return Value{primitive(*decl, block)};
  if (k == "function" && !block.args.empty()) return block.args.front();  // evaluated as a FunctionValue
  if (k == "spline") return Value{make_spline(block, reporter_)};
  if (plugins_) {
    for (const auto& p : plugins_->plugins)
      if (p.keyword == k && p.kind != VM_PLUGIN_PRIMITIVE && !is_pov_shape(k))
        reporter_.fail(block.where, "'" + k + "' is a " + kind_word(p.kind) + " plugin; it cannot be used here");
  }
  if (is_pov_shape(k)) {
    // A POV-Ray object no plugin renders yet: evaluated (its contents were
    // checked as expressions), reported once, and left out of the scene.
    reporter_.unsupported("'" + k + "'", block.where);
    return Value{ObjectValue{}};
  }
  // Any other block (normal, interior, media, fog, maps, ...): kept as its
  // evaluated items; the builders warn where one is used.
  return Value{BlockValue{k, block.where, std::make_shared<const EItem>(block)}};
}

void SceneBuilder::add(const EItem& item) {
  if (item.kind == EItem::Kind::Value) {
    if (std::holds_alternative<ObjectValue>(item.args[0]))
      reporter_.fail(item.where, "a declared object is placed with 'object { Name }'");
    reporter_.fail(item.where, "unexpected " + type_name(item.args[0]) + " at the top level of the scene");
  }
  if (item.kind == EItem::Kind::Keyword && item.children.empty() && item.args.empty()) {
    reporter_.fail(item.where, "'" + item.keyword + "' is not a scene statement");
  }
  const std::string& k = item.keyword;
  if (item.kind == EItem::Kind::Keyword) reporter_.fail(item.where, "'" + k + "' is not a scene statement");
  if (k == "camera") {
    if (camera_given_) reporter_.warn(item.where, "more than one camera; the last one is used");
    scene_.camera = camera(item);
    camera_given_ = true;
    return;
  }
  if (k == "light_source") { add_light(light(item)); return; }
  if (k == "background") {
    for (const auto& c : item.children) {
      if (c.kind != EItem::Kind::Value) reporter_.fail(c.where, "expected a colour in 'background'");
      Color5 color;
      if (!to_color(c.args[0], color)) reporter_.fail(c.where, "expected a colour in 'background', found " + type_name(c.args[0]));
      scene_.background = color;
    }
    return;
  }
  if (k == "fog") { scene_.fogs.push_back(fog(item, description::Fog{})); return; }
  if (k == "rainbow") { scene_.rainbows.push_back(rainbow(item)); return; }
  if (k == "sky_sphere") {
    // A second sky_sphere replaces the first (POV-Ray's Parse_Frame).
    scene_.sky_sphere = sky_sphere(item, description::SkySphere{});
    return;
  }
  if (k == "global_settings") { global_settings(item); return; }
  if (k == "default") { set_default(item); return; }  // `default {...}` without '#', as older scenes write it
  if (k == "pigment" || k == "finish" || k == "texture" || k == "interior" || k == "transform" || k == "color_map" ||
      k == "colour_map")
    reporter_.fail(item.where, "'" + k + "' must be inside an object (or declared)");
  auto v = value_of(item);
  if (!v) return;
  if (auto* o = std::get_if<ObjectValue>(&*v)) {
    for (auto& part : o->parts) scene_.objects.push_back(std::move(part.object));
    for (auto& light : o->lights) add_light(std::move(light));
    return;
  }
  if (ignored_statement(k)) {
    // fog, media, sky_sphere, rainbow, ...: scene statements not rendered yet.
    reporter_.unsupported("'" + k + "'", item.where);
    return;
  }
  reporter_.fail(item.where, "'" + k + "' is not a scene statement");
}

description::Scene SceneBuilder::finish(double version, bool version_given, const SourceLocation& version_where) {
  // POV-Ray 3.7 ("assumed_gamma", 3.4.1.1.3): without assumed_gamma a scene
  // whose #version is 3.7 or later is linear, 1.0; in an older scene - and
  // in one without #version, which POV-Ray 3.7 takes as 3.62 (its
  // SceneData::EffectiveLanguageVersion) - gamma correction is off
  // altogether: colours are written to the file as the scene gives them.
  // Input images: POV-Ray's gamma modes "none" and "3.6" both leave
  // their values as stored (Parse_Image).
  if (!version_given || version < 3.7 - 1e-9) {
    scene_.globals.decode_image_gamma = false;
    scene_.globals.before_3_7 = true;
  }
  if (!gamma_given_) {
    if (!version_given || version < 3.7 - 1e-9) {
      scene_.globals.assumed_gamma = 1.0;
      scene_.globals.gamma_correction = false;
      const std::string which = version_given
                                    ? "this pre-3.7 scene (#version " + std::to_string(version).substr(0, 4) + ")"
                                    : "a scene without #version (taken as 3.62, as POV-Ray 3.7 does)";
      reporter_.warn(version_where, "assumed_gamma not specified in " + which +
                                        "; gamma correction is off, as in POV-Ray 3.6. Add 'global_settings { "
                                        "assumed_gamma 1.0 }' and '#version 3.7;' for linear colour");
    } else {
      scene_.globals.assumed_gamma = 1.0;
    }
  }
  return std::move(scene_);
}

}  // namespace vermeer::lang
