// The CSG walk described in csg.hpp.
#include "csg.hpp"
#include "spawn.hpp"

namespace vermeer {
namespace {

Vec3 world_point(const BuiltScene& scene, const CsgHit& h) {
  return scene.objects[static_cast<size_t>(h.object)].transform.point_to_world(h.hit.point);
}

/// The crossing point pushed just past its rounding-error box to one side
/// of the child's surface: into the child's solid (`into` true) or out of
/// it. The other children are asked about that point, not the crossing
/// itself, so surfaces that coincide within rounding (a cut flush with a
/// face, boxes that touch) combine as the regularised set operation says
/// - as they do with a clear gap - instead of by how the inside tests
/// treat their own boundary.
Vec3 nudged_point(const BuiltScene& scene, const CsgHit& h, const Vec3& p, const Vec3& direction, bool into) {
  const SceneObject& object = scene.objects[static_cast<size_t>(h.object)];
  const Vec3 error = object.transform.error_to_world(h.hit.point, h.hit.point_error);
  const Vec3 n = object.transform.normal_to_world(h.hit.normal);
  // The child's solid lies ahead along the ray where the ray enters it.
  const Vec3 ahead = glm::dot(n, direction) < 0 ? -n : n;
  return offset_ray_origin(p, error, n, (into == h.entering) ? ahead : -ahead);
}

bool inside_all(const BuiltScene& scene, const std::vector<int>& nodes, const Vec3& p) {
  for (int n : nodes)
    if (!csg_inside(scene, n, p)) return false;
  return true;
}

/// A node's own processing of a crossing that its child (or, for a leaf,
/// its primitive) reports: the combination rule, then inverse and clip.
class NodeFilter final : public CsgSink {
 public:
  NodeFilter(const BuiltScene& scene, const CsgNode& node, int child, CsgSink& out, const Vec3& direction)
      : scene_(scene), node_(node), child_(child), out_(out), direction_(direction) {}

  bool add(const CsgHit& in) noexcept override {
    if (!(in.hit.t < out_.limit())) return true;
    CsgHit h = in;
    const bool needs_point = node_.op != CsgNode::Op::Union && node_.op != CsgNode::Op::Leaf;
    Vec3 p{0};
    if (needs_point || !node_.clips.empty()) p = world_point(scene_, h);
    if (needs_point && !keep(p, h)) return true;
    if (!inside_all(scene_, node_.clips, p)) return true;
    if (node_.inverse) h.entering = !h.entering;
    if (!out_.add(h)) {
      stopped = true;
      return false;
    }
    return true;
  }
  double limit() const noexcept override { return out_.limit(); }

  bool stopped = false;

 private:
  bool keep(const Vec3& p, CsgHit& h) const noexcept {
    const auto& children = node_.children;
    const int n = static_cast<int>(children.size());
    // The crossing is on the result's surface when the result holds the
    // point on one side of it and not the other: a merge's surface where
    // the outside of this child is outside the others, an intersection's
    // where its inside is inside them all, a difference's where the first
    // child's inside is outside every cutter, or a cutter's outside inside
    // the first child and outside the other cutters.
    switch (node_.op) {
      case CsgNode::Op::Merge: {
        const Vec3 q = nudged_point(scene_, h, p, direction_, false);
        for (int j = 0; j < n; ++j)
          if (j != child_ && csg_inside(scene_, children[static_cast<size_t>(j)], q)) return false;
        return true;
      }
      case CsgNode::Op::Intersection: {
        const Vec3 q = nudged_point(scene_, h, p, direction_, true);
        for (int j = 0; j < n; ++j)
          if (j != child_ && !csg_inside(scene_, children[static_cast<size_t>(j)], q)) return false;
        return true;
      }
      case CsgNode::Op::Difference: {
        const Vec3 q = nudged_point(scene_, h, p, direction_, child_ == 0);
        if (child_ != 0) {
          if (!csg_inside(scene_, children[0], q)) return false;
          h.entering = !h.entering;
        }
        for (int j = 1; j < n; ++j)
          if (j != child_ && csg_inside(scene_, children[static_cast<size_t>(j)], q)) return false;
        return true;
      }
      default: return true;
    }
  }

  const BuiltScene& scene_;
  const CsgNode& node_;
  int child_;
  CsgSink& out_;
  Vec3 direction_;  ///< the world ray's direction
};

/// Turns a primitive's crossings into a leaf node's CsgHits.
class LeafAdapter final : public HitSink {
 public:
  LeafAdapter(int object, NodeFilter& filter) : object_(object), filter_(filter) {}
  bool add(const SurfaceHit& hit, bool entering) noexcept override {
    CsgHit h;
    h.object = object_;
    h.hit = hit;
    h.entering = entering;
    return filter_.add(h);
  }

 private:
  int object_;
  NodeFilter& filter_;
};

/// Stops at the first crossing: does the ray meet the node at all?
class AnyHit final : public CsgSink {
 public:
  explicit AnyHit(double t_max) : t_max_(t_max) {}
  bool add(const CsgHit&) noexcept override {
    found = true;
    return false;
  }
  double limit() const noexcept override { return t_max_; }
  bool found = false;

 private:
  double t_max_;
};

bool ray_in_bounds(const BuiltScene& scene, const CsgNode& node, const Ray& ray, double t_min, double t_max) {
  for (int b : node.bounded_by) {
    if (csg_inside(scene, b, ray.origin + t_min * ray.direction)) return true;
    AnyHit any(t_max);
    csg_hits(scene, b, ray, t_min, t_max, any);
    if (any.found) return true;
  }
  return false;
}

}  // namespace

void csg_hits(const BuiltScene& scene, int index, const Ray& ray, double t_min, double t_max, CsgSink& sink) noexcept {
  const CsgNode& node = scene.nodes[static_cast<size_t>(index)];
  if (!node.bounded_by.empty() && !ray_in_bounds(scene, node, ray, t_min, t_max)) return;
  if (node.op == CsgNode::Op::Leaf) {
    const SceneObject& object = scene.objects[static_cast<size_t>(node.object)];
    NodeFilter filter(scene, node, 0, sink, ray.direction);
    LeafAdapter adapter(node.object, filter);
    object.primitive->all_hits(object.transform.ray_to_object(ray), t_min, std::min(t_max, sink.limit()), adapter);
    return;
  }
  for (size_t k = 0; k < node.children.size(); ++k) {
    NodeFilter filter(scene, node, static_cast<int>(k), sink, ray.direction);
    csg_hits(scene, node.children[k], ray, t_min, std::min(t_max, sink.limit()), filter);
    if (filter.stopped) return;
  }
}

bool csg_inside(const BuiltScene& scene, int index, const Vec3& p) noexcept {
  const CsgNode& node = scene.nodes[static_cast<size_t>(index)];
  // POV-Ray's Inside_Object: outside the clip is outside, inverse or not.
  if (!inside_all(scene, node.clips, p)) return false;
  bool in = false;
  switch (node.op) {
    case CsgNode::Op::Leaf: {
      const SceneObject& object = scene.objects[static_cast<size_t>(node.object)];
      in = object.primitive->inside(object.transform.point_to_object(p));
      break;
    }
    case CsgNode::Op::Union:
    case CsgNode::Op::Merge:
      for (int c : node.children)
        if (csg_inside(scene, c, p)) { in = true; break; }
      break;
    case CsgNode::Op::Intersection:
      in = true;
      for (int c : node.children)
        if (!csg_inside(scene, c, p)) { in = false; break; }
      break;
    case CsgNode::Op::Difference:
      in = !node.children.empty() && csg_inside(scene, node.children[0], p);
      for (size_t k = 1; in && k < node.children.size(); ++k)
        if (csg_inside(scene, node.children[k], p)) in = false;
      break;
  }
  return in != node.inverse;
}

}  // namespace vermeer
