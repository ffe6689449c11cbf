// Micro-benchmarks of the render paths the whole-render comparison with
// POV-Ray found slow (docs/performance.md, "Render hot paths"):
//
// - BM_FilmZeroed / BM_StdVectorFilmZeroed: making a 1920 x 1440 film
//   (177 MB of per-pixel sums) in huge pages against a plain std::vector
//   of the same accumulators in 4 KiB pages, each zeroed and freed.
// - BM_WritePng: a 1920 x 1440 film to PNG (gamma curve, quantisation,
//   libpng), the whole of write_image.
// - BM_FilteredShadows: a 160 x 120 render of a sphere grid with one glass
//   sphere, so every shadow ray takes the filtered path (one any-hit query
//   settles it unless only glass is in the way).
//
//   build/bench/bench_render_paths --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include "bench_scene_support.hpp"

#include <vermeer/kernel/film.hpp>
#include <vermeer/kernel/image_output.hpp>
#include <vermeer/kernel/renderer.hpp>

#include <benchmark/benchmark.h>

#include <filesystem>
#include <unistd.h>
#include <vector>

namespace {

using namespace vermeer;

constexpr int kWidth = 1920, kHeight = 1440;

void BM_FilmZeroed(benchmark::State& state) {
  for (auto _ : state) {
    Film film(kWidth, kHeight);
    benchmark::DoNotOptimize(film.accumulator(kWidth - 1, kHeight - 1));
  }
}
BENCHMARK(BM_FilmZeroed)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_StdVectorFilmZeroed(benchmark::State& state) {
  for (auto _ : state) {
    std::vector<Film::Accumulator> pixels(static_cast<size_t>(kWidth) * kHeight);
    benchmark::DoNotOptimize(pixels.back());
  }
}
BENCHMARK(BM_StdVectorFilmZeroed)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_WritePng(benchmark::State& state) {
  Film film(kWidth, kHeight);
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x)
      film.add_sample(x, y, Rgb{x / double(kWidth), y / double(kHeight), ((x ^ y) & 255) / 255.0});
  const auto path = std::filesystem::temp_directory_path() /
                    ("vermeer-bench-write-" + std::to_string(::getpid()) + ".png");
  OutputOptions options;
  options.threads = static_cast<int>(state.range(0));
  for (auto _ : state) write_image(film, path, options);
  std::filesystem::remove(path);
}
BENCHMARK(BM_WritePng)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_FilteredShadows(benchmark::State& state) {
  description::Scene scene = bench::sphere_grid(10, 0.0);
  description::Object glass = bench::phong_sphere({0, 3, 0}, 0.5);
  glass.texture.edit().pigment.color = Color5{1, 1, 1, 0, 0.8};
  scene.objects.push_back(glass);
  RenderOptions options;
  options.width = 160;
  options.height = 120;
  options.threads = 1;
  const auto built = build_scene(scene, bench::registry(), options);
  uint64_t shadow_rays = 0;
  for (auto _ : state) {
    RenderStatistics stats;
    Film film = built->render(options, stats);
    benchmark::DoNotOptimize(film);
    shadow_rays += stats.rays.shadow;
  }
  state.counters["shadow rays/s"] = benchmark::Counter(static_cast<double>(shadow_rays), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_FilteredShadows)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
