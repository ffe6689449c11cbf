// Description -> kernel scene. Plugin objects are created only through the
// PluginRegistry (the one place that knows about shared libraries); the
// kernel adds placement, material and flags from the description.
#include "scene_builder.hpp"

#include "function_binding.hpp"

#include <vermeer/kernel/error.hpp>

#include <cmath>
#include <functional>
#include <map>
#include <tuple>

namespace vermeer {

Bounds3 transform_bounds(const Bounds3& bounds, const Transform& transform) {
  if (!bounds.finite()) return bounds.empty() ? bounds : Bounds3::infinite();
  Bounds3 out;
  for (int corner = 0; corner < 8; ++corner) {
    const Vec3 p{(corner & 1) ? bounds.upper.x : bounds.lower.x, (corner & 2) ? bounds.upper.y : bounds.lower.y,
                 (corner & 4) ? bounds.upper.z : bounds.lower.z};
    const Vec3 w = transform.point_to_world(p);
    const Vec3 e = transform.error_to_world(p, Vec3{0});
    out.extend(w - e);
    out.extend(w + e);
  }
  return out;
}

namespace {

/// `texture_to_object`: where the texture's patterns sit relative to the
/// object (a texture inherited from a CSG parent is placed relative to it).
Material make_material(const description::Texture& texture, const description::Interior& interior,
                       const Mat4& texture_to_object, const Mat4& object_to_world,
                       const description::GlobalSettings& globals) {
  Material m;
  m.texture = compile_texture(texture, texture_to_object, object_to_world, globals);
  m.interior = interior;
  m.opaque = m.texture.opaque();
  return m;
}

Bounds3 intersect_bounds(const Bounds3& a, const Bounds3& b) {
  return {glm::max(a.lower, b.lower), glm::min(a.upper, b.upper)};
}
Bounds3 union_bounds(const Bounds3& a, const Bounds3& b) {
  return {glm::min(a.lower, b.lower), glm::max(a.upper, b.upper)};
}

/// Flattens the description's object tree into leaves (SceneObjects) and
/// nodes, composing transforms, inheriting textures and no_shadow.
class TreeBuilder {
 public:
  TreeBuilder(const PluginRegistry& plugins, BuiltScene& built, const description::GlobalSettings& globals,
              PrimitiveCache* kept)
      : plugins_(plugins), built_(built), globals_(globals), kept_(kept) {}

  /// `inherited`: the nearest textured ancestor's texture, or null;
  /// `flipped`: the orientation parity of the ancestors.
  int build(const description::Object& object, const Mat4& parent, const description::Texture* inherited,
            const Mat4& inherited_texture_world, const description::Interior* inherited_interior, bool no_shadow,
            bool flipped) {
    const Mat4 world = parent * object.transform;
    const description::Texture* texture = object.textured ? &*object.texture : inherited;
    // A pigment's pattern is placed relative to the object that carries the
    // texture; a child that inherits it sees it through its own transform.
    const Mat4 texture_world = object.textured || !inherited ? world : inherited_texture_world;
    // Children without an interior of their own take their CSG parent's (POV-Ray 3.7, "Interior").
    const description::Interior* interior = object.interior.where.known() ? &object.interior : inherited_interior;
    // An interior_texture passes to the children without one, as the texture does (Post_Process).
    const description::Texture* const outer_inside = inside_texture_;
    const Mat4 outer_inside_world = inside_texture_world_;
    if (object.interior_textured) {
      inside_texture_ = &*object.interior_texture;
      inside_texture_world_ = world;
    }
    no_shadow = no_shadow || object.no_shadow;
    flipped = flipped != object.inverse;
    // Motion is taken at the solid: the accelerator moves a solid as a
    // whole, so a part of a CSG that is one solid cannot move on its own.
    const std::shared_ptr<const MotionPath> outer_motion = motion_;
    const bool outer_may_move = may_move_;
    if (object.motion.moves()) {
      if (!may_move_)
        throw KernelError("motion on a part of an intersection, difference or merge, of a clipped, bounded or "
                          "inverted union, or on a clipping or bounding object is not supported: give the motion to "
                          "the whole object",
                          object.motion.where);
      motion_ = MotionPath::compose(object.motion, parent, motion_);
      built_.motions.push_back(object.motion.where);
    }
    // The parts of a union the accelerator splits are solids of their own.
    may_move_ = may_move_ && object.kind == description::ObjectKind::Union && object.clipped_by.empty() &&
                object.bounded_by.empty() && !object.inverse;
    CsgNode node;
    node.motion = motion_;
    node.inverse = object.inverse;
    switch (object.kind) {
      case description::ObjectKind::Primitive: node.op = CsgNode::Op::Leaf; break;
      case description::ObjectKind::Union: node.op = CsgNode::Op::Union; break;
      case description::ObjectKind::Merge: node.op = CsgNode::Op::Merge; break;
      case description::ObjectKind::Intersection: node.op = CsgNode::Op::Intersection; break;
      case description::ObjectKind::Difference: node.op = CsgNode::Op::Difference; break;
    }
    if (node.op == CsgNode::Op::Leaf) {
      SceneObject o;
      o.primitive = primitive_for(object.shape);
      o.transform = Transform(world);
      // A pattern is placed relative to the object that carries the texture.
      const Mat4 texture_to_object = texture_world != world ? glm::inverse(world) * texture_world : Mat4(1.0);
      o.material = make_material(texture ? *texture : *object.texture, interior ? *interior : object.interior,
                                 texture_to_object, world, globals_);
      if (inside_texture_) {
        const Mat4 inside_to_object =
            inside_texture_world_ != world ? glm::inverse(world) * inside_texture_world_ : Mat4(1.0);
        o.material.interior_texture = std::make_shared<const CompiledTexture>(
            compile_texture(*inside_texture_, inside_to_object, world, globals_));
        // A shadow ray passes only where both sides let light through (POV-Ray's Test_Opacity of both).
        o.material.opaque = o.material.opaque && o.material.interior_texture->opaque();
      }
      // Per-face textures sit in the object's own space, as its own texture does.
      for (const description::Texture& t : object.texture_list) {
        o.material.texture_list.push_back(compile_texture(t, Mat4(1.0), world, globals_));
        o.material.opaque = o.material.opaque && o.material.texture_list.back().opaque();
      }
      o.no_shadow = no_shadow;
      o.hollow = hollow_ || object.hollow;
      o.inverse = flipped;
      o.where = object.shape.where;
      o.motion = motion_;
      const Bounds3 local = o.primitive->bounds();
      o.bounded = local.finite() || local.empty();
      if (o.bounded) o.world_bounds = transform_bounds(local, o.transform);
      node.object = static_cast<int>(built_.objects.size());
      node.bounded = o.bounded && !object.inverse;
      node.world_bounds = o.world_bounds;
      built_.objects.push_back(std::move(o));
    } else {
      if (object.children.empty()) throw KernelError("a CSG object needs at least one child");
      const bool hollow_outside = hollow_;
      hollow_ = hollow_ || object.hollow;  // a hollow CSG makes its parts hollow
      for (size_t k = 0; k < object.children.size(); ++k) {
        const bool subtracted = object.kind == description::ObjectKind::Difference && k > 0;
        node.children.push_back(build(object.children[k], world, texture, texture_world, interior, no_shadow, flipped != subtracted));
      }
      hollow_ = hollow_outside;
      combine_bounds(node);
    }
    may_move_ = false;
    for (const auto& clip : object.clipped_by) node.clips.push_back(build(clip, world, texture, texture_world, interior, no_shadow, false));
    for (const auto& bound : object.bounded_by) node.bounded_by.push_back(build(bound, world, texture, texture_world, interior, no_shadow, false));
    for (int c : node.clips) restrict_bounds(node, c);
    if (!node.bounded_by.empty()) {
      // The user's bounds replace the computed ones where they are finite.
      bool all_bounded = true;
      Bounds3 b;
      for (int n : node.bounded_by) {
        const CsgNode& bn = built_.nodes[static_cast<size_t>(n)];
        all_bounded = all_bounded && bn.bounded;
        if (bn.bounded) b = union_bounds(b, bn.world_bounds);
      }
      if (all_bounded) {
        node.world_bounds = node.bounded ? intersect_bounds(node.world_bounds, b) : b;
        node.bounded = true;
      }
    }
    motion_ = outer_motion;
    may_move_ = outer_may_move;
    inside_texture_ = outer_inside;
    inside_texture_world_ = outer_inside_world;
    built_.nodes.push_back(std::move(node));
    return static_cast<int>(built_.nodes.size()) - 1;
  }

  /// POV-Ray's split_union: a plain union's parts go to the accelerator one by one.
  void add_solid(int index) {
    const CsgNode& node = built_.nodes[static_cast<size_t>(index)];
    if (node.op == CsgNode::Op::Union && node.clips.empty() && node.bounded_by.empty() && !node.inverse) {
      const std::vector<int> children = node.children;
      for (int c : children) add_solid(c);
      return;
    }
    built_.solids.push_back(index);
  }

 private:
  /// One plugin object per distinct plugin call. The copies of a declared
  /// object carry equal calls (same keyword, position and values), so they
  /// share it; equality is checked in full, since a macro can write
  /// different values at one position.
  std::shared_ptr<const Primitive> primitive_for(const description::PluginCall& call) {
    const auto key = std::make_tuple(call.keyword, call.where.file, call.where.line, call.where.column, fingerprint(call));
    auto& candidates = cache_[key];
    for (const auto& [known, primitive] : candidates)
      if (same_values(*known, call)) return primitive;
    if (kept_) {
      // An earlier build's (a parse-time query of the same object).
      auto& earlier = kept_->entries[key];
      for (const auto& [known, primitive] : earlier)
        if (same_values(known, call)) {
          candidates.emplace_back(&call, primitive);
          return primitive;
        }
    }
    // A function that reads pigments gets them bound before the plugin sees it.
    description::PluginCall bound = call;
    for (auto& parameter : bound.parameters)
      if (auto* f = std::get_if<FunctionRef>(&parameter.value)) *f = bind_function(*f, globals_);
    PluginObject<Primitive> created = plugins_.create_primitive(bound, &built_.warnings);
    if (!created) throw KernelError("the primitive plugin created no object", call.where);
    std::shared_ptr<const Primitive> shared(std::move(created));
    candidates.emplace_back(&call, shared);
    if (kept_) {
      // Kept for later builds, within a bound: a parse that queries many
      // different objects keeps only the latest.
      if (++kept_->size > 4096) {
        kept_->entries.clear();
        kept_->size = 1;
      }
      kept_->entries[key].emplace_back(call, shared);
    }
    return shared;
  }
  /// A cheap hash of the values (a loop writes many calls at one position):
  /// lists contribute their size and a few elements; equal fingerprints are
  /// then compared in full.
  static size_t fingerprint(const description::PluginCall& call) {
    size_t h = call.parameters.size();
    auto mix = [&h](double v) { h = h * 1000003u ^ std::hash<double>{}(v); };
    auto mix_vec = [&mix](const Vec3& v) { mix(v.x); mix(v.y); mix(v.z); };
    for (const auto& p : call.parameters) {
      h = h * 31u ^ std::hash<std::string>{}(p.name);
      if (const double* d = std::get_if<double>(&p.value)) mix(*d);
      else if (const Vec3* v = std::get_if<Vec3>(&p.value)) mix_vec(*v);
      else if (const Color5* c = std::get_if<Color5>(&p.value)) { mix(c->red); mix(c->green); mix(c->blue); mix(c->filter); mix(c->transmit); }
      else if (const std::string* s = std::get_if<std::string>(&p.value)) h = h * 31u ^ std::hash<std::string>{}(*s);
      else if (const bool* b = std::get_if<bool>(&p.value)) mix(*b ? 1.0 : 0.0);
      else if (const VectorList* l = std::get_if<VectorList>(&p.value)) {
        mix(static_cast<double>(l->size()));
        if (!l->empty()) { mix_vec(l->front()); mix_vec((*l)[l->size() / 2]); mix_vec(l->back()); }
      }
    }
    return h;
  }
  static bool same_values(const description::PluginCall& a, const description::PluginCall& b) {
    if (a.parameters.size() != b.parameters.size()) return false;
    for (size_t i = 0; i < a.parameters.size(); ++i)
      if (a.parameters[i].name != b.parameters[i].name || !(a.parameters[i].value == b.parameters[i].value)) return false;
    return true;
  }

  std::map<std::tuple<std::string, std::string, int, int, size_t>,
           std::vector<std::pair<const description::PluginCall*, std::shared_ptr<const Primitive>>>>
      cache_;

  void combine_bounds(CsgNode& node) const {
    const auto& nodes = built_.nodes;
    auto child = [&](size_t k) -> const CsgNode& { return nodes[static_cast<size_t>(node.children[k])]; };
    switch (node.op) {
      case CsgNode::Op::Union:
      case CsgNode::Op::Merge:
        node.bounded = true;
        node.world_bounds = Bounds3{};
        for (size_t k = 0; k < node.children.size(); ++k) {
          node.bounded = node.bounded && child(k).bounded;
          node.world_bounds = union_bounds(node.world_bounds, child(k).world_bounds);
        }
        break;
      case CsgNode::Op::Intersection:
        node.bounded = false;
        for (size_t k = 0; k < node.children.size(); ++k) {
          if (!child(k).bounded) continue;
          node.world_bounds = node.bounded ? intersect_bounds(node.world_bounds, child(k).world_bounds)
                                           : child(k).world_bounds;
          node.bounded = true;
        }
        break;
      case CsgNode::Op::Difference:
        node.bounded = child(0).bounded;
        node.world_bounds = child(0).world_bounds;
        break;
      case CsgNode::Op::Leaf: break;
    }
    // The complement of a bounded solid is unbounded.
    if (node.inverse) node.bounded = false;
  }

  void restrict_bounds(CsgNode& node, int clip) const {
    const CsgNode& c = built_.nodes[static_cast<size_t>(clip)];
    if (!c.bounded) return;
    node.world_bounds = node.bounded ? intersect_bounds(node.world_bounds, c.world_bounds) : c.world_bounds;
    node.bounded = true;
  }

  const PluginRegistry& plugins_;
  BuiltScene& built_;
  bool hollow_ = false;  ///< some CSG ancestor is hollow
  const description::Texture* inside_texture_ = nullptr;  ///< the nearest interior_texture, or null
  Mat4 inside_texture_world_{1.0};                         ///< where that one's object sits
  std::shared_ptr<const MotionPath> motion_;  ///< the motion of the solid being built (null: static)
  bool may_move_ = true;  ///< the node being built would be a solid (top level, or a part of a split union)
  const description::GlobalSettings& globals_;
  PrimitiveCache* kept_ = nullptr;  ///< an earlier build's primitives, or null
};

}  // namespace

BuiltScene build_kernel_scene(const description::Scene& scene, const PluginRegistry& plugins, PrimitiveCache* kept) {
  BuiltScene built;
  built.background = scene.background;
  for (const auto& p : scene.sky_sphere.pigments)
    built.sky.layers.push_back(compile_pigment(p, scene.globals));
  built.sky.world_to_sky = glm::inverse(scene.sky_sphere.transform);
  built.sky.emission = scene.sky_sphere.emission;
  for (const auto& fog : scene.fogs)
    if (std::abs(fog.distance) > 1e-10) built.fogs.push_back(fog);  // POV-Ray skips a fog of distance 0
  for (const auto& rainbow : scene.rainbows)  // as POV-Ray's ComputeRainbow skips the others
    if (!rainbow.color_map.empty() && rainbow.distance != 0.0 && rainbow.width != 0.0) built.rainbows.push_back(rainbow);
  built.globals = scene.globals;

  built.camera.camera = plugins.create_camera(scene.camera.projection);
  if (!built.camera.camera) throw KernelError("the camera plugin created no camera", scene.camera.projection.where);
  built.camera.transform = Transform(scene.camera.transform);
  built.camera.shutter_open = scene.camera.shutter_open;
  built.camera.shutter_close = scene.camera.shutter_close;
  if (scene.camera.normal.present())
    built.camera.normal = std::make_shared<CompiledNormal>(scene.camera.normal, scene.camera.normal.pattern.transform,
                                                           scene.globals.noise_generator, scene.globals.number_of_waves);
  {
    Ray centre;
    CameraSample sample;
    if (built.camera.camera->generate_ray(sample, centre))
      built.camera.position = built.camera.transform.point_to_world(centre.origin);
  }

  built.lights.reserve(scene.lights.size());
  for (const auto& light : scene.lights) {
    SceneLight l;
    l.light = plugins.create_light(light.emitter);
    if (!l.light) throw KernelError("the light plugin created no light", light.emitter.where);
    l.transform = Transform(light.transform);
    l.casts_shadows = l.light->casts_shadows();
    if (const AreaLightGrid* grid = l.light->area_grid()) l.area = *grid;
    if (!light.projected_through.empty()) {
      // The objects move with the light; they are queried, never rendered.
      std::vector<description::Object> through = light.projected_through;
      for (auto& o : through) o.transform = light.transform * o.transform;
      l.projected_through = std::make_shared<const ObjectQuery>(through, plugins);
    }
    l.where = light.emitter.where;
    built.lights.push_back(std::move(l));
  }

  built.objects.reserve(scene.objects.size());
  TreeBuilder tree(plugins, built, scene.globals, kept);
  for (const auto& object : scene.objects)
    tree.add_solid(tree.build(object, Mat4(1.0), nullptr, Mat4(1.0), nullptr, false, false));
  return built;
}

}  // namespace vermeer
