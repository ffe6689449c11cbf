// The shading formulas follow POV-Ray 3.7 (documentation sections
// "Finish": "Ambient", "Diffuse Reflection Items", "Highlights",
// "Specular Reflection", "Reflection", "Iridescence"; "Filter and
// Transmit"; "Interior"; global settings "adc_bailout", "max_trace_level")
// and the order in which POV-Ray's trace.cpp evaluates them
// (ComputeLightedTexture). In words, for a pigment colour C with filter f
// and transmit t, opacity a = 1 - f - t, and each light of colour Lc in
// direction L:
//   ambient   C * ambient * ambient_light * a   (+ C * emission * a)
//   diffuse   C * Lc * diffuse * a * |N.L|^brilliance          (N.L > 0;
//             diffuse_back for lights behind the surface)
//   phong     Lc * phong * (R.L)^phong_size, R the mirrored view ray
//   specular  Lc * specular * (N.H)^(1/roughness), H halfway view/light
//             (neither highlight for shadowless lights: POV-Ray's fill
//             lights; metallic tints both by C)
//   transmit  (C f + t) * fade * traced colour of the refracted ray
//             (Snell's law with the interiors' ior ratio; straight on,
//             at the same trace level, where the ratio is 1)
//   reflect   reflectivity(angle) * traced colour of the mirrored ray
// The normal is turned to face the incoming ray. A secondary ray whose
// weight (product of the reflection/transmission factors along the path)
// drops below adc_bailout, or that would exceed max_trace_level, is not
// traced and contributes black.
#include "whitted_integrator.hpp"

#include "interior_list.hpp"
#include "reflectance.hpp"
#include "spawn.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace vermeer {
namespace {

/// POV-Ray's greyscale weights (RED_INTENSITY etc.).
double greyscale(const Rgb& c) { return 0.297 * c.x + 0.589 * c.y + 0.114 * c.z; }

Rgb rgb_of(const Color5& c) { return {c.red, c.green, c.blue}; }
/// What a surface lets through: colour times filter plus transmit.
Rgb rgb_transmit(const Color5& c) { return rgb_of(c) * c.filter + Rgb{c.transmit}; }
bool negligible(const Rgb& c) {
  return std::abs(c.x) < kPovEpsilon && std::abs(c.y) < kPovEpsilon && std::abs(c.z) < kPovEpsilon;
}

/// A number in [0,1) from a point and a salt: crand's "random" dimming.
/// POV-Ray draws it from a per-thread generator, which no two renders
/// share; a hash of the point keeps our image independent of threads
/// (DESIGN-NOTES 5) with the same uniform distribution.
double point_hash(const Vec3& p, uint64_t salt) {
  uint64_t h = salt * 0x9E3779B97F4A7C15ull;
  for (int i = 0; i < 3; ++i) {
    uint64_t bits;
    std::memcpy(&bits, &p[i], sizeof bits);
    h ^= bits + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
    h ^= h >> 30; h *= 0xBF58476D1CE4E5B9ull;
    h ^= h >> 27; h *= 0x94D049BB133111EBull;
    h ^= h >> 31;
  }
  return static_cast<double>(h >> 11) * 0x1.0p-53;
}

/// A world-space hit ready for shading.
struct ShadingPoint {
  Vec3 point;
  Vec3 object_point;      ///< the hit in the object's space, where pigments are evaluated
  Vec3 error;
  Vec3 geometric_normal;  ///< unit, facing the incoming ray
  double depth;           ///< distance from the ray's origin
  int index;              ///< the object, which also names its interior
  const SceneObject* object;
};

template <bool kShadows, bool kReflection, bool kRefraction>
class Whitted final : public Integrator {
 public:
  Whitted(const BuiltScene& scene, const EmbreeScene& accel) : scene_(scene), accel_(accel) {
    max_level_ = std::max(scene.globals.max_trace_level, 1);
    bailout_ = scene.globals.adc_bailout;
    // Camera rays start inside every object that contains the camera
    // (POV-Ray's InitRayContainerState).
    const Vec3& eye = scene.camera.position;
    for (size_t i = 0; i < scene.objects.size(); ++i) {
      const SceneObject& o = scene.objects[i];
      if (o.primitive->inside(o.transform.point_to_object(eye)) != o.inverse) camera_inside_.append(static_cast<int>(i));
    }
  }

  TraceResult trace_camera_ray(const Ray& ray, RayCounters& counters) const noexcept override {
    ++counters.camera;
    return trace(ray, 1.0, 0, camera_inside_, counters);
  }

 private:
  double ior_of(int interior) const { return scene_.objects[static_cast<size_t>(interior)].material.interior.ior; }

  TraceResult background() const {
    const Color5& b = scene_.background;
    // Without an alpha channel POV-Ray 3.7 ignores the background's filter
    // and transmit for colour; the transmit channel reports how much of it
    // would be transparent with one (trace.cpp's ComputeSky, 3.7 branch).
    TraceResult r;
    r.color = rgb_of(b);
    r.transmit = std::min(1.0, std::abs(greyscale(rgb_transmit(b))));
    return r;
  }

  /// POV-Ray's TraceRay: `level` rays deep, `weight` the path's factor,
  /// `inside` the interiors the ray travels in.
  TraceResult trace(const Ray& ray, double weight, int level, const InteriorList& inside,
                    RayCounters& counters) const noexcept {
    HitRecord record;
    if (!accel_.intersect(ray, 0.0, kInfinity, record)) return background();
    const SceneObject& object = scene_.objects[static_cast<size_t>(record.object)];
    ShadingPoint sp;
    sp.object = &object;
    sp.index = record.object;
    sp.point = object.transform.point_to_world(record.hit.point);
    sp.object_point = record.hit.point;
    sp.error = object.transform.error_to_world(record.hit.point, record.hit.point_error);
    sp.depth = record.t * glm::length(ray.direction);
    Vec3 n = object.transform.normal_to_world(record.hit.normal);
    const double len = glm::length(n);
    n = len > 0 ? n / len : -glm::normalize(ray.direction);
    if (object.inverse) n = -n;
    if (glm::dot(n, ray.direction) > 0) n = -n;  // face the viewer (POV-Ray flips the normal)
    sp.geometric_normal = n;
    return shade(ray, sp, weight, level + 1, inside, counters);
  }

  /// The index of refraction Fresnel reflection sees at this surface
  /// (POV-Ray's ComputeRelativeIOR).
  double relative_ior(const InteriorList& inside, int interior) const {
    const double ior = ior_of(interior);
    if (inside.empty()) return ior;  // entering from the atmosphere (ior 1)
    if (inside.contains(interior)) return inside.size() == 1 ? 1.0 / ior : ior_of(inside.back()) / ior;
    return ior / ior_of(inside.back());
  }

  TraceResult shade(const Ray& ray, const ShadingPoint& sp, double weight, int level, const InteriorList& inside,
                    RayCounters& counters) const noexcept {
    const Material& m = sp.object->material;
    const description::Finish& f = m.finish;
    // The pigment once per shading point (POV-Ray's Compute_Pigment).
    const Color5 colour = m.pigment_at(sp.object_point);
    const Rgb pigment = rgb_of(colour);
    const Vec3 dir = glm::normalize(ray.direction);
    const Vec3& N = sp.geometric_normal;
    const double opacity = 1.0 - colour.filter - colour.transmit;

    // Angle-dependent reflectivity, needed before the transmitted part
    // (conserve_energy takes the reflected share from it).
    double reflect_weight = weight;
    Rgb reflec{0};
    if constexpr (kReflection) {
      const double cos_incidence = -glm::dot(dir, N);
      reflec = reflectivity(f, cos_incidence, f.reflection_fresnel ? relative_ior(inside, sp.index) : 1.0,
                            reflect_weight);
      if (f.reflection_metallic != 0.0)
        reflec = metallic_tint(reflec, pigment, f.reflection_metallic, metallic_fresnel(cos_incidence));
    }

    TraceResult result;
    result.color = pigment * (f.ambient * scene_.globals.ambient_light + f.emission) * opacity;

    if (f.diffuse != 0.0 || f.diffuse_back != 0.0 || f.phong != 0.0 || f.specular != 0.0)
      for (size_t i = 0; i < scene_.lights.size(); ++i)
        result.color += direct(scene_.lights[i], i, sp, dir, inside, pigment, opacity, counters);

    bool total_internal_reflection = false;
    if constexpr (kRefraction) {
      Rgb filter = rgb_transmit(colour);
      if (f.conserve_energy)
        filter *= Rgb(std::min(1.0, 1.0 - reflec.x), std::min(1.0, 1.0 - reflec.y), std::min(1.0, 1.0 - reflec.z));
      const double trans = std::min(1.0, std::abs(greyscale(filter)));
      if (trans > bailout_) {
        const double w = weight * max3(glm::abs(filter));
        TraceResult through;
        total_internal_reflection = refraction(ray, dir, sp, w, level, inside, through, counters);
        // Light fades over the distance travelled inside this object
        // (trace.cpp: fade_power >= 1000 means exponential).
        const description::Interior& in = m.interior;
        Rgb attenuation{in.refraction};
        if (inside.contains(sp.index) && std::abs(in.fade_distance) > kPovEpsilon) {
          const Rgb fc = in.fade_color;
          if (in.fade_power >= 1000) {
            attenuation *= glm::exp(-(Rgb(1.0) - fc) * (sp.depth / in.fade_distance));
          } else {
            const double k = 1.0 + std::pow(sp.depth / in.fade_distance, in.fade_power);
            attenuation *= fc + (Rgb(1.0) - fc) / k;
          }
        }
        if (total_internal_reflection) {
          result.color += attenuation * through.color;  // not filtered; no alpha
        } else {
          result.color += attenuation * through.color * filter;
          result.transmit = greyscale(attenuation) * through.transmit * trans;
        }
      }
    }
    if constexpr (kReflection) {
      // After total internal reflection the mirrored ray has been traced.
      if (!total_internal_reflection && (reflec.x != 0.0 || reflec.y != 0.0 || reflec.z != 0.0)) {
        const Rgb mirrored = reflection(ray, dir, sp, reflect_weight, level, inside, counters);
        if (f.reflection_exponent != 1.0) {
          const double e = 1.0 / f.reflection_exponent;
          result.color += reflec * Rgb(std::pow(mirrored.x, e), std::pow(mirrored.y, e), std::pow(mirrored.z, e));
        } else {
          result.color += reflec * mirrored;
        }
      }
    }
    return result;
  }

  /// The mirrored ray's colour (POV-Ray's ComputeReflection), tinted by
  /// iridescence.
  Rgb reflection(const Ray& ray, const Vec3& dir, const ShadingPoint& sp, double weight, int level,
                 const InteriorList& inside, RayCounters& counters) const noexcept {
    const Vec3& N = sp.geometric_normal;
    const Vec3 r = glm::normalize(dir - 2.0 * glm::dot(dir, N) * N);
    Ray next{offset_ray_origin(sp.point, sp.error, N, r), r, ray.time};
    Rgb c = secondary(next, weight, level, true, inside, counters.reflection, counters).color;
    const description::Finish& f = sp.object->material.finish;
    if (f.irid > 0.0) c *= iridescence(f, r, dir, N);
    return c;
  }

  /// The transmitted ray (POV-Ray's ComputeRefraction): which interiors it
  /// travels in next, the ratio of indices across the surface, Snell's
  /// law. Returns true on total internal reflection, `out` then holding
  /// the mirrored ray's colour.
  bool refraction(const Ray& ray, const Vec3& dir, const ShadingPoint& sp, double weight, int level,
                  const InteriorList& inside, TraceResult& out, RayCounters& counters) const noexcept {
    const int id = sp.index;
    InteriorList next_inside = inside;
    double ior;
    // Nested objects count as outside the one containing them; the overlap
    // of two belongs to the one entered last (trace.cpp's rules).
    if (next_inside.empty()) {
      next_inside.append(id);
      ior = 1.0 / ior_of(id);
    } else if (next_inside.back() == id) {
      next_inside.remove(id);
      ior = ior_of(id) / (next_inside.empty() ? 1.0 : ior_of(next_inside.back()));
    } else if (next_inside.remove(id)) {
      ior = 1.0;
    } else {
      ior = ior_of(next_inside.back()) / ior_of(id);
      next_inside.append(id);
    }
    const Vec3& N = sp.geometric_normal;
    if (std::abs(ior - 1.0) < kPovEpsilon) {
      // Same index on both sides: straight on, at the same trace level.
      Ray next{offset_ray_origin(sp.point, sp.error, N, ray.direction), ray.direction, ray.time};
      out = secondary(next, weight, level, false, next_inside, counters.refraction, counters);
      return false;
    }
    Vec3 refracted;
    if (!refract(dir, N, ior, refracted)) {
      out.color = reflection(ray, dir, sp, weight, level, inside, counters);
      out.transmit = 0;
      return true;
    }
    Ray next{offset_ray_origin(sp.point, sp.error, N, refracted), refracted, ray.time};
    out = secondary(next, weight, level, true, next_inside, counters.refraction, counters);
    return false;
  }

  /// A reflected or transmitted ray, unless bailout or depth stops it.
  /// `level` is the current trace level; a continued (straight-through)
  /// ray is checked against it but does not go one level deeper.
  TraceResult secondary(const Ray& ray, double weight, int level, bool deeper, const InteriorList& inside,
                        uint64_t& kind, RayCounters& counters) const noexcept {
    if (level >= max_level_) {
      ++counters.depth_limited;
      return {};
    }
    if (weight < bailout_) {
      ++counters.bailed_out;
      return {};
    }
    ++kind;
    return trace(ray, weight, deeper ? level : level - 1, inside, counters);
  }

  /// POV-Ray's thin-film interference factor ("Iridescence";
  /// ComputeIridColour) for light from `light_dir` seen along `view`.
  Rgb iridescence(const description::Finish& f, const Vec3& light_dir, const Vec3& view, const Vec3& N) const {
    const double phase =
        2.0 * kPi * f.irid_thickness * (std::abs(glm::dot(N, light_dir)) + std::abs(glm::dot(N, view)));
    const Rgb& wl = scene_.globals.irid_wavelength;
    return {1.0 + f.irid * std::cos(phase / wl.x), 1.0 + f.irid * std::cos(phase / wl.y),
            1.0 + f.irid * std::cos(phase / wl.z)};
  }

  /// One light's diffuse, phong and specular contribution.
  Rgb direct(const SceneLight& light, size_t light_index, const ShadingPoint& sp, const Vec3& view,
             const InteriorList& inside, const Rgb& pigment, double opacity, RayCounters& counters) const noexcept {
    const Material& m = sp.object->material;
    const description::Finish& f = m.finish;
    LightSample sample;
    const Vec3 local = light.transform.point_to_object(sp.point);
    if (!light.light->sample(local, Vec2{0.5}, sample)) return Rgb{0};
    Rgb color = sample.radiance;
    if (negligible(color)) return Rgb{0};
    Vec3 L;
    double distance;
    if (sample.at_infinity) {
      L = glm::normalize(light.transform.vector_to_world(sample.position));
      distance = kInfinity;
    } else {
      L = light.transform.point_to_world(sample.position) - sp.point;
      distance = glm::length(L);
      if (!(distance > 0)) return Rgb{0};
      L /= distance;
    }
    const Vec3& N = sp.geometric_normal;
    const double cos_incidence = glm::dot(N, L);
    // A light behind the surface lights it only through diffuse_back.
    bool backside = false;
    if (cos_incidence < kPovEpsilon) {
      if (f.diffuse_back == 0.0) return Rgb{0};  // no shadow ray either
      backside = true;
    }

    if constexpr (kShadows) {
      if (light.casts_shadows) {
        color = shadow(sp, L, distance, color, inside, counters);
        if (!(std::abs(color.x) > kPovEpsilon || std::abs(color.y) > kPovEpsilon || std::abs(color.z) > kPovEpsilon))
          return Rgb{0};
      }
    }

    Rgb out{0};
    const double diffuse = backside ? f.diffuse_back : f.diffuse;
    if (diffuse > 0.0) {
      const double c = std::abs(cos_incidence);
      double intensity = (f.brilliance != 1.0 ? std::pow(c, f.brilliance) : c) * diffuse * opacity;
      if (f.crand > 0.0) intensity -= point_hash(sp.point, light_index + 1) * f.crand;
      out += intensity * pigment * color;
    }
    // A shadowless light is POV-Ray's "fill light": it gives diffuse light
    // but no highlights (trace.cpp, ComputeOneDiffuseLight); nor does light
    // from behind.
    if (light.casts_shadows && !backside) {
      const double metal_fresnel = f.metallic > 0.0 ? metallic_fresnel(cos_incidence) : 0.0;
      const Rgb highlight = f.metallic > 0.0 ? metallic_tint(color, pigment, f.metallic, metal_fresnel) : color;
      if (f.phong > 0.0) {
        const Vec3 reflected = view - 2.0 * glm::dot(view, N) * N;
        const double c = glm::dot(reflected, L);
        // POV-Ray skips tiny cosines for large exponents (trace.cpp).
        if (c > 0.0) {
          const double intensity = (f.phong_size < 60 || c > 0.0008) ? f.phong * std::pow(c, f.phong_size) : 0.0;
          out += intensity * highlight;
        }
      }
      if (f.specular > 0.0) {
        const Vec3 halfway = 0.5 * (-view + L);
        const double hl = glm::length(halfway);
        if (hl > 0.0) {
          const double c = glm::dot(halfway, N) / hl;
          // POV-Ray stores 1/roughness; a roughness of 0 (warned) stays 0.
          const double exponent = f.roughness != 0.0 ? 1.0 / f.roughness : 0.0;
          if (c > 0.0) out += f.specular * std::pow(c, exponent) * highlight;
        }
      }
    }
    if (f.irid > 0.0) out *= iridescence(f, L, view, N);
    return out;
  }

  /// The light colour that reaches the point past the objects in between.
  /// The shadow ray starts in the interiors of the ray that found the
  /// point and enters or leaves one at each surface it crosses, as
  /// POV-Ray's does (trace.cpp, end of ComputeShadowMedia), so light fades
  /// over the distance it travels inside.
  Rgb shadow(const ShadingPoint& sp, const Vec3& L, double distance, Rgb color, InteriorList inside,
             RayCounters& counters) const noexcept {
    ++counters.shadow;
    Ray ray{offset_ray_origin(sp.point, sp.error, sp.geometric_normal, L), L, 0.0};
    if constexpr (!kRefraction) {
      // Every pigment is opaque: any hit blocks the light.
      return accel_.occluded(ray, 0.0, distance) ? Rgb{0} : color;
    } else {
      // Filtered shadows: each surface crossed multiplies the light by
      // what it lets through (POV-Ray's ComputeShadowTexture), by faked
      // caustics and by fading inside the object.
      double remaining = distance;
      for (int crossings = 0; crossings < 1024; ++crossings) {
        HitRecord record;
        if (!accel_.intersect(ray, 0.0, remaining, record, true)) return color;
        const SceneObject& object = scene_.objects[static_cast<size_t>(record.object)];
        if (object.material.opaque) return Rgb{0};
        const description::Interior& in = object.material.interior;
        Rgb through = rgb_transmit(object.material.pigment_at(record.hit.point));
        const Vec3 p = object.transform.point_to_world(record.hit.point);
        const Vec3 e = object.transform.error_to_world(record.hit.point, record.hit.point_error);
        const Vec3 n = object.transform.normal_to_world(record.hit.normal);
        if (in.caustics != 0.0) {
          const double nl = glm::length(n);
          const double cosine = nl > 0 ? std::abs(glm::dot(n, L)) / nl : 0.0;
          through *= 1.0 + std::pow(cosine, in.caustics * 45.0);  // POV-Ray scales caustics by 45
        }
        if (in.fade_power > 0.0 && std::abs(in.fade_distance) > kPovEpsilon && inside.contains(record.object)) {
          const double depth = record.t;  // L is unit
          const Rgb fc = in.fade_color;
          if (in.fade_power >= 1000) {
            through *= glm::exp(-(Rgb(1.0) - fc) * (depth / in.fade_distance));
          } else {
            through *= fc + (Rgb(1.0) - fc) / (1.0 + std::pow(depth / in.fade_distance, in.fade_power));
          }
        }
        color *= through;
        if (inside.empty() || !inside.remove(record.object)) inside.append(record.object);
        remaining = glm::length(sp.point + L * distance - p);
        ray.origin = offset_ray_origin(p, e, n, L);
        if (negligible(color)) return Rgb{0};
      }
      return Rgb{0};
    }
  }

  const BuiltScene& scene_;
  const EmbreeScene& accel_;
  InteriorList camera_inside_;
  int max_level_ = 5;
  double bailout_ = 1.0 / 255.0;
};

template <bool S, bool R, bool T>
std::unique_ptr<Integrator> make(const BuiltScene& scene, const EmbreeScene& accel) {
  return std::make_unique<Whitted<S, R, T>>(scene, accel);
}

}  // namespace

std::unique_ptr<Integrator> make_whitted_integrator(const BuiltScene& scene, const EmbreeScene& accel,
                                                    const EffectPlan& plan) {
  using Factory = std::unique_ptr<Integrator> (*)(const BuiltScene&, const EmbreeScene&);
  static constexpr Factory table[8] = {
      make<false, false, false>, make<false, false, true>, make<false, true, false>, make<false, true, true>,
      make<true, false, false>,  make<true, false, true>,  make<true, true, false>,  make<true, true, true>,
  };
  const int index = (plan.enabled(Effect::Shadows) ? 4 : 0) + (plan.enabled(Effect::Reflection) ? 2 : 0) +
                    (plan.enabled(Effect::Refraction) ? 1 : 0);
  return table[index](scene, accel);
}

}  // namespace vermeer
