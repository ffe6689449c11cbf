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
//             at the same trace level, where the ratio is 1; split
//             into spectral bands where the interior disperses,
//             "Dispersion", spectral.hpp)
//   reflect   reflectivity(angle) * traced colour of the mirrored ray
// The normal is turned to face the incoming ray. A secondary ray whose
// weight (product of the reflection/transmission factors along the path)
// drops below adc_bailout, or that would exceed max_trace_level, is not
// traced and contributes black.
#include "whitted_integrator.hpp"

#include "glossy.hpp"
#include "interior_list.hpp"
#include "lens_sampler.hpp"
#include "noise.hpp"
#include "reflectance.hpp"
#include "spawn.hpp"
#include "spectral.hpp"
#include "surface_context.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

namespace vermeer {
namespace {

/// POV-Ray's greyscale weights (RED_INTENSITY etc.).
double greyscale(const Rgb& c) { return 0.297 * c.x + 0.589 * c.y + 0.114 * c.z; }

Rgb rgb_of(const Color5& c) { return {c.red, c.green, c.blue}; }
/// What a surface lets through: colour times filter plus transmit.
Rgb rgb_transmit(const Color5& c) { return rgb_of(c) * c.filter + Rgb{c.transmit}; }

/// How the ray being traced on this thread sees the background: POV-Ray's
/// trace ticket's alphaBackground (trace.cpp). A camera ray sets it from
/// +UA, a transmitted ray keeps it, a reflected ray sees the background
/// opaque (ComputeReflection clears it for the reflected ray and restores
/// it after). Per thread, because one thread traces one camera ray's tree
/// at a time, depth first.
class BackgroundSeen {
 public:
  enum Mode { opaque, transparent };
  explicit BackgroundSeen(Mode mode) : saved_(current()) { current() = mode; }
  ~BackgroundSeen() { current() = saved_; }
  BackgroundSeen(const BackgroundSeen&) = delete;
  BackgroundSeen& operator=(const BackgroundSeen&) = delete;
  static Mode now() { return current(); }

 private:
  static Mode& current() {
    thread_local Mode mode = opaque;
    return mode;
  }
  Mode saved_;
};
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
  Vec2 uv;                ///< the surface's uv coordinates, where uv-mapped pigments are evaluated
  Vec3 error;
  Vec3 shadow_origin;     ///< where shadow rays start: the point, or on a smooth mesh the point lifted to its curved surface
  Vec3 shadow_error;      ///< the bound on shadow_origin's error
  Vec3 geometric_normal;  ///< unit, facing the incoming ray
  Vec3 pattern_point;     ///< the hit at shutter time 0, where world-space patterns (normals) are read
  double depth;           ///< distance from the ray's origin
  double time;            ///< the ray's shutter time, which the rays it spawns keep
  int index;              ///< the object, which also names its interior
  bool inner_side;        ///< the ray meets the surface from inside (where an interior_texture shows)
  const SceneObject* object;
  int texture[3];         ///< the hit's per-face textures (SurfaceHit::texture), -1: the object's
  double texture_weight[3];
};

template <bool kShadows, bool kReflection, bool kRefraction, bool kArea, bool kDispersion>
class Whitted final : public Integrator {
 public:
  Whitted(const BuiltScene& scene, const EmbreeScene& accel, bool output_alpha)
      : scene_(scene), accel_(accel), output_alpha_(output_alpha) {
    max_level_ = std::max(scene.globals.max_trace_level, 1);
    bailout_ = scene.globals.adc_bailout;
    // Camera rays start inside every object that contains the camera
    // (POV-Ray's InitRayContainerState), clip and bounding objects aside:
    // they have no interior of their own (an inverse clip box round a
    // ball would otherwise put the camera "inside" a solid, where fog is
    // not drawn).
    std::vector<char> clip_only(scene.objects.size(), 0);
    auto mark = [&](auto& self, int node) -> void {
      const CsgNode& n = scene.nodes[static_cast<size_t>(node)];
      if (n.object >= 0) clip_only[static_cast<size_t>(n.object)] = 1;
      for (int c : n.children) self(self, c);
      for (int c : n.clips) self(self, c);
      for (int c : n.bounded_by) self(self, c);
    };
    for (const CsgNode& n : scene.nodes) {
      for (int c : n.clips) mark(mark, c);
      for (int c : n.bounded_by) mark(mark, c);
    }
    const Vec3& eye = scene.camera.position;
    for (size_t i = 0; i < scene.objects.size(); ++i) {
      const SceneObject& o = scene.objects[i];
      if (clip_only[i]) continue;
      if (o.primitive->inside(o.transform.point_to_object(eye)) != o.inverse) camera_inside_.append(static_cast<int>(i));
    }
  }

  TraceResult trace_camera_ray(const Ray& ray, RayCounters& counters) const noexcept override {
    ++counters.camera;
    const BackgroundSeen seen(output_alpha_ ? BackgroundSeen::transparent : BackgroundSeen::opaque);
    return trace(ray, 1.0, 0, camera_inside_, counters);
  }

 private:
  const description::Interior& interior_of(int interior) const {
    return scene_.objects[static_cast<size_t>(interior)].material.interior;
  }
  double ior_of(int interior) const { return interior_of(interior).ior; }
  double dispersion_of(int interior) const { return interior_of(interior).dispersion; }

  /// The spectral band the ray being traced carries, or null for a ray of
  /// every wavelength (RGB). Set while the bands of a dispersed ray are
  /// traced, and so inherited by every ray they spawn, as POV-Ray's rays
  /// copy their parent's band (ray.cpp, SetSpectralBand).
  static const SpectralBand*& current_band() {
    thread_local const SpectralBand* band = nullptr;
    return band;
  }

  /// What a ray that hits nothing sees (POV-Ray 3.7's ComputeSky): the sky
  /// sphere's pigments from the top one down, each showing what lies
  /// beneath through its filter and transmit, and the background beneath
  /// them all as one more opaque layer.
  TraceResult background(const Ray& ray) const {
    if (BackgroundSeen::now() == BackgroundSeen::transparent && scene_.globals.before_3_7) {
      // POV-Ray 3.7 keeps 3.6's rule for older scenes: under +UA nothing
      // behind the objects is seen, sky sphere included - fully
      // transparent, black as the premultiplied colour must be.
      TraceResult clear;
      clear.transmit = 1.0;
      return clear;
    }
    const Color5& b = scene_.background;
    const ScopedSurface no_surface;  // the sky's patterns see no surface
    TraceResult r;
    Rgb filter{1.0};
    const BuiltSky& sky = scene_.sky;
    if (!sky.layers.empty()) {
      const Vec3 p = Vec3(sky.world_to_sky * Vec4(glm::normalize(ray.direction), 1.0));
      for (size_t i = sky.layers.size(); i-- > 0;) {
        const Color5 c = sky.layers[i].at(p);
        r.color += rgb_of(c) * (1.0 - c.filter - c.transmit) * filter * sky.emission;
        filter *= rgb_transmit(c);
      }
    }
    if (BackgroundSeen::now() == BackgroundSeen::opaque) {
      // Without an alpha channel POV-Ray 3.7 ignores the background's
      // filter and transmit for colour; the transmit channel reports how
      // much of it would be transparent with one.
      r.color += rgb_of(b) * filter;
    } else {
      // With one (+UA), the background is one more layer of its own
      // opacity, and the colour premultiplied by it (ComputeSky, 3.7 rules).
      r.color += rgb_of(b) * (1.0 - b.filter - b.transmit) * filter;
    }
    r.transmit = std::min(1.0, std::abs(greyscale(filter * rgb_transmit(b))));
    return r;
  }

  /// POV-Ray's TraceRay: `level` rays deep, `weight` the path's factor,
  /// `inside` the interiors the ray travels in.
  TraceResult trace(const Ray& ray, double weight, int level, const InteriorList& inside,
                    RayCounters& counters) const noexcept {
    HitRecord record = blank_hit_record();
    if (!accel_.intersect(ray, 0.0, kInfinity, record)) {
      TraceResult sky = background(ray);
      // A ray that leaves the scene has gone POV-Ray's BOUND_HUGE.
      if (!scene_.rainbows.empty()) apply_rainbows(ray, 2.0e10, inside, sky);
      if (!scene_.fogs.empty()) apply_fog(ray, 2.0e10, inside, sky);
      return sky;
    }
    const SceneObject& object = scene_.objects[static_cast<size_t>(record.object)];
    // A moving object stands where its motion has taken it at the ray's time.
    const Transform placed = placement(object, ray.time);
    ShadingPoint sp;
    sp.object = &object;
    sp.index = record.object;
    sp.point = placed.point_to_world(record.hit.point);
    sp.pattern_point = object.motion ? object.transform.point_to_world(record.hit.point) : sp.point;
    sp.object_point = record.hit.point;
    sp.uv = record.hit.uv;
    for (int k = 0; k < 3; ++k) {
      sp.texture[k] = record.hit.texture[k];
      sp.texture_weight[k] = record.hit.texture_weight[k];
    }
    sp.error = placed.error_to_world(record.hit.point, record.hit.point_error);
    sp.depth = record.t * glm::length(ray.direction);
    sp.time = ray.time;
    Vec3 n = placed.normal_to_world(record.hit.normal);
    const double len = glm::length(n);
    n = len > 0 ? n / len : -glm::normalize(ray.direction);
    const bool seen_from_front = glm::dot(n, ray.direction) < 0;  // the side the primitive's normal points to
    if (object.inverse) n = -n;
    sp.inner_side = glm::dot(n, ray.direction) > 0;
    if (sp.inner_side) n = -n;  // face the viewer (POV-Ray flips the normal)
    sp.geometric_normal = n;
    set_shadow_origin(placed, seen_from_front ? record.hit.lift_front : record.hit.lift_back, sp);
    TraceResult result = shade(ray, sp, weight, level + 1, inside, counters);
    if (!scene_.rainbows.empty()) apply_rainbows(ray, sp.depth, inside, result);
    if (!scene_.fogs.empty()) apply_fog(ray, sp.depth, inside, result);
    return result;
  }

  /// Shadow rays from a surface with interpolated normals start on the
  /// curved surface the normals describe, on the viewer's side (Hanika
  /// 2021; see SurfaceHit::lift_front). The lifted point's error is the
  /// hit point's, once for the point and once for the lift computed from
  /// it, plus the rounding of the lift and of the sum.
  static void set_shadow_origin(const Transform& placed, const Vec3& object_lift, ShadingPoint& sp) noexcept {
    sp.shadow_origin = sp.point;
    sp.shadow_error = sp.error;
    if (object_lift == Vec3{0}) return;
    const Vec3 lift = placed.vector_to_world(object_lift);
    sp.shadow_origin = sp.point + lift;
    sp.shadow_error = 2.0 * sp.error + gamma_bound(8) * (glm::abs(sp.point) + glm::abs(lift));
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
    // The surface the textures read (the slope pattern): the normal facing
    // the ray, as POV-Ray's PNormal starts out.
    const ScopedSurface surface(sp.geometric_normal, sp.point);
    // The inner side wears the interior_texture where there is one (trace.cpp, "Interior Texture patch").
    const Material& m = sp.object->material;
    const CompiledTexture& texture = sp.inner_side && m.interior_texture ? *m.interior_texture : m.texture;
    if (sp.texture[0] < 0 || m.texture_list.empty()) return shade_texture(texture, ray, sp, weight, level, inside, counters);
    // A face's own texture, or its corners' textures with the hit's
    // barycentric weights, each lit and then blended (POV-Ray's
    // Mesh::Determine_Textures feeds ComputeTextureColour a weighted list).
    TraceResult sum;
    double total = 0.0;
    for (int k = 0; k < 3; ++k) {
      const int i = sp.texture[k];
      const double w = sp.texture_weight[k];
      if (i < 0 || static_cast<size_t>(i) >= m.texture_list.size() || !(w > 0)) continue;
      const TraceResult r = shade_texture(m.texture_list[static_cast<size_t>(i)], ray, sp, weight, level, inside, counters);
      sum.color += w * r.color;
      sum.transmit += w * r.transmit;
      total += w;
    }
    if (!(total > 0)) return shade_texture(texture, ray, sp, weight, level, inside, counters);
    sum.color /= total;
    sum.transmit /= total;
    return sum;
  }

  /// POV-Ray's ComputeOneTextureColour: a texture map blends the lit
  /// colours of the two entries either side of its pattern's value.
  TraceResult shade_texture(const CompiledTexture& texture, const Ray& ray, const ShadingPoint& sp, double weight,
                            int level, const InteriorList& inside, RayCounters& counters) const noexcept {
    if (!texture.patterned()) return shade_layers(texture, ray, sp, weight, level, inside, counters);
    if (texture.warps_entries) {
      // The entries see the map's warped point (ComputeOneTextureColour's
      // tpoint); the lighting stays at the surface.
      ShadingPoint warped = sp;
      warped.object_point = texture.entry_point(sp.object_point, sp.uv);
      warped.pattern_point = sp.object->transform.point_to_world(warped.object_point);  // the normals' point
      return shade_texture_entries(texture, ray, sp, warped, weight, level, inside, counters);
    }
    return shade_texture_entries(texture, ray, sp, sp, weight, level, inside, counters);
  }

  /// shade_texture's map: the value at `sp`, the entries lit at `entry`.
  TraceResult shade_texture_entries(const CompiledTexture& texture, const Ray& ray, const ShadingPoint& sp,
                                    const ShadingPoint& entry, double weight, int level, const InteriorList& inside,
                                    RayCounters& counters) const noexcept {
    if (texture.material_mapped())
      return shade_texture(*texture.map[texture.material_at(sp.object_point, sp.uv)].texture, ray, entry, weight, level,
                           inside, counters);
    if (texture.averaged()) {
      // "average": every entry's lit colour, weighed by its value.
      TraceResult sum;
      double total = 0.0;
      for (const auto& e : texture.map) {
        const TraceResult r = shade_texture(*e.texture, ray, entry, weight, level, inside, counters);
        sum.color += e.value * r.color;
        sum.transmit += e.value * r.transmit;
        total += e.value;
      }
      if (total != 0.0) {
        sum.color /= total;
        sum.transmit /= total;
      }
      return sum;
    }
    size_t prev, cur;
    double w;
    search_texture_map(texture.map, texture.map_value(sp.object_point, sp.uv), prev, cur, w);
    TraceResult a = shade_texture(*texture.map[cur].texture, ray, entry, weight, level, inside, counters);
    if (prev != cur) {
      const TraceResult b = shade_texture(*texture.map[prev].texture, ray, entry, weight, level, inside, counters);
      a.color = w * a.color + (1.0 - w) * b.color;
      a.transmit = w * a.transmit + (1.0 - w) * b.transmit;
    }
    return a;
  }

  /// A layer's share of the reflected light, kept until every layer is lit
  /// (POV-Ray's WNRX list: weight, normal, reflectivity, exponent).
  struct LayerReflection {
    double weight;
    Vec3 normal;
    Rgb reflectivity;
    const description::Finish* finish;
  };

  /// POV-Ray's ComputeLightedTexture: each layer, top first, lit with its
  /// own pigment, finish and normal and seen through the filter of the
  /// layers above it; then the transmitted ray through all of them (with
  /// the top layer's normal), then each layer's reflection.
  TraceResult shade_layers(const CompiledTexture& texture, const Ray& ray, const ShadingPoint& sp, double weight,
                           int level, const InteriorList& inside, RayCounters& counters) const noexcept {
    const Material& m = sp.object->material;
    const Vec3 dir = glm::normalize(ray.direction);
    constexpr size_t kMaxLayers = 16;
    LayerReflection reflections[kMaxLayers];
    size_t layer_count = 0;
    Rgb filter{1.0};
    double trans = 1.0;
    Vec3 top_normal = sp.geometric_normal;
    TraceResult result;
    for (size_t li = 0; li < texture.layers.size() && li < kMaxLayers && trans > bailout_; ++li) {
      const TextureLayer& layer = texture.layers[li];
      const description::Finish& f = layer.finish;
      const Vec3 N = layer.normal ? layer.normal->perturb(sp.geometric_normal, sp.pattern_point, sp.uv) : sp.geometric_normal;
      // A layer's normal becomes the one later patterns read (normal.cpp's
      // Perturb_Normal sets PNormal), this layer's pigment first.
      if (layer.normal) surface_context().normal = N;
      if (li == 0) top_normal = N;
      const Color5 colour = layer.pigment.at(sp.object_point, sp.uv);
      const Rgb pigment = rgb_of(colour);
      const double opacity = 1.0 - colour.filter - colour.transmit;

      // Angle-dependent reflectivity, needed before the transmitted part
      // (conserve_energy takes the reflected share from it).
      LayerReflection& lr = reflections[layer_count++];
      lr = {weight * trans, N, Rgb{0}, &f};
      if constexpr (kReflection) {
        const double cos_incidence = -glm::dot(dir, N);
        lr.reflectivity = reflectivity(f, cos_incidence, f.reflection_fresnel ? relative_ior(inside, sp.index) : 1.0,
                                       lr.weight, scene_.globals.schlick_fresnel);
        if (f.reflection_metallic != 0.0)
          lr.reflectivity = metallic_tint(lr.reflectivity, pigment, f.reflection_metallic, metallic_fresnel(cos_incidence));
      }

      Rgb lit = pigment * (f.ambient * scene_.globals.ambient_light + f.emission) * opacity;
      if (f.diffuse != 0.0 || f.diffuse_back != 0.0 || f.phong != 0.0 || f.specular != 0.0)
        for (size_t i = 0; i < scene_.lights.size(); ++i)
          lit += direct(scene_.lights[i], i, sp, f, N, dir, inside, pigment, opacity, counters);
      result.color += lit * filter;

      filter *= rgb_transmit(colour);
      if (f.conserve_energy) {
        const Rgb& r = lr.reflectivity;
        filter *= Rgb(std::min(1.0, 1.0 - r.x), std::min(1.0, 1.0 - r.y), std::min(1.0, 1.0 - r.z));
      }
      trans = std::min(1.0, std::abs(greyscale(filter)));
    }

    bool total_internal_reflection = false;
    if constexpr (kRefraction) {
      if (trans > bailout_) {
        const double w = weight * max3(glm::abs(filter));
        TraceResult through;
        total_internal_reflection = refraction(ray, dir, sp, top_normal, *reflections[0].finish, w, level, inside,
                                               through, counters);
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
      for (size_t i = 0; i < layer_count; ++i) {
        const LayerReflection& lr = reflections[i];
        // After total internal reflection the top normal's mirrored ray has been traced.
        if (total_internal_reflection && glm::all(glm::lessThanEqual(glm::abs(top_normal - lr.normal), Vec3(kPovEpsilon))))
          continue;
        const Rgb& reflec = lr.reflectivity;
        if (reflec.x == 0.0 && reflec.y == 0.0 && reflec.z == 0.0) continue;
        const Rgb mirrored = reflection(ray, dir, sp, lr.normal, *lr.finish, lr.weight, level, inside, counters);
        const description::Finish& f = *lr.finish;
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
  /// iridescence. A ray that a tilted normal would send into the surface
  /// is mirrored about the true normal instead, as POV-Ray does.
  Rgb reflection(const Ray& ray, const Vec3& dir, const ShadingPoint& sp, const Vec3& N,
                 const description::Finish& f, double weight, int level, const InteriorList& inside,
                 RayCounters& counters) const noexcept {
    const Vec3& raw = sp.geometric_normal;
    Vec3 r = dir - 2.0 * glm::dot(dir, N) * N;
    const double into = glm::dot(r, raw);
    if (into < 0.0) {
      if (glm::dot(r, N) < 0.0) r = dir - 2.0 * glm::dot(dir, raw) * raw;
      else r -= 2.0 * into * raw;
    }
    r = glm::normalize(r);
    const BackgroundSeen opaque_behind_mirror(BackgroundSeen::opaque);
    Rgb c;
    if (f.reflection_blur > 0.0) {
      c = glossy(sp, r, f.reflection_blur, f.reflection_samples, 1.0, 0x676c6f7373790001ull + level, weight, level,
                 inside, counters.reflection, counters)
              .color;
    } else {
      Ray next{offset_ray_origin(sp.point, sp.error, raw, r), r, ray.time};
      c = secondary(next, weight, level, true, inside, counters.reflection, counters).color;
    }
    if (f.irid > 0.0) c *= iridescence(f, r, dir, N, sp.pattern_point);
    return c;
  }

  /// Glossy reflection or refraction (glossy.hpp): the weighted mean of
  /// rays over the Phong lobe about `axis`, those that would cross the
  /// surface to the wrong side (`side` +1: the side the incoming ray came
  /// from, -1: through) weighing 0. The lobe points are a Sobol
  /// (0,2)-sequence digitally shifted by a hash of the point, so the rays
  /// are stratified over the lobe and the image does not depend on
  /// threads (DESIGN-NOTES 5). A glossy surface seen through another
  /// glossy ray takes one ray, so nested glossiness does not multiply.
  TraceResult glossy(const ShadingPoint& sp, const Vec3& axis, double blur, int samples, double side, uint64_t salt,
                     double weight, int level, const InteriorList& inside, uint64_t& kind,
                     RayCounters& counters) const noexcept {
    const Vec3& raw = sp.geometric_normal;
    const double exponent = glossy_exponent(blur);
    thread_local int glossy_depth = 0;
    const int n = glossy_depth > 0 ? 1 : std::max(samples, 1);
    const auto shift_x = static_cast<uint32_t>(point_hash(sp.point, salt) * 0x1.0p32);
    const auto shift_y = static_cast<uint32_t>(point_hash(sp.point, salt ^ 0x9e3779b97f4a7c15ull) * 0x1.0p32);
    TraceResult sum;
    int taken = 0;
    ++glossy_depth;
    for (int i = 0; i < n; ++i) {
      const Vec3 w = sample_phong_lobe(axis, exponent, sobol_2d(static_cast<uint32_t>(i), shift_x, shift_y));
      if (!(glm::dot(w, raw) * side > 0.0)) continue;  // importance weight 0
      Ray next{offset_ray_origin(sp.point, sp.error, raw, w), w, sp.time};
      ++counters.glossy;
      const TraceResult r = secondary(next, weight, level, true, inside, kind, counters);
      sum.color += r.color;
      sum.transmit += r.transmit;
      ++taken;
    }
    if (taken == 0) {
      // Every sample crossed the surface (a wide lobe at a grazing angle): the axis itself.
      Ray next{offset_ray_origin(sp.point, sp.error, raw, axis), axis, sp.time};
      sum = secondary(next, weight, level, true, inside, kind, counters);
      taken = 1;
    }
    --glossy_depth;
    sum.color /= static_cast<double>(taken);
    sum.transmit /= taken;
    return sum;
  }

  /// The transmitted ray (POV-Ray's ComputeRefraction): which interiors it
  /// travels in next, the ratio of indices across the surface, Snell's
  /// law. Returns true on total internal reflection, `out` then holding
  /// the mirrored ray's colour.
  bool refraction(const Ray& ray, const Vec3& dir, const ShadingPoint& sp, const Vec3& N,
                  const description::Finish& top_finish, double weight, int level, const InteriorList& inside,
                  TraceResult& out, RayCounters& counters) const noexcept {
    const int id = sp.index;
    InteriorList next_inside = inside;
    // The ratios of indices and of dispersions across the surface, and how
    // many bands a split takes (the object's, or the larger of the two
    // where the ray leaves one object into another).
    double ior, dispersion = 1.0;
    int bands = interior_of(id).dispersion_samples;
    // Nested objects count as outside the one containing them; the overlap
    // of two belongs to the one entered last (trace.cpp's rules).
    if (next_inside.empty()) {
      next_inside.append(id);
      ior = 1.0 / ior_of(id);
      if constexpr (kDispersion) dispersion = 1.0 / dispersion_of(id);
    } else if (next_inside.back() == id) {
      next_inside.remove(id);
      if (next_inside.empty()) {
        ior = ior_of(id);
        if constexpr (kDispersion) dispersion = dispersion_of(id);
      } else {
        ior = ior_of(id) / ior_of(next_inside.back());
        if constexpr (kDispersion) {
          dispersion = dispersion_of(id) / dispersion_of(next_inside.back());
          bands = std::max(bands, interior_of(next_inside.back()).dispersion_samples);
        }
      }
    } else if (next_inside.remove(id)) {
      ior = 1.0;
    } else {
      ior = ior_of(next_inside.back()) / ior_of(id);
      if constexpr (kDispersion) dispersion = dispersion_of(next_inside.back()) / dispersion_of(id);
      next_inside.append(id);
    }
    const Vec3& raw = sp.geometric_normal;
    const bool disperses = kDispersion && std::abs(dispersion - 1.0) >= kPovEpsilon;
    if (std::abs(ior - 1.0) < kPovEpsilon && !disperses) {
      // Same index on both sides: straight on, at the same trace level.
      Ray next{offset_ray_origin(sp.point, sp.error, raw, ray.direction), ray.direction, ray.time};
      out = secondary(next, weight, level, false, next_inside, counters.refraction, counters);
      return false;
    }
    if constexpr (kDispersion) {
      if (disperses) {
        // A ray of one band already refracts with that band's index; a ray
        // of every wavelength is split here (trace.cpp, ComputeRefraction).
        if (const SpectralBand* band = current_band()) {
          ior = band->ior(ior, dispersion);
        } else {
          out = dispersed(ray, dir, sp, N, top_finish, weight, level, inside, next_inside, ior, dispersion, bands,
                          counters);
          return false;
        }
      }
    }
    Vec3 refracted;
    if (!refract(dir, N, ior, refracted)) {
      out.color = reflection(ray, dir, sp, N, top_finish, weight, level, inside, counters);
      out.transmit = 0;
      return true;
    }
    out = refracted_ray(sp, refracted, weight, level, next_inside, counters);
    return false;
  }

  /// The refracted ray along `refracted`, glossy where the interior blurs.
  TraceResult refracted_ray(const ShadingPoint& sp, const Vec3& refracted, double weight, int level,
                            const InteriorList& next_inside, RayCounters& counters) const noexcept {
    const description::Interior& interior = interior_of(sp.index);
    if (interior.blur > 0.0)
      return glossy(sp, refracted, interior.blur, interior.blur_samples, -1.0, 0x676c6f7373790100ull + level, weight,
                    level, next_inside, counters.refraction, counters);
    Ray next{offset_ray_origin(sp.point, sp.error, sp.geometric_normal, refracted), refracted, sp.time};
    return secondary(next, weight, level, true, next_inside, counters.refraction, counters);
  }

  /// A ray of every wavelength split into `bands` spectral bands where it
  /// refracts (spectral.hpp): each band refracted with its own index and
  /// traced as a ray of that band, its colour tinted by the band's hue, and
  /// the bands averaged. A band that is totally reflected sees the mirrored
  /// ray of the unsplit ray (POV-Ray reflects the incoming ray there); that
  /// ray is the same for every such band, so it is traced once. As in
  /// POV-Ray, the split as a whole counts as no total internal reflection.
  TraceResult dispersed(const Ray& ray, const Vec3& dir, const ShadingPoint& sp, const Vec3& N,
                        const description::Finish& top_finish, double weight, int level, const InteriorList& inside,
                        const InteriorList& next_inside, double ior, double dispersion, int bands,
                        RayCounters& counters) const noexcept {
    TraceResult sum;
    Rgb mirrored{0};
    bool mirrored_known = false;
    for (int i = 0; i < bands; ++i) {
      const SpectralBand band = SpectralBand::of(i, bands);
      Vec3 refracted;
      TraceResult r;
      if (!refract(dir, N, band.ior(ior, dispersion), refracted)) {
        if (!mirrored_known) {
          mirrored = reflection(ray, dir, sp, N, top_finish, weight, level, inside, counters);
          mirrored_known = true;
        }
        r.color = mirrored;
      } else {
        if (level < max_level_ && weight >= bailout_) ++counters.spectral;
        current_band() = &band;
        r = refracted_ray(sp, refracted, weight, level, next_inside, counters);
        current_band() = nullptr;
      }
      sum.color += r.color * band.hue();
      sum.transmit += r.transmit;
    }
    sum.color /= static_cast<double>(bands);
    sum.transmit /= bands;
    return sum;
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
    if (deeper) return trace(ray, weight, level, inside, counters);
    // A straight-through ray stays at its level (POV-Ray's rule), so only
    // this bound keeps a chain of them finite: a ray that keeps meeting
    // ior-1 surfaces (coincident layers, a mesh seen edge on) must not
    // recurse until the thread's stack runs out.
    thread_local int straight_chain = 0;
    if (straight_chain >= kMaxStraightChain) {
      ++counters.depth_limited;
      return {};
    }
    ++straight_chain;
    TraceResult result = trace(ray, weight, level - 1, inside, counters);
    --straight_chain;
    return result;
  }
  static constexpr int kMaxStraightChain = 256;

  /// POV-Ray's thin-film interference factor ("Iridescence";
  /// ComputeIridColour) for light from `light_dir` seen along `view` at
  /// the world point `p`. `turbulence` varies the film's thickness by
  /// 1 +/- turbulence with five octaves of the scene's noise at the point
  /// (omega 0.5, lambda 2: fixed in POV-Ray's ComputeIridColour).
  Rgb iridescence(const description::Finish& f, const Vec3& light_dir, const Vec3& view, const Vec3& N,
                  const Vec3& p) const {
    double thickness = f.irid_thickness;
    if (f.irid_turbulence != 0.0) {
      const double noise = 2.0 * pov_turbulence(p, 5, 0.5, 2.0, scene_.globals.noise_generator) - 1.0;
      thickness *= 1.0 + noise * f.irid_turbulence;
    }
    const double phase =
        2.0 * kPi * thickness * (std::abs(glm::dot(N, light_dir)) + std::abs(glm::dot(N, view)));
    const Rgb& wl = scene_.globals.irid_wavelength;
    return {1.0 + f.irid * std::cos(phase / wl.x), 1.0 + f.irid * std::cos(phase / wl.y),
            1.0 + f.irid * std::cos(phase / wl.z)};
  }

  /// One light's diffuse, phong and specular contribution.
  Rgb direct(const SceneLight& light, size_t light_index, const ShadingPoint& sp, const description::Finish& f,
             const Vec3& N, const Vec3& view, const InteriorList& inside, const Rgb& pigment, double opacity,
             RayCounters& counters) const noexcept {
    if constexpr (kArea)
      if (light.area && light.area->area_illumination && !light.projected_through)
        return area_illumination(light, light_index, sp, f, N, view, inside, pigment, opacity, counters);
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
    const double cos_incidence = glm::dot(N, L);
    // A light behind the surface lights it only through diffuse_back.
    bool backside = false;
    if (cos_incidence < kPovEpsilon) {
      if (f.diffuse_back == 0.0) return Rgb{0};  // no shadow ray either
      backside = true;
    }

    if (light.projected_through) {
      // projected_through: lit only where the way to the light crosses the
      // object first; shadows are sought before it, not in it.
      const auto hit = light.projected_through->trace(sp.point, L);
      if (!hit) return Rgb{0};
      const double through = glm::length(hit->point - sp.point);
      if (!(through < distance)) return Rgb{0};
      distance = through;
    }

    if constexpr (kShadows) {
      if (light.casts_shadows) {
        bool area = false;
        if constexpr (kArea) area = light.area.has_value();
        if (area) {
          const Vec3 centre = sample.at_infinity ? sp.point + L * 1e30 : light.transform.point_to_world(sample.position);
          color = area_shadow(light, light_index, sp, centre, L, color, inside, counters);
        } else {
          ++counters.shadow;
          color = shadow(sp, L, distance, color, inside, counters);
        }
        if (!(std::abs(color.x) > kPovEpsilon || std::abs(color.y) > kPovEpsilon || std::abs(color.z) > kPovEpsilon))
          return Rgb{0};
      }
    }

    Rgb out = diffuse_and_highlights(f, sp.point, light_index, light.casts_shadows, N, view, L, cos_incidence,
                                     backside, color, pigment, opacity);
    if (f.irid > 0.0) out *= iridescence(f, L, view, N, sp.pattern_point);
    return out;
  }

  /// The diffuse light and the highlights that light of colour `color`
  /// arriving from direction `L` (cos_incidence = N . L) gives the point:
  /// POV-Ray's ComputeOneDiffuseLight and, per grid point,
  /// ComputeFullAreaDiffuseLight (trace.cpp) share it.
  Rgb diffuse_and_highlights(const description::Finish& f, const Vec3& point, size_t light_index, bool casts_shadows,
                             const Vec3& N, const Vec3& view, const Vec3& L, double cos_incidence, bool backside,
                             const Rgb& color, const Rgb& pigment, double opacity) const noexcept {
    Rgb out{0};
    const double diffuse = backside ? f.diffuse_back : f.diffuse;
    if (diffuse > 0.0) {
      const double c = std::abs(cos_incidence);
      double intensity = (f.brilliance != 1.0 ? std::pow(c, f.brilliance) : c) * diffuse * opacity;
      if (f.crand > 0.0) intensity -= point_hash(point, light_index + 1) * f.crand;
      out += intensity * pigment * color;
    }
    // A shadowless light is POV-Ray's "fill light": it gives diffuse light
    // but no highlights (trace.cpp, ComputeOneDiffuseLight); nor does light
    // from behind.
    if (casts_shadows && !backside) {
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
    return out;
  }

  /// An area light with area_illumination (POV-Ray 3.7 "Area Lights";
  /// trace.cpp's ComputeFullAreaDiffuseLight): the shadow is taken over the
  /// grid as without it, and then every grid point lights the surface with
  /// a 1 / (size1 size2) share of the light, from its own direction and
  /// faded (and, for a spotlight, cut off) by its own position; a surface
  /// facing away from the centre may still face some of the points. A
  /// point's share is the light's sample at the shading point moved by
  /// minus the point's offset, which is the light moved by the offset.
  Rgb area_illumination(const SceneLight& light, size_t light_index, const ShadingPoint& sp,
                        const description::Finish& f, const Vec3& N, const Vec3& view, const InteriorList& inside,
                        const Rgb& pigment, double opacity, RayCounters& counters) const noexcept {
    const AreaLightGrid& g = *light.area;
    const Vec3 local = light.transform.point_to_object(sp.point);
    LightSample centre_sample;
    if (!light.light->sample(local, Vec2{0.5}, centre_sample)) return Rgb{0};
    const Vec3 centre = centre_sample.at_infinity ? sp.point + light.transform.vector_to_world(centre_sample.position) * 1e30
                                                  : light.transform.point_to_world(centre_sample.position);
    const Vec3 to_centre = centre - sp.point;
    if (!(glm::length(to_centre) > 0)) return Rgb{0};
    const Vec3 Lc = glm::normalize(to_centre);
    // The shadow carries the centre's colour (POV-Ray's unfaded light colour,
    // the same for a light that neither fades nor is a spot), which sets how
    // much the grid's corners may differ before it is refined; what comes
    // through is that colour's fraction.
    Rgb through{1.0};
    if constexpr (kShadows)
      if (light.casts_shadows) {
        const Rgb carried = negligible(centre_sample.radiance) ? Rgb{1.0} : centre_sample.radiance;
        const Rgb shadowed = area_shadow(light, light_index, sp, centre, Lc, carried, inside, counters);
        for (int k = 0; k < 3; ++k) through[k] = carried[k] > 0.0 ? shadowed[k] / carried[k] : 0.0;
        if (negligible(through)) return Rgb{0};
      }
    Vec3 axis1 = light.transform.vector_to_world(g.axis1);
    Vec3 axis2 = light.transform.vector_to_world(g.axis2);
    if (g.orient) {  // as area_shadow turns them
      const double length = glm::length(axis1);
      const Vec3 up = std::abs(std::abs(Lc.z) - 1.0) < 0.01 ? Vec3(0, 1, 0) : Vec3(0, 0, 1);
      axis1 = glm::normalize(glm::cross(Lc, up));
      axis2 = glm::normalize(glm::cross(Lc, axis1)) * length;
      axis1 *= length;
    }
    const double share = 1.0 / (static_cast<double>(g.size1) * static_cast<double>(g.size2));
    Rgb out{0};
    for (int v = 0; v < g.size2; ++v) {
      for (int u = 0; u < g.size1; ++u) {
        double ju = u, jv = v;
        if (g.jitter) {
          const uint64_t cell = static_cast<uint64_t>(u) * static_cast<uint64_t>(g.size2) + static_cast<uint64_t>(v);
          const uint64_t salt = (static_cast<uint64_t>(light_index) << 40) ^ (cell << 1) ^ 0x5bd1e995ull;
          ju += point_hash(sp.point, salt) - 0.5;
          jv += point_hash(sp.point, salt | 1) - 0.5;
        }
        Vec3 offset{0};
        if (g.circular && g.size1 > 1 && g.size2 > 1) {
          ju = ju / (g.size1 - 1) - 0.5 + 0.001;
          jv = jv / (g.size2 - 1) - 0.5 + 0.001;
          const double scale = std::max(std::abs(ju), std::abs(jv)) / std::sqrt(ju * ju + jv * jv);
          offset = axis1 * (ju * scale) + axis2 * (jv * scale);
        } else {
          if (g.size1 > 1) offset += axis1 * (ju / (g.size1 - 1) - 0.5);
          if (g.size2 > 1) offset += axis2 * (jv / (g.size2 - 1) - 0.5);
        }
        const Vec3 local_offset = light.transform.vector_to_object(offset);
        LightSample s;
        if (!light.light->sample(local - local_offset, Vec2{0.5}, s)) continue;
        Vec3 L;
        if (s.at_infinity) {
          L = glm::normalize(light.transform.vector_to_world(s.position));
        } else {
          L = light.transform.point_to_world(s.position + local_offset) - sp.point;
          const double distance = glm::length(L);
          if (!(distance > 0)) continue;
          L /= distance;
        }
        const Rgb color = through * s.radiance * share;
        const double cos_incidence = glm::dot(N, L);
        bool backside = false;
        if (cos_incidence < kPovEpsilon) {
          if (f.diffuse_back == 0.0) continue;
          backside = true;
        }
        out += diffuse_and_highlights(f, sp.point, light_index, light.casts_shadows, N, view, L, cos_incidence,
                                      backside, color, pigment, opacity);
      }
    }
    // Iridescence takes the centre's direction for every point (POV-Ray's
    // lightsourceray), so it scales the sum.
    if (f.irid > 0.0) out *= iridescence(f, Lc, view, N, sp.pattern_point);
    return out;
  }

  /// The light colour that reaches the point past the objects in between.
  /// The shadow ray starts in the interiors of the ray that found the
  /// point and enters or leaves one at each surface it crosses, as
  /// POV-Ray's does (trace.cpp, end of ComputeShadowMedia), so light fades
  /// over the distance it travels inside.
  Rgb shadow(const ShadingPoint& sp, const Vec3& L, double distance, Rgb color, InteriorList inside,
             RayCounters& /*counters*/) const noexcept {
    Ray ray{offset_ray_origin(sp.shadow_origin, sp.shadow_error, sp.geometric_normal, L), L, sp.time};
    if constexpr (!kRefraction) {
      // Every pigment is opaque: any hit blocks the light.
      return accel_.occluded(ray, 0.0, distance) ? Rgb{0} : color;
    } else {
      // Filtered shadows: each surface crossed multiplies the light by
      // what it lets through (POV-Ray's ComputeShadowTexture), by faked
      // caustics and by fading inside the object. One any-hit query first
      // settles the common cases without walking the crossings: nothing
      // on the way (the walk's first query would find nothing either), or
      // an opaque caster (the walk would end at it with black). Area light
      // shadows on a scene with one glass object were 0.67 of POV-Ray's
      // speed with every shadow ray a closest-hit walk.
      switch (accel_.shadow_blockers(ray, 0.0, distance)) {
        case EmbreeScene::Blockers::none: return color;
        case EmbreeScene::Blockers::opaque: return Rgb{0};
        case EmbreeScene::Blockers::translucent_only: break;
      }
      double remaining = distance;
      for (int crossings = 0; crossings < 1024; ++crossings) {
        HitRecord record = blank_hit_record();
        if (!accel_.intersect(ray, 0.0, remaining, record, true)) return color;
        const SceneObject& object = scene_.objects[static_cast<size_t>(record.object)];
        if (object.material.opaque) return Rgb{0};
        const description::Interior& in = object.material.interior;
        const Transform placed = placement(object, sp.time);
        const Vec3 p = placed.point_to_world(record.hit.point);
        const Vec3 e = placed.error_to_world(record.hit.point, record.hit.point_error);
        const Vec3 n = placed.normal_to_world(record.hit.normal);
        Rgb through;
        {
          const double nl = glm::length(n);
          Vec3 facing = nl > 0 ? n / nl : -L;
          if (glm::dot(facing, L) > 0) facing = -facing;
          const ScopedSurface surface(facing, p);
          // The side the shadow ray meets: its inner one wears the interior_texture.
          const Material& m = object.material;
          const bool inner = m.interior_texture && glm::dot(object.inverse ? -n : n, L) > 0;
          through = shadow_filter(m, inner ? *m.interior_texture : m.texture, record.hit);
        }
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

  /// What a surface lets through to a shadow ray: its texture's filter, or
  /// a mesh face's own texture's, or its corners' textures' weighted by the
  /// hit's barycentric coordinates (POV-Ray's ComputeShadowColour sums the
  /// weighted filter colours of Determine_Textures' list), as shade() does
  /// for the lit colour.
  static Rgb shadow_filter(const Material& m, const CompiledTexture& texture, const SurfaceHit& hit) noexcept {
    if (hit.texture[0] < 0 || m.texture_list.empty()) return texture.shadow_filter(hit.point, hit.uv);
    Rgb sum{0.0};
    double total = 0.0;
    for (int k = 0; k < 3; ++k) {
      const int i = hit.texture[k];
      const double w = hit.texture_weight[k];
      if (i < 0 || static_cast<size_t>(i) >= m.texture_list.size() || !(w > 0)) continue;
      sum += w * m.texture_list[static_cast<size_t>(i)].shadow_filter(hit.point, hit.uv);
      total += w;
    }
    return total > 0 ? sum / total : texture.shadow_filter(hit.point, hit.uv);
  }

  /// POV-Ray's ComputeFog, for a ray segment of length `depth` outside
  /// every solid object (fog fills only the atmosphere and hollow
  /// objects): each fog lets exp(-thickness / distance) of the light
  /// through, at least its transmit, tinted by its filter, and adds its
  /// colour for the rest. Ground fog's thickness is the integral of
  /// 1 / (1 + h^2) over the segment's heights h above fog_offset in units
  /// of fog_alt (ComputeGroundFogColour).
  void apply_fog(const Ray& ray, double depth, const InteriorList& inside, TraceResult& result) const noexcept {
    for (int i = 0; i < inside.size(); ++i)
      if (!scene_.objects[static_cast<size_t>(inside[i])].hollow) return;
    const Vec3 dir = glm::normalize(ray.direction);
    Rgb attenuation{1.0}, added{0.0};
    for (const description::Fog& fog : scene_.fogs) {
      double width = depth, density = 1.0;
      Vec3 middle = ray.origin + dir * (depth * 0.5);
      if (fog.type == 2) {
        const Vec3 end_point = ray.origin + dir * depth;
        const double start = (glm::dot(ray.origin, fog.up) - fog.offset) / fog.alt;
        const double end = (glm::dot(end_point, fog.up) - fog.offset) / fog.alt;
        if (start <= 0.0) density = end <= 0.0 ? 1.0 : (std::atan(end) - start) / (end - start);
        else if (end <= 0.0) density = (std::atan(start) - end) / (start - end);
        else if (std::abs(start - end) > kPovEpsilon) density = (std::atan(start) - std::atan(end)) / (start - end);
        else density = 1.0 / (start * start + 1.0);
      }
      if (fog.turbulent) {
        const double k = std::exp(-width / fog.distance);
        const double t = pov_turbulence(middle * fog.turbulence, fog.octaves, fog.omega, fog.lambda,
                                        scene_.globals.noise_generator);
        width *= 1.0 - k * std::min(1.0, t * fog.turb_depth);
      }
      double att = std::exp(-width * density / fog.distance);
      const Color5& c = fog.color;
      att = std::max(att, c.transmit);
      attenuation *= att * ((1.0 - c.filter) + c.filter * rgb_of(c));
      added += (1.0 - att) * rgb_of(c);
    }
    result.color = added + attenuation * result.color;
    result.transmit *= greyscale(attenuation);
  }

  /// POV-Ray's ComputeRainbow, for a ray of length `depth` outside every
  /// solid object: each rainbow whose arc holds the ray's direction and
  /// whose band holds its angle to the antisolar direction reads its colour
  /// map there, and the ray's colour goes towards that colour by
  /// 1 - exp(-depth / distance) (at least the colour's transmit, or the
  /// fade towards the arc's ends), filtered by the colour's filter; the
  /// rainbows that show are averaged. Jitter spreads the index by a hash of
  /// the direction where POV-Ray draws a random number (DESIGN-NOTES 5).
  void apply_rainbows(const Ray& ray, double depth, const InteriorList& inside, TraceResult& result) const noexcept {
    for (int i = 0; i < inside.size(); ++i)
      if (!scene_.objects[static_cast<size_t>(inside[i])].hollow) return;
    const Vec3 dir = glm::normalize(ray.direction);
    Rgb sum{0.0};
    double transmit = 1.0;
    int shown = 0;
    for (const description::Rainbow& rb : scene_.rainbows) {
      const double x = glm::dot(dir, rb.right);
      double y = glm::dot(dir, rb.up);
      const double l = x * x + y * y;
      if (l > 0.0) y /= std::sqrt(l);
      const double angle = std::abs(std::acos(std::clamp(y, -1.0, 1.0)));
      if (angle > rb.arc_angle) continue;
      const double along = glm::dot(dir, rb.direction);
      if (along < 0.0) continue;
      double index = (std::acos(std::min(along, 1.0)) - rb.angle) / rb.width;
      if (rb.jitter > 0.0) index += (2.0 * point_hash(dir, 0x7261696e626f7701ull) - 1.0) * rb.jitter;
      if (!(index >= 0.0 && index <= 1.0 - kPovEpsilon)) continue;
      const Color5 c = color_map_at(rb.color_map, index);
      double fade = 0.0;
      if (rb.falloff_width > 0.0 && angle > rb.falloff_angle) {
        fade = (angle - rb.falloff_angle) / rb.falloff_width;
        fade = (3.0 - 2.0 * fade) * fade * fade;
      }
      double k = std::exp(-depth / rb.distance);
      k = std::max(k, fade * (1.0 - c.transmit) + c.transmit);
      const double ki = 1.0 - k;
      const double f = c.filter * ki;
      const Rgb cr = rgb_of(c);
      sum += k * result.color * ((1.0 - f) + f * cr) + ki * cr;
      transmit *= k * c.transmit;
      ++shown;
    }
    if (shown == 0) return;
    result.color = sum / static_cast<double>(shown);
    result.transmit *= transmit;
  }

  /// An area light's shadow (POV-Ray's TraceAreaLightShadowRay and
  /// TraceAreaLightSubsetShadowRay): the light colour past the objects in
  /// between, averaged over the grid's corners and refined by quarters
  /// while `adaptive` levels remain or neighbouring corners differ by more
  /// than 0.1 (summed over red, green and blue). Each grid point is traced
  /// once per shading point. Jitter moves a point within its cell by a
  /// hash of the shading point, the light and the cell, where POV-Ray draws
  /// random numbers: the image stays independent of threads (DESIGN-NOTES 5).
  Rgb area_shadow(const SceneLight& light, size_t light_index, const ShadingPoint& sp, const Vec3& centre,
                  const Vec3& L, const Rgb& color, const InteriorList& inside, RayCounters& counters) const noexcept {
    const AreaLightGrid& g = *light.area;
    Vec3 axis1 = light.transform.vector_to_world(g.axis1);
    Vec3 axis2 = light.transform.vector_to_world(g.axis2);
    if (g.orient) {
      // Square, at right angles to the ray towards the light.
      const double length = glm::length(axis1);
      const Vec3 up = std::abs(std::abs(L.z) - 1.0) < 0.01 ? Vec3(0, 1, 0) : Vec3(0, 0, 1);
      axis1 = glm::normalize(glm::cross(L, up));
      axis2 = glm::normalize(glm::cross(L, axis1)) * length;
      axis1 *= length;
    }
    thread_local std::vector<Rgb> grid;
    thread_local std::vector<char> known;
    const size_t cells = static_cast<size_t>(g.size1) * static_cast<size_t>(g.size2);
    grid.resize(cells);
    known.assign(cells, 0);
    AreaContext c{light, light_index, sp, centre, axis1, axis2, color, inside, counters, grid, known};
    return area_subset(c, 0, 0, g.size1 - 1, g.size2 - 1, 0);
  }

  struct AreaContext {
    const SceneLight& light;
    size_t light_index;
    const ShadingPoint& sp;
    Vec3 centre, axis1, axis2;
    Rgb color;
    const InteriorList& inside;
    RayCounters& counters;
    std::vector<Rgb>& grid;
    std::vector<char>& known;
  };

  Rgb area_point(AreaContext& c, int u, int v) const noexcept {
    const AreaLightGrid& g = *c.light.area;
    const size_t index = static_cast<size_t>(u) * static_cast<size_t>(g.size2) + static_cast<size_t>(v);
    if (c.known[index]) return c.grid[index];
    double ju = u, jv = v;
    if (g.jitter) {
      const uint64_t salt = (static_cast<uint64_t>(c.light_index) << 40) ^ (static_cast<uint64_t>(index) << 1);
      ju += point_hash(c.sp.point, salt) - 0.5;
      jv += point_hash(c.sp.point, salt | 1) - 0.5;
    }
    Vec3 offset{0};
    if (g.circular && g.size1 > 1 && g.size2 > 1) {
      ju = ju / (g.size1 - 1) - 0.5 + 0.001;
      jv = jv / (g.size2 - 1) - 0.5 + 0.001;
      double scale = std::max(std::abs(ju), std::abs(jv)) / std::sqrt(ju * ju + jv * jv);
      offset = c.axis1 * (ju * scale) + c.axis2 * (jv * scale);
    } else {
      if (g.size1 > 1) offset += c.axis1 * (ju / (g.size1 - 1) - 0.5);
      if (g.size2 > 1) offset += c.axis2 * (jv / (g.size2 - 1) - 0.5);
    }
    Vec3 L = c.centre + offset - c.sp.point;
    const double distance = glm::length(L);
    Rgb result{0};
    if (distance > 0) {
      L /= distance;
      ++c.counters.area_shadow;
      result = shadow(c.sp, L, distance, c.color, c.inside, c.counters);
    }
    c.grid[index] = result;
    c.known[index] = 1;
    return result;
  }

  Rgb area_subset(AreaContext& c, int u1, int v1, int u2, int v2, int level) const noexcept {
    const AreaLightGrid& g = *c.light.area;
    Rgb s[4] = {area_point(c, u1, v1), area_point(c, u2, v1), area_point(c, u1, v2), area_point(c, u2, v2)};
    auto distance = [](const Rgb& a, const Rgb& b) {
      return std::abs(a.x - b.x) + std::abs(a.y - b.y) + std::abs(a.z - b.z);
    };
    if ((u2 - u1 > 1 || v2 - v1 > 1) &&
        (level < g.adaptive || distance(s[0], s[1]) > 0.1 || distance(s[1], s[3]) > 0.1 ||
         distance(s[3], s[2]) > 0.1 || distance(s[2], s[0]) > 0.1)) {
      const int um = (u1 + u2) / 2, vm = (v1 + v2) / 2;          // floor of the middle (non-negative)
      const int un = (u1 + u2 + 1) / 2, vn = (v1 + v2 + 1) / 2;  // its ceiling
      s[0] = area_subset(c, u1, v1, um, vm, level + 1);
      s[1] = area_subset(c, un, v1, u2, vm, level + 1);
      s[2] = area_subset(c, u1, vn, um, v2, level + 1);
      s[3] = area_subset(c, un, vn, u2, v2, level + 1);
    }
    return (s[0] + s[1] + s[2] + s[3]) * 0.25;
  }

  const BuiltScene& scene_;
  const EmbreeScene& accel_;
  InteriorList camera_inside_;
  bool output_alpha_ = false;
  int max_level_ = 5;
  double bailout_ = 1.0 / 255.0;
};

template <bool S, bool R, bool T, bool A, bool D>
std::unique_ptr<Integrator> make(const BuiltScene& scene, const EmbreeScene& accel, bool output_alpha) {
  return std::make_unique<Whitted<S, R, T, A, D>>(scene, accel, output_alpha);
}

}  // namespace

std::unique_ptr<Integrator> make_whitted_integrator(const BuiltScene& scene, const EmbreeScene& accel,
                                                    const EffectPlan& plan, bool output_alpha) {
  using Factory = std::unique_ptr<Integrator> (*)(const BuiltScene&, const EmbreeScene&, bool);
  // Area shadows only with shadows: eight plain paths, four with area
  // lights; dispersion only with refraction: six more.
  static constexpr Factory table[18] = {
      make<false, false, false, false, false>, make<false, false, true, false, false>,
      make<false, true, false, false, false>,  make<false, true, true, false, false>,
      make<true, false, false, false, false>,  make<true, false, true, false, false>,
      make<true, true, false, false, false>,   make<true, true, true, false, false>,
      make<true, false, false, true, false>,   make<true, false, true, true, false>,
      make<true, true, false, true, false>,    make<true, true, true, true, false>,
      make<false, false, true, false, true>,   make<false, true, true, false, true>,
      make<true, false, true, false, true>,    make<true, true, true, false, true>,
      make<true, false, true, true, true>,     make<true, true, true, true, true>,
  };
  const bool shadows = plan.enabled(Effect::Shadows);
  const bool area = shadows && plan.enabled(Effect::AreaShadows);
  const bool reflection = plan.enabled(Effect::Reflection);
  const bool refraction = plan.enabled(Effect::Refraction);
  int index;
  if (refraction && plan.enabled(Effect::Dispersion)) {
    index = 12 + (area ? 4 : shadows ? 2 : 0) + (reflection ? 1 : 0);
  } else {
    const int rest = (reflection ? 2 : 0) + (refraction ? 1 : 0);
    index = area ? 8 + rest : (shadows ? 4 : 0) + rest;
  }
  return table[index](scene, accel, output_alpha);
}

}  // namespace vermeer
