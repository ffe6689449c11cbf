// The camera's normal ("Camera Ray Perturbation") into the description.
#include "test_support.hpp"

namespace vermeer::lang::test {
namespace {

TEST(CameraNormalScene, ThePatternIsKeptAndTheCamerasTransformsLeaveIt) {
  auto plain = scene("camera { location -5*z look_at 0 }");
  EXPECT_FALSE(plain.camera.normal.present());
  auto s = scene("camera { location -5*z look_at 0 normal { bumps 0.3 scale 0.1 } rotate <0, 30, 0> translate x }");
  ASSERT_TRUE(s.camera.normal.present());
  EXPECT_DOUBLE_EQ(s.camera.normal.amount, 0.3);
  const Mat4& m = s.camera.normal.pattern.transform;
  EXPECT_DOUBLE_EQ(m[0][0], 0.1);
  EXPECT_DOUBLE_EQ(m[3][0], 0.0) << "the camera's translate does not move the pattern";
  EXPECT_DOUBLE_EQ(m[0][2], 0.0) << "nor does its rotate";
  EXPECT_NE(s.camera.transform, Mat4(1.0));
}

}  // namespace
}  // namespace vermeer::lang::test
