// Kernel micro-benchmarks (Google Benchmark): rays per second through the
// whole kernel for small described scenes, so changes to the integrator,
// the Embree boundary or the plugins show up as numbers.
//
//   build/bench/bench_kernel --benchmark_repetitions=5

#include <vermeer/kernel/plugin_registry.hpp>
#include <vermeer/kernel/renderer.hpp>

#include <benchmark/benchmark.h>

#include <memory>

namespace {

using namespace vermeer;

const PluginRegistry& registry() {
  static const auto plugins = [] {
    auto r = std::make_unique<PluginRegistry>();
    r->load_directory(VERMEER_PLUGIN_BUILD_DIR);
    return r;
  }();
  return *plugins;
}

Parameter given(const std::string& name, ParameterValue value) {
  Parameter p;
  p.name = name;
  p.value = std::move(value);
  p.given = true;
  return p;
}

/// n x n spheres on a plane, one point light, a perspective camera.
description::Scene sphere_grid(int n, double reflection) {
  description::Scene scene;
  scene.camera.projection.keyword = "perspective";
  scene.camera.projection.parameters = {given("location", Vec3{0, n * 0.8, -n * 1.5}),
                                        given("look_at", Vec3{0, 0, 0})};
  description::Light light;
  light.emitter.keyword = "point";
  light.emitter.parameters = {given("location", Vec3{n, 3.0 * n, -n}), given("color", Color5{1, 1, 1, 0, 0})};
  scene.lights.push_back(light);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      description::Object sphere;
      sphere.shape.keyword = "sphere";
      sphere.shape.parameters = {given("center", Vec3{i - n / 2.0, 0.4, j - n / 2.0}), given("radius", 0.4)};
      sphere.texture.edit().pigment.color = Color5{0.8, 0.3, 0.2, 0, 0};
      sphere.texture.edit().finish.phong = 0.5;
      sphere.texture.edit().finish.reflection_min = sphere.texture.edit().finish.reflection_max = Rgb(reflection);
      scene.objects.push_back(sphere);
    }
  description::Object floor;
  floor.shape.keyword = "plane";
  floor.shape.parameters = {given("normal", Vec3{0, 1, 0}), given("distance", 0.0)};
  floor.texture.edit().pigment.color = Color5{0.7, 0.7, 0.7, 0, 0};
  scene.objects.push_back(floor);
  return scene;
}

void render_scene(benchmark::State& state, const description::Scene& scene) {
  RenderOptions options;
  options.width = 160;
  options.height = 120;
  const auto built = build_scene(scene, registry(), options);
  uint64_t rays = 0;
  for (auto _ : state) {
    RenderStatistics stats;
    Film film = built->render(options, stats);
    benchmark::DoNotOptimize(film);
    rays += stats.rays.camera + stats.rays.shadow + stats.rays.reflection + stats.rays.refraction;
  }
  state.counters["rays/s"] = benchmark::Counter(static_cast<double>(rays), benchmark::Counter::kIsRate);
}

void BM_SphereGrid(benchmark::State& state) {
  render_scene(state, sphere_grid(static_cast<int>(state.range(0)), 0.0));
}
BENCHMARK(BM_SphereGrid)->Arg(3)->Arg(10)->Arg(30)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ReflectiveSphereGrid(benchmark::State& state) {
  render_scene(state, sphere_grid(static_cast<int>(state.range(0)), 0.5));
}
BENCHMARK(BM_ReflectiveSphereGrid)->Arg(10)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
