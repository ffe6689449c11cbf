// The bicubic_patch plugin (POV-Ray 3.7 "Bicubic Patch"): a flat patch
// hits where its plane is, with its uv; a curved patch's hits lie on the
// Bézier surface to the triangulation's accuracy, with normals from the
// patch's derivatives; misses, a ray in the plane, no inside, bad values.
#include "kernel_test_support.hpp"

#include <vermeer/kernel/error.hpp>

#include <gtest/gtest.h>

namespace vermeer {
namespace {

using test::call;
using test::param;
using test::plugins;

VectorList grid(double bulge) {
  VectorList l;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) {
      const bool middle = (r == 1 || r == 2) && (c == 1 || c == 2);
      l.push_back(Vec3{static_cast<double>(c), static_cast<double>(r), middle ? bulge : 0.0});
    }
  return l;
}

PluginObject<Primitive> patch(const VectorList& points, std::vector<Parameter> more = {}) {
  std::vector<Parameter> ps{param("points", points)};
  for (auto& p : more) ps.push_back(std::move(p));
  return plugins().create_primitive(call("bicubic_patch", std::move(ps)));
}

TEST(BicubicPatch, FlatPatchHitsItsPlaneWithUv) {
  auto p = patch(grid(0), {param("type", 1.0), param("u_steps", 3.0)});
  SurfaceHit h;
  ASSERT_TRUE(p->intersect(Ray{Vec3{0.75, 1.5, -2}, Vec3{0, 0, 1}}, 0, kInfinity, h));
  EXPECT_NEAR(h.t, 2.0, 1e-12);
  EXPECT_NEAR(std::abs(glm::normalize(h.normal).z), 1.0, 1e-12);
  // Control points evenly spaced; u runs along POV-Ray's first index (the
  // written rows, here y), v along the second: u = y / 3, v = x / 3.
  EXPECT_NEAR(h.uv.x, 0.5, 1e-12);
  EXPECT_NEAR(h.uv.y, 0.25, 1e-12);
  EXPECT_FALSE(p->intersect(Ray{Vec3{3.5, 1.5, -2}, Vec3{0, 0, 1}}, 0, kInfinity, h));
  EXPECT_FALSE(p->intersect(Ray{Vec3{-1, 1.5, 0}, Vec3{1, 0, 0}}, 0, kInfinity, h));  // in the plane
  EXPECT_FALSE(p->inside(Vec3{1, 1, 0}));
}

TEST(BicubicPatch, CurvedPatchHitsLieOnTheBezierSurface) {
  auto p = patch(grid(1.5), {param("u_steps", 6.0), param("v_steps", 6.0)});
  // Along z through (1.5, 1.5): u = v = 0.5, where the four raised control
  // points weigh (B1 + B2)^2 = (3/4)^2.
  const double b = 0.375;  // B1(0.5) = B2(0.5)
  const double centre = 1.5 * (2 * b) * (2 * b);
  SurfaceHit h;
  ASSERT_TRUE(p->intersect(Ray{Vec3{1.5, 1.5, 5}, Vec3{0, 0, -1}}, 0, kInfinity, h));
  EXPECT_NEAR(5 - h.t, centre, 1e-3);
  // The normal there is the patch's, along z by symmetry.
  EXPECT_NEAR(std::abs(glm::normalize(h.normal).z), 1.0, 1e-9);
  // Off-centre, the normal leans away from the bulge.
  ASSERT_TRUE(p->intersect(Ray{Vec3{0.6, 1.5, 5}, Vec3{0, 0, -1}}, 0, kInfinity, h));
  const Vec3 n = glm::normalize(h.normal) * (h.normal.z > 0 ? 1.0 : -1.0);
  EXPECT_LT(n.x, -0.1);
}

TEST(BicubicPatch, DefaultStepsMakeTheFourCornersTwoTriangles) {
  // POV-Ray's u_steps and v_steps default to 0: the bulge is not seen.
  auto p = patch(grid(1.5));
  TriangleArrays t;
  ASSERT_TRUE(p->triangles(t));
  EXPECT_EQ(t.triangle_count, 2u);
  SurfaceHit h;
  ASSERT_TRUE(p->intersect(Ray{Vec3{1.5, 1.5, 5}, Vec3{0, 0, -1}}, 0, kInfinity, h));
  EXPECT_NEAR(h.t, 5.0, 1e-12);
  auto fine = patch(grid(1.5), {param("u_steps", 2.0), param("v_steps", 3.0)});
  ASSERT_TRUE(fine->triangles(t));
  EXPECT_EQ(t.triangle_count, 2u * 4u * 8u);
}

TEST(BicubicPatch, FlatnessStopsTheSubdivisionWhereAPieceIsFlat) {
  // A flat patch is flat enough at once: two triangles whatever the steps.
  auto flat = patch(grid(0), {param("u_steps", 4.0), param("v_steps", 4.0), param("flatness", 0.01)});
  TriangleArrays t;
  ASSERT_TRUE(flat->triangles(t));
  EXPECT_EQ(t.triangle_count, 2u);
  // Without flatness the full subdivision: 2 * 16 * 16.
  auto full = patch(grid(0), {param("u_steps", 4.0), param("v_steps", 4.0)});
  ASSERT_TRUE(full->triangles(t));
  EXPECT_EQ(t.triangle_count, 512u);
}

TEST(BicubicPatch, UvVectorsMapTheCornersBilinearly) {
  auto p = patch(grid(0), {param("uv_vectors", VectorList{Vec3{0, 0, 0}, Vec3{2, 0, 0}, Vec3{2, 4, 0}, Vec3{0, 4, 0}})});
  SurfaceHit h;
  ASSERT_TRUE(p->intersect(Ray{Vec3{0.75, 1.5, -2}, Vec3{0, 0, 1}}, 0, kInfinity, h));
  EXPECT_NEAR(h.uv.x, 2 * 0.5, 1e-12);
  EXPECT_NEAR(h.uv.y, 4 * 0.25, 1e-12);
  EXPECT_THROW(patch(grid(0), {param("uv_vectors", VectorList{Vec3{0}, Vec3{1}})}), KernelError);
}

TEST(BicubicPatch, BadValuesAreErrors) {
  VectorList few = grid(0);
  VectorList fifteen;
  for (std::size_t i = 0; i < 15; ++i) fifteen.push_back(few[i]);
  EXPECT_THROW(patch(fifteen), KernelError);
  EXPECT_THROW(patch(grid(0), {param("type", -1.0)}), KernelError);
  EXPECT_THROW(patch(VectorList(std::vector<Vec3>(16, Vec3{0}))), KernelError);
}

}  // namespace
}  // namespace vermeer
