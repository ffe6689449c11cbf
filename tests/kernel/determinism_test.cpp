// The film is bit-identical for any thread count and tile size
// (DESIGN-NOTES 5), antialiasing (jittered samples) included.
#include "kernel_test_support.hpp"

#include <vermeer/kernel/renderer.hpp>

#include <gtest/gtest.h>

namespace vermeer {
namespace {

using test::camera;
using test::plugins;
using test::point_light;
using test::rgb;
using test::sphere;

description::Scene scene() {
  description::Scene s;
  s.camera = camera({0, 1, -6}, {0, 0, 0});
  s.lights.push_back(point_light({4, 6, -4}, rgb(1, 1, 1)));
  s.objects.push_back(sphere({0, 0, 0}, 1, Color5{1, 0.6, 0.2, 0.3, 0.1}));
  s.objects.push_back(sphere({1.6, 0, 0.5}, 0.6, rgb(0.2, 0.4, 1)));
  s.objects[1].texture.edit().finish.reflection_min = s.objects[1].texture.edit().finish.reflection_max = Rgb{0.4};
  s.objects[1].texture.edit().finish.phong = 0.8;
  description::Object floor;
  floor.shape = test::call("plane", {test::param("normal", Vec3{0, 1, 0}), test::param("distance", -1.0)});
  floor.texture.edit().pigment.color = rgb(0.8, 0.8, 0.8);
  s.objects.push_back(floor);
  return s;
}

Film render(int threads, int tile) {
  RenderOptions o;
  o.width = 48;
  o.height = 36;
  o.threads = threads;
  o.tile_size = tile;
  o.antialias = true;
  o.antialias_threshold = 0.1;
  o.seed = 5;
  auto k = build_scene(scene(), plugins(), o);
  RenderStatistics stats;
  return k->render(o, stats);
}

TEST(Determinism, OneAndTwoThreadsGiveIdenticalFilms) {
  const Film a = render(1, 16);
  const Film b = render(2, 16);
  const Film c = render(2, 5);
  int supersampled = 0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) {
      ASSERT_EQ(a.mean(x, y), b.mean(x, y)) << x << "," << y;
      ASSERT_EQ(a.mean(x, y), c.mean(x, y)) << x << "," << y;
      ASSERT_EQ(a.sample_count(x, y), b.sample_count(x, y));
      supersampled += a.sample_count(x, y) > 1;
    }
  // The scene has edges: antialiasing did supersample some pixels.
  EXPECT_GT(supersampled, 0);
}

}  // namespace
}  // namespace vermeer
