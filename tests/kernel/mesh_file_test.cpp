// mesh { file "..." }: the OpenMesh importer on each format it reads (OBJ,
// PLY, OFF, STL, OM), errors at the file parameter, and a relative path
// resolved next to the scene file.
#include "kernel_test_support.hpp"

#include <vermeer/kernel/error.hpp>

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace vermeer {
namespace {

namespace fs = std::filesystem;
using test::call;
using test::param;

fs::path folder() {
  const fs::path f = fs::temp_directory_path() / ("vermeer-mesh-file-test-" + std::to_string(::getpid()));
  fs::create_directories(f);
  return f;
}

void write(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

// A tetrahedron with corners at the origin and the three unit points.
const char* kObj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
const char* kOff = "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
const char* kPly =
    "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
    "element face 4\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
    "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
std::string stl() {
  const char* tris[4][3] = {{"0 0 0", "0 1 0", "1 0 0"}, {"0 0 0", "1 0 0", "0 0 1"}, {"0 0 0", "0 0 1", "0 1 0"},
                            {"1 0 0", "0 1 0", "0 0 1"}};
  std::string s = "solid t\n";
  for (auto& t : tris) {
    s += " facet normal 0 0 0\n  outer loop\n";
    for (auto* v : t) s += std::string("   vertex ") + v + "\n";
    s += "  endloop\n endfacet\n";
  }
  return s + "endsolid t\n";
}

PluginObject<Primitive> mesh_file(const std::string& file, const std::string& scene = "test.pov") {
  Parameter f = param("file", file);
  f.where = SourceLocation{scene, 3, 7};
  return test::plugins().create_primitive(call("mesh", {f, param("inside_vector", Vec3{0.3, 0.2, 1})}));
}

void expect_tetrahedron(const Primitive& m, const std::string& format) {
  TriangleArrays t;
  ASSERT_TRUE(m.triangles(t)) << format;
  EXPECT_EQ(t.triangle_count, 4u) << format;
  EXPECT_EQ(t.vertex_count, 4u) << format;
  SurfaceHit h;
  ASSERT_TRUE(m.intersect(Ray{{0.2, 0.2, -1}, {0, 0, 1}}, 0, kInfinity, h)) << format;
  EXPECT_DOUBLE_EQ(h.t, 1.0) << format;
  EXPECT_TRUE(m.inside({0.1, 0.1, 0.1})) << format;
  EXPECT_FALSE(m.inside({0.5, 0.5, 0.5})) << format;
}

TEST(MeshFile, ReadsEachFormatOpenMeshReads) {
  const fs::path dir = folder();
  write(dir / "t.obj", kObj);
  write(dir / "t.off", kOff);
  write(dir / "t.ply", kPly);
  write(dir / "t.stl", stl());
  {
    OpenMesh::TriMesh_ArrayKernelT<> om;
    std::vector<OpenMesh::VertexHandle> v;
    for (auto p : {OpenMesh::Vec3f(0, 0, 0), OpenMesh::Vec3f(1, 0, 0), OpenMesh::Vec3f(0, 1, 0), OpenMesh::Vec3f(0, 0, 1)})
      v.push_back(om.add_vertex(p));
    om.add_face(v[0], v[2], v[1]);
    om.add_face(v[0], v[1], v[3]);
    om.add_face(v[0], v[3], v[2]);
    om.add_face(v[1], v[2], v[3]);
    ASSERT_TRUE(OpenMesh::IO::write_mesh(om, (dir / "t.om").string()));
  }
  for (const char* ext : {"obj", "off", "ply", "stl", "om"}) {
    auto m = mesh_file((dir / (std::string("t.") + ext)).string());
    expect_tetrahedron(*m, ext);
  }
  fs::remove_all(dir);
}

TEST(MeshFile, RelativePathIsFoundNextToTheScene) {
  const fs::path dir = folder();
  write(dir / "model.obj", kObj);
  auto m = mesh_file("model.obj", (dir / "scene.pov").string());
  expect_tetrahedron(*m, "obj");
  fs::remove_all(dir);
}

TEST(MeshFile, MissingOrMalformedFileIsAnErrorAtTheFileParameter) {
  const fs::path dir = folder();
  try {
    mesh_file((dir / "nothing.obj").string());
    ADD_FAILURE() << "no error";
  } catch (const KernelError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot open mesh file"), std::string::npos) << e.what();
    EXPECT_EQ(e.where().line, 3);
    EXPECT_EQ(e.where().column, 7);
  }
  write(dir / "bad.obj", "this is not a mesh\n");
  EXPECT_THROW(mesh_file((dir / "bad.obj").string()), KernelError);
  write(dir / "bad.xyz", kObj);
  EXPECT_THROW(mesh_file((dir / "bad.xyz").string()), KernelError);  // not a format OpenMesh reads
  fs::remove_all(dir);
}

}  // namespace
}  // namespace vermeer
