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

TEST(CameraProjections, SphericalSecondAngleIsTheVerticalField) {
  // angle 360, 90: a quarter of the height up is 22.5 degrees, not 45.
  auto cam = camera("spherical", {param("angle", 360.0), param("angle_2", 90.0)});
  expect_direction(*cam, 0.5, 0.25, Vec3{0, std::sin(22.5 * kDeg), std::cos(22.5 * kDeg)});
  expect_direction(*cam, 0.75, 0.5, Vec3{-1, 0, 0});  // the horizontal angle is unchanged
  EXPECT_THROW(camera("spherical", {param("angle_2", -1.0)}), KernelError);
}

TEST(CameraProjections, CylinderOneTurnsAboutUpAcrossTheWidth) {
  auto cam = camera("cylinder", {param("type", 1.0), param("angle", 180.0), param("up", Vec3{0, 2, 0})});
  expect_direction(*cam, 1.0, 0.5, Vec3{1, 0, 0});  // half of 180 degrees to the right
  expect_direction(*cam, 0.75, 0.5, Vec3{std::sin(45 * kDeg), 0, std::cos(45 * kDeg)});
  // Vertically linear: a quarter up is y0 = 0.25 times |up| = 0.5.
  expect_direction(*cam, 0.5, 0.25, Vec3{0, 0.5, 1});
}

TEST(CameraProjections, CylinderTwoTurnsAboutRightUpTheHeight) {
  auto cam = camera("cylinder", {param("type", 2.0), param("angle", 180.0), param("right", Vec3{2, 0, 0})});
  expect_direction(*cam, 0.5, 0.0, Vec3{0, 1, 0});  // the top edge: 90 degrees up
  expect_direction(*cam, 0.75, 0.5, Vec3{0.5, 0, 1});  // linear across: 0.25 times |right| = 0.5
}

TEST(CameraProjections, CylinderThreeAndFourAreParallelAlongTheirAxis) {
  Ray a, b;
  auto three = camera("cylinder", {param("type", 3.0), param("location", Vec3{0, 1, 0})});
  ASSERT_TRUE(ray_at(*three, 0.5, 0.0, a));
  ASSERT_TRUE(ray_at(*three, 0.5, 1.0, b));
  EXPECT_EQ(a.direction, b.direction);
  EXPECT_NEAR(a.origin.y - b.origin.y, 1.0, 1e-12) << "the origin moves by |up| over the height";
  expect_direction(*three, 0.75, 0.2, Vec3{std::sin(22.5 * kDeg), 0, std::cos(22.5 * kDeg)});
  auto four = camera("cylinder", {param("type", 4.0)});
  ASSERT_TRUE(ray_at(*four, 0.0, 0.5, a));
  ASSERT_TRUE(ray_at(*four, 1.0, 0.5, b));
  EXPECT_EQ(a.direction, b.direction);
  EXPECT_NEAR(b.origin.x - a.origin.x, 1.33, 1e-12) << "the origin moves by |right| over the width";
}

TEST(CameraProjections, CylinderRefusesTypesOtherThanOneToFour) {
  EXPECT_THROW(camera("cylinder", {param("type", 5.0)}), KernelError);
  EXPECT_THROW(camera("cylinder", {param("type", 0.0)}), KernelError);
}

TEST(CameraProjections, FourCornerRectangleEqualsThePerspectiveCamera) {
  // A perspective camera off the axes, and the rectangle its image plane is.
  const Vec3 location{1, 2, -3}, direction{0.3, -0.2, 1.5}, right{1.6, 0, -0.32}, up{0.05, 1.2, 0.0};
  auto persp = camera("perspective", {param("location", location), param("direction", direction),
                                      param("right", right), param("up", up)});
  const Vec3 centre = location + direction;
  auto corners = camera("four_corner", {param("location", location),
                                        param("lower_left", centre - 0.5 * right - 0.5 * up),
                                        param("lower_right", centre + 0.5 * right - 0.5 * up),
                                        param("upper_left", centre - 0.5 * right + 0.5 * up),
                                        param("upper_right", centre + 0.5 * right + 0.5 * up)});
  for (double u : {0.0, 0.13, 0.5, 0.77, 1.0})
    for (double v : {0.0, 0.31, 0.5, 0.9, 1.0}) {
      Ray a, b;
      ASSERT_TRUE(ray_at(*persp, u, v, a));
      ASSERT_TRUE(ray_at(*corners, u, v, b));
      for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(a.origin[k], b.origin[k], 1e-12);
        EXPECT_NEAR(a.direction[k], b.direction[k], 1e-12) << u << ", " << v;
      }
    }
}

TEST(CameraProjections, FourCornerInterpolatesAKeystone) {
  // A trapezoid: the top edge half as wide as the bottom.
  auto cam = camera("four_corner", {param("lower_left", Vec3{-1, -1, 1}), param("lower_right", Vec3{1, -1, 1}),
                                    param("upper_left", Vec3{-0.5, 1, 1}), param("upper_right", Vec3{0.5, 1, 1})});
  expect_direction(*cam, 1.0, 0.0, Vec3{0.5, 1, 1});
  expect_direction(*cam, 1.0, 1.0, Vec3{1, -1, 1});
  expect_direction(*cam, 1.0, 0.5, Vec3{0.75, 0, 1});  // halfway down the slanted right edge
}

}  // namespace
}  // namespace vermeer
