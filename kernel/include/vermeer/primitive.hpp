#pragma once
// The interface a primitive plugin implements. A primitive lives in its
// own object space: the kernel applies the object's transform, texture
// and modifiers, so the plugin sees only its own parameters.

#include <vermeer/math.hpp>
#include <vermeer/ray.hpp>

#include <cstddef>
#include <cstdint>

namespace vermeer {

struct SurfaceHit {
  double t = kInfinity;
  Vec3 point{0};        ///< object-space hit point, as accurately as the primitive can compute it
  Vec3 point_error{0};  ///< per-axis bound on |computed point - exact point|
  Vec3 normal{0};       ///< object-space geometric normal pointing out of the solid; need not be unit
  Vec2 uv{0};
  /// Surfaces whose `normal` is interpolated (smooth triangles, meshes with
  /// normals): the displacement from `point` to the curved surface those
  /// normals describe, on the side the normal points to and on the other.
  /// Shadow rays start there, so a coarse smooth mesh shows no faceted
  /// shadow terminator (Hanika 2021; plugins/primitive/support/terminator_lift.hpp).
  /// Zero for surfaces whose normal is their true normal.
  Vec3 lift_front{0};
  Vec3 lift_back{0};
  /// Meshes whose faces wear their own textures (mesh2's texture_list and
  /// face indices, a mesh's triangle textures; POV-Ray 3.7 "Mesh2"): up to
  /// three indices into the object's texture list with their weights, -1
  /// for none. One index (weight 1) is the face's texture; three are the
  /// corners' textures, weighted by the hit's barycentric coordinates, whose
  /// lit colours POV-Ray blends. texture[0] = -1: the object's own texture.
  int texture[3] = {-1, -1, -1};
  double texture_weight[3] = {1, 0, 0};
};

/// Receives the crossings of a ray with a primitive's surface, one at a
/// time (Primitive::all_hits). CSG keeps or drops each crossing by the other
/// children's inside tests, as POV-Ray 3.7 does ("CSG", and its
/// All_*_Intersections), so the sink sees hits in increasing t and may stop
/// the search early.
class HitSink {
 public:
  /// One crossing at hit.t; `entering` when the ray passes from outside the
  /// solid to inside there. Return false to stop the search.
  virtual bool add(const SurfaceHit& hit, bool entering) noexcept = 0;

 protected:
  ~HitSink() = default;
};

/// Triangles a primitive hands to the kernel for native intersection (one
/// Embree triangle geometry, watertight in robust mode): object-space
/// vertex positions and three indices per triangle. The arrays belong to
/// the primitive and live as long as it does.
struct TriangleArrays {
  const double* positions = nullptr;  ///< x, y, z per vertex
  std::size_t vertex_count = 0;
  const std::uint32_t* indices = nullptr;  ///< three vertex indices per triangle
  std::size_t triangle_count = 0;
};

class Primitive {
 public:
  static constexpr int kMaxWalkedHits = 256;

  virtual ~Primitive() = default;

  /// Object-space bounds; Bounds3::infinite() for unbounded primitives.
  virtual Bounds3 bounds() const = 0;

  /// The closest hit with t in (t_min, t_max); fills hit and returns true.
  virtual bool intersect(const Ray& ray, double t_min, double t_max, SurfaceHit& hit) const noexcept = 0;

  /// Whether any hit exists in (t_min, t_max): the shadow-ray query.
  virtual bool occluded(const Ray& ray, double t_min, double t_max) const noexcept {
    SurfaceHit hit;
    return intersect(ray, t_min, t_max, hit);
  }

  /// Every crossing of the surface with t in (t_min, t_max), in increasing
  /// t, handed to `sink` until it returns false. The default walks the
  /// crossings with intersect(), each search starting at the previous hit
  /// (a primitive accepts a root only beyond its own rounding error, so the
  /// walk advances), and takes "entering" from the outward normal. A
  /// primitive with a closed-form root list (quadrics, quartics) should
  /// override it to solve once.
  virtual void all_hits(const Ray& ray, double t_min, double t_max, HitSink& sink) const noexcept {
    double from = t_min;
    // A bound on the walk: no primitive has this many crossings on one ray
    // in practice, and it guarantees termination if a hit fails to advance.
    for (int i = 0; i < kMaxWalkedHits; ++i) {
      SurfaceHit hit;
      if (!intersect(ray, from, t_max, hit) || !(hit.t > from)) return;
      const bool entering = glm::dot(hit.normal, ray.direction) < 0;
      if (!sink.add(hit, entering)) return;
      from = hit.t;
    }
  }

  /// A primitive made of triangles (meshes) may hand them to the kernel,
  /// which then intersects them natively and asks intersect_triangle() only
  /// to refine the hit in double. Default: not a mesh.
  virtual bool triangles(TriangleArrays&) const noexcept { return false; }

  /// The hit on triangle `index` of triangles() by a watertight test in
  /// double (a ray through an edge or vertex shared by several triangles
  /// hits at least one of them), with t in (t_min, t_max) beyond t's error
  /// bound, so a spawned ray does not re-find the surface it left. The
  /// kernel's float test only proposes candidates (it sees each triangle
  /// slightly enlarged); this test decides.
  virtual bool intersect_triangle(const Ray&, std::size_t /*index*/, double /*t_min*/, double /*t_max*/,
                                  SurfaceHit&) const noexcept {
    return false;
  }

  /// Whether an object-space point is inside the solid (POV-Ray's
  /// inside/outside rules; for a plane, the side opposite the normal).
  virtual bool inside(const Vec3& point) const noexcept = 0;
};

}  // namespace vermeer
