// Meshes: the mesh2 plugin (built through OpenMesh) and the kernel's
// native Embree triangle path with its double-precision refinement.
#include "embree_scene.hpp"
#include "kernel_test_support.hpp"
#include "scene_builder.hpp"
#include "spawn.hpp"

#include <vermeer/kernel/error.hpp>

#include <gtest/gtest.h>

#include <memory>

namespace vermeer {
namespace {

using test::call;
using test::param;

/// A unit square in z = 0 from two triangles, plus what the test adds.
std::vector<Parameter> square(VectorList extra_faces = {}) {
  VectorList faces{{0, 1, 2}, {0, 2, 3}};
  faces.insert(faces.end(), extra_faces.begin(), extra_faces.end());
  return {param("vertex_vectors", VectorList{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}),
          param("face_indices", faces)};
}

PluginObject<Primitive> mesh2(std::vector<Parameter> ps) { return test::plugins().create_primitive(call("mesh2", std::move(ps))); }

TEST(Mesh2, HandsItsTrianglesToTheKernel) {
  auto m = mesh2(square());
  TriangleArrays t;
  ASSERT_TRUE(m->triangles(t));
  EXPECT_EQ(t.vertex_count, 4u);
  EXPECT_EQ(t.triangle_count, 2u);
  SurfaceHit h;
  ASSERT_TRUE(m->intersect(Ray{{0.7, 0.2, -1}, {0, 0, 1}}, 0, kInfinity, h));
  EXPECT_DOUBLE_EQ(h.t, 1.0);
  EXPECT_FALSE(m->intersect(Ray{{1.5, 0.2, -1}, {0, 0, 1}}, 0, kInfinity, h));
}

TEST(Mesh2, FaceTexturesNameTheFacesTextureOrItsCornersTextures) {
  // Face 0 (corners 0, 1, 2) wears texture 2; face 1 (corners 0, 2, 3)
  // blends textures 0, 1, 2 of its corners by the barycentric weights.
  std::vector<Parameter> ps = square();
  ps.push_back(param("face_textures", VectorList{{2, 2, 2}, {0, 1, 2}}));
  auto m = mesh2(ps);
  SurfaceHit h;
  ASSERT_TRUE(m->intersect(Ray{{0.7, 0.2, -1}, {0, 0, 1}}, 0, kInfinity, h));
  EXPECT_EQ(h.texture[0], 2);
  EXPECT_EQ(h.texture[1], -1);
  EXPECT_EQ(h.texture_weight[0], 1.0);
  // (0.2, 0.7) = 0.3 (0, 0) + 0.2 (1, 1) + 0.5 (0, 1).
  const Ray ray{{0.2, 0.7, -1}, {0, 0, 1}};
  ASSERT_TRUE(m->intersect(ray, 0, kInfinity, h));
  TriangleArrays t;
  ASSERT_TRUE(m->triangles(t));
  for (int k = 0; k < 3; ++k) {
    // The corner order is the face's: find the texture of each corner.
    const std::uint32_t v = t.indices[3 + k];
    const int expected = v == 0 ? 0 : v == 2 ? 1 : 2;
    EXPECT_EQ(h.texture[k], expected) << k;
    const double weight = v == 0 ? 0.3 : v == 2 ? 0.2 : 0.5;
    EXPECT_NEAR(h.texture_weight[k], weight, 1e-12) << k;
  }
  // The kernel's native path fills them too.
  SurfaceHit n;
  ASSERT_TRUE(m->intersect_triangle(ray, 1, 0, kInfinity, n));
  EXPECT_EQ(n.texture[2], h.texture[2]);
  EXPECT_NEAR(n.texture_weight[1], h.texture_weight[1], 1e-15);
  // Without face_textures: the object's texture.
  auto plain = mesh2(square());
  ASSERT_TRUE(plain->intersect(ray, 0, kInfinity, h));
  EXPECT_EQ(h.texture[0], -1);
  // One entry per face, or an error.
  std::vector<Parameter> short_list = square();
  short_list.push_back(param("face_textures", VectorList{{1, 1, 1}}));
  EXPECT_THROW(mesh2(short_list), KernelError);
}

TEST(Mesh2, DropsDegenerateAndDuplicateFaces) {
  auto m = mesh2(square({{0, 0, 1}, {0, 1, 2}, {2, 0, 1}, {0, 1, 1}}));
  TriangleArrays t;
  ASSERT_TRUE(m->triangles(t));
  EXPECT_EQ(t.triangle_count, 2u);
  EXPECT_THROW(mesh2({param("vertex_vectors", VectorList{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}),
                      param("face_indices", VectorList{{0, 1, 2}})}),
               KernelError);  // only a collinear face
  EXPECT_THROW(mesh2({param("vertex_vectors", VectorList{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}),
                      param("face_indices", VectorList{{0, 1, 3}})}),
               KernelError);  // index out of range
}

TEST(Mesh2, KeepsFacesOpenMeshCallsComplex) {
  // Three triangles on one edge make it non-manifold; all three are kept.
  auto m = mesh2({param("vertex_vectors", VectorList{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}}),
                  param("face_indices", VectorList{{0, 1, 2}, {0, 1, 3}, {0, 1, 4}})});
  TriangleArrays t;
  ASSERT_TRUE(m->triangles(t));
  EXPECT_EQ(t.triangle_count, 3u);
}

TEST(Mesh2, FacesGivenTheirOwnVerticesKeepTheirPositions) {
  // Many faces on one edge, the same way round: each after the first gets
  // copies of its vertices, which grows OpenMesh's point array while a
  // copy is made (reading the point through a reference into that array
  // once gave garbage vertices, renders that changed from run to run).
  VectorList v{{0, 0, 0}, {1, 0, 0}};
  VectorList f;
  for (int i = 0; i < 300; ++i) {
    v.push_back(Vec3{0.5, std::cos(0.02 * i), std::sin(0.02 * i)});
    f.push_back(Vec3{0, 1, double(i + 2)});
  }
  auto m = mesh2({param("vertex_vectors", v), param("face_indices", f)});
  TriangleArrays t;
  ASSERT_TRUE(m->triangles(t));
  ASSERT_EQ(t.triangle_count, 300u);
  for (std::size_t k = 0; k < t.triangle_count; ++k) {
    // Each triangle is (0,0,0), (1,0,0) and a point of the unit circle at x = 0.5.
    int on_circle = 0, at_ends = 0;
    for (int c = 0; c < 3; ++c) {
      const double* p = t.positions + 3 * t.indices[3 * k + c];
      const Vec3 q{p[0], p[1], p[2]};
      if (q == Vec3{0, 0, 0} || q == Vec3{1, 0, 0}) ++at_ends;
      else if (q.x == 0.5 && std::abs(q.y * q.y + q.z * q.z - 1) < 1e-12) ++on_circle;
    }
    EXPECT_EQ(at_ends, 2) << "triangle " << k;
    EXPECT_EQ(on_circle, 1) << "triangle " << k;
  }
  // The smallest case (an open tetrahedron with one face the wrong way
  // round), built many times: every vertex where it was given.
  const VectorList tv{{0, 0, 0}, {1, 0, 0}, {0.5, 1.2, 0}, {0.5, 0.4, -0.8}};
  for (int round = 0; round < 200; ++round) {
    auto small = mesh2({param("vertex_vectors", tv), param("face_indices", VectorList{{0, 1, 2}, {0, 3, 2}, {1, 2, 3}})});
    TriangleArrays st;
    ASSERT_TRUE(small->triangles(st));
    ASSERT_EQ(st.triangle_count, 3u);
    for (std::size_t c = 0; c < 3 * st.triangle_count; ++c) {
      const double* p = st.positions + 3 * st.indices[c];
      const Vec3 q{p[0], p[1], p[2]};
      ASSERT_TRUE(q == tv[0] || q == tv[1] || q == tv[2] || q == tv[3]) << "round " << round << ": " << q.x << ", " << q.y << ", " << q.z;
    }
  }
}

TEST(Mesh2, NormalsInterpolateAndTheTriangleTestIsStrict) {
  std::vector<Parameter> ps = square();
  ps.push_back(param("normal_vectors", VectorList{{0, 0, -1}, {1, 0, -1}, {1, 0, -1}, {0, 0, -1}}));
  auto m = mesh2(ps);
  SurfaceHit h;
  ASSERT_TRUE(m->intersect(Ray{{0.5, 0.5, -1}, {0, 0, 1}}, 0, kInfinity, h));
  const Vec3 n = glm::normalize(h.normal);
  EXPECT_GT(n.x, 0.2);
  EXPECT_LT(n.z, 0);
  // A ray crossing the plane just outside triangle 0 misses it (the
  // kernel's enlarged float candidates may propose it; the double test decides)...
  EXPECT_FALSE(m->intersect_triangle(Ray{{1.0 + 1e-12, 0.5, -1}, {0, 0, 1}}, 0, 0, kInfinity, h));
  // ... and one exactly on its edge hits it.
  ASSERT_TRUE(m->intersect_triangle(Ray{{1.0, 0.5, -1}, {0, 0, 1}}, 0, 0, kInfinity, h));
  EXPECT_NEAR(h.point.x, 1.0, 1e-12);
  // A ray leaving the surface does not find it again.
  EXPECT_FALSE(m->intersect_triangle(Ray{{0.7, 0.2, 1e-300}, {0, 0, 1}}, 0, 0, kInfinity, h));
}

TEST(Mesh2, InsideVectorMakesAClosedMeshSolid) {
  // A tetrahedron.
  VectorList v{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  VectorList f{{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  auto solid = mesh2({param("vertex_vectors", v), param("face_indices", f), param("inside_vector", Vec3{0.3, 0.2, 1})});
  EXPECT_TRUE(solid->inside({0.1, 0.1, 0.1}));
  EXPECT_FALSE(solid->inside({0.5, 0.5, 0.5}));
  auto shell = mesh2({param("vertex_vectors", v), param("face_indices", f)});
  EXPECT_FALSE(shell->inside({0.1, 0.1, 0.1}));
}

/// One `triangle { a, b, c }` (or smooth_triangle) entry as the language writes it.
void entry(VectorList& list, std::initializer_list<Vec3> values) {
  list.push_back(Vec3{static_cast<double>(values.size())});
  for (const Vec3& v : values) list.push_back(v);
  for (int k = 0; k < 4; ++k) list.push_back(Vec3{k == 0, k == 1, k == 2});
}

TEST(MeshTriangles, InlineTrianglesHitMissAndDropDegenerates) {
  VectorList flat, smooth;
  entry(flat, {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}});
  entry(flat, {{0, 0, 0}, {1, 1, 0}, {1, 1, 0}});  // no area: dropped with a warning
  entry(smooth, {{0, 0, 0}, {0, 0, -1}, {1, 1, 0}, {0, 0, -1}, {0, 1, 0}, {-1, 0, -1}});
  auto m = test::plugins().create_primitive(
      call("mesh", {param("component_triangle", flat), param("component_smooth_triangle", smooth)}));
  TriangleArrays t;
  ASSERT_TRUE(m->triangles(t));
  EXPECT_EQ(t.triangle_count, 2u);
  SurfaceHit h;
  ASSERT_TRUE(m->intersect(Ray{{0.7, 0.2, -1}, {0, 0, 1}}, 0, kInfinity, h));
  EXPECT_DOUBLE_EQ(h.t, 1.0);
  EXPECT_EQ(glm::normalize(h.normal), Vec3(0, 0, 1));  // the flat triangle's face normal
  // The smooth triangle's normal leans towards its third corner's.
  ASSERT_TRUE(m->intersect(Ray{{0.1, 0.8, -1}, {0, 0, 1}}, 0, kInfinity, h));
  EXPECT_LT(h.normal.x, 0);
  EXPECT_LT(h.normal.z, 0);
  EXPECT_FALSE(m->intersect(Ray{{1.5, 0.2, -1}, {0, 0, 1}}, 0, kInfinity, h));
  // Grazing: in the triangles' plane, nothing.
  EXPECT_FALSE(m->intersect(Ray{{-1, 0.5, 0}, {1, 0, 0}}, 0, kInfinity, h));
  EXPECT_FALSE(m->inside(Vec3{0.5, 0.5, 0}));  // no inside_vector: nothing is inside
}

TEST(MeshTriangles, EachTriangleWearsItsOwnTexture) {
  VectorList flat;
  entry(flat, {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}});
  entry(flat, {{0, 0, 0}, {1, 1, 0}, {0, 1, 0}});
  auto m = test::plugins().create_primitive(
      call("mesh", {param("component_triangle", flat), param("triangle_textures", VectorList{Vec3{-1}, Vec3{4}})}));
  SurfaceHit h;
  ASSERT_TRUE(m->intersect(Ray{{0.7, 0.2, -1}, {0, 0, 1}}, 0, kInfinity, h));
  EXPECT_EQ(h.texture[0], -1);  // the mesh's texture
  ASSERT_TRUE(m->intersect(Ray{{0.2, 0.7, -1}, {0, 0, 1}}, 0, kInfinity, h));
  EXPECT_EQ(h.texture[0], 4);
  EXPECT_EQ(h.texture[1], -1);
  EXPECT_EQ(h.texture_weight[0], 1.0);
  // Fewer entries than triangles: an error.
  EXPECT_THROW(test::plugins().create_primitive(
                   call("mesh", {param("component_triangle", flat), param("triangle_textures", VectorList{Vec3{1}})})),
               KernelError);
}

TEST(MeshTriangles, CornerTexturesAreWeightedByTheHitsBarycentricCoordinates) {
  // `triangle { a, b, c texture_list { T0, T1, T2 } }` (POV-Ray's
  // Parse_Mesh_Texture): the language hands <i0, i1, i2>.
  VectorList flat;
  entry(flat, {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
  entry(flat, {{1, 0, 0}, {1, 1, 0}, {0, 1, 0}});
  auto m = test::plugins().create_primitive(call(
      "mesh", {param("component_triangle", flat), param("triangle_textures", VectorList{Vec3{0, 1, 2}, Vec3{-1}})}));
  SurfaceHit h;
  ASSERT_TRUE(m->intersect(Ray{{0.2, 0.3, -1}, {0, 0, 1}}, 0, kInfinity, h));
  EXPECT_EQ(h.texture[0], 0);
  EXPECT_EQ(h.texture[1], 1);
  EXPECT_EQ(h.texture[2], 2);
  // The weights are the corners' barycentric coordinates of (0.2, 0.3).
  EXPECT_NEAR(h.texture_weight[0], 0.5, 1e-12);
  EXPECT_NEAR(h.texture_weight[1], 0.2, 1e-12);
  EXPECT_NEAR(h.texture_weight[2], 0.3, 1e-12);
  ASSERT_TRUE(m->intersect(Ray{{0.8, 0.7, -1}, {0, 0, 1}}, 0, kInfinity, h));
  EXPECT_EQ(h.texture[0], -1);  // the second triangle wears the mesh's texture
  // Some corners with a texture and others without: an error.
  EXPECT_THROW(test::plugins().create_primitive(call(
                   "mesh", {param("component_triangle", flat), param("triangle_textures", VectorList{Vec3{0, -1, 2}, Vec3{-1}})})),
               KernelError);
}

TEST(MeshTriangles, NeedsTrianglesOrAFileNotBoth) {
  EXPECT_THROW(test::plugins().create_primitive(call("mesh", {})), KernelError);
  VectorList flat;
  entry(flat, {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}});
  EXPECT_THROW(test::plugins().create_primitive(call("mesh", {param("component_triangle", flat), param("file", std::string("x.obj"))})),
               KernelError);
  VectorList wrong;
  entry(wrong, {{0, 0, 0}, {1, 0, 0}});
  EXPECT_THROW(test::plugins().create_primitive(call("mesh", {param("component_triangle", wrong)})), KernelError);
}

TEST(MeshInEmbree, NativeTrianglesRefinedInDouble) {
  description::Scene d;
  d.camera = test::camera({0, 0, -10}, {0, 0, 0});
  description::Object mesh;
  mesh.shape = call("mesh2", square());
  mesh.transform = Mat4(2.0);  // scale 2
  mesh.transform[3][3] = 1.0;
  d.objects.push_back(mesh);
  d.objects.push_back(test::sphere({0, 0, 5}, 1, test::rgb(1, 1, 1)));
  BuiltScene built = build_kernel_scene(d, test::plugins());
  EmbreeScene accel(built, {0, 0, -10});
  EXPECT_EQ(accel.triangle_geometry_count(), 1u);
  HitRecord h;
  ASSERT_TRUE(accel.intersect(Ray{{1.5, 1.5, -3}, {0, 0, 1}}, 0, kInfinity, h));
  EXPECT_DOUBLE_EQ(h.t, 3.0);
  EXPECT_EQ(h.object, 0);
  EXPECT_DOUBLE_EQ(h.hit.point.x, 0.75);  // object space
  // Beside the mesh: the sphere behind it.
  // Through the middle of the diagonal the two triangles share: watertight.
  ASSERT_TRUE(accel.intersect(Ray{{1, 1, -3}, {0, 0, 1}}, 0, kInfinity, h));
  EXPECT_EQ(h.object, 0);
  EXPECT_DOUBLE_EQ(h.t, 3.0);
  ASSERT_TRUE(accel.intersect(Ray{{-0.5, 0, -3}, {0, 0, 1}}, 0, kInfinity, h));
  EXPECT_EQ(h.object, 1);
  EXPECT_NEAR(h.t, 8.0 - std::sqrt(0.75), 1e-12);
  // Rays spawned from the mesh never re-hit it: shadow rays, and closest-hit
  // rays (which continue past a refused self-hit to what lies beyond).
  ASSERT_TRUE(accel.intersect(Ray{{1.2, 0.7, -3}, {0, 0, 1}}, 0, kInfinity, h));
  const Vec3 p = built.objects[0].transform.point_to_world(h.hit.point);
  const Vec3 e = built.objects[0].transform.error_to_world(h.hit.point, h.hit.point_error);
  const Vec3 n = built.objects[0].transform.normal_to_world(h.hit.normal);
  for (const Vec3 w : {Vec3{0.3, 0.1, -1}, Vec3{-0.2, 0.4, -1}, Vec3{0, 0, -1}}) {
    const Vec3 o = offset_ray_origin(p, e, n, w);
    EXPECT_FALSE(accel.occluded(Ray{o, w}, 0, kInfinity));
    EXPECT_FALSE(accel.intersect(Ray{o, w}, 0, kInfinity, h));
  }
  // Spawned through the mesh (towards +z): the sphere behind it, not the mesh again.
  {
    const Vec3 w{-0.1, -0.1, 1};
    const Vec3 o = offset_ray_origin(p, e, n, w);
    ASSERT_TRUE(accel.intersect(Ray{o, w}, 0, kInfinity, h));
    EXPECT_EQ(h.object, 1);
  }
  EXPECT_TRUE(accel.occluded(Ray{{1.2, 0.7, -3}, {0, 0, 1}}, 0, kInfinity));
  EXPECT_FALSE(accel.occluded(Ray{{1.2, 0.7, -3}, {0, 0, 1}}, 0, 2.5));
}

TEST(MeshInEmbree, NoShadowMeshDoesNotOcclude) {
  description::Scene d;
  d.camera = test::camera({0, 0, -10}, {0, 0, 0});
  description::Object mesh;
  mesh.shape = call("mesh2", square());
  mesh.no_shadow = true;
  d.objects.push_back(mesh);
  BuiltScene built = build_kernel_scene(d, test::plugins());
  EmbreeScene accel(built, {0, 0, -10});
  HitRecord h;
  EXPECT_TRUE(accel.intersect(Ray{{0.5, 0.5, -3}, {0, 0, 1}}, 0, kInfinity, h));
  EXPECT_FALSE(accel.occluded(Ray{{0.5, 0.5, -3}, {0, 0, 1}}, 0, kInfinity));
  EXPECT_FALSE(accel.intersect(Ray{{0.5, 0.5, -3}, {0, 0, 1}}, 0, kInfinity, h, true));
}

TEST(MeshInEmbree, CopiesOfADeclaredMeshAreInstancesOfOneGeometry) {
  // What `#declare M = mesh2 {...}` and a thousand `object { M translate ... }`
  // produce: equal plugin calls with different transforms.
  description::Scene d;
  d.camera = test::camera({0, 0, -10}, {0, 0, 0});
  description::Object mesh;
  mesh.shape = call("mesh2", square());
  for (int i = 0; i < 1000; ++i) {
    description::Object copy = mesh;
    copy.transform[3] = Vec4{2.0 * (i % 40), 2.0 * (i / 40), 0, 1};
    d.objects.push_back(copy);
  }
  // Same position, different values (a macro): not shared.
  description::Object other = mesh;
  other.shape.parameters[0].value = VectorList{{0, 0, 0}, {1, 0, 0}, {1, 2, 0}, {0, 2, 0}};
  other.transform[3] = Vec4{-5, 0, 0, 1};
  d.objects.push_back(other);
  BuiltScene built = build_kernel_scene(d, test::plugins());
  ASSERT_EQ(built.objects.size(), 1001u);
  EXPECT_EQ(built.objects[0].primitive.get(), built.objects[999].primitive.get());
  EXPECT_NE(built.objects[0].primitive.get(), built.objects[1000].primitive.get());
  EmbreeScene accel(built, {0, 0, -10});
  EXPECT_EQ(accel.instance_count(), 1000u);
  EXPECT_EQ(accel.triangle_geometry_count(), 2u);  // the shared mesh once, and the other
  for (int i : {0, 1, 41, 517, 999}) {
    HitRecord h;
    const Vec3 target{2.0 * (i % 40) + 0.3, 2.0 * (i / 40) + 0.6, 0};
    ASSERT_TRUE(accel.intersect(Ray{target - Vec3{0, 0, 4}, {0, 0, 1}}, 0, kInfinity, h)) << i;
    EXPECT_EQ(h.object, i);
    EXPECT_DOUBLE_EQ(h.t, 4.0);
    EXPECT_NEAR(h.hit.point.x, 0.3, 1e-12);
    EXPECT_TRUE(accel.occluded(Ray{target - Vec3{0, 0, 4}, {0, 0, 1}}, 0, kInfinity));
    // Between the copies: nothing.
    EXPECT_FALSE(accel.intersect(Ray{target + Vec3{1.0, 0, -4}, {0, 0, 1}}, 0, kInfinity, h)) << i;
  }
  HitRecord h;
  ASSERT_TRUE(accel.intersect(Ray{{-4.5, 1.5, -4}, {0, 0, 1}}, 0, kInfinity, h));
  EXPECT_EQ(h.object, 1000);
}

}  // namespace
}  // namespace vermeer
