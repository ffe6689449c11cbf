// Each POV-Ray projection maps known film positions to known directions
// (POV-Ray 3.7 documentation, "Camera"; the formulas of its CreateCameraRay).

#include "kernel_test_support.hpp"

#include <vermeer/kernel/error.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace vermeer {
namespace {

using test::call;
using test::param;
using test::plugins;

constexpr double kDeg = kPi / 180.0;

bool ray_at(const Camera& cam, double u, double v, Ray& r) {
  CameraSample s;
  s.film = Vec2{u, v};
  return cam.generate_ray(s, r);
}

void expect_direction(const Camera& cam, double u, double v, const Vec3& want) {
  Ray r;
  ASSERT_TRUE(cam.generate_ray(CameraSample{Vec2{u, v}, Vec2{0.5}, 0.0}, r)) << u << ", " << v;
  const Vec3 w = glm::normalize(want);
  EXPECT_NEAR(r.direction.x, w.x, 1e-12) << u << ", " << v;
  EXPECT_NEAR(r.direction.y, w.y, 1e-12) << u << ", " << v;
  EXPECT_NEAR(r.direction.z, w.z, 1e-12) << u << ", " << v;
}

auto camera(const std::string& type, std::vector<Parameter> p = {}) { return plugins().create_camera(call(type, std::move(p))); }

TEST(CameraProjections, EveryProjectionLooksAlongDirectionAtTheCentre) {
  // (Omnimax's axis is not at the image centre: see its own test.)
  for (const char* type : {"perspective", "orthographic", "fisheye", "ultra_wide_angle", "spherical"}) {
    SCOPED_TRACE(type);
    expect_direction(*camera(type), 0.5, 0.5, Vec3{0, 0, 1});
  }
}

TEST(CameraProjections, OrthographicRaysAreParallelFromTheImagePlane) {
  auto cam = camera("orthographic", {param("location", Vec3{1, 2, 3}), param("right", Vec3{4, 0, 0}), param("up", Vec3{0, 3, 0})});
  Ray a, b;
  ASSERT_TRUE(ray_at(*cam, 0.0, 0.0, a));
  ASSERT_TRUE(ray_at(*cam, 1.0, 1.0, b));
  EXPECT_EQ(a.direction, b.direction);
  EXPECT_NEAR(a.origin.x, 1 - 2, 1e-12);  // left edge: location - right/2
  EXPECT_NEAR(a.origin.y, 2 + 1.5, 1e-12);  // top edge: location + up/2
  EXPECT_NEAR(b.origin.x, 1 + 2, 1e-12);
  EXPECT_NEAR(b.origin.y, 2 - 1.5, 1e-12);
}

TEST(CameraProjections, OrthographicWithoutUpOrRightCoversTheLookAtDistance) {
  // POV-Ray scales right and up by |look_at - location| / |direction|.
  auto cam = camera("orthographic", {param("location", Vec3{0, 0, -10}), param("look_at", Vec3{0, 0, 0})});
  Ray left;
  ASSERT_TRUE(ray_at(*cam, 0.0, 0.5, left));
  EXPECT_NEAR(left.origin.x, -0.5 * 1.33 * 10, 1e-9);
}

TEST(CameraProjections, FisheyeAngleIsTheFullAngleAcrossItsCircle) {
  auto cam = camera("fisheye", {param("angle", 180.0), param("right", Vec3{1, 0, 0})});
  // The right edge of the circle (u = 1 with |right| = 1) looks 90 degrees off axis.
  expect_direction(*cam, 1.0, 0.5, Vec3{1, 0, 0});
  // Halfway out: 45 degrees.
  expect_direction(*cam, 0.75, 0.5, Vec3{std::sin(45 * kDeg), 0, std::cos(45 * kDeg)});
  Ray r;
  EXPECT_FALSE(ray_at(*cam, 0.0, 0.0, r)) << "a corner lies outside the circle";
}

TEST(CameraProjections, UltraWideAngleIsLinearInAngle) {
  auto cam = camera("ultra_wide_angle", {param("angle", 180.0)});
  // u = 1: x0 = 0.5 * 180 degrees = 90 degrees to the right.
  expect_direction(*cam, 1.0, 0.5, Vec3{1, 0, 0});
  expect_direction(*cam, 0.75, 0.5, Vec3{std::sin(45 * kDeg), 0, std::cos(45 * kDeg)});
}

TEST(CameraProjections, PanoramicSpansHalfATurnAcrossTheWidth) {
  auto cam = camera("panoramic");
  expect_direction(*cam, 0.0, 0.5, Vec3{-1.33, 0, 0});  // left edge: along -right
  expect_direction(*cam, 1.0, 0.5, Vec3{1.33, 0, 0});
  expect_direction(*cam, 0.5, 0.25, Vec3{0, 1, 1});  // a quarter up: 45 degrees
}

TEST(CameraProjections, SphericalMapsLongitudeAndLatitude) {
  auto cam = camera("spherical", {param("angle", 360.0)});
  // 90 degrees round, to -right: POV-Ray's rotation sense (the reference
  // scene camera_spherical matches POV-Ray's image pixel for pixel).
  expect_direction(*cam, 0.75, 0.5, Vec3{-1, 0, 0});
  expect_direction(*cam, 0.0, 0.5, Vec3{0, 0, -1});   // behind
  expect_direction(*cam, 0.5, 0.25, Vec3{0, 1, 1});   // 45 degrees up (vertical angle 180)
}

TEST(CameraProjections, OmnimaxAxisSitsBelowTheCentreOfAWideFrame) {
  // A 4:3 frame is cropped from the 1.283458 omnimax frame, whose axis
  // lies (1.283458 - 1) / 2 of the height below the image centre.
  expect_direction(*camera("omnimax"), 0.5, 0.5 + (1.283458 - 1) / 2, Vec3{0, 0, 1});
}

TEST(CameraProjections, OmnimaxSeesNoLowerThan45DegreesBelowItsAxis) {
  auto cam = camera("omnimax", {param("right", Vec3{1, 0, 0})});  // square frame: axis at the centre
  Ray r;
  EXPECT_FALSE(ray_at(*cam, 0.5, 0.995, r)) << "near the bottom of the circle: 90 degrees below the axis";
  EXPECT_TRUE(ray_at(*cam, 0.5, 0.3, r));
  EXPECT_TRUE(ray_at(*cam, 0.5, 0.6, r)) << "a little below the axis";
}

}  // namespace
}  // namespace vermeer
