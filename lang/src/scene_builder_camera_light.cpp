// SceneBuilder: camera and light_source blocks.
#include "scene_builder.hpp"

#include "scene_builder_internal.hpp"
#include "transforms.hpp"

#include <algorithm>

namespace vermeer::lang {

// ---------------------------------------------------------------- camera, lights

description::Camera SceneBuilder::camera(const EItem& block) {
  description::Camera cam;
  cam.projection.keyword = "perspective";
  cam.projection.where = block.where;
  const PluginDeclaration* decl = plugins_ ? plugins_->find(VM_PLUGIN_CAMERA, "perspective") : nullptr;
  bool other_type = false;
  for (const auto& item : block.children) {
    if (item.kind == EItem::Kind::Value) {
      if (const auto* c = std::get_if<CameraValue>(&item.args[0])) {
        cam = c->camera;
        decl = plugins_ ? plugins_->find(VM_PLUGIN_CAMERA, cam.projection.keyword) : nullptr;
        continue;
      }
      reporter_.fail(item.where, "expected a camera keyword in 'camera', found " + type_name(item.args[0]));
    }
    const std::string& k = item.keyword;
    if (item.kind == EItem::Kind::Keyword) {
      const PluginDeclaration* type = plugins_ ? plugins_->find(VM_PLUGIN_CAMERA, k) : nullptr;
      if (type || (k == "perspective" && item.args.empty())) {
        cam.projection.keyword = k;
        decl = type;
        // Camera type values (`cylinder 1`): the plugin's positional
        // parameters, in order.
        std::vector<const ParameterDeclaration*> positionals;
        if (type)
          for (const auto& p : type->parameters)
            if (p.positional) positionals.push_back(&p);
        if (item.args.size() > positionals.size())
          reporter_.fail(item.arg_where[positionals.size()], "too many values after camera type '" + k + "'");
        for (std::size_t i = 0; i < item.args.size(); ++i)
          add_parameter(cam.projection, positional(*positionals[i], k, item.args[i], item.arg_where[i]));
        if (item.args.size() < positionals.size())
          reporter_.fail(item.after, "expected a value for '" + positionals[item.args.size()]->name + "' after '" + k +
                                         "', found " + item.found);
        continue;
      }
    }
    if (k == "orthographic" || k == "fisheye" || k == "ultra_wide_angle" || k == "omnimax" || k == "panoramic" ||
        k == "spherical" || k == "cylinder" || k == "mesh_camera") {
      // A camera type no plugin provides: rendered as the default
      // perspective camera, without the other type's parameters.
      reporter_.unsupported("camera type '" + k + "' (rendered as perspective)", item.where);
      other_type = true;
      continue;
    }
    if (auto m = transform_item(item)) { cam.transform = *m * cam.transform; continue; }
    if (k == "shutter" && item.kind == EItem::Kind::Keyword) {
      // shutter <open, close> (a Vermeer extension, description/motion.hpp).
      const Value& v = one_value(item);
      const auto* vec = std::get_if<Vector>(&v);
      if (!vec || vec->size < 2)
        reporter_.fail(item.arg_where[0], "expected <open, close> after 'shutter', found " + type_name(v));
      const double open = vec->c[0], close = vec->c[1];
      if (!(open >= 0.0 && open <= close && close <= 1.0))
        reporter_.fail(item.arg_where[0], "'shutter' needs 0 <= open <= close <= 1 (motion is given at time 1)");
      cam.shutter_open = open;
      cam.shutter_close = close;
      cam.shutter_where = item.where;
      continue;
    }
    if (item.kind == EItem::Kind::Block && k == "normal") {
      // Camera ray perturbation ("Camera Ray Perturbation"): the pattern is
      // read at screen points, so the camera's transforms do not move it.
      cam.normal = normal(item, cam.normal);
      continue;
    }
    if (other_type || item.kind == EItem::Kind::Block) {
      if (item.kind == EItem::Kind::Block) reporter_.unsupported("camera '" + k + "'", item.where);
      continue;
    }
    if (decl) {
      if (const ParameterDeclaration* p = decl->find(k); p && !p->positional && item.kind == EItem::Kind::Keyword) {
        // `angle H, V`, `blur_samples MIN, MAX`: a second value goes to the
        // parameter the plugin declares as `<keyword>_2`.
        const ParameterDeclaration* second = decl->find(k + "_2");
        if (second && item.args.size() == 2) {
          EItem first = item;
          first.args.resize(1);
          first.arg_where.resize(1);
          add_parameter(cam.projection, parameter(*p, cam.projection.keyword, first));
          add_parameter(cam.projection, positional(*second, cam.projection.keyword, item.args[1], item.arg_where[1]));
          continue;
        }
        add_parameter(cam.projection, parameter(*p, cam.projection.keyword, item));
        continue;
      }
      // Focal blur, camera normal, ...: POV-Ray camera items the plugin
      // does not take are not rendered yet.
      reporter_.unsupported("camera '" + k + "'", item.where);
      continue;
    }
    if (item.kind == EItem::Kind::Keyword && !item.args.empty()) {
      add_parameter(cam.projection, Parameter{k, untyped(item.args[0]), item.where, true});
      continue;
    }
    reporter_.fail(item.where, "'" + k + "' is not allowed in 'camera'");
  }
  return cam;
}

description::Light SceneBuilder::light(const EItem& block) {
  description::Light light;
  light.emitter.keyword = "point";
  light.emitter.where = block.where;
  const PluginDeclaration* decl = plugins_ ? plugins_->find(VM_PLUGIN_LIGHT, "point") : nullptr;
  std::vector<std::pair<Value, SourceLocation>> values;
  EItem looks_like, projected;
  for (const auto& item : block.children) {
    if (item.kind == EItem::Kind::Value) {
      if (const auto* l = std::get_if<LightValue>(&item.args[0]); l && values.empty()) {
        light = l->light;
        decl = plugins_ ? plugins_->find(VM_PLUGIN_LIGHT, light.emitter.keyword) : nullptr;
        continue;
      }
      values.emplace_back(item.args[0], item.where);
      continue;
    }
    const std::string& k = item.keyword;
    if (item.kind == EItem::Kind::Keyword && item.args.empty() && plugins_ && plugins_->find(VM_PLUGIN_LIGHT, k)) {
      light.emitter.keyword = k;
      decl = plugins_->find(VM_PLUGIN_LIGHT, k);
      continue;
    }
    if (auto m = transform_item(item)) { light.transform = *m * light.transform; continue; }
    if (item.kind == EItem::Kind::Block && k == "looks_like") {
      // Parse_Light_Source: one object, moved to the light's location,
      // casting no shadow; it then moves with the light.
      if (!looks_like.children.empty()) reporter_.fail(item.where, "Only one looks_like allowed per light_source.");
      looks_like = item;
      looks_like.keyword = "object";
      if (looks_like.children.empty()) reporter_.fail(item.where, "expected an object in 'looks_like'");
      continue;
    }
    if (item.kind == EItem::Kind::Block && k == "projected_through") {
      if (!projected.children.empty()) reporter_.fail(item.where, "Only one projected through allowed per light_source.");
      projected = item;
      projected.keyword = "object";
      if (projected.children.empty()) reporter_.fail(item.where, "expected an object in 'projected_through'");
      continue;
    }
    if (decl && item.kind == EItem::Kind::Keyword && k == "area_light" && decl->find("area_axis1")) {
      // `area_light <axis1>, <axis2>, size1, size2` ("Area Lights"): four
      // named parameters of the light plugin.
      if (item.args.size() != 4)
        reporter_.fail(item.args.empty() ? item.after : item.arg_where[std::min<std::size_t>(item.args.size(), 4) - 1],
                       "'area_light' takes <axis1>, <axis2>, size1, size2");
      static const char* const names[] = {"area_axis1", "area_axis2", "area_size1", "area_size2"};
      for (std::size_t a = 0; a < 4; ++a) {
        EItem one = item;
        one.keyword = names[a];
        one.args = {item.args[a]};
        one.arg_where = {item.arg_where[a]};
        add_parameter(light.emitter, parameter(*decl->find(names[a]), light.emitter.keyword, one));
      }
      continue;
    }
    if (decl) {
      if (const ParameterDeclaration* p = decl->find(k); p && !p->positional && item.kind == EItem::Kind::Keyword) {
        add_parameter(light.emitter, parameter(*p, light.emitter.keyword, item));
        continue;
      }
      // A POV-Ray light keyword the plugin does not take (spotlight,
      // area_light, looks_like...): not rendered yet.
      reporter_.unsupported("light '" + k + "'", item.where);
      continue;
    }
    if (item.kind == EItem::Kind::Keyword) {
      add_parameter(light.emitter, Parameter{k, item.args.empty() ? ParameterValue{true} : untyped(item.args[0]), item.where, true});
      continue;
    }
    reporter_.fail(item.where, "'" + k + "' is not allowed in 'light_source'");
  }
  // Positional values: the light's location and colour.
  std::vector<const ParameterDeclaration*> positionals;
  if (decl)
    for (const auto& p : decl->parameters)
      if (p.positional) positionals.push_back(&p);
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (decl) {
      if (i >= positionals.size())
        reporter_.fail(values[i].second, "too many values in 'light_source': '" + light.emitter.keyword + "' takes " +
                                             std::to_string(positionals.size()));
      add_parameter(light.emitter, positional(*positionals[i], light.emitter.keyword, values[i].first, values[i].second));
    } else {
      add_parameter(light.emitter, Parameter{i == 0 ? "location" : i == 1 ? "color" : "value" + std::to_string(i),
                                             untyped(values[i].first), values[i].second, true});
    }
  }
  if (!looks_like.children.empty()) {
    Vec3 location(0.0);
    for (const auto& p : light.emitter.parameters)
      if (p.name == "location")
        if (const auto* v = std::get_if<Vec3>(&p.value)) location = *v;
    ObjectValue shape = object(looks_like);
    light.looks_like.clear();
    for (auto& part : shape.parts) {
      part.object.transform = translate_matrix(location) * part.object.transform;
      part.object.no_shadow = true;
      light.looks_like.push_back(std::move(part.object));
    }
  }
  if (!projected.children.empty()) {
    ObjectValue shape = object(projected);
    light.projected_through.clear();
    for (auto& part : shape.parts) light.projected_through.push_back(std::move(part.object));
  }
  return light;
}

void SceneBuilder::add_light(description::Light light) {
  // The looks_like objects go where the light's transforms put it.
  for (auto& o : light.looks_like) {
    o.transform = light.transform * o.transform;
    scene_.objects.push_back(std::move(o));
  }
  light.looks_like.clear();
  scene_.lights.push_back(std::move(light));
}

}  // namespace vermeer::lang
