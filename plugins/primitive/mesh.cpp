/// @plugin mesh
/// A triangle mesh (POV-Ray 3.7 documentation, "Mesh"): `mesh { triangle
/// { <a>, <b>, <c> } smooth_triangle { <a>, <na>, <b>, <nb>, <c>, <nc> } ...
/// [inside_vector <v>] }`, or, as an extension, read from a file:
/// `mesh { file "model.obj" [smooth] [inside_vector <v>] }`. File formats
/// are what OpenMesh reads: OBJ, PLY, OFF, STL, OM; polygons are
/// triangulated by OpenMesh. A relative path is looked up next to the scene
/// file that names it, then in the working folder. Zero-area triangles are
/// dropped (with a warning that counts them when written inline). A
/// triangle's own texture (`triangle { a, b, c texture { T } }`) wins over
/// the mesh's, as in POV-Ray; `texture_list { T1, T2, T3 }` gives its
/// corners a texture each, lit and blended by the hit's barycentric
/// weights (POV-Ray's Parse_Mesh_Texture and Mesh::Determine_Textures). The
/// language puts the textures in the object's texture list and their
/// indices, one entry per block, in `triangle_textures` /
/// `smooth_triangle_textures`: <i, i, i> for one texture, the corners'
/// <i1, i2, i3>, -1 for none.
///
/// | parameter                 | type        | placement | default  | meaning                                  |
/// |---------------------------|-------------|-----------|----------|------------------------------------------|
/// | component_triangle        | vector list | named     | none     | `triangle { <a>, <b>, <c> }` blocks      |
/// | component_smooth_triangle | vector list | named     | none     | `smooth_triangle { ... }` blocks         |
/// | file                      | string      | named     | none     | the mesh file (instead of triangles)     |
/// | smooth                    | bool        | named     | off      | interpolate a file's normals, or computed ones |
/// | inside_vector             | vector      | named     | <0,0,0>  | direction of the inside test; zero: no inside |
/// | triangle_textures         | vector list | named     | none     | per triangle block, its corners' texture indices |
/// | smooth_triangle_textures  | vector list | named     | none     | per smooth_triangle block, likewise      |
///
/// A missing or unreadable file, or a mesh with no triangle, is an error.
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
    inside_vector_ = p.get_vector("inside_vector");
    const bool smooth = p.get_bool("smooth");
    // (The loader fills an empty list for each undeclared one: ask what the scene gave.)
    const bool inline_triangles = p.given("component_triangle") || p.given("component_smooth_triangle");
    if (p.given("file") && inline_triangles)
      throw ParameterError("a mesh takes either a file or triangles, not both", p.where("file"));
    if (inline_triangles) {
      read_triangles(p);
      return;
    }
    if (!p.given("file")) throw ParameterError("a mesh needs triangles or a file", p.owner());
    const std::string name = p.get_string("file");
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

 private:
  /// The language's entries (scene_builder's component_entry): <n>, the n
  /// values, then four vectors of a transformation a mesh's triangles never have.
  void read_triangles(const ParameterMap& p) {
    struct Face {
      Vec3 v[3], n[3];
      bool smooth;
      int texture[3];  ///< its corners' textures (all three alike: the face's), -1 none
    };
    std::vector<Face> faces;
    bool any_texture = false;
    for (const char* name : {"component_triangle", "component_smooth_triangle"}) {
      if (!p.given(name)) continue;
      const VectorList& list = p.get_vector_list(name);
      const bool smooth_entry = name[10] == 's';
      // The triangles' own textures, one entry per block in order (the language's).
      const char* textures_name = smooth_entry ? "smooth_triangle_textures" : "triangle_textures";
      const VectorList& textures = p.get_vector_list(textures_name);
      std::size_t block = 0;
      const std::size_t values = smooth_entry ? 6 : 3;
      for (std::size_t i = 0; i < list.size();) {
        const std::size_t n = static_cast<std::size_t>(list[i].x);
        if (n != values || i + 1 + n + 4 > list.size())
          throw ParameterError(std::string(smooth_entry ? "smooth_triangle takes three corners, each with a normal"
                                                        : "triangle takes three corners") +
                                   ", found " + std::to_string(n) + " values",
                               p.where(name));
        const Vec3* v = &list[i + 1];
        Face f{};
        f.smooth = smooth_entry;
        f.texture[0] = f.texture[1] = f.texture[2] = -1;
        if (!textures.empty()) {
          if (block >= textures.size())
            throw ParameterError(std::string(textures_name) + " has fewer entries than there are triangles",
                                 p.where(textures_name));
          const Vec3& t = textures[block];
          for (int k = 0; k < 3; ++k) {
            f.texture[k] = static_cast<int>(t[k]);
            any_texture = any_texture || f.texture[k] >= 0;
          }
          if ((f.texture[0] < 0) != (f.texture[1] < 0) || (f.texture[0] < 0) != (f.texture[2] < 0))
            throw ParameterError(std::string(textures_name) + ": a triangle names a texture for some corners only",
                                 p.where(textures_name));
        }
        ++block;
        for (int k = 0; k < 3; ++k) {
          f.v[k] = smooth_entry ? v[2 * k] : v[k];
          f.n[k] = smooth_entry ? v[2 * k + 1] : Vec3{0};
        }
        faces.push_back(f);
        i += 1 + n + 4;
      }
    }
    bool any_smooth = false;
    for (const Face& f : faces) any_smooth = any_smooth || f.smooth;
    std::size_t degenerate = 0;
    for (const Face& f : faces) {
      const Vec3 normal = glm::cross(f.v[1] - f.v[0], f.v[2] - f.v[0]);
      if (!(glm::length(normal) > 0)) {
        ++degenerate;
        continue;
      }
      const auto base = static_cast<std::uint32_t>(positions_.size() / 3);
      for (int k = 0; k < 3; ++k) positions_.insert(positions_.end(), {f.v[k].x, f.v[k].y, f.v[k].z});
      indices_.insert(indices_.end(), {base, base + 1, base + 2});
      if (any_texture) corner_textures_.push_back({f.texture[0], f.texture[1], f.texture[2]});
      if (any_smooth)
        for (int k = 0; k < 3; ++k)
          // A flat triangle among smooth ones keeps its face normal; so does
          // a smooth corner whose normal is zero (POV-Ray's fallback).
          corner_normals_.push_back(f.smooth && glm::length(f.n[k]) > 0 ? f.n[k] : glm::normalize(normal));
    }
    if (degenerate > 0)
      p.warn("mesh: " + std::to_string(degenerate) + " degenerate triangle" + (degenerate == 1 ? "" : "s") + " dropped",
             p.owner());
    if (indices_.empty()) throw ParameterError("the mesh has no triangle with an area", p.owner());
    compute_bounds();
  }
};

const vm_param_decl kParams[] = {
    vm_param_decl{"component_triangle", VM_PARAM_VECTOR_LIST, 0, 0, {0, 0, 0, 0, 0}, nullptr,
                  "triangle { <a>, <b>, <c> } blocks"},
    vm_param_decl{"component_smooth_triangle", VM_PARAM_VECTOR_LIST, 0, 0, {0, 0, 0, 0, 0}, nullptr,
                  "smooth_triangle { <a>, <na>, <b>, <nb>, <c>, <nc> } blocks"},
    vm_param_decl{"file", VM_PARAM_STRING, 0, 0, {0, 0, 0, 0, 0}, "", "(extension) the mesh file: OBJ, PLY, OFF, STL or OM"},
    flag("smooth", "interpolate vertex normals (the file's, or computed from the faces)"),
    with_default("inside_vector", Vec3{0}, "direction of the ray the inside test casts; zero: nothing is inside"),
    vm_param_decl{"triangle_textures", VM_PARAM_VECTOR_LIST, 0, 0, {0, 0, 0, 0, 0}, nullptr,
                  "per triangle block, its corners' indices in the object's texture list (all three alike for "
                  "one texture), -1 for none (the language fills it)"},
    vm_param_decl{"smooth_triangle_textures", VM_PARAM_VECTOR_LIST, 0, 0, {0, 0, 0, 0, 0}, nullptr,
                  "per smooth_triangle block, likewise"},
};

}  // namespace

VERMEER_PRIMITIVE_PLUGIN(Mesh, "mesh", "a triangle mesh: triangles, or a file (OBJ, PLY, OFF, STL, OM)", kParams)
