#pragma once
// What the mesh plugins share: a triangle mesh as flat arrays in double,
// handed to the kernel as native triangles (Primitive::triangles), with the
// double-precision refinement the kernel asks for, corner normals and uvs,
// the inside_vector rule, and an OpenMesh mesh type in double. The
// constructors of mesh2.cpp and mesh.cpp fill the arrays.

#include "terminator_lift.hpp"
#include "triangle_math.hpp"

#include <vermeer/primitive.hpp>

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <array>
#include <cstdint>
#include <vector>

namespace vermeer::plugin_support {

struct DoubleTraits : public OpenMesh::DefaultTraits {
  typedef OpenMesh::Vec3d Point;
  typedef OpenMesh::Vec3d Normal;
  VertexAttributes(OpenMesh::Attributes::Normal);
  FaceAttributes(OpenMesh::Attributes::Normal);
};
using OMesh = OpenMesh::TriMesh_ArrayKernelT<DoubleTraits>;

class TriangleMesh : public Primitive {
 public:
  Bounds3 bounds() const override { return bounds_; }

  bool triangles(TriangleArrays& out) const noexcept override {
    out.positions = positions_.data();
    out.vertex_count = positions_.size() / 3;
    out.indices = indices_.data();
    out.triangle_count = indices_.size() / 3;
    return true;
  }

  bool intersect_triangle(const Ray& ray, std::size_t index, double t_min, double t_max,
                          SurfaceHit& hit) const noexcept override {
    if (index >= indices_.size() / 3) return false;
    Vec3 p0, p1, p2;
    corners(index, p0, p1, p2);
    TriangleHit h;
    if (!watertight_triangle_hit(ray, t_min, t_max, p0, p1, p2, h)) return false;
    fill(index, h, p0, p1, p2, hit);
    return true;
  }

  bool intersect(const Ray& ray, double t_min, double t_max, SurfaceHit& hit) const noexcept override {
    bool found = false;
    for (std::size_t i = 0; i < indices_.size() / 3; ++i) {
      Vec3 p0, p1, p2;
      corners(i, p0, p1, p2);
      TriangleHit h;
      if (!intersect_triangle_test(ray, t_min, t_max, p0, p1, p2, h)) continue;
      t_max = h.t;
      fill(i, h, p0, p1, p2, hit);
      found = true;
    }
    return found;
  }

  bool inside(const Vec3& p) const noexcept override {
    if (inside_vector_ == Vec3{0}) return false;
    int crossings = 0;
    const Ray ray{p, inside_vector_};
    for (std::size_t i = 0; i < indices_.size() / 3; ++i) {
      Vec3 p0, p1, p2;
      corners(i, p0, p1, p2);
      TriangleHit h;
      if (intersect_triangle_test(ray, 0, kInfinity, p0, p1, p2, h)) ++crossings;
    }
    return crossings % 2 == 1;
  }

 protected:
  static bool intersect_triangle_test(const Ray& ray, double t_min, double t_max, const Vec3& p0, const Vec3& p1,
                                      const Vec3& p2, TriangleHit& h) noexcept {
    return watertight_triangle_hit(ray, t_min, t_max, p0, p1, p2, h);
  }
  void corners(std::size_t i, Vec3& p0, Vec3& p1, Vec3& p2) const noexcept {
    auto at = [&](std::uint32_t v) { return Vec3{positions_[3 * v], positions_[3 * v + 1], positions_[3 * v + 2]}; };
    p0 = at(indices_[3 * i]);
    p1 = at(indices_[3 * i + 1]);
    p2 = at(indices_[3 * i + 2]);
  }
  void fill(std::size_t i, const TriangleHit& h, const Vec3& p0, const Vec3& p1, const Vec3& p2, SurfaceHit& hit) const noexcept {
    hit.t = h.t;
    hit.point = triangle_point(h, p0, p1, p2, hit.point_error);
    Vec3 n{0};
    hit.lift_front = hit.lift_back = Vec3{0};
    if (!corner_normals_.empty()) {
      const Vec3 corner_normals[3] = {corner_normals_[3 * i], corner_normals_[3 * i + 1], corner_normals_[3 * i + 2]};
      n = h.b0 * corner_normals[0] + h.b1 * corner_normals[1] + h.b2 * corner_normals[2];
      set_terminator_lifts(hit, {p0, p1, p2}, corner_normals, {h.b0, h.b1, h.b2});
    }
    if (!(glm::length(n) > 0)) n = glm::cross(p1 - p0, p2 - p0);
    hit.normal = n;
    hit.uv = corner_uvs_.empty()
                 ? Vec2{h.b1, h.b2}
                 : h.b0 * corner_uvs_[3 * i] + h.b1 * corner_uvs_[3 * i + 1] + h.b2 * corner_uvs_[3 * i + 2];
    hit.texture[0] = hit.texture[1] = hit.texture[2] = -1;
    hit.texture_weight[0] = 1;
    hit.texture_weight[1] = hit.texture_weight[2] = 0;
    if (!corner_textures_.empty()) {
      const std::array<int, 3>& t = corner_textures_[i];
      if (t[0] == t[1] && t[1] == t[2]) {  // the face's own texture, or none (-1)
        hit.texture[0] = t[0];
      } else {  // the corners' textures, interpolated (POV-Ray's three texture indices)
        for (int k = 0; k < 3; ++k) hit.texture[k] = t[k];
        hit.texture_weight[0] = h.b0;
        hit.texture_weight[1] = h.b1;
        hit.texture_weight[2] = h.b2;
      }
    }
  }

  void compute_bounds() {
    for (std::size_t i = 0; i + 2 < positions_.size(); i += 3)
      bounds_.extend(Vec3{positions_[i], positions_[i + 1], positions_[i + 2]});
  }

  std::vector<double> positions_;
  std::vector<std::uint32_t> indices_;
  std::vector<Vec3> corner_normals_;
  std::vector<Vec2> corner_uvs_;
  /// Per triangle, the texture-list index of each corner (all three equal
  /// for a face's own texture, -1 for the object's); empty: no list.
  std::vector<std::array<int, 3>> corner_textures_;
  Vec3 inside_vector_{0};
  Bounds3 bounds_;
};

}  // namespace vermeer::plugin_support
