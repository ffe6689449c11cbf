// The effect plan. Each decision follows from the scene alone (plus the
// antialiasing option), is made once, and names its cause:
//  - Shadows: some light casts shadows and some object is not no_shadow
//    (POV-Ray 3.7 documentation "shadowless", "no_shadow").
//  - Reflection: some finish has a reflection colour above zero
//    ("Reflection").
//  - Refraction: some pigment has filter or transmit above zero; the
//    transmitted ray refracts by the interiors' ior ratio, or continues
//    straight on where that is 1 ("Filter and Transmit", "Interior").
//  - Antialiasing: the options ask for it (+A, with method +AM1 or +AM2),
//    or for more than one stratified sample per pixel (--spp), or for
//    progressive sampling to a target error (--target-error).
//  - Depth of field: the camera has a non-zero aperture and blur samples
//    ("Focal Blur"); otherwise no lens sample is drawn.
//  - AreaShadows: some shadow-casting light is an area_light: its shadow
//    rays go to a grid of points ("Area Lights").
//  - MotionBlur (a Vermeer extension): some object has `motion` and the
//    camera's shutter is open for a while; otherwise camera rays draw no
//    time sample (all take the shutter's opening time).
//  - Glossy (a Vermeer extension): some reflecting finish has a reflection
//    blur, or some transmitting object's interior a blur: those surfaces
//    spread their rays over a lobe (glossy.hpp).
//  - Dispersion: refraction is on and some transmitting object's interior
//    has a dispersion other than 1: rays refracted there are split into
//    spectral bands ("Dispersion"; spectral.hpp). Otherwise every ray
//    carries RGB and no band is ever looked at.
#include "effect_planner.hpp"

namespace vermeer {

const char* to_string(Effect effect) {
  switch (effect) {
    case Effect::Shadows: return "shadows";
    case Effect::Reflection: return "reflection";
    case Effect::Refraction: return "refraction";
    case Effect::Antialiasing: return "antialiasing";
    case Effect::DepthOfField: return "depth of field";
    case Effect::AreaShadows: return "area shadows";
    case Effect::MotionBlur: return "motion blur";
    case Effect::Glossy: return "glossy";
    case Effect::Dispersion: return "dispersion";
  }
  return "?";
}

namespace {

EffectDecision shadows(const description::Scene& scene, const BuiltScene& built) {
  EffectDecision d{Effect::Shadows};
  std::vector<SourceLocation> casting_lights;
  for (const auto& light : built.lights)
    if (light.casts_shadows) casting_lights.push_back(light.where);
  bool receiver_casts = false;
  for (const auto& object : scene.objects) receiver_casts = receiver_casts || !object.no_shadow;
  if (casting_lights.empty()) {
    d.reason = built.lights.empty() ? "the scene has no light" : "every light is shadowless";
  } else if (!receiver_casts) {
    d.reason = scene.objects.empty() ? "the scene has no object" : "every object is no_shadow";
  } else {
    d.enabled = true;
    d.reason = std::to_string(casting_lights.size()) + " light(s) cast shadows";
    d.cause = std::move(casting_lights);
  }
  return d;
}

EffectDecision reflection(const description::Scene& scene) {
  EffectDecision d{Effect::Reflection};
  for (const auto& top : scene.objects)
    description::for_each_object(top, [&](const description::Object& object) {
      if (object.texture->reflects()) d.cause.push_back(object.texture->finish.where);
      if (object.interior_textured && object.interior_texture->reflects())
        d.cause.push_back(object.interior_texture->finish.where);
      for (const auto& t : object.texture_list)  // per-face textures
        if (t.reflects()) d.cause.push_back(t.finish.where);
    });
  d.enabled = !d.cause.empty();
  d.reason = d.enabled ? std::to_string(d.cause.size()) + " finish(es) reflect"
                       : "no finish has reflection above 0";
  return d;
}

EffectDecision refraction(const description::Scene& scene) {
  EffectDecision d{Effect::Refraction};
  for (const auto& top : scene.objects)
    description::for_each_object(top, [&](const description::Object& object) {
      // A pattern lets light through if any colour of its map does; a
      // layered texture if every layer does (Texture::transmits).
      if (object.texture->transmits()) d.cause.push_back(object.texture->pigment.where);
      if (object.interior_textured && object.interior_texture->transmits())
        d.cause.push_back(object.interior_texture->pigment.where);
      for (const auto& t : object.texture_list)  // per-face textures
        if (t.transmits()) d.cause.push_back(t.pigment.where);
    });
  d.enabled = !d.cause.empty();
  d.reason = d.enabled ? std::to_string(d.cause.size()) +
                             " pigment(s) filter or transmit"
                       : "no pigment has filter or transmit above 0";
  return d;
}

EffectDecision depth_of_field(const description::Scene& scene, const BuiltScene& built) {
  EffectDecision d{Effect::DepthOfField};
  d.enabled = built.camera.camera && built.camera.camera->uses_lens();
  if (d.enabled) {
    const LensSampling lens = built.camera.camera->lens_sampling();
    d.reason = "the camera has an aperture: " + std::to_string(lens.min_samples) + " to " +
               std::to_string(lens.max_samples) + " lens samples per camera sample";
    d.cause.push_back(scene.camera.projection.where);
  } else {
    d.reason = "the camera has no aperture or no blur samples";
  }
  return d;
}

EffectDecision motion_blur(const BuiltScene& built) {
  EffectDecision d{Effect::MotionBlur};
  const double open = built.camera.shutter_open, close = built.camera.shutter_close;
  if (built.motions.empty()) {
    d.reason = "no object has motion";
  } else if (!(close > open)) {
    d.reason = std::to_string(built.motions.size()) + " object(s) move, but the shutter opens and closes at once (time " +
               std::to_string(open) + ")";
  } else {
    d.enabled = true;
    d.reason = std::to_string(built.motions.size()) + " object(s) move over the shutter, times " + std::to_string(open) +
               " to " + std::to_string(close);
    d.cause = built.motions;
  }
  return d;
}

/// A reflecting finish with a blur in any layer or map entry of the texture.
const description::Finish* blurred_reflection(const description::Texture& t) {
  if (!t.patterned() && t.finish.reflects() && t.finish.reflection_blur > 0.0) return &t.finish;
  for (const auto& e : t.texture_map)
    if (const auto* f = blurred_reflection(e.texture)) return f;
  for (const auto& layer : t.layers)
    if (const auto* f = blurred_reflection(layer)) return f;
  return nullptr;
}

EffectDecision glossy(const description::Scene& scene) {
  EffectDecision d{Effect::Glossy};
  size_t reflecting = 0, refracting = 0;
  for (const auto& top : scene.objects)
    description::for_each_object(top, [&](const description::Object& object) {
      const description::Texture& t = *object.texture;
      if (const description::Finish* f = blurred_reflection(t)) {
        d.cause.push_back(f->where);
        ++reflecting;
      }
      if (object.interior_textured)
        if (const description::Finish* f = blurred_reflection(*object.interior_texture)) {
          d.cause.push_back(f->where);
          ++reflecting;
        }
      if (t.transmits() && object.interior.blur > 0.0 && object.interior.ior != 1.0) {
        d.cause.push_back(object.interior.where);
        ++refracting;
      }
    });
  d.enabled = !d.cause.empty();
  d.reason = d.enabled ? std::to_string(reflecting) + " finish(es) with blurred reflection, " +
                             std::to_string(refracting) + " interior(s) with blurred refraction"
                       : "no reflection or interior has a blur above 0";
  return d;
}

EffectDecision dispersion(const description::Scene& scene, bool refraction) {
  EffectDecision d{Effect::Dispersion};
  for (const auto& top : scene.objects)
    description::for_each_object(top, [&](const description::Object& object) {
      const bool transmits =
          object.texture->transmits() || (object.interior_textured && object.interior_texture->transmits());
      if (object.interior.dispersion != 1.0 && transmits) d.cause.push_back(object.interior.where);
    });
  if (d.cause.empty()) {
    d.reason = "no transmitting object's interior has a dispersion other than 1";
  } else if (!refraction) {
    d.reason = "interiors disperse, but no ray refracts";
  } else {
    d.enabled = true;
    d.reason = std::to_string(d.cause.size()) + " interior(s) disperse: refracted rays split into spectral bands";
  }
  return d;
}

}  // namespace

EffectPlan plan_effects(const description::Scene& scene, const BuiltScene& built, const RenderOptions& options) {
  EffectPlan plan;
  plan.decisions.push_back(shadows(scene, built));
  plan.decisions.push_back(reflection(scene));
  plan.decisions.push_back(refraction(scene));
  {
    // Soft shadows: some area light casts shadows where shadows are on.
    EffectDecision area{Effect::AreaShadows};
    for (const auto& light : built.lights)
      if (light.area && light.casts_shadows) area.cause.push_back(light.where);
    area.enabled = plan.enabled(Effect::Shadows) && !area.cause.empty();
    area.reason = area.enabled ? std::to_string(area.cause.size()) + " area light(s) cast soft shadows"
                               : "no shadow-casting area light";
    plan.decisions.push_back(area);
  }
  EffectDecision aa{Effect::Antialiasing};
  if (options.target_error > 0) {
    aa.enabled = true;
    aa.reason = "progressive stratified sampling to an estimated RMSE of " + std::to_string(options.target_error) +
                " (--target-error)";
  } else if (options.samples_per_pixel > 0) {
    aa.enabled = options.samples_per_pixel > 1;
    aa.reason = std::to_string(options.samples_per_pixel) + " stratified sample(s) per pixel (--spp)";
  } else {
    aa.enabled = options.antialias;
    aa.reason = !options.antialias              ? "antialiasing not requested"
                : options.antialias_method == 2 ? "antialiasing requested (+A, adaptive recursive +AM2)"
                                                : "antialiasing requested (+A)";
  }
  plan.decisions.push_back(aa);
  plan.decisions.push_back(depth_of_field(scene, built));
  plan.decisions.push_back(motion_blur(built));
  plan.decisions.push_back(glossy(scene));
  plan.decisions.push_back(dispersion(scene, plan.enabled(Effect::Refraction)));
  return plan;
}

}  // namespace vermeer
