// Embree user geometry over plugin primitives. Nothing thrown may cross
// the callbacks: the primitive interface is noexcept and the callbacks do
// no allocation.
#include "embree_scene.hpp"

#include "csg.hpp"

#include <vermeer/kernel/error.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace vermeer {
namespace {

/// The extended intersection context (Embree 3 "rtcInitIntersectContext":
/// user data may follow the RTCIntersectContext it starts with). It carries
/// the double-precision ray and the exact closest hit.
struct QueryContext {
  RTCIntersectContext embree;  // must be first
  const BuiltScene* scene;
  const Ray* ray;
  double t_min;
  HitRecord* best;       ///< for occlusion queries: only its t (the limit) is meaningful
  bool shadow_casters_only;
  bool any_hit;          ///< an occlusion query
  bool refine_in_filter; ///< closest-hit query: refine every triangle candidate in the filter
  const std::vector<int>* instance_nodes;  ///< node of each instance geometry, by Embree geometry ID
  bool occluded;
  /// Occlusion query of shadow_blockers: only opaque objects occlude; a
  /// shadow caster that is not opaque sets saw_translucent and the
  /// traversal goes on.
  bool opaque_only = false;
  bool saw_translucent = false;
  /// Under opaque_only, an opaque hit at or beyond this t is passed too
  /// (and noted in saw_translucent): where the segment ends on a surface
  /// (projected_through ends it on the object), whether that surface
  /// counts depends on rounding, and the walk must decide it as it did.
  double opaque_before = kInfinity;
};

/// Whether an object a shadow-casting occlusion query met at t ends it;
/// under opaque_only, one that lets light through, or lies at the very
/// end of the segment, is noted and passed.
bool blocks(QueryContext& q, const SceneObject& object, double t) {
  if (!q.opaque_only || (object.material.opaque && t < q.opaque_before)) return true;
  q.saw_translucent = true;
  return false;
}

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

/// The closest CSG crossing, skipping no_shadow leaves for shadow rays.
class ClosestCsgHit final : public CsgSink {
 public:
  ClosestCsgHit(const BuiltScene& scene, double t_max, bool shadow_casters_only)
      : scene_(scene), best_(t_max), shadow_casters_only_(shadow_casters_only) {}
  bool add(const CsgHit& h) noexcept override {
    if (shadow_casters_only_ && scene_.objects[static_cast<size_t>(h.object)].no_shadow) return true;
    if (h.hit.t < best_) {
      best_ = h.hit.t;
      hit = h;
      found = true;
    }
    return true;
  }
  double limit() const noexcept override { return best_; }
  CsgHit hit;
  bool found = false;

 private:
  const BuiltScene& scene_;
  double best_;
  bool shadow_casters_only_;
};

/// Any shadow-casting CSG crossing (under opaque_only, any opaque one).
class AnyCsgHit final : public CsgSink {
 public:
  AnyCsgHit(QueryContext& q, double t_max) : q_(q), t_max_(t_max) {}
  bool add(const CsgHit& h) noexcept override {
    const SceneObject& object = q_.scene->objects[static_cast<size_t>(h.object)];
    if (object.no_shadow || !blocks(q_, object, h.hit.t)) return true;
    found = true;
    return false;
  }
  double limit() const noexcept override { return t_max_; }
  bool found = false;

 private:
  QueryContext& q_;
  double t_max_;
};

/// The ray a solid is intersected with: the query's, or for a moving
/// solid the query's taken back to shutter time 0 (motion.hpp). An affine
/// map keeps the ray's parameter t.
const Ray& solid_ray(const QueryContext& q, const CsgNode& node, Ray& storage) {
  if (!node.motion) return *q.ray;
  const Mat4 back = node.motion->inverse_at(q.ray->time);
  storage.origin = Vec3(back * Vec4(q.ray->origin, 1.0));
  storage.direction = Vec3(back * Vec4(q.ray->direction, 0.0));
  storage.time = q.ray->time;
  return storage;
}

/// The closest hit of one solid below t_max. `out` must be blank
/// (blank_hit_record): the primitive writes its hit straight into it, so
/// on a miss it may hold a partial record, which callers discard.
bool hit_object(const QueryContext& q, int node_index, double t_max, HitRecord& out) {
  const CsgNode& node = q.scene->nodes[static_cast<size_t>(node_index)];
  Ray storage;
  const Ray& ray = solid_ray(q, node, storage);
  if (!node.simple()) {
    ClosestCsgHit closest(*q.scene, t_max, q.shadow_casters_only);
    csg_hits(*q.scene, node_index, ray, q.t_min, t_max, closest);
    if (!closest.found) return false;
    out.t = closest.hit.hit.t;
    out.object = closest.hit.object;
    out.hit = closest.hit.hit;
    return true;
  }
  const SceneObject& object = q.scene->objects[static_cast<size_t>(node.object)];
  if (q.shadow_casters_only && object.no_shadow) return false;
  const Ray local = object.transform.ray_to_object(ray);
  if (!object.primitive->intersect(local, q.t_min, t_max, out.hit)) return false;
  if (!(out.hit.t > q.t_min && out.hit.t < t_max)) return false;
  out.t = out.hit.t;
  out.object = node.object;
  return true;
}

bool occludes(QueryContext& q, int node_index, double t_max) {
  const CsgNode& node = q.scene->nodes[static_cast<size_t>(node_index)];
  Ray storage;
  const Ray& ray = solid_ray(q, node, storage);
  if (!node.simple()) {
    AnyCsgHit any(q, t_max);
    csg_hits(*q.scene, node_index, ray, q.t_min, t_max, any);
    return any.found;
  }
  const SceneObject& object = q.scene->objects[static_cast<size_t>(node.object)];
  if (object.no_shadow) return false;
  const Ray local = object.transform.ray_to_object(ray);
  if (q.opaque_only) {
    // The primitive's closest-hit test, not its occlusion test: the answer
    // must be the one the filtered shadow walk's own query would give
    // (the two tests can differ on grazing rays, as a torus's do).
    SurfaceHit hit = blank_surface_hit();
    if (!object.primitive->intersect(local, q.t_min, t_max, hit) || !(hit.t > q.t_min && hit.t < t_max)) return false;
    return blocks(q, object, hit.t);
  }
  return object.primitive->occluded(local, q.t_min, t_max);
}

void bounds_callback(const RTCBoundsFunctionArguments* args) {
  const auto* record = static_cast<const EmbreeGeometryRecord*>(args->geometryUserPtr);
  *args->bounds_o = record->step_bounds.empty() ? record->bounds : record->step_bounds[args->timeStep];
}

/// Float bounds of a world box relative to the reference point, rounded
/// outwards and padded for the float ray's own rounding (origin and
/// direction are float copies of the double ray) with a relative margin.
RTCBounds float_bounds(const Bounds3& box, const Vec3& reference) {
  const Vec3 lo = box.lower - reference;
  const Vec3 hi = box.upper - reference;
  const double scale =
      std::max({std::abs(lo.x), std::abs(lo.y), std::abs(lo.z), std::abs(hi.x), std::abs(hi.y), std::abs(hi.z)});
  const double pad = scale * 0x1.0p-18;
  RTCBounds b;
  b.lower_x = round_down(lo.x - pad);
  b.lower_y = round_down(lo.y - pad);
  b.lower_z = round_down(lo.z - pad);
  b.upper_x = round_up(hi.x + pad);
  b.upper_y = round_up(hi.y + pad);
  b.upper_z = round_up(hi.z + pad);
  b.align0 = b.align1 = 0;
  return b;
}

void intersect_callback(const RTCIntersectFunctionNArguments* args) {
  if (args->N != 1 || !args->valid[0]) return;
  auto* q = reinterpret_cast<QueryContext*>(args->context);
  auto* rayhit = reinterpret_cast<RTCRayHit*>(args->rayhit);
  const int index = static_cast<const EmbreeGeometryRecord*>(args->geometryUserPtr)->node;
  HitRecord candidate = blank_hit_record();
  // Within both the closest double hit so far and Embree's current range,
  // which a native triangle found in float may have shortened.
  const double limit = std::min(q->best->t, static_cast<double>(rayhit->ray.tfar));
  if (!hit_object(*q, index, limit, candidate)) return;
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
  const int index = static_cast<const EmbreeGeometryRecord*>(args->geometryUserPtr)->node;
  if (occludes(*q, index, q->best ? q->best->t : kInfinity)) {
    q->occluded = true;
    ray->tfar = -std::numeric_limits<float>::infinity();  // Embree's "occluded" mark
  }
}

/// The triangle Embree is given in place of `corners`: scaled about its
/// centroid so that every edge moves outwards by at least `margin` (the
/// centroid lies 2A / (3 l) from an edge of length l), so a ray that
/// passes within `margin` of the triangle is a candidate. Embree's own
/// test is then only a conservative filter, and the primitive's watertight
/// double-precision test (Woop, Benthin, Wald 2013) decides. Embree 3's
/// test is not watertight even in robust mode (embree issue 387): without
/// this, rays through shared edges and vertices of a closed mesh slip
/// through. A degenerate triangle stays as it is (the double test never
/// hits it).
void candidate_triangle(const Vec3 (&corners)[3], double margin, Vec3 (&out)[3]) {
  const Vec3 centre = (corners[0] + corners[1] + corners[2]) / 3.0;
  const double area2 = glm::length(glm::cross(corners[1] - corners[0], corners[2] - corners[0]));
  const double longest = std::max({glm::length(corners[1] - corners[0]), glm::length(corners[2] - corners[1]),
                                   glm::length(corners[0] - corners[2])});
  const double scale = area2 > 0 ? 1.0 + 3.0 * margin * longest / area2 : 1.0;
  for (int i = 0; i < 3; ++i) out[i] = std::isfinite(scale) ? centre + (corners[i] - centre) * scale : corners[i];
}

/// Native triangles: each candidate Embree's float test finds is redone in
/// double by the primitive's watertight test, which alone decides (Embree
/// sees every triangle slightly enlarged, candidate_triangle, so its float
/// test, which is not watertight even in robust mode, cannot drop a ray the
/// double test hits); a spawned ray's re-hit of its own surface and
/// no_shadow meshes (for shadow rays) are rejected here.
void triangle_filter(const RTCFilterFunctionNArguments* args) {
  if (args->N != 1 || !args->valid[0]) return;
  auto* q = reinterpret_cast<QueryContext*>(args->context);
  int index = static_cast<const EmbreeGeometryRecord*>(args->geometryUserPtr)->node;
  if (index < 0) {
    // A shared mesh: the instance says which copy was hit.
    const unsigned instance = RTCHitN_instID(args->hit, 1, 0, 0);
    if (instance >= q->instance_nodes->size()) {
      args->valid[0] = 0;
      return;
    }
    index = (*q->instance_nodes)[instance];
  }
  const CsgNode& node = q->scene->nodes[static_cast<size_t>(index)];
  const SceneObject& object = q->scene->objects[static_cast<size_t>(node.object)];
  if ((q->shadow_casters_only || q->any_hit) && object.no_shadow) {
    args->valid[0] = 0;
    return;
  }
  // Closest-hit queries refine only the final hit (EmbreeScene::intersect),
  // unless that was refused: then every candidate is refined here.
  if (!q->any_hit && !q->refine_in_filter) return;
  const unsigned prim = RTCHitN_primID(args->hit, 1, 0);
  SurfaceHit hit = blank_surface_hit();
  if (!object.primitive->intersect_triangle(object.transform.ray_to_object(*q->ray), prim, q->t_min, q->best->t, hit)) {
    args->valid[0] = 0;
    return;
  }
  if (q->any_hit) {
    if (blocks(*q, object, hit.t)) q->occluded = true;
    else args->valid[0] = 0;  // passed: the traversal goes on
    return;
  }
  q->best->t = hit.t;
  q->best->object = node.object;
  q->best->hit = hit;
}

void error_callback(void*, RTCError, const char*) {}

/// Robust traversal, and filters set per query (RTCIntersectContext::filter)
/// rather than per geometry: Embree calls a geometry's filter for every
/// candidate of every query, which a closest-hit query with nothing to
/// filter paid for (bench_geometry's ratio to bare Embree, median of runs
/// on a loaded machine: 1.53 with the geometry filter, 1.31 without).
constexpr RTCSceneFlags kSceneFlags =
    static_cast<RTCSceneFlags>(static_cast<int>(RTC_SCENE_FLAG_ROBUST) | static_cast<int>(RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION));

}  // namespace

EmbreeScene::EmbreeScene(const BuiltScene& scene, const Vec3& reference) : built_(scene), reference_(reference) {
  device_ = rtcNewDevice(nullptr);
  if (!device_) throw KernelError("cannot create the Embree device");
  rtcSetDeviceErrorFunction(device_, error_callback, nullptr);
  scene_ = rtcNewScene(device_);
  // Robust traversal: no culling shortcuts that could miss a padded box.
  // The triangles' filter is the query's (a context filter), so a plain
  // closest-hit query, which refines only Embree's final candidate, runs
  // with none at all.
  rtcSetSceneFlags(scene_, kSceneFlags);

  geometries_.reserve(scene.solids.size());
  // How many solids use each mesh: a mesh used more than once is one Embree
  // scene instanced per copy.
  for (int i : scene.solids) {
    const CsgNode& o = scene.nodes[static_cast<size_t>(i)];
    if (o.bounded && !o.world_bounds.empty()) {
      const Bounds3 box = o.motion ? o.motion->swept_bounds(o.world_bounds, 0.0, 1.0) : o.world_bounds;
      for (const Vec3& corner : {box.lower - reference_, box.upper - reference_})
        magnitude_ = std::max({magnitude_, std::abs(corner.x), std::abs(corner.y), std::abs(corner.z)});
    }
    TriangleArrays mesh;
    // A moving mesh is user geometry: its solid is intersected at time 0.
    if (o.simple() && o.bounded && !o.motion && scene.objects[static_cast<size_t>(o.object)].primitive->triangles(mesh)) {
      const SceneObject& object = scene.objects[static_cast<size_t>(o.object)];
      ++mesh_users_[object.primitive.get()];
      // How far world distances stretch in the mesh's own space (the
      // largest row sum of the inverse's linear part), for its instances.
      const Mat4& inverse = object.transform.to_object();
      double stretch = 0;
      for (int r = 0; r < 3; ++r)
        stretch = std::max(stretch, std::abs(inverse[0][r]) + std::abs(inverse[1][r]) + std::abs(inverse[2][r]));
      double& largest = mesh_stretch_[object.primitive.get()];
      largest = std::max(largest, stretch);
    }
  }
  for (int i : scene.solids) {
    const CsgNode& o = scene.nodes[static_cast<size_t>(i)];
    if (!o.bounded) {
      unbounded_.push_back(i);
      continue;
    }
    if (o.world_bounds.empty()) continue;
    TriangleArrays mesh;
    if (o.simple() && !o.motion && scene.objects[static_cast<size_t>(o.object)].primitive->triangles(mesh)) {
      EmbreeGeometryRecord g;
      g.node = i;
      g.triangles = true;
      geometries_.push_back(g);
      continue;
    }
    EmbreeGeometryRecord g;
    g.node = i;
    g.bounds = float_bounds(o.world_bounds, reference_);
    if (o.motion) {
      // Embree interpolates the boxes of neighbouring time steps linearly;
      // each step's box holds the solid over both spans it borders, so
      // the interpolated box holds it at every time between them.
      const int n = o.motion->time_steps();
      for (int k = 0; k < n; ++k) {
        const double t0 = std::max(0.0, (k - 1.0) / (n - 1)), t1 = std::min(1.0, (k + 1.0) / (n - 1));
        g.step_bounds.push_back(float_bounds(o.motion->swept_bounds(o.world_bounds, t0, t1), reference_));
      }
    }
    geometries_.push_back(g);
  }
  for (EmbreeGeometryRecord& g : geometries_) {
    if (g.triangles) {
      const Primitive* mesh = built_.objects[static_cast<size_t>(built_.nodes[static_cast<size_t>(g.node)].object)].primitive.get();
      if (mesh_users_[mesh] > 1) add_instance(g);
      else add_triangles(g);
      continue;
    }
    RTCGeometry geometry = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_USER);
    rtcSetGeometryUserPrimitiveCount(geometry, 1);
    if (!g.step_bounds.empty()) rtcSetGeometryTimeStepCount(geometry, static_cast<unsigned>(g.step_bounds.size()));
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

RTCGeometry EmbreeScene::triangle_geometry(const Primitive& primitive, const Transform* to_world,
                                           EmbreeGeometryRecord* record, const SourceLocation& where) {
  TriangleArrays mesh;
  primitive.triangles(mesh);
  RTCGeometry geometry = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
  // Three vertices of its own per triangle: each is enlarged on its own.
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                               3 * sizeof(float), 3 * mesh.triangle_count));
  auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                 3 * sizeof(unsigned), mesh.triangle_count));
  if (!vertices || !indices) {
    rtcReleaseGeometry(geometry);
    throw KernelError("Embree cannot allocate a mesh of " + std::to_string(mesh.triangle_count) + " triangles", where);
  }
  // World space relative to the reference point (DESIGN-NOTES 2), or the
  // mesh's own space for a shared mesh (its instances carry the placement).
  auto position = [&](size_t v) {
    const Vec3 p{mesh.positions[3 * v], mesh.positions[3 * v + 1], mesh.positions[3 * v + 2]};
    return to_world ? to_world->point_to_world(p) - reference_ : p;
  };
  // The margin covers what the float test can be off by, in the space the
  // vertices are given in: vertices, ray origin and direction rounded to
  // float (2^-24 each of the magnitudes involved: at most `magnitude_`
  // for a ray that starts in the scene) and the dozen or so float
  // operations of Embree's test on values up to twice that, about
  // 2^-20 of the magnitude in all; 2^-18 leaves a factor of four.
  double magnitude = 0;
  for (size_t v = 0; v < mesh.vertex_count; ++v) {
    const Vec3 p = glm::abs(position(v));
    magnitude = std::max({magnitude, p.x, p.y, p.z});
  }
  const double stretch = to_world ? 1.0 : mesh_stretch_[&primitive];
  const double margin = 0x1.0p-18 * (magnitude + stretch * magnitude_);
  for (size_t k = 0; k < mesh.triangle_count; ++k) {
    const Vec3 a = position(mesh.indices[3 * k]), b = position(mesh.indices[3 * k + 1]),
               c = position(mesh.indices[3 * k + 2]);
    const Vec3 corners[3] = {a, b, c};
    Vec3 enlarged[3];
    candidate_triangle(corners, margin, enlarged);
    for (int i = 0; i < 3; ++i) {
      vertices[9 * k + 3 * i] = static_cast<float>(enlarged[i].x);
      vertices[9 * k + 3 * i + 1] = static_cast<float>(enlarged[i].y);
      vertices[9 * k + 3 * i + 2] = static_cast<float>(enlarged[i].z);
      indices[3 * k + i] = static_cast<unsigned>(3 * k + i);
    }
  }
  rtcSetGeometryUserData(geometry, record);  // triangle_filter runs as the query's context filter
  rtcCommitGeometry(geometry);
  return geometry;
}

void EmbreeScene::add_triangles(EmbreeGeometryRecord& g) {
  const CsgNode& node = built_.nodes[static_cast<size_t>(g.node)];
  const SceneObject& object = built_.objects[static_cast<size_t>(node.object)];
  RTCGeometry geometry = triangle_geometry(*object.primitive, &object.transform, &g, object.where);
  const unsigned id = rtcAttachGeometry(scene_, geometry);
  if (triangle_nodes_.size() <= id) triangle_nodes_.resize(id + 1, -1);
  triangle_nodes_[id] = g.node;
  rtcReleaseGeometry(geometry);
  ++triangle_geometries_;
}

void EmbreeScene::add_instance(EmbreeGeometryRecord& g) {
  const CsgNode& node = built_.nodes[static_cast<size_t>(g.node)];
  const SceneObject& object = built_.objects[static_cast<size_t>(node.object)];
  RTCScene& prototype = prototypes_[object.primitive.get()];
  if (!prototype) {
    prototype = rtcNewScene(device_);
    rtcSetSceneFlags(prototype, kSceneFlags);
    prototype_records_.push_back(std::make_unique<EmbreeGeometryRecord>(EmbreeGeometryRecord{-1, {}, true}));
    RTCGeometry geometry = triangle_geometry(*object.primitive, nullptr, prototype_records_.back().get(), object.where);
    rtcAttachGeometry(prototype, geometry);
    rtcReleaseGeometry(geometry);
    rtcCommitScene(prototype);
    ++triangle_geometries_;
  }
  RTCGeometry instance = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_INSTANCE);
  rtcSetGeometryInstancedScene(instance, prototype);
  // The placement relative to the reference point, column-major 3x4.
  const Mat4& m = object.transform.to_world();
  float xfm[12];
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 3; ++r) xfm[3 * c + r] = static_cast<float>(c == 3 ? m[3][r] - reference_[r] : m[c][r]);
  rtcSetGeometryTransform(instance, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, xfm);
  rtcCommitGeometry(instance);
  const unsigned id = rtcAttachGeometry(scene_, instance);
  rtcReleaseGeometry(instance);
  if (instance_nodes_.size() <= id) instance_nodes_.resize(id + 1, -1);
  instance_nodes_[id] = g.node;
  ++instances_;
}

EmbreeScene::~EmbreeScene() {
  if (scene_) rtcReleaseScene(scene_);
  for (auto& [mesh, prototype] : prototypes_)
    if (prototype) rtcReleaseScene(prototype);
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
  record = blank_hit_record();
  record.t = t_max;
  QueryContext q;
  rtcInitIntersectContext(&q.embree);
  q.scene = &built_;
  q.ray = &ray;
  q.t_min = t_min;
  q.best = &record;
  q.shadow_casters_only = shadow_casters_only;
  q.any_hit = false;
  q.refine_in_filter = false;
  q.instance_nodes = &instance_nodes_;
  q.occluded = false;
  // Shadow rays skip no_shadow meshes in the filter; other closest-hit
  // queries need none on the first pass.
  q.embree.filter = shadow_casters_only ? triangle_filter : nullptr;
  // Unbounded objects first: their hit (if any) tightens Embree's range.
  for (int index : unbounded_) {
    HitRecord candidate = blank_hit_record();
    if (hit_object(q, index, record.t, candidate)) record = candidate;
  }
  if (geometries_.empty()) return record.object >= 0;
  RTCRayHit rayhit;
  set_ray(ray, t_min, record.t, rayhit.ray);
  // A triangle is refined in double only if it is the closest in float.
  // If the refinement refuses it (a spawned ray re-finding the surface it
  // left, or a tie that other geometry wins in double), the query is run
  // again refining every candidate in the filter, so a neighbour at the
  // same float distance is still found.
  rayhit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rayhit.hit.primID = RTC_INVALID_GEOMETRY_ID;
  rayhit.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(scene_, &q.embree, &rayhit);
  if (rayhit.hit.geomID == RTC_INVALID_GEOMETRY_ID) return record.object >= 0;
  const unsigned inst = rayhit.hit.instID[0];
  int node_index = -1;
  if (inst != RTC_INVALID_GEOMETRY_ID) node_index = inst < instance_nodes_.size() ? instance_nodes_[inst] : -1;
  else if (rayhit.hit.geomID < triangle_nodes_.size()) node_index = triangle_nodes_[rayhit.hit.geomID];
  if (node_index < 0) return record.object >= 0;  // user geometry: its callback has recorded the hit
  const CsgNode& node = built_.nodes[static_cast<size_t>(node_index)];
  const SceneObject& object = built_.objects[static_cast<size_t>(node.object)];
  SurfaceHit hit = blank_surface_hit();
  if (object.primitive->intersect_triangle(object.transform.ray_to_object(ray), rayhit.hit.primID, t_min, record.t,
                                           hit)) {
    record.t = hit.t;
    record.object = node.object;
    record.hit = hit;
    return true;
  }
  q.refine_in_filter = true;
  q.embree.filter = triangle_filter;
  set_ray(ray, t_min, record.t, rayhit.ray);
  rayhit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rayhit.hit.primID = RTC_INVALID_GEOMETRY_ID;
  rayhit.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(scene_, &q.embree, &rayhit);
  return record.object >= 0;
}

bool EmbreeScene::occluded(const Ray& ray, double t_min, double t_max) const noexcept {
  bool saw_translucent = false;
  return any_blocker(ray, t_min, t_max, false, saw_translucent);
}

EmbreeScene::Blockers EmbreeScene::shadow_blockers(const Ray& ray, double t_min, double t_max) const noexcept {
  bool saw_translucent = false;
  if (any_blocker(ray, t_min, t_max, true, saw_translucent)) return Blockers::opaque;
  return saw_translucent ? Blockers::translucent_only : Blockers::none;
}

bool EmbreeScene::any_blocker(const Ray& ray, double t_min, double t_max, bool opaque_only,
                              bool& saw_translucent) const noexcept {
  QueryContext q;
  rtcInitIntersectContext(&q.embree);
  HitRecord limit;
  limit.t = t_max;
  q.scene = &built_;
  q.ray = &ray;
  q.t_min = t_min;
  q.best = &limit;
  q.shadow_casters_only = true;
  q.any_hit = true;
  q.refine_in_filter = false;
  q.instance_nodes = &instance_nodes_;
  q.occluded = false;
  q.opaque_only = opaque_only;
  q.opaque_before = t_max * (1.0 - 0x1.0p-20);
  q.embree.filter = triangle_filter;  // each candidate refined; the first that holds occludes
  bool found = false;
  for (int index : unbounded_)
    if (occludes(q, index, t_max)) {
      found = true;
      break;
    }
  if (!found && !geometries_.empty()) {
    RTCRay r;
    set_ray(ray, t_min, t_max, r);
    rtcOccluded1(scene_, &q.embree, &r);
    found = q.occluded;
  }
  saw_translucent = q.saw_translucent;
  return found;
}

}  // namespace vermeer
