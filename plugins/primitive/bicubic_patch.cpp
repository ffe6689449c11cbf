/// @plugin bicubic_patch
/// A bicubic Bézier patch (POV-Ray 3.7 documentation, "Bicubic Patch"):
/// `bicubic_patch { type 0|1 [flatness f] [u_steps u] [v_steps v]
/// <p00>, <p01>, ..., <p33> }`, sixteen control points row by row.
///
/// | parameter | type        | placement  | default  | meaning                                        |
/// |-----------|-------------|------------|----------|------------------------------------------------|
/// | points    | vector list | positional | required | the 16 control points, row by row              |
/// | type      | int         | named      | 0        | 0 or 1 (above 1 is 1, as POV-Ray); both are triangulated |
/// | flatness  | float       | named      | 0        | accepted; the full subdivision is always used  |
/// | u_steps   | int         | named      | 0        | 2^u_steps columns of quads (up to 2^10)        |
/// | v_steps   | int         | named      | 0        | 2^v_steps rows of quads (up to 2^10)           |
/// | uv_vectors| vector list | named      | none     | the texture uv of the corners (0,0), (1,0), (1,1), (0,1) |
///
/// POV-Ray renders a patch as triangles (bezier.cpp, bezier_tree_builder):
/// it halves the patch u_steps times in u and v_steps times in v (stopping
/// early where a piece is within `flatness` of flat) and takes each piece's
/// four corners, which lie on the surface, as two triangles (diagonal from
/// (u0, v0) to (u1, v1)), with the patch's own normals at those corners
/// interpolated. This plugin builds the full subdivision, a regular grid of
/// 2^u_steps by 2^v_steps quads, the same way, and hands it to the kernel
/// as native triangles; normals and uv come from the patch's Bernstein
/// form at the grid points. With the default steps of 0 a patch is its
/// four corners. `uv_vectors` maps (u, v) bilinearly onto the four given
/// corners (POV-Ray's Compute_Texture_UV). A patch has no inside (POV-Ray's Inside_Bicubic_Patch).
#include "support/triangle_mesh.hpp"

#include <vermeer/plugin.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

namespace {

using namespace vermeer;
using namespace vermeer::plugin_support;

/// The cubic Bernstein weights at t and their derivatives.
void bernstein(double t, double b[4], double db[4]) {
  const double s = 1 - t;
  b[0] = s * s * s;
  b[1] = 3 * t * s * s;
  b[2] = 3 * t * t * s;
  b[3] = t * t * t;
  db[0] = -3 * s * s;
  db[1] = 3 * s * s - 6 * t * s;
  db[2] = 6 * t * s - 3 * t * t;
  db[3] = 3 * t * t;
}

using Patch = std::array<std::array<Vec3, 4>, 4>;  ///< [u][v], POV-Ray's Control_Points order

/// de Casteljau halves of a cubic's four points.
void halve(const Vec3 (&p)[4], Vec3 (&a)[4], Vec3 (&b)[4]) {
  const Vec3 p01 = 0.5 * (p[0] + p[1]), p12 = 0.5 * (p[1] + p[2]), p23 = 0.5 * (p[2] + p[3]);
  const Vec3 p012 = 0.5 * (p01 + p12), p123 = 0.5 * (p12 + p23), mid = 0.5 * (p012 + p123);
  a[0] = p[0]; a[1] = p01; a[2] = p012; a[3] = mid;
  b[0] = mid; b[1] = p123; b[2] = p23; b[3] = p[3];
}
/// Halves in u (the first index).
void split_u(const Patch& p, Patch& a, Patch& b) {
  for (int j = 0; j < 4; ++j) {
    Vec3 col[4] = {p[0][j], p[1][j], p[2][j], p[3][j]}, ca[4], cb[4];
    halve(col, ca, cb);
    for (int i = 0; i < 4; ++i) { a[i][j] = ca[i]; b[i][j] = cb[i]; }
  }
}
/// Halves in v (the second index).
void split_v(const Patch& p, Patch& a, Patch& b) {
  for (int i = 0; i < 4; ++i) {
    Vec3 row[4] = {p[i][0], p[i][1], p[i][2], p[i][3]}, ra[4], rb[4];
    halve(row, ra, rb);
    for (int j = 0; j < 4; ++j) { a[i][j] = ra[j]; b[i][j] = rb[j]; }
  }
}

/// POV-Ray's determine_subpatch_flatness: the largest distance of the
/// control points from the plane of three distinct corners; negative when
/// no three distinct corners span a plane.
double flatness_of(const Patch& p) {
  const Vec3 corners[4] = {p[0][0], p[0][3], p[3][3], p[3][0]};
  for (int a = 0; a < 4; ++a)
    for (int b = a + 1; b < 4; ++b)
      for (int c = b + 1; c < 4; ++c) {
        Vec3 n = glm::cross(corners[b] - corners[a], corners[c] - corners[a]);
        const double len = glm::length(n);
        if (!(len > 1e-10 * (glm::length(corners[b] - corners[a]) * glm::length(corners[c] - corners[a])))) continue;
        n /= len;
        double dist = 0;
        for (const auto& row : p)
          for (const Vec3& q : row) dist = std::max(dist, std::abs(glm::dot(q - corners[a], n)));
        return dist;
      }
  return -1;
}

class BicubicPatch final : public TriangleMesh {
 public:
  explicit BicubicPatch(const ParameterMap& p) {
    const VectorList& list = p.get_vector_list("points");
    if (list.size() != 16)
      throw ParameterError("bicubic_patch takes 16 control points, found " + std::to_string(list.size()), p.where("points"));
    const int type = p.get_int("type");
    if (type < 0) throw ParameterError("bicubic_patch type must be 0 or 1", p.where("type"));
    if (type > 1) p.warn("bicubic_patch type above 1 is type 1", p.where("type"));
    flatness_ = p.get_float("flatness");
    u_steps_ = p.get_int("u_steps");
    v_steps_ = p.get_int("v_steps");
    if (u_steps_ < 0 || v_steps_ < 0) throw ParameterError("u_steps and v_steps must not be negative", p.where("u_steps"));
    if (u_steps_ > 10 || v_steps_ > 10) p.warn("bicubic_patch steps above 10 are 10", p.where("u_steps"));
    u_steps_ = std::min(u_steps_, 10);
    v_steps_ = std::min(v_steps_, 10);
    for (int i = 0; i < 16; ++i) control_[i / 4][i % 4] = list[static_cast<std::size_t>(i)];
    if (p.given("uv_vectors")) {
      const VectorList& st = p.get_vector_list("uv_vectors");
      if (st.size() != 4) throw ParameterError("uv_vectors takes four corners' uv", p.where("uv_vectors"));
      for (int k = 0; k < 4; ++k) st_[k] = Vec2{st[static_cast<std::size_t>(k)].x, st[static_cast<std::size_t>(k)].y};
    }
    build(control_, 0, 1, 0, 1, 0);
    if (indices_.empty()) throw ParameterError("the bicubic_patch has no area", p.where("points"));
    compute_bounds();
  }

 private:
  /// POV-Ray's bezier_tree_builder: halve until flat enough or u_steps
  /// and v_steps deep, then the piece's corners make two triangles.
  void build(const Patch& piece, double u0, double u1, double v0, double v1, int depth) {
    const double flat = flatness_of(piece);
    const bool leaf = (flat >= 0 && flat < flatness_) || (depth >= u_steps_ && depth >= v_steps_);
    if (leaf) {
      add_quad(piece, u0, u1, v0, v1);
      return;
    }
    Patch a, b;
    if (depth >= u_steps_) {
      split_v(piece, a, b);
      build(a, u0, u1, v0, 0.5 * (v0 + v1), depth + 1);
      build(b, u0, u1, 0.5 * (v0 + v1), v1, depth + 1);
    } else if (depth >= v_steps_) {
      split_u(piece, a, b);
      build(a, u0, 0.5 * (u0 + u1), v0, v1, depth + 1);
      build(b, 0.5 * (u0 + u1), u1, v0, v1, depth + 1);
    } else {
      Patch aa, ab, ba, bb;
      split_u(piece, a, b);
      split_v(a, aa, ab);
      split_v(b, ba, bb);
      const double um = 0.5 * (u0 + u1), vm = 0.5 * (v0 + v1);
      build(aa, u0, um, v0, vm, depth + 1);
      build(ab, u0, um, vm, v1, depth + 1);
      build(ba, um, u1, v0, vm, depth + 1);
      build(bb, um, u1, vm, v1, depth + 1);
    }
  }

  /// The patch's normal at (u, v) (POV-Ray's bezier_value): dP/du x dP/dv.
  Vec3 normal_at(double u, double v) const {
    double bu[4], dbu[4], bv[4], dbv[4];
    bernstein(u, bu, dbu);
    bernstein(v, bv, dbv);
    Vec3 du{0}, dv{0};
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) {
        du += dbu[i] * bv[j] * control_[i][j];
        dv += bu[i] * dbv[j] * control_[i][j];
      }
    return glm::cross(du, dv);
  }

  void add_quad(const Patch& piece, double u0, double u1, double v0, double v1) {
    // POV-Ray's leaf corners: (u0, v0), (u0, v1), (u1, v1), (u1, v0).
    const Vec3 corner[4] = {piece[0][0], piece[0][3], piece[3][3], piece[3][0]};
    const Vec2 uv[4] = {{u0, v0}, {u0, v1}, {u1, v1}, {u1, v0}};
    const auto base = static_cast<std::uint32_t>(positions_.size() / 3);
    for (const Vec3& q : corner) positions_.insert(positions_.end(), {q.x, q.y, q.z});
    for (const auto& tri : {std::array<int, 3>{0, 1, 2}, std::array<int, 3>{2, 3, 0}}) {
      const Vec3 face = glm::cross(corner[tri[1]] - corner[tri[0]], corner[tri[2]] - corner[tri[0]]);
      if (!(glm::length(face) > 0)) continue;  // a collapsed edge (a pole): nothing to see
      for (int k : tri) {
        indices_.push_back(base + static_cast<std::uint32_t>(k));
        // Where the patch's own normal vanishes (a pole), the face's.
        const Vec3 n = normal_at(uv[k].x, uv[k].y);
        corner_normals_.push_back(glm::length(n) > 0 ? n : face);
        corner_uvs_.push_back(texture_uv(uv[k]));
      }
    }
  }

  /// POV-Ray's Compute_Texture_UV: bilinear over the uv_vectors corners.
  Vec2 texture_uv(const Vec2& p) const {
    const Vec2 a = st_[0] + p.x * (st_[1] - st_[0]), b = st_[3] + p.x * (st_[2] - st_[3]);
    return a + p.y * (b - a);
  }

  Patch control_;
  Vec2 st_[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  double flatness_ = 0;
  int u_steps_ = 0, v_steps_ = 0;
};

const vm_param_decl kParams[] = {
    required("points", VM_PARAM_VECTOR_LIST, "the 16 control points, row by row", Positional),
    with_default("type", 0.0, "0 or 1 (POV-Ray's two subdivision strategies; both are triangulated here)", VM_PARAM_INT),
    with_default("flatness", 0.0, "accepted for POV-Ray compatibility; the full subdivision is used"),
    with_default("u_steps", 0.0, "the patch is halved u_steps times in u: 2^u_steps columns of quads", VM_PARAM_INT),
    with_default("v_steps", 0.0, "the patch is halved v_steps times in v: 2^v_steps rows of quads", VM_PARAM_INT),
    vm_param_decl{"uv_vectors", VM_PARAM_VECTOR_LIST, 0, 0, {0, 0, 0, 0, 0}, nullptr,
                  "texture uv of the corners (0,0), (1,0), (1,1), (0,1): four 2D vectors"},
};

}  // namespace

VERMEER_PRIMITIVE_PLUGIN(BicubicPatch, "bicubic_patch", "a bicubic Bézier patch, triangulated", kParams)
