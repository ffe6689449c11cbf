// Per-pixel sampling: the --spp stratified jittered grid (one sample per
// stratum, the same image for any thread count) and POV-Ray's adaptive
// recursive antialiasing (+AM2).
#include "kernel_test_support.hpp"

#include "pixel_sampling.hpp"

#include <vermeer/kernel/error.hpp>
#include <vermeer/kernel/renderer.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <set>

namespace vermeer {
namespace {

using test::camera;
using test::plugins;
using test::point_light;
using test::rgb;
using test::sphere;

TEST(StratifiedGrid, OneSamplePerStratum) {
  const Sampler sampler(7);
  for (int k : {1, 2, 3, 4, 8, 16})
    for (int x : {0, 5, 319})
      for (int y : {0, 17, 239}) {
        std::set<int> cells;
        for (int j = 0; j < k; ++j)
          for (int i = 0; i < k; ++i) {
            const Vec2 o = stratified_offset(sampler, x, y, static_cast<uint32_t>(j * k + i), i, j, k, 1.0);
            ASSERT_GE(o.x, 0.0);
            ASSERT_LT(o.x, 1.0);
            ASSERT_GE(o.y, 0.0);
            ASSERT_LT(o.y, 1.0);
            const int ci = static_cast<int>(std::floor(o.x * k)), cj = static_cast<int>(std::floor(o.y * k));
            EXPECT_EQ(ci, i);
            EXPECT_EQ(cj, j);
            cells.insert(cj * k + ci);
          }
        EXPECT_EQ(cells.size(), static_cast<size_t>(k * k)) << k << " x " << k << " at " << x << "," << y;
      }
}

TEST(StratifiedGrid, JitterSpreadsSamplesAndNoJitterTakesCellCentres) {
  const Sampler sampler(0);
  const Vec2 centre = stratified_offset(sampler, 3, 4, 5, 1, 2, 4, 0.0);
  EXPECT_DOUBLE_EQ(centre.x, 1.5 / 4);
  EXPECT_DOUBLE_EQ(centre.y, 2.5 / 4);
  // Jittered samples of one stratum over many pixels cover the cell, not its centre only.
  double lo = 1, hi = 0;
  for (int x = 0; x < 200; ++x) {
    const Vec2 o = stratified_offset(sampler, x, 0, 0, 0, 0, 2, 1.0);
    lo = std::min(lo, o.x);
    hi = std::max(hi, o.x);
  }
  EXPECT_LT(lo, 0.05);
  EXPECT_GT(hi, 0.45);
}

TEST(StratifiedGrid, CountMustBeASquare) {
  EXPECT_EQ(stratified_grid_side(1), 1);
  EXPECT_EQ(stratified_grid_side(16), 4);
  EXPECT_EQ(stratified_grid_side(256), 16);
  EXPECT_THROW(stratified_grid_side(8), KernelError);
  EXPECT_THROW(stratified_grid_side(0), KernelError);
}

description::Scene scene() {
  description::Scene s;
  s.camera = camera({0, 1, -6}, {0, 0, 0});
  s.lights.push_back(point_light({4, 6, -4}, rgb(1, 1, 1)));
  s.objects.push_back(sphere({0, 0, 0}, 1, rgb(1, 0.6, 0.2)));
  s.objects.push_back(sphere({1.6, 0, 0.5}, 0.6, rgb(0.2, 0.4, 1)));
  return s;
}

struct Rendered {
  Film film;
  RenderStatistics stats;
  bool antialias_planned = false;
};

Rendered render(const description::Scene& s, RenderOptions o) {
  o.width = 40;
  o.height = 30;
  o.seed = 3;
  auto k = build_scene(s, plugins(), o);
  Rendered r;
  r.antialias_planned = k->plan().enabled(Effect::Antialiasing);
  r.film = k->render(o, r.stats);
  return r;
}

RenderOptions spp(int n, int threads = 0, int tile = 16) {
  RenderOptions o;
  o.samples_per_pixel = n;
  o.threads = threads;
  o.tile_size = tile;
  return o;
}

TEST(SamplesPerPixel, EveryPixelTakesExactlyN) {
  const Rendered r = render(scene(), spp(9));
  EXPECT_TRUE(r.antialias_planned);
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 40; ++x) ASSERT_EQ(r.film.sample_count(x, y), 9u) << x << "," << y;
  EXPECT_EQ(r.stats.rays.camera, 9u * 40u * 30u);
  // One sample per pixel is no antialiasing.
  EXPECT_FALSE(render(scene(), spp(1)).antialias_planned);
}

TEST(SamplesPerPixel, SameImageWhateverTheThreadCount) {
  const Rendered a = render(scene(), spp(16, 1, 16)), b = render(scene(), spp(16, 2, 16)), c = render(scene(), spp(16, 2, 7));
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 40; ++x) {
      ASSERT_EQ(a.film.mean(x, y), b.film.mean(x, y)) << x << "," << y;
      ASSERT_EQ(a.film.mean(x, y), c.film.mean(x, y)) << x << "," << y;
    }
}

TEST(SamplesPerPixel, ANonSquareCountIsRefused) {
  description::Scene s = scene();
  RenderOptions o = spp(8);
  auto k = build_scene(s, plugins(), o);
  RenderStatistics stats;
  EXPECT_THROW(k->render(o, stats), KernelError);
}

RenderOptions recursive(int threads = 0, int tile = 16) {
  RenderOptions o;
  o.antialias = true;
  o.antialias_method = 2;
  o.antialias_threshold = 0.1;
  o.threads = threads;
  o.tile_size = tile;
  return o;
}

TEST(RecursiveAntialiasing, AFlatImageTracesOnlyThePixelCorners) {
  description::Scene s = scene();
  s.objects.clear();
  const Rendered r = render(s, recursive());
  EXPECT_EQ(r.stats.rays.camera, 41u * 31u);
  EXPECT_EQ(r.stats.rays.samples, 41u * 31u);
}

TEST(RecursiveAntialiasing, EdgesAreSubdividedAndTheImageIsDeterministic) {
  const Rendered a = render(scene(), recursive(1, 16)), b = render(scene(), recursive(2, 5));
  EXPECT_GT(a.stats.rays.camera, 41u * 31u) << "the spheres' edges were subdivided";
  // At most every pixel subdivided to the full depth 3: a 9 x 9 grid per pixel.
  EXPECT_LE(a.stats.rays.camera, 41u * 31u + 40u * 30u * (81u - 4u));
  EXPECT_EQ(a.stats.rays.camera, b.stats.rays.camera);
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 40; ++x) ASSERT_EQ(a.film.mean(x, y), b.film.mean(x, y)) << x << "," << y;
}

}  // namespace
}  // namespace vermeer

namespace vermeer {
namespace {

double estimated_rmse(const Film& f) {
  double sum = 0;
  for (int y = 0; y < f.height(); ++y)
    for (int x = 0; x < f.width(); ++x) {
      const Rgb v = f.variance_of_mean(x, y);
      sum += (v.x + v.y + v.z) / 3.0;
    }
  return std::sqrt(sum / (f.width() * f.height()));
}

double true_rmse(const Film& f, const Film& reference) {
  double sum = 0;
  for (int y = 0; y < f.height(); ++y)
    for (int x = 0; x < f.width(); ++x) {
      const Rgb d = f.mean(x, y) - reference.mean(x, y);
      sum += glm::dot(d, d) / 3.0;
    }
  return std::sqrt(sum / (f.width() * f.height()));
}

RenderOptions progressive(double target, int threads = 0, int tile = 16) {
  RenderOptions o;
  o.target_error = target;
  o.threads = threads;
  o.tile_size = tile;
  return o;
}

TEST(ProgressiveSampling, StopsWhenTheEstimatedErrorReachesTheTarget) {
  const Rendered r = render(scene(), progressive(0.004));
  EXPECT_TRUE(r.antialias_planned);
  EXPECT_LE(estimated_rmse(r.film), 0.004);
  // Samples went where the variance is: flat background pixels keep the
  // first four, the spheres' edges took more.
  uint32_t least = ~0u, most = 0;
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 40; ++x) {
      least = std::min(least, r.film.sample_count(x, y));
      most = std::max(most, r.film.sample_count(x, y));
    }
  EXPECT_EQ(least, 4u);
  EXPECT_GT(most, 16u);
  EXPECT_LT(r.stats.rays.camera, 40u * 30u * 16u) << "fewer samples than a uniform 16 per pixel";
}

TEST(ProgressiveSampling, SameImageWhateverTheThreadCount) {
  const Rendered a = render(scene(), progressive(0.005, 1, 16)), b = render(scene(), progressive(0.005, 2, 5));
  EXPECT_EQ(a.stats.rays.camera, b.stats.rays.camera);
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 40; ++x) ASSERT_EQ(a.film.mean(x, y), b.film.mean(x, y)) << x << "," << y;
}

TEST(ErrorEstimate, FallsWithSamplesAndTracksTheTrueError) {
  const Film reference = render(scene(), spp(1024)).film;
  double previous = 1e9;
  for (int n : {4, 16, 64}) {
    const Film f = render(scene(), spp(n)).film;
    const double truth = true_rmse(f, reference), estimate = estimated_rmse(f);
    SCOPED_TRACE(n);
    std::printf("[error] spp %d: true RMSE %.6f, estimated %.6f\n", n, truth, estimate);
    // Independent samples: error ~ N^-1/2, a factor 2 per 4x samples;
    // strata do better on this smooth-but-for-edges image (measured: 3.2x
    // from 4 to 16, 3.0x from 16 to 64).
    EXPECT_LT(truth, previous / 2.5);
    previous = truth;
    // The estimate treats the samples as independent, so over stratified
    // samples it errs high, more so as strata shrink (measured 1.9x, 2.7x,
    // 4.0x): an upper bound within a factor 5.
    EXPECT_GE(estimate, truth);
    EXPECT_LT(estimate, truth * 5);
  }
}

}  // namespace
}  // namespace vermeer
