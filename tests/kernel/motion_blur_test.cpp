// Motion blur (a Vermeer extension): the motion path, its conservative
// bounds, and renders - a moving sphere is the average of the sphere
// standing at the sampled times; a static scene draws no time sample.
#include "kernel_test_support.hpp"

#include "motion.hpp"

#include <vermeer/kernel/error.hpp>
#include <vermeer/kernel/renderer.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace vermeer {
namespace {

using test::call;
using test::param;
using test::plugins;
using test::point_light;
using test::rgb;
using test::sphere;
using Kind = description::MotionStep::Kind;

description::Motion motion(std::vector<description::MotionStep> steps) {
  description::Motion m;
  m.steps = std::move(steps);
  m.where = SourceLocation{"test.pov", 5, 7};
  return m;
}

Vec3 apply(const Mat4& m, const Vec3& p) { return Vec3(m * Vec4(p, 1.0)); }

TEST(MotionPath, StartsStillAndEndsAtTheWrittenTransform) {
  // translate x, then rotate 90 about y: +x goes to -z (left-hand rule), so
  // the origin ends at <0, 0, -1>; half way it has turned 45 degrees.
  const auto path = MotionPath::compose(motion({{Kind::Translate, {1, 0, 0}}, {Kind::Rotate, {0, 90, 0}}}), Mat4(1.0), nullptr);
  const Vec3 p{0, 0, 0};
  EXPECT_NEAR(glm::length(apply(path->at(0.0), {0.3, -2, 5}) - Vec3(0.3, -2, 5)), 0.0, 1e-15);
  EXPECT_NEAR(glm::length(apply(path->at(1.0), p) - Vec3(0, 0, -1)), 0.0, 1e-15);
  const double h = std::sqrt(0.5) * 0.5;
  EXPECT_NEAR(glm::length(apply(path->at(0.5), p) - Vec3(h, 0, -h)), 0.0, 1e-15);
  for (double t : {0.0, 0.2, 0.77, 1.0}) {
    const Mat4 round_trip = path->inverse_at(t) * path->at(t);
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) EXPECT_NEAR(round_trip[c][r], c == r ? 1.0 : 0.0, 1e-14);
  }
}

TEST(MotionPath, TheMotionSitsBetweenTheTransformsAroundIt) {
  // Placed at parent * after * motion(t) * before: a spin written before
  // `translate 3x` turns the object about its own centre, not the origin.
  description::Motion m = motion({{Kind::Rotate, {0, 180, 0}}});
  m.after = Mat4(1.0);
  m.after[3] = Vec4(3, 0, 0, 1);
  const auto path = MotionPath::compose(m, Mat4(1.0), nullptr);
  EXPECT_NEAR(glm::length(apply(path->at(1.0), {3, 0, 0}) - Vec3(3, 0, 0)), 0.0, 1e-14) << "the centre stays";
  EXPECT_NEAR(glm::length(apply(path->at(1.0), {4, 0, 0}) - Vec3(2, 0, 0)), 0.0, 1e-14) << "a point turns about it";
  // An outer motion composes: the parent's translation is added.
  const auto outer = MotionPath::compose(motion({{Kind::Translate, {0, 1, 0}}}), Mat4(1.0), nullptr);
  const auto both = MotionPath::compose(m, Mat4(1.0), outer);
  EXPECT_NEAR(glm::length(apply(both->at(1.0), {4, 0, 0}) - Vec3(2, 1, 0)), 0.0, 1e-14);
}

TEST(MotionPath, SweptBoundsHoldEveryPointAtEveryTime) {
  // A box spun by 400 degrees while it moves and grows: every corner, at
  // ten thousand times, lies inside the bounds of the time step spans.
  const auto path = MotionPath::compose(motion({{Kind::Scale, {2, 0.5, 1}}, {Kind::Rotate, {30, 400, 0}},
                                                {Kind::Translate, {5, 0, -2}}}),
                                        Mat4(1.0), nullptr);
  const Bounds3 rest{Vec3{1, -1, 2}, Vec3{3, 1, 2.5}};
  const int n = path->time_steps();
  EXPECT_GE(n, 2 + 430 / 15);
  for (int k = 0; k + 1 < n; ++k) {
    const double t0 = static_cast<double>(k) / (n - 1), t1 = static_cast<double>(k + 1) / (n - 1);
    const Bounds3 b = path->swept_bounds(rest, t0, t1);
    for (int s = 0; s <= 400; ++s) {
      const double t = t0 + (t1 - t0) * s / 400.0;
      for (int c = 0; c < 8; ++c) {
        const Vec3 corner{(c & 1) ? rest.upper.x : rest.lower.x, (c & 2) ? rest.upper.y : rest.lower.y,
                          (c & 4) ? rest.upper.z : rest.lower.z};
        const Vec3 p = apply(path->at(t), corner);
        ASSERT_TRUE(glm::all(glm::lessThanEqual(b.lower, p)) && glm::all(glm::lessThanEqual(p, b.upper)))
            << "t " << t << " corner " << c;
      }
    }
    // Not absurdly loose: within the box's diagonal of the exact sweep.
    EXPECT_LT(glm::length(b.upper - b.lower), 40.0);
  }
  // A pure translation needs no more than the two ends.
  EXPECT_EQ(MotionPath::compose(motion({{Kind::Translate, {1, 2, 3}}}), Mat4(1.0), nullptr)->time_steps(), 2);
}

// ---------------------------------------------------------------- renders

constexpr int kWidth = 40, kHeight = 30;

description::Scene scene(const Vec3& centre, const description::Motion* m = nullptr) {
  description::Scene s;
  s.camera = test::camera({0, 0, -6}, {0, 0, 0});
  s.lights.push_back(point_light({3, 5, -6}, rgb(1, 1, 1)));
  s.background = rgb(0.1, 0.2, 0.3);
  description::Object ball = sphere(centre, 0.8, rgb(1, 0.6, 0.2));
  if (m) ball.motion = *m;
  s.objects.push_back(ball);
  description::Object back;
  back.shape = call("box", {param("corner1", Vec3{-4, -3, 2}), param("corner2", Vec3{4, 3, 2.5})});
  back.texture.edit().pigment.color = rgb(0.3, 0.8, 0.4);
  s.objects.push_back(back);
  return s;
}

struct Rendered {
  Film film{1, 1};
  RenderStatistics stats;
  EffectPlan plan;
};

Rendered render(const description::Scene& s, int spp, int threads = 0) {
  RenderOptions o;
  o.width = kWidth;
  o.height = kHeight;
  o.threads = threads;
  o.samples_per_pixel = spp;
  auto k = build_scene(s, plugins(), o);
  Rendered r;
  r.plan = k->plan();
  r.film = k->render(o, r.stats);
  return r;
}

TEST(MotionBlur, AMovingSphereIsTheAverageOfStillOnesAtTheSampledTimes) {
  const Vec3 start{-1.5, 0, 0}, travel{3, 0.5, 0};
  const description::Motion m = motion({{Kind::Translate, travel}});
  const Rendered moving = render(scene(start, &m), 64);
  EXPECT_TRUE(moving.plan.enabled(Effect::MotionBlur));
  // 64 times per pixel are one in each 64th of the shutter: the average of
  // the still sphere at the middles of those 64 spans.
  constexpr int kTimes = 64;
  std::vector<Rgb> average(kWidth * kHeight, Rgb{0});
  for (int i = 0; i < kTimes; ++i) {
    const Rendered still = render(scene(start + travel * ((i + 0.5) / kTimes)), 64);
    EXPECT_FALSE(still.plan.enabled(Effect::MotionBlur));
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x) average[y * kWidth + x] += still.film.mean(x, y) / double(kTimes);
  }
  const Rendered at_start = render(scene(start), 64);
  double sum = 0, largest = 0, blurred = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const Rgb d = glm::abs(moving.film.mean(x, y) - average[y * kWidth + x]);
      const double e = (d.x + d.y + d.z) / 3;
      sum += e;
      largest = std::max(largest, e);
      // Pixels that the motion changed: the streak.
      const Rgb c = glm::abs(moving.film.mean(x, y) - at_start.film.mean(x, y));
      if (c.x + c.y + c.z > 0.3) blurred += 1;
    }
  // Measured: mean 0.0012, largest 0.012 (the noise of 64 samples).
  EXPECT_LT(sum / (kWidth * kHeight), 0.0015);
  EXPECT_LT(largest, 0.02);
  EXPECT_GT(blurred, 150) << "the streak is there (measured 182 pixels)";
}

TEST(MotionBlur, AStaticSceneDrawsNoTimeSample) {
  const Rendered still = render(scene({0, 0, 0}), 4);
  EXPECT_FALSE(still.plan.enabled(Effect::MotionBlur));
  EXPECT_EQ(still.stats.rays.timed, 0u);
  EXPECT_GT(still.stats.rays.camera, 0u);
  const description::Motion m = motion({{Kind::Translate, {1, 0, 0}}});
  const Rendered moving = render(scene({0, 0, 0}, &m), 4);
  EXPECT_TRUE(moving.plan.enabled(Effect::MotionBlur));
  EXPECT_EQ(moving.stats.rays.timed, moving.stats.rays.camera);
  EXPECT_EQ(moving.stats.rays.camera, 4u * kWidth * kHeight);
}

TEST(MotionBlur, AShutterThatOpensAndClosesAtOnceShowsThatMoment) {
  const description::Motion m = motion({{Kind::Translate, {2, 0, 0}}});
  description::Scene s = scene({-1, 0, 0}, &m);
  s.camera.shutter_open = s.camera.shutter_close = 0.5;
  const Rendered r = render(s, 1);
  EXPECT_FALSE(r.plan.enabled(Effect::MotionBlur));
  EXPECT_EQ(r.stats.rays.timed, 0u);
  const Rendered still = render(scene({0, 0, 0}), 1);
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x)
      for (int k = 0; k < 3; ++k) ASSERT_NEAR(r.film.mean(x, y)[k], still.film.mean(x, y)[k], 1e-9) << x << "," << y;
}

TEST(MotionBlur, SameImageWhateverTheThreadCount) {
  const description::Motion m = motion({{Kind::Rotate, {0, 0, 120}}, {Kind::Translate, {0.5, 0, 0}}});
  const description::Scene s = scene({1, 0, 0}, &m);
  const Rendered a = render(s, 4, 1), b = render(s, 4, 2);
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) ASSERT_EQ(a.film.mean(x, y), b.film.mean(x, y)) << x << "," << y;
}

TEST(MotionBlur, WithFocalBlurEveryLensRayHasATime) {
  const description::Motion m = motion({{Kind::Translate, {1, 0, 0}}});
  description::Scene s = scene({0, 0, 0}, &m);
  s.camera.projection.parameters.push_back(param("aperture", 0.3));
  s.camera.projection.parameters.push_back(param("blur_samples", 7.0));
  const Rendered r = render(s, 0);
  EXPECT_TRUE(r.plan.enabled(Effect::DepthOfField));
  EXPECT_EQ(r.stats.rays.timed, r.stats.rays.lens);
  EXPECT_EQ(r.stats.rays.timed, r.stats.rays.camera);
}

TEST(MotionBlur, APartOfAnIntersectionCannotMoveOnItsOwn) {
  description::Scene s = scene({0, 0, 0});
  description::Object cut;
  cut.kind = description::ObjectKind::Intersection;
  cut.children.push_back(sphere({0, 0, 0}, 1, rgb(1, 1, 1)));
  cut.children.push_back(sphere({0.5, 0, 0}, 1, rgb(1, 1, 1)));
  cut.children[1].motion = motion({{Kind::Translate, {1, 0, 0}}});
  s.objects.push_back(cut);
  try {
    render(s, 1);
    FAIL() << "no error";
  } catch (const KernelError& e) {
    EXPECT_NE(std::string(e.what()).find("give the motion to the whole object"), std::string::npos) << e.what();
    EXPECT_EQ(e.where().line, 5);
  }
  // The whole intersection may move; so may the parts of a union.
  s.objects.back().children[1].motion = {};
  s.objects.back().motion = motion({{Kind::Translate, {1, 0, 0}}});
  EXPECT_EQ(render(s, 1).stats.rays.timed, static_cast<uint64_t>(kWidth * kHeight));
}

}  // namespace
}  // namespace vermeer
