// Does a primitive cost more per ray as a plugin than linked in? The same
// sphere code (plugins/primitive/sphere.cpp) is compiled into this program
// and also loaded as sphere.so through the PluginRegistry; both are called
// through the Primitive interface, as the kernel calls every primitive.
//
//   build/bench/bench_plugin_call --benchmark_repetitions=5
// The ratio of BM_SphereAsPlugin to BM_SphereLinkedIn is the plugin cost.

#include <vermeer/kernel/plugin_registry.hpp>
#include <vermeer/plugin.hpp>

#include <benchmark/benchmark.h>

#include <memory>
#include <random>
#include <vector>

extern "C" const vm_plugin_descriptor* vermeer_plugin_descriptor(void);  // sphere.cpp, linked in

namespace {

using namespace vermeer;

std::vector<Ray> random_rays(size_t n) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  std::vector<Ray> rays(n);
  for (auto& r : rays) {
    r.origin = Vec3{0, 0, -5};
    r.direction = glm::normalize(Vec3{u(rng), u(rng), 5});
  }
  return rays;
}

ParameterMap sphere_parameters() {
  ParameterMap map;
  map.set(Parameter{"center", Vec3{0}, {}, true});
  map.set(Parameter{"radius", 1.0, {}, true});
  return map;
}

void intersect_all(benchmark::State& state, const Primitive& sphere) {
  const auto rays = random_rays(1 << 16);
  for (auto _ : state) {
    size_t hits = 0;
    for (const Ray& ray : rays) {
      SurfaceHit hit;
      hits += sphere.intersect(ray, 0.0, kInfinity, hit);
    }
    benchmark::DoNotOptimize(hits);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(rays.size()));
}

void BM_SphereLinkedIn(benchmark::State& state) {
  const vm_plugin_descriptor* d = vermeer_plugin_descriptor();
  const ParameterMap params = sphere_parameters();
  vm_error error;
  std::unique_ptr<Primitive> sphere(static_cast<Primitive*>(d->create(&params, &error)));
  if (!sphere) {
    state.SkipWithError(error.message);
    return;
  }
  intersect_all(state, *sphere);
}
BENCHMARK(BM_SphereLinkedIn);

void BM_SphereAsPlugin(benchmark::State& state) {
  PluginRegistry registry;
  registry.load_file(std::string(VERMEER_PLUGIN_BUILD_DIR) + "/sphere.so");
  description::PluginCall call;
  call.keyword = "sphere";
  call.parameters = {Parameter{"center", Vec3{0}, {}, true}, Parameter{"radius", 1.0, {}, true}};
  auto sphere = registry.create_primitive(call);
  intersect_all(state, *sphere);
}
BENCHMARK(BM_SphereAsPlugin);

}  // namespace

BENCHMARK_MAIN();
