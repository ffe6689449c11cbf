// The shading formulas follow POV-Ray 3.7 (documentation sections
// "Finish": "Ambient", "Diffuse Reflection Items", "Highlights",
// "Specular Reflection", "Reflection"; "Filter and Transmit"; global
// settings "adc_bailout", "max_trace_level"). In words, for a pigment
// colour C with filter f and transmit t, opacity a = 1 - f - t, and each
// light of colour Lc in direction L:
//   ambient   C * ambient * ambient_light * a   (+ C * emission * a)
//   diffuse   C * Lc * diffuse * a * |N.L|^brilliance          (N.L > 0)
//   phong     Lc * phong * (R.L)^phong_size, R the mirrored view ray
//   specular  Lc * specular * (N.H)^(1/roughness), H halfway view/light
//             (neither highlight for shadowless lights: POV-Ray's fill lights)
//   reflect   reflection * traced colour of the mirrored ray
//   transmit  (C f + t) * traced colour of the ray continued straight on
// The normal is turned to face the incoming ray. A secondary ray whose
// weight (product of the reflection/transmission factors along the path)
// drops below adc_bailout, or that would exceed max_trace_level, is not
// traced and contributes black; a straight-through continuation does not
// count as a new trace level.
#include "whitted_integrator.hpp"

#include "spawn.hpp"

#include <algorithm>
#include <cmath>

namespace vermeer {
namespace {

/// POV-Ray's own small-value guard for light colours and N.L.
constexpr double kPovEpsilon = 1e-10;

/// POV-Ray's greyscale weights (RED_INTENSITY etc.).
double greyscale(const Rgb& c) { return 0.297 * c.x + 0.589 * c.y + 0.114 * c.z; }

Rgb rgb_of(const Color5& c) { return {c.red, c.green, c.blue}; }
/// What a surface lets through: colour times filter plus transmit.
Rgb rgb_transmit(const Color5& c) { return rgb_of(c) * c.filter + Rgb{c.transmit}; }
double max3(const Rgb& c) { return std::max({c.x, c.y, c.z}); }

/// A world-space hit ready for shading.
struct ShadingPoint {
  Vec3 point;
  Vec3 error;
  Vec3 geometric_normal;  ///< unit, facing the incoming ray
  const SceneObject* object;
};

template <bool kShadows, bool kReflection, bool kRefraction>
class Whitted final : public Integrator {
 public:
  Whitted(const BuiltScene& scene, const EmbreeScene& accel) : scene_(scene), accel_(accel) {
    max_level_ = std::max(scene.globals.max_trace_level, 1);
    bailout_ = scene.globals.adc_bailout;
  }

  TraceResult trace_camera_ray(const Ray& ray, RayCounters& counters) const noexcept override {
    ++counters.camera;
    return trace(ray, 1.0, 0, counters);
  }

 private:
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

  /// POV-Ray's TraceRay: `level` rays deep, `weight` the path's factor.
  TraceResult trace(const Ray& ray, double weight, int level, RayCounters& counters) const noexcept {
    HitRecord record;
    if (!accel_.intersect(ray, 0.0, kInfinity, record)) return background();
    const SceneObject& object = scene_.objects[static_cast<size_t>(record.object)];
    ShadingPoint sp;
    sp.object = &object;
    sp.point = object.transform.point_to_world(record.hit.point);
    sp.error = object.transform.error_to_world(record.hit.point, record.hit.point_error);
    Vec3 n = object.transform.normal_to_world(record.hit.normal);
    const double len = glm::length(n);
    n = len > 0 ? n / len : -glm::normalize(ray.direction);
    if (object.inverse) n = -n;
    if (glm::dot(n, ray.direction) > 0) n = -n;  // face the viewer (POV-Ray flips the normal)
    sp.geometric_normal = n;
    return shade(ray, sp, weight, level + 1, counters);
  }

  TraceResult shade(const Ray& ray, const ShadingPoint& sp, double weight, int level,
                    RayCounters& counters) const noexcept {
    const Material& m = sp.object->material;
    const description::Finish& f = m.finish;
    const Rgb pigment = rgb_of(m.pigment);
    const Vec3 dir = glm::normalize(ray.direction);
    const Vec3& N = sp.geometric_normal;
    const double opacity = 1.0 - m.pigment.filter - m.pigment.transmit;

    TraceResult result;
    result.color = pigment * (f.ambient * scene_.globals.ambient_light + f.emission) * opacity;

    if (f.diffuse != 0.0 || f.phong != 0.0 || f.specular != 0.0)
      for (const SceneLight& light : scene_.lights) result.color += direct(light, sp, dir, pigment, opacity, counters);

    const Rgb filter = rgb_transmit(m.pigment);
    if constexpr (kRefraction) {
      const double trans = std::min(1.0, std::abs(greyscale(filter)));
      if (trans > bailout_) {
        // Index of refraction 1: the ray continues in the same direction
        // from the far side of the surface, at the same trace level.
        const double w = weight * max3(glm::abs(filter));
        Ray next{offset_ray_origin(sp.point, sp.error, N, ray.direction), ray.direction, ray.time};
        const TraceResult through = secondary(next, w, level, false, counters.refraction, counters);
        result.color += through.color * filter;
        result.transmit = through.transmit * trans;
      }
    }
    if constexpr (kReflection) {
      if (f.reflection.x != 0.0 || f.reflection.y != 0.0 || f.reflection.z != 0.0) {
        const Vec3 r = dir - 2.0 * glm::dot(dir, N) * N;
        const double w = weight * max3(f.reflection);
        Ray next{offset_ray_origin(sp.point, sp.error, N, r), r, ray.time};
        const TraceResult mirrored = secondary(next, w, level, true, counters.reflection, counters);
        result.color += f.reflection * mirrored.color;
      }
    }
    return result;
  }

  /// A reflected or transmitted ray, unless bailout or depth stops it.
  /// `level` is the current trace level; a continued (straight-through)
  /// ray is checked against it but does not go one level deeper.
  TraceResult secondary(const Ray& ray, double weight, int level, bool deeper, uint64_t& kind,
                        RayCounters& counters) const noexcept {
    if (level >= max_level_) {
      ++counters.depth_limited;
      return {};
    }
    if (weight < bailout_) {
      ++counters.bailed_out;
      return {};
    }
    ++kind;
    return trace(ray, weight, deeper ? level : level - 1, counters);
  }

  /// One light's diffuse, phong and specular contribution.
  Rgb direct(const SceneLight& light, const ShadingPoint& sp, const Vec3& view, const Rgb& pigment,
             double opacity, RayCounters& counters) const noexcept {
    const Material& m = sp.object->material;
    const description::Finish& f = m.finish;
    LightSample sample;
    const Vec3 local = light.transform.point_to_object(sp.point);
    if (!light.light->sample(local, Vec2{0.5}, sample)) return Rgb{0};
    Rgb color = sample.radiance;
    if (std::abs(color.x) < kPovEpsilon && std::abs(color.y) < kPovEpsilon && std::abs(color.z) < kPovEpsilon)
      return Rgb{0};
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
    if (cos_incidence < kPovEpsilon) return Rgb{0};  // light behind the surface: no shadow ray either

    if constexpr (kShadows) {
      if (light.casts_shadows) {
        color = shadow(sp, L, distance, color, counters);
        if (std::abs(color.x) <= kPovEpsilon && std::abs(color.y) <= kPovEpsilon && std::abs(color.z) <= kPovEpsilon)
          return Rgb{0};
      }
    }

    Rgb out{0};
    if (f.diffuse > 0.0) {
      const double intensity =
          (f.brilliance != 1.0 ? std::pow(std::abs(cos_incidence), f.brilliance) : std::abs(cos_incidence)) *
          f.diffuse * opacity;
      out += intensity * pigment * color;
    }
    // A shadowless light is POV-Ray's "fill light": it gives diffuse light
    // but no highlights (trace.cpp, ComputeOneDiffuseLight).
    if (!light.casts_shadows) return out;
    if (f.phong > 0.0) {
      const Vec3 reflected = view - 2.0 * glm::dot(view, N) * N;
      const double c = glm::dot(reflected, L);
      // POV-Ray skips tiny cosines for large exponents (trace.cpp).
      if (c > 0.0 && (f.phong_size < 60 || c > 0.0008)) out += f.phong * std::pow(c, f.phong_size) * color;
    }
    if (f.specular > 0.0) {
      const Vec3 halfway = 0.5 * (-view + L);
      const double hl = glm::length(halfway);
      if (hl > 0.0) {
        const double c = glm::dot(halfway, N) / hl;
        if (c > 0.0) out += f.specular * std::pow(c, 1.0 / f.roughness) * color;
      }
    }
    return out;
  }

  /// The light colour that reaches the point past the objects in between.
  Rgb shadow(const ShadingPoint& sp, const Vec3& L, double distance, Rgb color, RayCounters& counters) const noexcept {
    ++counters.shadow;
    Ray ray{offset_ray_origin(sp.point, sp.error, sp.geometric_normal, L), L, 0.0};
    if constexpr (!kRefraction) {
      // Every pigment is opaque: any hit blocks the light.
      return accel_.occluded(ray, 0.0, distance) ? Rgb{0} : color;
    } else {
      // Filtered shadows: each surface crossed multiplies the light by
      // what it lets through (POV-Ray's ComputeShadowTexture).
      double remaining = distance;
      for (int crossings = 0; crossings < 1024; ++crossings) {
        HitRecord record;
        if (!accel_.intersect(ray, 0.0, remaining, record, true)) return color;
        const SceneObject& object = scene_.objects[static_cast<size_t>(record.object)];
        if (object.material.opaque) return Rgb{0};
        const Color5& c = object.material.pigment;
        if (std::abs(c.filter) + std::abs(c.transmit) < bailout_) return Rgb{0};
        color *= rgb_transmit(c);
        const Vec3 p = object.transform.point_to_world(record.hit.point);
        const Vec3 e = object.transform.error_to_world(record.hit.point, record.hit.point_error);
        const Vec3 n = object.transform.normal_to_world(record.hit.normal);
        remaining = glm::length(sp.point + L * distance - p);
        ray.origin = offset_ray_origin(p, e, n, L);
        if (std::abs(color.x) < kPovEpsilon && std::abs(color.y) < kPovEpsilon && std::abs(color.z) < kPovEpsilon)
          return Rgb{0};
      }
      return Rgb{0};
    }
  }

  const BuiltScene& scene_;
  const EmbreeScene& accel_;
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
