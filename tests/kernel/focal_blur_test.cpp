// Focal blur: the thin lens of the perspective camera, its stratified lens
// samples and POV-Ray's adaptive stopping (documentation "Focal Blur").
#include "kernel_test_support.hpp"

#include "lens_sampler.hpp"

#include <vermeer/kernel/error.hpp>
#include <vermeer/kernel/renderer.hpp>

#include <gtest/gtest.h>

#include <set>

namespace vermeer {
namespace {

using test::call;
using test::param;
using test::plugins;
using test::point_light;
using test::rgb;
using test::sphere;

TEST(LensSequence, EveryPowerOfTwoPrefixHasOnePointPerStratum) {
  // Any digital shift keeps the (0,2)-sequence property.
  for (uint32_t shift : {0u, 0x9e3779b9u, 0x12345678u}) {
    for (int k = 0; k <= 8; ++k) {
      const uint32_t n = 1u << k;
      // Every elementary interval shape 2^a x 2^(k-a) of the first 2^k points.
      for (int a = 0; a <= k; ++a) {
        const uint32_t cols = 1u << a, rows = 1u << (k - a);
        std::set<uint32_t> cells;
        for (uint32_t i = 0; i < n; ++i) {
          const Vec2 p = sobol_2d(i, shift, shift * 3u + 1u);
          ASSERT_GE(p.x, 0.0);
          ASSERT_LT(p.x, 1.0);
          cells.insert(static_cast<uint32_t>(p.y * rows) * cols + static_cast<uint32_t>(p.x * cols));
        }
        EXPECT_EQ(cells.size(), n) << "2^" << k << " points, " << cols << " x " << rows << " strata";
      }
    }
  }
}

TEST(FocalBlurSchedule, BatchesFollowPovRaysLensGrids) {
  EXPECT_EQ(FocalBlurSchedule(LensSampling{0, 4}).batch(0), 4);
  EXPECT_EQ(FocalBlurSchedule(LensSampling{0, 7}).batch(0), 7);
  EXPECT_EQ(FocalBlurSchedule(LensSampling{0, 7}).batch(1), 4);
  const FocalBlurSchedule big(LensSampling{0, 40});
  const int want[] = {7, 6, 6, 4, 4, 4, 4, 2, 4, 4};
  for (int level = 0; level < 10; ++level) EXPECT_EQ(big.batch(level), want[level]) << level;
}

TEST(FocalBlurSchedule, StopsOnLowVarianceAndNotBeforeTheMinimum) {
  const FocalBlurSchedule s(LensSampling{10, 40, 0.9, 1e-4});
  const std::array<double, 4> flat{7 * 0.5, 7 * 0.5, 7 * 0.5, 0}, flat_sq{7 * 0.25, 7 * 0.25, 7 * 0.25, 0};
  EXPECT_FALSE(s.good_enough(7, flat, flat_sq)) << "below the minimum of 10";
  const std::array<double, 4> flat13{13 * 0.5, 13 * 0.5, 13 * 0.5, 0}, flat13_sq{13 * 0.25, 13 * 0.25, 13 * 0.25, 0};
  EXPECT_TRUE(s.good_enough(13, flat13, flat13_sq));
  // Half the samples 0, half 1: variance of the mean 0.25 / n, far above 1e-4.
  const std::array<double, 4> split{6, 6, 6, 0}, split_sq{6, 6, 6, 0};
  EXPECT_FALSE(s.good_enough(12, split, split_sq));
}

description::Scene scene(std::vector<Parameter> lens) {
  description::Scene s;
  std::vector<Parameter> ps{param("location", Vec3{0, 0, -5}), param("look_at", Vec3{0, 0, 0})};
  for (auto& p : lens) ps.push_back(std::move(p));
  s.camera.projection = call("perspective", std::move(ps));
  s.lights.push_back(point_light({4, 6, -4}, rgb(1, 1, 1)));
  s.objects.push_back(sphere({0, 0, 0}, 1, rgb(1, 0.5, 0.2)));
  s.objects.push_back(sphere({1.5, 0.5, 4}, 1, rgb(0.2, 0.5, 1)));
  return s;
}

struct Rendered {
  Film film;
  RenderStatistics stats;
  bool planned = false;
};

Rendered render(const description::Scene& s, int threads = 0) {
  RenderOptions o;
  o.width = 40;
  o.height = 30;
  o.threads = threads;
  auto k = build_scene(s, plugins(), o);
  Rendered r;
  r.planned = k->plan().enabled(Effect::DepthOfField);
  r.film = k->render(o, r.stats);
  return r;
}

TEST(FocalBlur, ZeroApertureDrawsNoLensSamples) {
  const Rendered pinhole = render(scene({}));
  // Every focal blur setting given, as a scene switching blur off by its aperture would.
  const Rendered zero = render(scene({param("aperture", 0.0), param("blur_samples", 4.0), param("blur_samples_2", 20.0),
                                      param("focal_point", Vec3{0, 0, 1}), param("confidence", 0.5),
                                      param("variance", 0.01)}));
  EXPECT_FALSE(zero.planned);
  EXPECT_EQ(zero.stats.rays.lens, 0u);
  EXPECT_EQ(zero.stats.rays.camera, 40u * 30u);
  EXPECT_EQ(zero.stats.rays.camera, pinhole.stats.rays.camera);
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 40; ++x) ASSERT_EQ(zero.film.mean(x, y), pinhole.film.mean(x, y));
  // An aperture without blur samples is no focal blur either (POV-Ray's useFocalBlur).
  EXPECT_EQ(render(scene({param("aperture", 0.5)})).stats.rays.lens, 0u);
}

TEST(FocalBlur, EveryLensSampleIsACountedCameraRay) {
  const Rendered r = render(scene({param("aperture", 0.4), param("blur_samples", 4.0), param("blur_samples_2", 20.0)}));
  EXPECT_TRUE(r.planned);
  EXPECT_EQ(r.stats.rays.lens, r.stats.rays.camera);
  // At least one batch of 7 (the 19-sample grid's first) per pixel, at most 20.
  EXPECT_GE(r.stats.rays.lens, 7u * 40u * 30u);
  EXPECT_LE(r.stats.rays.lens, 20u * 40u * 30u);
  EXPECT_GT(r.stats.rays.lens, 7u * 40u * 30u) << "the blurred edges needed more than the first batch";
}

TEST(FocalBlur, AFlatImageStopsAfterTheFirstBatch) {
  // Only background: zero variance, so every pixel stops at the first test.
  description::Scene s = scene({param("aperture", 0.4), param("blur_samples", 4.0), param("blur_samples_2", 20.0)});
  s.objects.clear();
  EXPECT_EQ(render(s).stats.rays.lens, 7u * 40u * 30u);
  // With a minimum above the first batch, the test waits for it (7 + 6).
  description::Scene m = scene({param("aperture", 0.4), param("blur_samples", 10.0), param("blur_samples_2", 20.0)});
  m.objects.clear();
  EXPECT_EQ(render(m).stats.rays.lens, 13u * 40u * 30u);
}

TEST(FocalBlur, ThePointInFocusStaysSharp) {
  // Focused on the near sphere: its centre pixel keeps the pinhole colour;
  // the far sphere's edge blurs.
  const Rendered pinhole = render(scene({}));
  const Rendered focused = render(scene({param("aperture", 0.6), param("blur_samples", 37.0),
                                         param("focal_point", Vec3{0, 0, -1}), param("variance", 0.0)}));
  const Rgb a = pinhole.film.mean(20, 15), b = focused.film.mean(20, 15);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(a[k], b[k], 0.02) << k;
  double changed = 0;
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 40; ++x) changed += glm::length(pinhole.film.mean(x, y) - focused.film.mean(x, y));
  EXPECT_GT(changed, 1.0) << "the far sphere is out of focus";
}

TEST(FocalBlur, SameImageWhateverTheThreadCount) {
  const description::Scene s = scene({param("aperture", 0.5), param("blur_samples", 4.0), param("blur_samples_2", 37.0)});
  const Rendered a = render(s, 1), b = render(s, 2);
  EXPECT_EQ(a.stats.rays.lens, b.stats.rays.lens);
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 40; ++x) ASSERT_EQ(a.film.mean(x, y), b.film.mean(x, y)) << x << "," << y;
}

TEST(FocalBlur, BadSettingsAreErrors) {
  EXPECT_THROW(render(scene({param("aperture", 0.5), param("blur_samples", 9.0), param("blur_samples_2", 4.0)})),
               KernelError);
  EXPECT_THROW(render(scene({param("aperture", 0.5), param("blur_samples", 9.0), param("confidence", 1.5)})),
               KernelError);
  EXPECT_THROW(render(scene({param("aperture", 0.5), param("blur_samples", -2.0)})), KernelError);
}

}  // namespace
}  // namespace vermeer
