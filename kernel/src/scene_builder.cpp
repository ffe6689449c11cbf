// Description -> kernel scene. Plugin objects are created only through the
// PluginRegistry (the one place that knows about shared libraries); the
// kernel adds placement, material and flags from the description.
#include "scene_builder.hpp"

#include <vermeer/kernel/error.hpp>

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

Material make_material(const description::Texture& texture, const description::Interior& interior,
                       const description::GlobalSettings& globals) {
  Material m;
  m.pigment = texture.pigment.color;
  if (texture.pigment.patterned()) {
    m.pattern.emplace(texture.pigment);
    // A pattern without its own noise generator uses the scene's
    // (POV-Ray's GetNoiseGen).
    if (m.pattern->pigment.noise_generator == 0) m.pattern->pigment.noise_generator = globals.noise_generator;
  }
  m.finish = texture.finish;
  m.interior = interior;
  m.opaque = !(m.pattern ? m.pattern->pigment.transparent() : texture.pigment.transparent());
  return m;
}

}  // namespace

BuiltScene build_kernel_scene(const description::Scene& scene, const PluginRegistry& plugins) {
  BuiltScene built;
  built.background = scene.background;
  built.globals = scene.globals;

  built.camera.camera = plugins.create_camera(scene.camera.projection);
  if (!built.camera.camera) throw KernelError("the camera plugin created no camera", scene.camera.projection.where);
  built.camera.transform = Transform(scene.camera.transform);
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
    l.where = light.emitter.where;
    built.lights.push_back(std::move(l));
  }

  built.objects.reserve(scene.objects.size());
  for (const auto& object : scene.objects) {
    SceneObject o;
    o.primitive = plugins.create_primitive(object.shape);
    if (!o.primitive) throw KernelError("the primitive plugin created no object", object.shape.where);
    o.transform = Transform(object.transform);
    o.material = make_material(object.texture, object.interior, scene.globals);
    o.no_shadow = object.no_shadow;
    o.inverse = object.inverse;
    o.where = object.shape.where;
    const Bounds3 local = o.primitive->bounds();
    o.bounded = local.finite();
    if (o.bounded) o.world_bounds = transform_bounds(local, o.transform);
    built.objects.push_back(std::move(o));
  }
  return built;
}

}  // namespace vermeer
