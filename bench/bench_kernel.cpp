// Kernel micro-benchmarks (Google Benchmark): rays per second through the
// whole kernel for small described scenes, so changes to the integrator,
// the Embree boundary or the plugins show up as numbers.
//
//   build/bench/bench_kernel --benchmark_repetitions=5

#include "bench_scene_support.hpp"

#include <vermeer/kernel/plugin_registry.hpp>
#include <vermeer/kernel/renderer.hpp>

#include <benchmark/benchmark.h>

#include <memory>

namespace {

using namespace vermeer;

using bench::registry;
using bench::sphere_grid;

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
