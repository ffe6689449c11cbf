// The perspective camera's rays for known image-plane positions.
#include "kernel_test_support.hpp"

#include <vermeer/kernel/error.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace vermeer {
namespace {

using test::call;
using test::param;
using test::plugins;

Ray ray_at(const Camera& cam, double u, double v) {
  CameraSample s;
  s.film = Vec2{u, v};
  Ray r;
  EXPECT_TRUE(cam.generate_ray(s, r));
  return r;
}

void expect_dir(const Vec3& got, const Vec3& want) {
  const Vec3 w = glm::normalize(want);
  EXPECT_NEAR(got.x, w.x, 1e-12);
  EXPECT_NEAR(got.y, w.y, 1e-12);
  EXPECT_NEAR(got.z, w.z, 1e-12);
}

TEST(Perspective, DefaultCamera) {
  auto cam = plugins().create_camera(call("perspective", {}));
  const Ray c = ray_at(*cam, 0.5, 0.5);
  EXPECT_EQ(c.origin, Vec3{0});
  expect_dir(c.direction, {0, 0, 1});
  // Top-left corner of the image: direction - right/2 + up/2.
  expect_dir(ray_at(*cam, 0, 0).direction, {-0.665, 0.5, 1});
  expect_dir(ray_at(*cam, 1, 1).direction, {0.665, -0.5, 1});
}

TEST(Perspective, LookAtKeepsLengthsAndSky) {
  auto cam = plugins().create_camera(
      call("perspective", {param("location", Vec3{0, 0, -5}), param("look_at", Vec3{5, 0, -5})}));
  // Looking along +x: right = sky x direction = y x x = -z, scaled 1.33.
  const Ray c = ray_at(*cam, 0.5, 0.5);
  EXPECT_EQ(c.origin, (Vec3{0, 0, -5}));
  expect_dir(c.direction, {1, 0, 0});
  expect_dir(ray_at(*cam, 1, 0.5).direction, {1, 0, -0.665});
  expect_dir(ray_at(*cam, 0.5, 0).direction, {1, 0.5, 0});
}

TEST(Perspective, AngleSetsTheHorizontalFieldOfView) {
  auto cam = plugins().create_camera(call("perspective", {param("angle", 90.0), param("look_at", Vec3{0, 0, 1})}));
  // 90 degrees: the right edge's ray is at 45 degrees from the axis.
  const Ray r = ray_at(*cam, 1, 0.5);
  EXPECT_NEAR(std::atan2(r.direction.x, r.direction.z), kPi / 4, 1e-12);
  // direction length = 1.33 / (2 tan 45) = 0.665; the top edge is at up/2 = 0.5.
  const Ray t = ray_at(*cam, 0.5, 0);
  EXPECT_NEAR(t.direction.y / t.direction.z, 0.5 / 0.665, 1e-12);
}

TEST(Perspective, LeftHandedRightIsNegatedByLookAt) {
  // right <-1.33,0,0> (a right-handed setup): look_at keeps that flip.
  auto cam = plugins().create_camera(call(
      "perspective", {param("right", Vec3{-1.33, 0, 0}), param("look_at", Vec3{0, 0, 1})}));
  expect_dir(ray_at(*cam, 1, 0.5).direction, {-0.665, 0, 1});
}

TEST(Perspective, RejectsBadValues) {
  EXPECT_THROW(plugins().create_camera(call("perspective", {param("angle", 180.0)})), KernelError);
  EXPECT_THROW(plugins().create_camera(call("perspective", {param("look_at", Vec3{0, 0, 0})})), KernelError);
}

}  // namespace
}  // namespace vermeer
