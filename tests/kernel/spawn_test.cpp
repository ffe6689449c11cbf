#include "spawn.hpp"
#include "transform.hpp"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

namespace vermeer {
namespace {

TEST(OffsetRayOrigin, MovesOutOfTheErrorBoxOnTheLeavingSide) {
  const Vec3 p{1, 2, 3}, err{1e-10, 2e-10, 3e-10}, n{0, 0, 1};
  const Vec3 out = offset_ray_origin(p, err, n, Vec3{0.3, 0, 1});
  EXPECT_GT(out.z - p.z, err.z);
  EXPECT_EQ(out.x, p.x);
  const Vec3 in = offset_ray_origin(p, err, n, Vec3{0, 0, -1});
  EXPECT_GT(p.z - in.z, err.z);
}

TEST(OffsetRayOrigin, ZeroErrorLeavesAnExactPointAlone) {
  const Vec3 p{1, 1, 1};
  const Vec3 out = offset_ray_origin(p, Vec3{0}, Vec3{1, 0, 0}, Vec3{1, 0, 0});
  EXPECT_EQ(out.x, p.x);  // no offset along a zero error: the point is exact
}

TEST(Transform, ErrorBoundCoversTheRoundingOfTheTransform) {
  const Mat4 m = glm::translate(Mat4(1.0), Vec3{1e6, -3e5, 7}) * glm::scale(Mat4(1.0), Vec3{3, 0.5, 2e3});
  const Transform t(m);
  const Vec3 p{0.1234567, -8.7654321, 3.3};
  const Vec3 w = t.point_to_world(p);
  const Vec3 e = t.error_to_world(p, Vec3{0});
  // Exact result computed in long double.
  const long double ex = 1e6L + 3.0L * 0.1234567L, ey = -3e5L + 0.5L * -8.7654321L, ez = 7.0L + 2e3L * 3.3L;
  EXPECT_LE(std::abs(static_cast<long double>(w.x) - ex), e.x);
  EXPECT_LE(std::abs(static_cast<long double>(w.y) - ey), e.y);
  EXPECT_LE(std::abs(static_cast<long double>(w.z) - ez), e.z);
  EXPECT_GT(e.x, 0);
}

TEST(Transform, InverseAndNormalMatrix) {
  const Mat4 m = glm::scale(Mat4(1.0), Vec3{2, 1, 1});
  const Transform t(m);
  EXPECT_FALSE(t.identity());
  EXPECT_EQ(t.point_to_object(t.point_to_world(Vec3{1, 2, 3})), (Vec3{1, 2, 3}));
  // The normal of the plane x + y = c scaled by 2 in x: (1/2, 1, 0).
  const Vec3 n = t.normal_to_world(Vec3{1, 1, 0});
  EXPECT_DOUBLE_EQ(n.x, 0.5);
  EXPECT_DOUBLE_EQ(n.y, 1.0);
  EXPECT_TRUE(Transform().identity());
}

}  // namespace
}  // namespace vermeer
