// Embree user geometry over plugin primitives. Nothing thrown may cross
// the callbacks: the primitive interface is noexcept and the callbacks do
// no allocation.
#include "embree_scene.hpp"

#include <vermeer/kernel/error.hpp>

#include <cmath>
#include <limits>

namespace vermeer {
namespace {

/// The extended intersection context (Embree 3 "rtcInitIntersectContext":
/// user data may follow the RTCIntersectContext it starts with). It carries
/// the double-precision ray and the exact closest hit.
struct QueryContext {
  RTCIntersectContext embree;  // must be first
  const std::vector<SceneObject>* objects;
  const Ray* ray;
  double t_min;
  HitRecord* best;       ///< null for occlusion queries
  bool shadow_casters_only;
  bool occluded;
};

float round_down(double v) {
  float f = static_cast<float>(v);
  if (static_cast<double>(f) > v) f = std::nextafter(f, -std::numeric_limits<float>::infinity());
  return f;
}
float round_up(double v) {
  float f = static_cast<float>(v);
  if (static_cast<double>(f) < v) f = std::nextafter(f, std::numeric_limits<float>::infinity());
  return f;
}

bool hit_object(const QueryContext& q, int index, double t_max, HitRecord& out) {
  const SceneObject& object = (*q.objects)[static_cast<size_t>(index)];
  if (q.shadow_casters_only && object.no_shadow) return false;
  const Ray local = object.transform.ray_to_object(*q.ray);
  SurfaceHit hit;
  if (!object.primitive->intersect(local, q.t_min, t_max, hit)) return false;
  if (!(hit.t > q.t_min && hit.t < t_max)) return false;
  out.t = hit.t;
  out.object = index;
  out.hit = hit;
  return true;
}

bool occludes(const QueryContext& q, int index, double t_max) {
  const SceneObject& object = (*q.objects)[static_cast<size_t>(index)];
  if (object.no_shadow) return false;
  return object.primitive->occluded(object.transform.ray_to_object(*q.ray), q.t_min, t_max);
}

void bounds_callback(const RTCBoundsFunctionArguments* args) {
  *args->bounds_o = static_cast<const EmbreeGeometryRecord*>(args->geometryUserPtr)->bounds;
}

void intersect_callback(const RTCIntersectFunctionNArguments* args) {
  if (args->N != 1 || !args->valid[0]) return;
  auto* q = reinterpret_cast<QueryContext*>(args->context);
  auto* rayhit = reinterpret_cast<RTCRayHit*>(args->rayhit);
  const int index = static_cast<const EmbreeGeometryRecord*>(args->geometryUserPtr)->object;
  HitRecord candidate;
  if (!hit_object(*q, index, q->best->t, candidate)) return;
  *q->best = candidate;
  // Let Embree cull what lies beyond; the exact comparison is in double.
  rayhit->ray.tfar = round_up(candidate.t);
  rayhit->hit.geomID = args->geomID;
  rayhit->hit.primID = args->primID;
  rayhit->hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
}

void occluded_callback(const RTCOccludedFunctionNArguments* args) {
  if (args->N != 1 || !args->valid[0]) return;
  auto* q = reinterpret_cast<QueryContext*>(args->context);
  auto* ray = reinterpret_cast<RTCRay*>(args->ray);
  const int index = static_cast<const EmbreeGeometryRecord*>(args->geometryUserPtr)->object;
  if (occludes(*q, index, q->best ? q->best->t : kInfinity)) {
    q->occluded = true;
    ray->tfar = -std::numeric_limits<float>::infinity();  // Embree's "occluded" mark
  }
}

void error_callback(void*, RTCError, const char*) {}

}  // namespace

EmbreeScene::EmbreeScene(const std::vector<SceneObject>& objects, const Vec3& reference)
    : objects_(objects), reference_(reference) {
  device_ = rtcNewDevice(nullptr);
  if (!device_) throw KernelError("cannot create the Embree device");
  rtcSetDeviceErrorFunction(device_, error_callback, nullptr);
  scene_ = rtcNewScene(device_);
  // Robust traversal: no culling shortcuts that could miss a padded box.
  rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);

  geometries_.reserve(objects.size());
  for (size_t i = 0; i < objects.size(); ++i) {
    const SceneObject& o = objects[i];
    if (!o.bounded) {
      unbounded_.push_back(static_cast<int>(i));
      continue;
    }
    if (o.world_bounds.empty()) continue;
    // Bounds relative to the reference point, rounded outwards and padded
    // for the float ray's own rounding (origin and direction are float
    // copies of the double ray) with a relative margin.
    const Vec3 lo = o.world_bounds.lower - reference_;
    const Vec3 hi = o.world_bounds.upper - reference_;
    const double scale = std::max({std::abs(lo.x), std::abs(lo.y), std::abs(lo.z), std::abs(hi.x),
                                   std::abs(hi.y), std::abs(hi.z)});
    const double pad = scale * 0x1.0p-18;
    EmbreeGeometryRecord g;
    g.object = static_cast<int>(i);
    g.bounds.lower_x = round_down(lo.x - pad);
    g.bounds.lower_y = round_down(lo.y - pad);
    g.bounds.lower_z = round_down(lo.z - pad);
    g.bounds.upper_x = round_up(hi.x + pad);
    g.bounds.upper_y = round_up(hi.y + pad);
    g.bounds.upper_z = round_up(hi.z + pad);
    g.bounds.align0 = g.bounds.align1 = 0;
    geometries_.push_back(g);
  }
  for (EmbreeGeometryRecord& g : geometries_) {
    RTCGeometry geometry = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_USER);
    rtcSetGeometryUserPrimitiveCount(geometry, 1);
    // The same record is the geometry's user data and the bounds callback's
    // user pointer.
    rtcSetGeometryUserData(geometry, &g);
    rtcSetGeometryBoundsFunction(geometry, bounds_callback, &g);
    rtcSetGeometryIntersectFunction(geometry, intersect_callback);
    rtcSetGeometryOccludedFunction(geometry, occluded_callback);
    rtcCommitGeometry(geometry);
    rtcAttachGeometry(scene_, geometry);
    rtcReleaseGeometry(geometry);
  }
  rtcCommitScene(scene_);
  if (rtcGetDeviceError(device_) != RTC_ERROR_NONE) throw KernelError("Embree failed to build the scene");
}

EmbreeScene::~EmbreeScene() {
  if (scene_) rtcReleaseScene(scene_);
  if (device_) rtcReleaseDevice(device_);
}

void EmbreeScene::set_ray(const Ray& ray, double t_min, double t_max, RTCRay& out) const noexcept {
  const Vec3 o = ray.origin - reference_;
  out.org_x = static_cast<float>(o.x);
  out.org_y = static_cast<float>(o.y);
  out.org_z = static_cast<float>(o.z);
  out.dir_x = static_cast<float>(ray.direction.x);
  out.dir_y = static_cast<float>(ray.direction.y);
  out.dir_z = static_cast<float>(ray.direction.z);
  out.tnear = std::max(0.0f, round_down(t_min));
  out.tfar = std::isfinite(t_max) ? round_up(t_max) : std::numeric_limits<float>::infinity();
  out.time = static_cast<float>(ray.time);
  out.mask = 0xffffffffu;
  out.id = 0;
  out.flags = 0;
}

bool EmbreeScene::intersect(const Ray& ray, double t_min, double t_max, HitRecord& record,
                            bool shadow_casters_only) const noexcept {
  record = HitRecord{};
  record.t = t_max;
  QueryContext q;
  rtcInitIntersectContext(&q.embree);
  q.objects = &objects_;
  q.ray = &ray;
  q.t_min = t_min;
  q.best = &record;
  q.shadow_casters_only = shadow_casters_only;
  q.occluded = false;
  // Unbounded objects first: their hit (if any) tightens Embree's range.
  for (int index : unbounded_) {
    HitRecord candidate;
    if (hit_object(q, index, record.t, candidate)) record = candidate;
  }
  if (!geometries_.empty()) {
    RTCRayHit rayhit;
    set_ray(ray, t_min, record.t, rayhit.ray);
    rayhit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rayhit.hit.primID = RTC_INVALID_GEOMETRY_ID;
    rayhit.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene_, &q.embree, &rayhit);
  }
  return record.object >= 0;
}

bool EmbreeScene::occluded(const Ray& ray, double t_min, double t_max) const noexcept {
  QueryContext q;
  rtcInitIntersectContext(&q.embree);
  HitRecord limit;
  limit.t = t_max;
  q.objects = &objects_;
  q.ray = &ray;
  q.t_min = t_min;
  q.best = &limit;
  q.shadow_casters_only = true;
  q.occluded = false;
  for (int index : unbounded_)
    if (occludes(q, index, t_max)) return true;
  if (geometries_.empty()) return false;
  RTCRay r;
  set_ray(ray, t_min, t_max, r);
  rtcOccluded1(scene_, &q.embree, &r);
  return q.occluded;
}

}  // namespace vermeer
