/// @plugin mesh
/// A triangle mesh read from a file (an extension of POV-Ray's `mesh`):
/// `mesh { file "model.obj" [smooth] [inside_vector <v>] }`. Formats are
/// what OpenMesh reads: OBJ, PLY, OFF, STL, OM. Polygons are triangulated
/// by OpenMesh; zero-area triangles are dropped. A relative path is looked
/// up next to the scene file that names it, then in the working folder.
/// POV-Ray's own `mesh { triangle { ... } ... }` form is not supported yet
/// (the parameter model has no list of blocks); use mesh2.
///
/// | parameter     | type   | placement | default  | meaning                                          |
/// |---------------|--------|-----------|----------|--------------------------------------------------|
/// | file          | string | named     | required | the mesh file                                    |
/// | smooth        | bool   | named     | off      | interpolate normals: the file's, or computed     |
/// | inside_vector | vector | named     | <0,0,0>  | direction of the inside test; zero: no inside    |
///
/// A missing or unreadable file, or one with no triangle, is an error at
/// the `file` parameter.
#include "support/triangle_mesh.hpp"

#include <vermeer/plugin.hpp>

#include <OpenMesh/Core/IO/MeshIO.hh>

#include <filesystem>
#include <string>

namespace {

using namespace vermeer;
using namespace vermeer::plugin_support;
namespace fs = std::filesystem;

fs::path resolve(const std::string& name, const SourceLocation& where) {
  const fs::path path(name);
  if (path.is_absolute()) return path;
  if (!where.file.empty()) {
    const fs::path beside = fs::path(where.file).parent_path() / path;
    std::error_code ec;
    if (fs::exists(beside, ec)) return beside;
  }
  return path;
}

class Mesh final : public TriangleMesh {
 public:
  explicit Mesh(const ParameterMap& p) {
    const std::string name = p.get_string("file");
    const bool smooth = p.get_bool("smooth");
    inside_vector_ = p.get_vector("inside_vector");
    const fs::path path = resolve(name, p.where("file"));
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) throw ParameterError("cannot open mesh file '" + name + "'", p.where("file"));
    OMesh mesh;
    mesh.request_vertex_normals();
    OpenMesh::IO::Options options = OpenMesh::IO::Options::VertexNormal;
    if (!OpenMesh::IO::read_mesh(mesh, path.string(), options))
      throw ParameterError("cannot read mesh file '" + name + "' (OBJ, PLY, OFF, STL and OM are read)", p.where("file"));
    const bool file_normals = options.check(OpenMesh::IO::Options::VertexNormal);
    if (smooth && !file_normals) {
      mesh.update_face_normals();
      mesh.update_vertex_normals();
    }
    for (auto vh : mesh.vertices()) {
      const OMesh::Point& q = mesh.point(vh);
      positions_.insert(positions_.end(), {q[0], q[1], q[2]});
    }
    for (auto fh : mesh.faces()) {
      std::uint32_t idx[3];
      Vec3 corner[3];
      int k = 0;
      for (auto vh : mesh.fv_range(fh)) {
        if (k < 3) {
          idx[k] = static_cast<std::uint32_t>(vh.idx());
          const OMesh::Point& q = mesh.point(vh);
          corner[k] = Vec3{q[0], q[1], q[2]};
        }
        ++k;
      }
      if (k != 3 || glm::length(glm::cross(corner[1] - corner[0], corner[2] - corner[0])) == 0) continue;
      indices_.insert(indices_.end(), {idx[0], idx[1], idx[2]});
      if (smooth)
        for (std::uint32_t v : idx) {
          const OMesh::Normal& n = mesh.normal(OMesh::VertexHandle(static_cast<int>(v)));
          corner_normals_.push_back(Vec3{n[0], n[1], n[2]});
        }
    }
    if (indices_.empty()) throw ParameterError("mesh file '" + name + "' has no triangle", p.where("file"));
    compute_bounds();
  }
};

const vm_param_decl kParams[] = {
    vm_param_decl{"file", VM_PARAM_STRING, 0, 1, {0, 0, 0, 0, 0}, nullptr, "the mesh file: OBJ, PLY, OFF, STL or OM"},
    flag("smooth", "interpolate vertex normals (the file's, or computed from the faces)"),
    with_default("inside_vector", Vec3{0}, "direction of the ray the inside test casts; zero: nothing is inside"),
};

}  // namespace

VERMEER_PRIMITIVE_PLUGIN(Mesh, "mesh", "a triangle mesh read from a file (OBJ, PLY, OFF, STL, OM)", kParams)
