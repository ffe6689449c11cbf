// A render stopped after some units and continued from its checkpoint
// (in memory, and through the checkpoint file) ends with exactly the film
// of an uninterrupted render, for every sampling method; a region renders
// its pixels as the whole image does and leaves the rest empty.
#include "kernel_test_support.hpp"

#include <vermeer/kernel/error.hpp>
#include <vermeer/kernel/renderer.hpp>

#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <mutex>

namespace vermeer {
namespace {

namespace fs = std::filesystem;
using test::camera;
using test::plugins;
using test::point_light;
using test::rgb;
using test::sphere;

description::Scene scene() {
  description::Scene s;
  s.camera = camera({0, 1, -6}, {0, 0, 0});
  s.lights.push_back(point_light({4, 6, -4}, rgb(1, 1, 1)));
  s.objects.push_back(sphere({0, 0, 0}, 1, rgb(1, 0.6, 0.2)));
  s.objects.push_back(sphere({1.6, 0, 0.5}, 0.6, rgb(0.2, 0.4, 1)));
  s.objects[1].texture.edit().finish.reflection_min = s.objects[1].texture.edit().finish.reflection_max = Rgb{0.4};
  description::Object floor;
  floor.shape = test::call("plane", {test::param("normal", Vec3{0, 1, 0}), test::param("distance", -1.0)});
  floor.texture.edit().pigment.color = rgb(0.8, 0.8, 0.8);
  s.objects.push_back(floor);
  return s;
}

enum class Method { Centres, Method1, Method2, Stratified };

RenderOptions options(Method m) {
  RenderOptions o;
  o.width = 70;  // not a multiple of the tile or block size
  o.height = 45;
  o.threads = 2;
  o.tile_size = 8;
  o.antialias = m == Method::Method1 || m == Method::Method2;
  o.antialias_method = m == Method::Method2 ? 2 : 1;
  o.antialias_threshold = 0.1;
  o.samples_per_pixel = m == Method::Stratified ? 4 : 0;
  o.seed = 3;
  return o;
}

void expect_same_film(const Film& a, const Film& b) {
  ASSERT_EQ(a.width(), b.width());
  ASSERT_EQ(a.height(), b.height());
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) {
      const auto& p = a.accumulator(x, y);
      const auto& q = b.accumulator(x, y);
      ASSERT_EQ(p.sum, q.sum) << x << "," << y;
      ASSERT_EQ(p.sum_squares, q.sum_squares) << x << "," << y;
      ASSERT_EQ(p.alpha_sum, q.alpha_sum) << x << "," << y;
      ASSERT_EQ(p.count, q.count) << x << "," << y;
    }
}

/// Renders until `stop_after` units are done (the cancel flag is raised
/// from the progress callback), then returns the checkpoint.
RenderCheckpoint render_part(const KernelScene& k, RenderOptions o, int stop_after) {
  std::atomic<bool> cancel{false};
  std::atomic<int> calls{0};
  o.threads = 1;  // stop at a known unit
  o.cancel = &cancel;
  o.progress = [&](double) {
    if (++calls >= stop_after) cancel = true;
  };
  RenderCheckpoint checkpoint;
  RenderStatistics stats;
  k.render(o, stats, checkpoint);
  EXPECT_TRUE(stats.cancelled);
  return checkpoint;
}

class Resume : public ::testing::TestWithParam<Method> {};

TEST_P(Resume, AStoppedRenderContinuedEqualsAnUninterruptedOne) {
  const RenderOptions o = options(GetParam());
  const auto k = build_scene(scene(), plugins(), o);
  RenderStatistics stats;
  const Film whole = k->render(o, stats);
  EXPECT_FALSE(stats.cancelled);

  // Progress counts units (method 1: 6 blocks of 32; method 2 reports
  // its 54 corner-pass tiles first).
  const int stop_after = GetParam() == Method::Method1 ? 2 : GetParam() == Method::Method2 ? 54 + 7 : 7;
  RenderCheckpoint checkpoint = render_part(*k, o, stop_after);
  ASSERT_TRUE(checkpoint.resumable);
  EXPECT_GT(checkpoint.finished_count(), 0);
  EXPECT_LT(checkpoint.finished_count(), checkpoint.unit_count());

  // Through the file, as the command line does it.
  const fs::path file = fs::temp_directory_path() / ("vermeer-checkpoint-" + std::to_string(getpid()));
  write_checkpoint(checkpoint, 42, file);
  RenderCheckpoint restored = read_checkpoint(file, 42);
  fs::remove(file);
  EXPECT_EQ(restored.finished, checkpoint.finished);
  const int before = restored.finished_count();

  RenderStatistics rest;
  k->render(o, rest, restored);
  EXPECT_FALSE(rest.cancelled);
  EXPECT_TRUE(restored.complete());
  expect_same_film(whole, restored.film);
  // The continued render traced only what was missing (method 2 traces
  // every pixel corner again: they are not film samples; the finished
  // tiles here, at the top of the image, needed no more than those).
  if (GetParam() == Method::Method2) EXPECT_LE(rest.rays.camera, stats.rays.camera);
  else EXPECT_LT(rest.rays.camera, stats.rays.camera);
  EXPECT_GT(before, 0);
}

INSTANTIATE_TEST_SUITE_P(EveryMethod, Resume,
                         ::testing::Values(Method::Centres, Method::Method1, Method::Method2, Method::Stratified));

TEST(Checkpoint, ADamagedOrForeignFileIsRefused) {
  const RenderOptions o = options(Method::Centres);
  const auto k = build_scene(scene(), plugins(), o);
  const RenderCheckpoint checkpoint = render_part(*k, o, 3);
  const fs::path file = fs::temp_directory_path() / ("vermeer-checkpoint-bad-" + std::to_string(getpid()));
  write_checkpoint(checkpoint, 7, file);
  EXPECT_THROW(read_checkpoint(file, 8), KernelError);  // another scene or other settings
  const auto size = fs::file_size(file);
  fs::resize_file(file, size - 100);
  try {
    read_checkpoint(file, 7);
    FAIL() << "a truncated checkpoint was read";
  } catch (const KernelError& e) {
    EXPECT_NE(std::string(e.what()).find("damaged or truncated"), std::string::npos) << e.what();
  }
  fs::remove(file);
  EXPECT_THROW(read_checkpoint(file, 7), KernelError);  // missing
  // A checkpoint of another size is refused by the render.
  RenderOptions other = o;
  other.width = 71;
  RenderCheckpoint c = checkpoint;
  RenderStatistics stats;
  EXPECT_THROW(k->render(other, stats, c), KernelError);
}

// Units passed on one by one as they finish (how a cluster's ranks send
// their work to rank 0) rebuild the whole film, in any order of arrival.
TEST(Checkpoint, FinishedUnitsPassedOnAsTheyFinishRebuildTheFilm) {
  const RenderOptions base = options(Method::Method1);
  const auto k = build_scene(scene(), plugins(), base);
  RenderStatistics stats;
  const Film whole = k->render(base, stats);

  RenderOptions o = base;
  RenderCheckpoint rendering;
  std::mutex lock;
  std::vector<std::string> sent;
  o.unit_finished = [&](int unit) {
    std::string bytes = unit_bytes(rendering, unit);
    std::lock_guard guard(lock);
    sent.push_back(std::move(bytes));
  };
  k->render(o, stats, rendering);
  ASSERT_EQ(static_cast<int>(sent.size()), rendering.unit_count());

  RenderCheckpoint collected;  // takes its layout from the first unit
  for (size_t i = sent.size(); i-- > 0;) merge_unit_bytes(collected, sent[i], "a unit");
  EXPECT_TRUE(collected.complete());
  expect_same_film(whole, collected.film);

  EXPECT_THROW(merge_unit_bytes(collected, "not a unit", "junk"), KernelError);
  EXPECT_THROW(merge_unit_bytes(collected, sent[0].substr(0, sent[0].size() / 2), "half a unit"), KernelError);
  RenderCheckpoint other;
  other.film = Film(10, 10);
  other.unit_size = 32;
  other.units_x = other.units_y = 1;
  other.finished.assign(1, 0);
  EXPECT_THROW(merge_unit_bytes(other, sent[0], "a unit of another image"), KernelError);
}

class Region : public ::testing::TestWithParam<Method> {};

TEST_P(Region, RendersItsPixelsAsTheWholeImageDoesAndNothingElse) {
  RenderOptions o = options(GetParam());
  const auto k = build_scene(scene(), plugins(), o);
  RenderStatistics stats;
  const Film whole = k->render(o, stats);
  // Two strips that meet in the middle of a block make the whole image.
  const PixelRect top{3, 0, 61, 20}, bottom{3, 20, 61, 45};
  Film parts[2];
  for (int i = 0; i < 2; ++i) {
    o.region = i == 0 ? top : bottom;
    parts[i] = k->render(o, stats);
  }
  for (int y = 0; y < whole.height(); ++y)
    for (int x = 0; x < whole.width(); ++x) {
      const Film& part = top.contains(x, y) ? parts[0] : parts[1];
      if (top.contains(x, y) || bottom.contains(x, y)) {
        ASSERT_EQ(part.accumulator(x, y).sum, whole.accumulator(x, y).sum) << x << "," << y;
        ASSERT_EQ(part.sample_count(x, y), whole.sample_count(x, y)) << x << "," << y;
      }
      for (int i = 0; i < 2; ++i) {
        if (!(i == 0 ? top : bottom).contains(x, y)) {
          ASSERT_EQ(parts[i].sample_count(x, y), 0u) << x << "," << y;
        }
      }
    }
}

INSTANTIATE_TEST_SUITE_P(EveryMethod, Region,
                         ::testing::Values(Method::Centres, Method::Method1, Method::Method2, Method::Stratified));

}  // namespace
}  // namespace vermeer
