// CSG in the kernel: the object tree built from the description (split
// unions, inherited textures and flags, combined bounds) and its exact
// intersection through all-hits and inside queries, through the Embree
// scene as the integrator uses it.
#include "csg.hpp"
#include "embree_scene.hpp"
#include "kernel_test_support.hpp"
#include "scene_builder.hpp"

#include <vermeer/kernel/error.hpp>

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <memory>
#include <vector>

namespace vermeer {
namespace {

using description::Object;
using description::ObjectKind;
using test::call;
using test::param;

Object sphere(Vec3 c, double r) { return test::sphere(c, r, test::rgb(1, 1, 1)); }
Object box(Vec3 a, Vec3 b) {
  Object o;
  o.shape = call("box", {param("corner1", a), param("corner2", b)});
  return o;
}
Object plane(Vec3 n, double d) {
  Object o;
  o.shape = call("plane", {param("normal", n), param("distance", d)});
  return o;
}
Object csg(ObjectKind kind, std::vector<Object> children) {
  Object o;
  o.kind = kind;
  o.children = std::move(children);
  return o;
}

/// A built scene and its accelerator, as the renderer makes them.
struct Built {
  BuiltScene scene;
  std::unique_ptr<EmbreeScene> accel;
  explicit Built(std::vector<Object> objects) {
    description::Scene d;
    d.camera = test::camera({0, 0, -10}, {0, 0, 0});
    d.objects = std::move(objects);
    scene = build_kernel_scene(d, test::plugins());
    accel = std::make_unique<EmbreeScene>(scene, Vec3{0, 0, -10});
  }
  bool hit(const Ray& r, HitRecord& h) const { return accel->intersect(r, 0, kInfinity, h); }
  Vec3 world(const HitRecord& h) const {
    return scene.objects[static_cast<size_t>(h.object)].transform.point_to_world(h.hit.point);
  }
};

struct Collect final : CsgSink {
  std::vector<CsgHit> hits;
  bool add(const CsgHit& h) noexcept override {
    hits.push_back(h);
    return true;
  }
  double limit() const noexcept override { return kInfinity; }
};

std::vector<CsgHit> sorted_hits(const BuiltScene& s, int node, const Ray& r) {
  Collect c;
  csg_hits(s, node, r, 0, kInfinity, c);
  std::sort(c.hits.begin(), c.hits.end(), [](const CsgHit& a, const CsgHit& b) { return a.hit.t < b.hit.t; });
  return c.hits;
}

TEST(CsgTree, AKeptCacheSharesPrimitivesAcrossBuilds) {
  // ObjectQueryCache's store: a parse that traces one object many times
  // builds its plugin objects once; a call with other values gets its own.
  auto scene_of = [](double radius) {
    description::Scene d;
    d.camera.projection.keyword = "perspective";
    d.objects.push_back(test::sphere({0, 0, 0}, radius, test::rgb(1, 1, 1)));
    return d;
  };
  PrimitiveCache kept;
  const BuiltScene a = build_kernel_scene(scene_of(1), test::plugins(), &kept);
  const BuiltScene b = build_kernel_scene(scene_of(1), test::plugins(), &kept);
  const BuiltScene c = build_kernel_scene(scene_of(2), test::plugins(), &kept);
  const BuiltScene d = build_kernel_scene(scene_of(1), test::plugins());
  EXPECT_EQ(a.objects[0].primitive.get(), b.objects[0].primitive.get());
  EXPECT_NE(a.objects[0].primitive.get(), c.objects[0].primitive.get());
  EXPECT_NE(a.objects[0].primitive.get(), d.objects[0].primitive.get());
  EXPECT_EQ(kept.size, 2u);
}

TEST(CsgTree, PlainUnionsAreSplitIntoTheirParts) {
  Built b({csg(ObjectKind::Union, {sphere({-2, 0, 0}, 1), csg(ObjectKind::Union, {sphere({2, 0, 0}, 1), box({0, 3, 0}, {1, 4, 1})})})});
  EXPECT_EQ(b.scene.solids.size(), 3u);
  EXPECT_EQ(b.scene.objects.size(), 3u);
  Object clipped = csg(ObjectKind::Union, {sphere({-2, 0, 0}, 1), sphere({2, 0, 0}, 1)});
  clipped.clipped_by.push_back(plane({0, 1, 0}, 0));
  Object inverted = csg(ObjectKind::Union, {sphere({-2, 0, 0}, 1), sphere({2, 0, 0}, 1)});
  inverted.inverse = true;
  Built c({clipped, inverted, csg(ObjectKind::Merge, {sphere({0, 0, 0}, 1), sphere({1, 0, 0}, 1)})});
  EXPECT_EQ(c.scene.solids.size(), 3u);
}

TEST(CsgTree, TransformsComposeAndTexturesInherit) {
  Object inner = sphere({0, 0, 0}, 1);
  inner.transform = glm::translate(Mat4(1.0), Vec3{1, 0, 0});
  Object textured = sphere({0, 0, 0}, 1);
  textured.textured = true;
  textured.texture.edit().pigment.color = test::rgb(0, 0, 1);
  Object u = csg(ObjectKind::Intersection, {inner, textured});
  u.transform = glm::translate(Mat4(1.0), Vec3{0, 5, 0});
  u.textured = true;
  u.texture.edit().pigment.color = test::rgb(1, 0, 0);
  u.no_shadow = true;
  Built b({u});
  ASSERT_EQ(b.scene.objects.size(), 2u);
  EXPECT_EQ(b.scene.objects[0].transform.point_to_world(Vec3{0}), (Vec3{1, 5, 0}));
  EXPECT_EQ(b.scene.objects[0].material.texture.layers[0].pigment.color, test::rgb(1, 0, 0));  // inherited
  EXPECT_EQ(b.scene.objects[1].material.texture.layers[0].pigment.color, test::rgb(0, 0, 1));  // its own
  EXPECT_TRUE(b.scene.objects[0].no_shadow && b.scene.objects[1].no_shadow);
  const CsgNode& root = b.scene.nodes[static_cast<size_t>(b.scene.solids[0])];
  ASSERT_TRUE(root.bounded);
  EXPECT_NEAR(root.world_bounds.lower.x, 0.0, 1e-9);  // the overlap of [0,2] and [-1,1]
  EXPECT_NEAR(root.world_bounds.upper.x, 1.0, 1e-9);
}

TEST(Csg, IntersectionIsTheLens) {
  Built b({csg(ObjectKind::Intersection, {sphere({-0.5, 0, 0}, 1), sphere({0.5, 0, 0}, 1)})});
  HitRecord h;
  ASSERT_TRUE(b.hit(Ray{{-5, 0, 0}, {1, 0, 0}}, h));
  EXPECT_NEAR(h.t, 4.5, 1e-12);  // the right sphere's left side
  EXPECT_NEAR(b.world(h).x, -0.5, 1e-12);
  EXPECT_FALSE(b.hit(Ray{{-5, 0.95, 0}, {1, 0, 0}}, h));  // within each sphere's reach, outside the lens
  const auto all = sorted_hits(b.scene, b.scene.solids[0], Ray{{-5, 0, 0}, {1, 0, 0}});
  ASSERT_EQ(all.size(), 2u);
  EXPECT_TRUE(all[0].entering);
  EXPECT_FALSE(all[1].entering);
  EXPECT_NEAR(all[1].hit.t, 5.5, 1e-12);
  EXPECT_TRUE(csg_inside(b.scene, b.scene.solids[0], {0, 0, 0}));
  EXPECT_FALSE(csg_inside(b.scene, b.scene.solids[0], {-1, 0, 0}));
}

TEST(Csg, DifferenceCutsAHoleWithReversedSurface) {
  Built b({csg(ObjectKind::Difference, {box({-1, -1, -1}, {1, 1, 1}), sphere({0, 0, -1}, 0.5)})});
  HitRecord h;
  // Straight into the dimple: the sphere's inside surface at z = -0.5.
  ASSERT_TRUE(b.hit(Ray{{0, 0, -5}, {0, 0, 1}}, h));
  EXPECT_NEAR(h.t, 4.5, 1e-12);
  const SceneObject& hole = b.scene.objects[static_cast<size_t>(h.object)];
  EXPECT_TRUE(hole.inverse);  // its outward normal points into the result
  // Beside it: the box face.
  ASSERT_TRUE(b.hit(Ray{{0.8, 0.8, -5}, {0, 0, 1}}, h));
  EXPECT_NEAR(h.t, 4.0, 1e-12);
  const auto all = sorted_hits(b.scene, b.scene.solids[0], Ray{{0, 0, -5}, {0, 0, 1}});
  ASSERT_EQ(all.size(), 2u);
  EXPECT_TRUE(all[0].entering);  // entering the result through the hole's wall
  EXPECT_FALSE(all[1].entering);
  EXPECT_FALSE(csg_inside(b.scene, b.scene.solids[0], {0, 0, -0.8}));
  EXPECT_TRUE(csg_inside(b.scene, b.scene.solids[0], {0, 0, 0}));
}

TEST(Csg, MergeDropsInnerSurfacesUnionKeepsThem) {
  const Ray r{{-5, 0, 0}, {1, 0, 0}};
  Object u = csg(ObjectKind::Union, {sphere({-0.5, 0, 0}, 1), sphere({0.5, 0, 0}, 1)});
  u.clipped_by.push_back(box({-10, -10, -10}, {10, 10, 10}));  // keeps the union one solid
  Built b({u, csg(ObjectKind::Merge, {sphere({-0.5, 0, 0}, 1), sphere({0.5, 0, 0}, 1)})});
  EXPECT_EQ(sorted_hits(b.scene, b.scene.solids[0], r).size(), 4u);
  const auto merged = sorted_hits(b.scene, b.scene.solids[1], r);
  ASSERT_EQ(merged.size(), 2u);
  EXPECT_NEAR(merged[0].hit.t, 3.5, 1e-12);
  EXPECT_NEAR(merged[1].hit.t, 6.5, 1e-12);
}

TEST(Csg, InverseSwapsInsideOnly) {
  Object s = sphere({0, 0, 0}, 1);
  s.inverse = true;
  Built b({s});
  EXPECT_FALSE(csg_inside(b.scene, b.scene.solids[0], {0, 0, 0}));
  EXPECT_TRUE(csg_inside(b.scene, b.scene.solids[0], {3, 0, 0}));
  HitRecord h;
  ASSERT_TRUE(b.hit(Ray{{-5, 0, 0}, {1, 0, 0}}, h));
  EXPECT_NEAR(h.t, 4.0, 1e-12);
  EXPECT_FALSE(b.scene.nodes[static_cast<size_t>(b.scene.solids[0])].bounded);  // the outside is unbounded
}

TEST(Csg, ClippedByKeepsTheSurfaceInsideTheClip) {
  Object s = sphere({0, 0, 0}, 1);
  s.clipped_by.push_back(plane({0, 1, 0}, 0));  // keep y < 0
  Built b({s});
  HitRecord h;
  ASSERT_TRUE(b.hit(Ray{{0, 5, 0}, {0, -1, 0}}, h));
  EXPECT_NEAR(h.t, 6.0, 1e-12);  // through the missing cap to the inside of the bottom
  ASSERT_TRUE(b.hit(Ray{{0, -5, 0}, {0, 1, 0}}, h));
  EXPECT_NEAR(h.t, 4.0, 1e-12);
  EXPECT_FALSE(b.hit(Ray{{-5, 0.5, 0}, {1, 0, 0}}, h));
  EXPECT_FALSE(b.accel->occluded(Ray{{-5, 0.5, 0}, {1, 0, 0}}, 0, kInfinity));
  EXPECT_TRUE(b.accel->occluded(Ray{{-5, -0.5, 0}, {1, 0, 0}}, 0, kInfinity));
}

TEST(Csg, BoundedByCutsOffWhatItDoesNotCover) {
  Object s = sphere({0, 0, 0}, 1);
  s.bounded_by.push_back(box({-0.5, -2, -2}, {0.5, 2, 2}));
  Built b({s});
  HitRecord h;
  ASSERT_TRUE(b.hit(Ray{{0, 0, -5}, {0, 0, 1}}, h));
  EXPECT_NEAR(h.t, 4.0, 1e-12);
  // A ray that misses the bounding box misses the object (POV-Ray's manual bounds).
  EXPECT_FALSE(b.hit(Ray{{0.8, 0, -5}, {0, 0, 1}}, h));
}

TEST(Csg, NoShadowChildIsSkippedByShadowRaysOnly) {
  Object a = sphere({0, 0, 0}, 1);
  a.no_shadow = true;
  Object m = csg(ObjectKind::Merge, {a, sphere({0, 3, 0}, 1)});
  Built b({m});
  EXPECT_FALSE(b.accel->occluded(Ray{{-5, 0, 0}, {1, 0, 0}}, 0, kInfinity));
  EXPECT_TRUE(b.accel->occluded(Ray{{-5, 3, 0}, {1, 0, 0}}, 0, kInfinity));
  HitRecord h;
  EXPECT_TRUE(b.hit(Ray{{-5, 0, 0}, {1, 0, 0}}, h));
}

TEST(Csg, GrazingTheEdgeOfAnIntersectionIsSane) {
  // Just inside and outside the lens's rim, beside its plane of symmetry
  // (on the plane itself both surfaces coincide, which no inside test can
  // resolve, in POV-Ray either): at x = 0.01 the left sphere limits it.
  Built b({csg(ObjectKind::Intersection, {sphere({-0.5, 0, 0}, 1), sphere({0.5, 0, 0}, 1)})});
  const double rim = std::sqrt(1 - 0.51 * 0.51);
  HitRecord h;
  EXPECT_FALSE(b.hit(Ray{{0.01, rim + 1e-9, -5}, {0, 0, 1}}, h));
  ASSERT_TRUE(b.hit(Ray{{0.01, rim - 1e-9, -5}, {0, 0, 1}}, h));
  EXPECT_NEAR(h.t, 5.0, 1e-3);
  EXPECT_EQ(h.object, 0);  // the left sphere's surface
}

TEST(Csg, AnEmptyCsgIsAKernelError) {
  EXPECT_THROW(Built({csg(ObjectKind::Intersection, {})}), KernelError);
}

}  // namespace
}  // namespace vermeer
