// What the effect plan costs and what it saves (issue #9; DESIGN-NOTES 7):
//
//  - BM_PlanEffects/N: deciding the plan for a scene of N x N spheres,
//    against BM_BuildScene/N, the whole build it is part of.
//  - BM_RenderPlanned: a diffuse scene, rendered by the integrator the plan
//    picks (no reflection or refraction code compiled into it), against
//    BM_RenderEveryPathCompiledIn: the same scene with one reflective,
//    transparent sphere far behind the camera, never hit, so the plan turns
//    reflection and refraction on and the render runs the integrator with
//    every path compiled in - the same rays (checked: the benchmark fails
//    if the counts differ), only the unused effects' branches added.
//
//   build/bench/bench_effect_plan --benchmark_repetitions=5
//
// docs/accuracy.md has the figures.

#include "bench_scene_support.hpp"
#include "effect_planner.hpp"
#include "scene_builder.hpp"

#include <vermeer/kernel/plugin_registry.hpp>
#include <vermeer/kernel/renderer.hpp>

#include <benchmark/benchmark.h>

#include <memory>

namespace {

using namespace vermeer;

using bench::registry;
using bench::sphere_grid;

RenderOptions options() {
  RenderOptions o;
  o.width = 160;
  o.height = 120;
  o.threads = 1;  // one thread: steadier figures on a shared machine; the paths' cost is per ray
  return o;
}

void BM_PlanEffects(benchmark::State& state) {
  const description::Scene scene = sphere_grid(static_cast<int>(state.range(0)));
  const BuiltScene built = build_kernel_scene(scene, registry());
  const RenderOptions o = options();
  for (auto _ : state) {
    EffectPlan plan = plan_effects(scene, built, o);
    benchmark::DoNotOptimize(plan);
  }
}
BENCHMARK(BM_PlanEffects)->Arg(3)->Arg(30)->Arg(100)->Unit(benchmark::kMicrosecond);

void BM_BuildScene(benchmark::State& state) {
  const description::Scene scene = sphere_grid(static_cast<int>(state.range(0)));
  const RenderOptions o = options();
  for (auto _ : state) {
    auto built = build_scene(scene, registry(), o);
    benchmark::DoNotOptimize(built);
  }
}
BENCHMARK(BM_BuildScene)->Arg(3)->Arg(30)->Arg(100)->Unit(benchmark::kMicrosecond)->UseRealTime();

RayCounters g_planned_rays;  // what the planned render traced, for the check below

void render(benchmark::State& state, const description::Scene& scene, RayCounters* out, const RayCounters* expected) {
  const RenderOptions o = options();
  const auto built = build_scene(scene, registry(), o);
  RayCounters rays;
  for (auto _ : state) {
    RenderStatistics stats;
    Film film = built->render(o, stats);
    benchmark::DoNotOptimize(film);
    rays = stats.rays;
  }
  if (out) *out = rays;
  if (expected && (rays.camera != expected->camera || rays.shadow != expected->shadow ||
                   rays.reflection != expected->reflection || rays.refraction != expected->refraction))
    state.SkipWithError("the hidden sphere changed the rays traced: not the same render");
  state.counters["reflection"] = built->plan().enabled(Effect::Reflection);
  state.counters["refraction"] = built->plan().enabled(Effect::Refraction);
  state.counters["rays"] = static_cast<double>(rays.camera + rays.shadow + rays.reflection + rays.refraction);
}

void BM_RenderPlanned(benchmark::State& state) { render(state, sphere_grid(10), &g_planned_rays, nullptr); }
BENCHMARK(BM_RenderPlanned)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_RenderEveryPathCompiledIn(benchmark::State& state) {
  description::Scene scene = sphere_grid(10);
  // Behind the camera and above the light: no camera or shadow ray meets it.
  description::Object hidden = bench::phong_sphere({0, 200, -400}, 0.5);
  hidden.texture.edit().finish.reflection_min = hidden.texture.edit().finish.reflection_max = Rgb{0.5};
  hidden.texture.edit().pigment.color.transmit = 0.5;
  hidden.interior.ior = 1.5;
  scene.objects.push_back(hidden);
  render(state, scene, nullptr, &g_planned_rays);
}
BENCHMARK(BM_RenderEveryPathCompiledIn)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
