// Geometry benchmarks, side by side in one run (docs/performance.md):
//  1. primary-ray throughput on a 1,000,000-triangle mesh: Vermeer's
//     accelerator (the mesh2 plugin's triangles as native Embree geometry,
//     every hit refined in double) against a minimal program casting the
//     same rays into bare Embree with the same float vertices;
//  2. scaling: time per primary ray for 10, 1,000 and 100,000 spheres at
//     a fixed image size (should grow like log n, not n).
// Single thread, so the two sides compare like for like.
//
//   build/bench/bench_geometry [triangles=1000000] [image=640]

#include "bench_scene_support.hpp"
#include "embree_scene.hpp"
#include "scene_builder.hpp"

#include <vermeer/kernel/plugin_registry.hpp>

#include <embree3/rtcore.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace {

using namespace vermeer;
using Clock = std::chrono::steady_clock;

using bench::given;

/// A bumpy sphere of about `triangles` triangles: a latitude/longitude grid.
void sphere_mesh(int triangles, VectorList& vertices, VectorList& faces) {
  const int rings = static_cast<int>(std::sqrt(triangles / 4.0));
  const int segments = 2 * rings;
  for (int r = 0; r <= rings; ++r)
    for (int s = 0; s < segments; ++s) {
      const double theta = kPi * r / rings, phi = 2 * kPi * s / segments;
      const double radius = 1 + 0.05 * std::sin(7 * theta) * std::cos(5 * phi);
      vertices.push_back(radius * Vec3{std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi)});
    }
  for (int r = 0; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      const double a = r * segments + s, b = r * segments + (s + 1) % segments;
      const double c = a + segments, d = b + segments;
      if (r > 0) faces.push_back(Vec3{a, b, c});
      if (r < rings - 1) faces.push_back(Vec3{b, d, c});
    }
}

struct Camera {
  Vec3 origin{0, 0, -3};
  int size;
  Ray ray(int x, int y) const {
    const Vec3 d{(x + 0.5) / size - 0.5, 0.5 - (y + 0.5) / size, 1.0};
    return Ray{origin, d};
  }
};

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

void mesh_benchmark(const PluginRegistry& plugins, int triangles, int image) {
  VectorList vertices, faces;
  sphere_mesh(triangles, vertices, faces);
  description::Scene scene;
  scene.camera.projection.keyword = "perspective";
  description::Object mesh;
  mesh.shape.keyword = "mesh2";
  mesh.shape.parameters = {given("vertex_vectors", vertices), given("face_indices", faces)};
  scene.objects.push_back(mesh);
  const Camera camera{{0, 0, -3}, image};

  auto start = Clock::now();
  BuiltScene built = build_kernel_scene(scene, plugins);
  const double plugin_seconds = seconds_since(start);
  start = Clock::now();
  EmbreeScene accel(built, camera.origin);
  const double build_seconds = seconds_since(start);

  // Bare Embree: the same float vertices (relative to the camera), same rays.
  RTCDevice device = rtcNewDevice(nullptr);
  RTCScene bare = rtcNewScene(device);
  rtcSetSceneFlags(bare, RTC_SCENE_FLAG_ROBUST);
  RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 12, vertices.size()));
  auto* ix = static_cast<unsigned*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 12, faces.size()));
  for (size_t i = 0; i < vertices.size(); ++i)
    for (int k = 0; k < 3; ++k) v[3 * i + k] = static_cast<float>(vertices[i][k] - camera.origin[k]);
  for (size_t i = 0; i < faces.size(); ++i)
    for (int k = 0; k < 3; ++k) ix[3 * i + k] = static_cast<unsigned>(faces[i][k]);
  rtcCommitGeometry(g);
  rtcAttachGeometry(bare, g);
  rtcReleaseGeometry(g);
  start = Clock::now();
  rtcCommitScene(bare);
  const double bare_build_seconds = seconds_since(start);

  // Interleave the two, three rounds each, keep the best of each.
  double best_vermeer = 1e30, best_bare = 1e30;
  long hits_vermeer = 0, hits_bare = 0;
  for (int round = 0; round < 3; ++round) {
    start = Clock::now();
    hits_vermeer = 0;
    for (int y = 0; y < image; ++y)
      for (int x = 0; x < image; ++x) {
        HitRecord h;
        hits_vermeer += accel.intersect(camera.ray(x, y), 0, kInfinity, h);
      }
    best_vermeer = std::min(best_vermeer, seconds_since(start));
    start = Clock::now();
    hits_bare = 0;
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    for (int y = 0; y < image; ++y)
      for (int x = 0; x < image; ++x) {
        const Ray r = camera.ray(x, y);
        RTCRayHit rh;
        rh.ray.org_x = rh.ray.org_y = rh.ray.org_z = 0;
        rh.ray.dir_x = static_cast<float>(r.direction.x);
        rh.ray.dir_y = static_cast<float>(r.direction.y);
        rh.ray.dir_z = static_cast<float>(r.direction.z);
        rh.ray.tnear = 0;
        rh.ray.tfar = std::numeric_limits<float>::infinity();
        rh.ray.mask = 0xffffffffu;
        rh.ray.flags = 0;
        rh.ray.time = 0;
        rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        rtcIntersect1(bare, &context, &rh);
        hits_bare += rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
      }
    best_bare = std::min(best_bare, seconds_since(start));
  }
  rtcReleaseScene(bare);
  rtcReleaseDevice(device);
  const double rays = static_cast<double>(image) * image;
  std::printf("mesh: %zu triangles, %d x %d primary rays, one thread\n", faces.size(), image, image);
  std::printf("  plugin (OpenMesh) build %.2f s, Embree build %.2f s (bare Embree build %.2f s)\n", plugin_seconds,
              build_seconds, bare_build_seconds);
  std::printf("  vermeer     %.3f s  %.2f Mrays/s  (%ld hits)\n", best_vermeer, rays / best_vermeer / 1e6, hits_vermeer);
  std::printf("  bare Embree %.3f s  %.2f Mrays/s  (%ld hits)\n", best_bare, rays / best_bare / 1e6, hits_bare);
  std::printf("  ratio vermeer / bare Embree: %.2f\n", best_vermeer / best_bare);
}

void sphere_scaling(const PluginRegistry& plugins, int image) {
  std::printf("spheres: %d x %d primary rays, one thread\n", image, image);
  for (int n : {10, 1000, 100000}) {
    description::Scene scene;
    scene.camera.projection.keyword = "perspective";
    // Spheres filling the view at constant coverage: radius shrinks as n grows.
    const int side = static_cast<int>(std::ceil(std::cbrt(static_cast<double>(n))));
    const double r = 0.4 / side;
    int made = 0;
    for (int i = 0; i < side && made < n; ++i)
      for (int j = 0; j < side && made < n; ++j)
        for (int k = 0; k < side && made < n; ++k, ++made) {
          description::Object s;
          s.shape.keyword = "sphere";
          s.shape.parameters = {given("center", Vec3{(i + 0.5) / side - 0.5, (j + 0.5) / side - 0.5, (k + 0.5) / side}),
                                given("radius", r)};
          scene.objects.push_back(s);
        }
    BuiltScene built = build_kernel_scene(scene, plugins);
    const Camera camera{{0, 0, -2}, image};
    auto start = Clock::now();
    EmbreeScene accel(built, camera.origin);
    const double build = seconds_since(start);
    double best = 1e30;
    for (int round = 0; round < 3; ++round) {
      start = Clock::now();
      long hits = 0;
      for (int y = 0; y < image; ++y)
        for (int x = 0; x < image; ++x) {
          HitRecord h;
          hits += accel.intersect(camera.ray(x, y), 0, kInfinity, h);
        }
      best = std::min(best, seconds_since(start));
      (void)hits;
    }
    std::printf("  %6d spheres: build %.3f s, render %.3f s, %.0f ns per ray\n", n, build, best,
                best / (static_cast<double>(image) * image) * 1e9);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const int triangles = argc > 1 ? std::atoi(argv[1]) : 1000000;
  const int image = argc > 2 ? std::atoi(argv[2]) : 640;
  PluginRegistry plugins;
  plugins.load_directory(VERMEER_PLUGIN_BUILD_DIR);
  mesh_benchmark(plugins, triangles, image);
  sphere_scaling(plugins, image);
  return 0;
}
