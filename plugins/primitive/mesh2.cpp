/// @plugin mesh2
/// A triangle mesh in POV-Ray's mesh2 form (POV-Ray 3.7 documentation,
/// "Mesh2"), built through OpenMesh and intersected natively by the
/// kernel's Embree scene.
///
/// | parameter      | type        | placement | default  | meaning                                           |
/// |----------------|-------------|-----------|----------|---------------------------------------------------|
/// | vertex_vectors | vector list | named     | required | the vertices                                      |
/// | face_indices   | vector list | named     | required | three vertex indices per triangle                 |
/// | normal_vectors | vector list | named     | empty    | normals; with them the mesh is smooth             |
/// | normal_indices | vector list | named     | empty    | normal indices per triangle (default: face_indices) |
/// | uv_vectors     | vector list | named     | empty    | uv coordinates                                    |
/// | uv_indices     | vector list | named     | empty    | uv indices per triangle (default: face_indices)   |
/// | inside_vector  | vector      | named     | <0,0,0>  | direction of the inside test; zero: no inside     |
/// | smooth         | bool        | named     | off      | (extension) vertex normals computed by OpenMesh   |
/// | face_textures  | vector list | named     | empty    | per face <a, b, c>: texture_list indices of its corners (-1: none) |
///
/// Faces that repeat a vertex or have zero area, and faces that repeat
/// another face's vertices, are dropped (POV-Ray drops degenerate
/// triangles with a warning; so do we, through ParameterMap::warn). OpenMesh refuses a face that would make an
/// edge non-manifold; such a face keeps its own copies of its vertices, so
/// every valid triangle is kept. `face_textures` (filled by the language from
/// the texture indices after each face of `face_indices`, which index the
/// mesh2's `texture_list`) gives each face its texture, or its corners'
/// textures to interpolate; the kernel shades with the object's list.
///
/// Inside (POV-Ray "inside_vector"): a point is inside when a ray from it
/// along inside_vector crosses the surface an odd number of times; without
/// inside_vector nothing is inside. Intersection outside the kernel's
/// native path (in CSG, or the inside test) tests every triangle: fine for
/// small meshes, slow for large ones.
#include "support/triangle_mesh.hpp"

#include <vermeer/plugin.hpp>


#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <string>
#include <vector>

namespace {

using namespace vermeer;
using namespace vermeer::plugin_support;

std::array<int, 3> indices_of(const Vec3& v) {
  return {static_cast<int>(v.x), static_cast<int>(v.y), static_cast<int>(v.z)};
}

class Mesh2 final : public TriangleMesh {
 public:
  explicit Mesh2(const ParameterMap& p) {
    const VectorList& vertices = p.get_vector_list("vertex_vectors");
    const VectorList& faces = p.get_vector_list("face_indices");
    const VectorList& normals = p.get_vector_list("normal_vectors");
    const VectorList& normal_indices = p.get_vector_list("normal_indices");
    const VectorList& uvs = p.get_vector_list("uv_vectors");
    const VectorList& uv_indices = p.get_vector_list("uv_indices");
    const VectorList& face_textures = p.get_vector_list("face_textures");
    if (!face_textures.empty() && face_textures.size() != faces.size())
      throw ParameterError("face_textures must have one entry per face (" + std::to_string(faces.size()) + ")",
                           p.where("face_textures"));
    inside_vector_ = p.get_vector("inside_vector");
    const bool smooth = p.get_bool("smooth");
    if (!normal_indices.empty() && normal_indices.size() != faces.size())
      throw ParameterError("normal_indices must have one entry per face (" + std::to_string(faces.size()) + ")",
                           p.where("normal_indices"));
    if (!uv_indices.empty() && uv_indices.size() != faces.size())
      throw ParameterError("uv_indices must have one entry per face (" + std::to_string(faces.size()) + ")",
                           p.where("uv_indices"));

    auto check_index = [&](double value, std::size_t size, const char* list, const char* of) {
      if (value < 0 || value != std::floor(value) || value >= static_cast<double>(size))
        throw ParameterError(std::string(list) + " refers to " + of + " " + std::to_string(static_cast<long long>(value)) +
                                 ", but there are " + std::to_string(size),
                             p.where(list));
    };
    OMesh mesh;
    std::vector<OMesh::VertexHandle> handles;
    handles.reserve(vertices.size());
    for (const Vec3& v : vertices) handles.push_back(mesh.add_vertex(OMesh::Point(v.x, v.y, v.z)));
    std::set<std::array<int, 3>> seen;
    std::size_t degenerate = 0;
    // Corner attributes per kept face, in OpenMesh face order.
    std::vector<std::array<int, 3>> face_normals, face_uvs, face_texture_indices;
    for (std::size_t f = 0; f < faces.size(); ++f) {
      const Vec3& face = faces[f];
      for (int k = 0; k < 3; ++k) check_index(face[k], vertices.size(), "face_indices", "vertex");
      std::array<int, 3> idx = indices_of(face);
      if (idx[0] == idx[1] || idx[1] == idx[2] || idx[0] == idx[2] ||
          glm::length(glm::cross(vertices[static_cast<std::size_t>(idx[1])] - vertices[static_cast<std::size_t>(idx[0])],
                                 vertices[static_cast<std::size_t>(idx[2])] - vertices[static_cast<std::size_t>(idx[0])])) == 0) {
        ++degenerate;
        continue;
      }
      std::array<int, 3> key = idx;
      std::sort(key.begin(), key.end());
      if (!seen.insert(key).second) continue;
      OMesh::FaceHandle fh = mesh.add_face(handles[static_cast<std::size_t>(idx[0])], handles[static_cast<std::size_t>(idx[1])],
                                           handles[static_cast<std::size_t>(idx[2])]);
      if (!fh.is_valid()) {
        // A complex edge: the face gets its own vertices.
        std::vector<OMesh::VertexHandle> own;
        for (int k = 0; k < 3; ++k) {
          // A copy: add_vertex may grow the point array the reference would point into.
          const OMesh::Point q = mesh.point(handles[static_cast<std::size_t>(idx[k])]);
          own.push_back(mesh.add_vertex(q));
        }
        fh = mesh.add_face(own);
        if (!fh.is_valid()) continue;
      }
      std::array<int, 3> n{-1, -1, -1}, uv{-1, -1, -1};
      if (!normals.empty()) {
        const Vec3& ni = normal_indices.empty() ? face : normal_indices[f];
        for (int k = 0; k < 3; ++k) check_index(ni[k], normals.size(), normal_indices.empty() ? "face_indices" : "normal_indices", "normal");
        n = indices_of(ni);
      }
      if (!uvs.empty()) {
        const Vec3& ui = uv_indices.empty() ? face : uv_indices[f];
        for (int k = 0; k < 3; ++k) check_index(ui[k], uvs.size(), uv_indices.empty() ? "face_indices" : "uv_indices", "uv");
        uv = indices_of(ui);
      }
      face_normals.push_back(n);
      face_uvs.push_back(uv);
      if (!face_textures.empty()) face_texture_indices.push_back(indices_of(face_textures[f]));
    }
    if (mesh.n_faces() == 0) throw ParameterError("mesh2 has no triangle that is not degenerate", p.where("face_indices"));
    if (degenerate > 0)
      p.warn(std::to_string(degenerate) + (degenerate == 1 ? " face has" : " faces have") +
                 " no area (a repeated or collinear vertex) and " + (degenerate == 1 ? "was" : "were") + " dropped",
             p.where("face_indices"));
    if (smooth && normals.empty()) {
      mesh.update_face_normals();
      mesh.update_vertex_normals();
    }

    // Flat arrays for the kernel, in OpenMesh's face order.
    positions_.reserve(3 * mesh.n_vertices());
    for (auto vh : mesh.vertices()) {
      const OMesh::Point& q = mesh.point(vh);
      positions_.insert(positions_.end(), {q[0], q[1], q[2]});
    }
    indices_.reserve(3 * mesh.n_faces());
    const bool smooth_normals = !normals.empty() || smooth;
    if (smooth_normals) corner_normals_.reserve(3 * mesh.n_faces());
    if (!uvs.empty()) corner_uvs_.reserve(3 * mesh.n_faces());
    std::size_t f = 0;
    for (auto fh : mesh.faces()) {
      int k = 0;
      for (auto vh : mesh.fv_range(fh)) {
        indices_.push_back(static_cast<std::uint32_t>(vh.idx()));
        if (!normals.empty()) corner_normals_.push_back(normals[static_cast<std::size_t>(face_normals[f][k])]);
        else if (smooth) {
          const OMesh::Normal& nn = mesh.normal(vh);
          corner_normals_.push_back(Vec3{nn[0], nn[1], nn[2]});
        }
        if (!uvs.empty()) {
          const Vec3& t = uvs[static_cast<std::size_t>(face_uvs[f][k])];
          corner_uvs_.push_back(Vec2{t.x, t.y});
        }
        ++k;
      }
      if (!face_texture_indices.empty()) corner_textures_.push_back(face_texture_indices[f]);
      ++f;
    }
    compute_bounds();
  }
};

const vm_param_decl kParams[] = {
    required("vertex_vectors", VM_PARAM_VECTOR_LIST, "the vertices: vertex_vectors { count, <x,y,z>, ... }"),
    required("face_indices", VM_PARAM_VECTOR_LIST, "three vertex indices per triangle"),
    vm_param_decl{"normal_vectors", VM_PARAM_VECTOR_LIST, 0, 0, {0, 0, 0, 0, 0}, nullptr, "normals (the mesh is smooth with them)"},
    vm_param_decl{"normal_indices", VM_PARAM_VECTOR_LIST, 0, 0, {0, 0, 0, 0, 0}, nullptr, "normal indices per triangle; default face_indices"},
    vm_param_decl{"uv_vectors", VM_PARAM_VECTOR_LIST, 0, 0, {0, 0, 0, 0, 0}, nullptr, "uv coordinates"},
    vm_param_decl{"uv_indices", VM_PARAM_VECTOR_LIST, 0, 0, {0, 0, 0, 0, 0}, nullptr, "uv indices per triangle; default face_indices"},
    with_default("inside_vector", Vec3{0}, "direction of the ray the inside test casts; zero: nothing is inside"),
    flag("smooth", "(extension) interpolate vertex normals computed from the faces"),
    vm_param_decl{"face_textures", VM_PARAM_VECTOR_LIST, 0, 0, {0, 0, 0, 0, 0}, nullptr,
                  "per face <a, b, c>, texture_list indices of its corners, equal for one texture, -1 for none "
                  "(the language fills it from face_indices)"},
};

}  // namespace

VERMEER_PRIMITIVE_PLUGIN(Mesh2, "mesh2", "a triangle mesh (POV-Ray's mesh2)", kParams)
