// The polygon plugin (POV-Ray 3.7 "Polygon"): sub-polygons closed by
// repeating their first point, holes by the even-odd rule, a tilted plane,
// misses, a ray in the plane, no inside, and bad point sets.
#include "kernel_test_support.hpp"

#include <vermeer/kernel/error.hpp>

#include <gtest/gtest.h>

namespace vermeer {
namespace {

using test::call;
using test::param;
using test::plugins;

PluginObject<Primitive> polygon(const VectorList& points) {
  return plugins().create_primitive(
      call("polygon", {param("count", static_cast<double>(points.size())), param("points", points)}));
}

TEST(Polygon, SquareWithAHoleByEvenOdd) {
  auto p = polygon({Vec3{-1, -1, 0}, Vec3{1, -1, 0}, Vec3{1, 1, 0}, Vec3{-1, 1, 0}, Vec3{-1, -1, 0},
                    Vec3{-0.5, -0.5, 0}, Vec3{0.5, -0.5, 0}, Vec3{0.5, 0.5, 0}, Vec3{-0.5, 0.5, 0}, Vec3{-0.5, -0.5, 0}});
  SurfaceHit h;
  ASSERT_TRUE(p->intersect(Ray{Vec3{0.75, 0, -2}, Vec3{0, 0, 1}}, 0, kInfinity, h));
  EXPECT_DOUBLE_EQ(h.t, 2.0);
  EXPECT_NEAR(std::abs(glm::normalize(h.normal).z), 1.0, 1e-15);
  EXPECT_FALSE(p->intersect(Ray{Vec3{0, 0, -2}, Vec3{0, 0, 1}}, 0, kInfinity, h));    // the hole
  EXPECT_FALSE(p->intersect(Ray{Vec3{1.5, 0, -2}, Vec3{0, 0, 1}}, 0, kInfinity, h));  // outside
  EXPECT_FALSE(p->intersect(Ray{Vec3{0.75, 0, -2}, Vec3{0, 0, -1}}, 0, kInfinity, h)); // behind
  EXPECT_FALSE(p->intersect(Ray{Vec3{-3, 0.75, 0}, Vec3{1, 0, 0}}, 0, kInfinity, h));  // in the plane
  EXPECT_TRUE(p->occluded(Ray{Vec3{0.75, 0, 2}, Vec3{0, 0, -1}}, 0, kInfinity));
  EXPECT_FALSE(p->inside(Vec3{0.75, 0, 0}));
}

TEST(Polygon, TiltedTriangleUnclosedIsClosed) {
  // In the plane x + y + z = 1, not closed (POV-Ray closes it with a warning).
  auto p = polygon({Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}});
  SurfaceHit h;
  const Vec3 dir = glm::normalize(Vec3{-1, -1, -1});
  ASSERT_TRUE(p->intersect(Ray{Vec3{2, 2, 2}, dir}, 0, kInfinity, h));
  EXPECT_NEAR(h.t, (6 - 1) / std::sqrt(3.0), 1e-14);
  const Vec3 n = glm::normalize(h.normal);
  EXPECT_NEAR(std::abs(glm::dot(n, Vec3{1, 1, 1})) / std::sqrt(3.0), 1.0, 1e-14);
  EXPECT_NEAR(h.point.x + h.point.y + h.point.z, 1.0, 1e-15);
  // Beyond the edge from (1,0,0) to (0,1,0): a miss.
  EXPECT_FALSE(p->intersect(Ray{Vec3{0.6, 0.6, 5}, Vec3{0, 0, -1}}, 0, kInfinity, h));
  // A spawned ray from the hit, beyond its error, does not find the polygon again.
  EXPECT_FALSE(p->intersect(Ray{h.point + glm::dot(h.point_error, glm::abs(n)) * 2.0 * n * glm::sign(glm::dot(n, -dir)),
                                -dir},
                            0, kInfinity, h));
}

TEST(Polygon, BadPointsAreErrors) {
  EXPECT_THROW(polygon({Vec3{0}, Vec3{1, 0, 0}}), KernelError);
  EXPECT_THROW(polygon({Vec3{0}, Vec3{1, 0, 0}, Vec3{2, 0, 0}, Vec3{0}}), KernelError);             // collinear
  EXPECT_THROW(polygon({Vec3{0}, Vec3{1, 0, 0}, Vec3{1, 1, 0}, Vec3{0, 1, 0.5}, Vec3{0}}), KernelError);  // not planar
  EXPECT_THROW(plugins().create_primitive(call("polygon", {param("count", 4.0), param("points", VectorList{Vec3{0}, Vec3{1, 0, 0}, Vec3{0, 1, 0}})})),
               KernelError);
}

}  // namespace
}  // namespace vermeer
