/// @plugin polygon
/// A flat polygon, possibly with holes (POV-Ray 3.7 documentation,
/// "Polygon"): `polygon { count, <p1>, <p2>, ... }`, the points in one
/// plane (2D points are <x, y, 0>).
///
/// | parameter | type        | placement    | default  | meaning                          |
/// |-----------|-------------|--------------|----------|----------------------------------|
/// | count     | int         | positional 1 | required | how many points follow (≥ 3)     |
/// | points    | vector list | positional 2 | required | the points                       |
///
/// As POV-Ray's Parse_Polygon: a sub-polygon closes where a point repeats
/// its first (to 1e-10), the next point starting another; an unclosed last
/// one is closed (with a warning). A point is on the polygon where an odd
/// number of all the edges cross a ray from it in the plane (even-odd: a
/// sub-polygon inside another is a hole). The plane's normal is Newell's
/// (robust for any point order); points off that plane are an error, as
/// collinear points are. A polygon has no inside (POV-Ray's Inside_Polygon).
#include <vermeer/float_error.hpp>
#include <vermeer/plugin.hpp>

#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace {

using namespace vermeer;

bool same_point(const Vec3& a, const Vec3& b) {
  return std::abs(a.x - b.x) < 1e-10 && std::abs(a.y - b.y) < 1e-10 && std::abs(a.z - b.z) < 1e-10;
}

class Polygon final : public Primitive {
 public:
  explicit Polygon(const ParameterMap& p) {
    const int count = p.get_int("count");
    const VectorList& list = p.get_vector_list("points");
    if (count < 0 || static_cast<std::size_t>(count) != list.size())
      throw ParameterError("polygon count is " + std::to_string(count) + " but " + std::to_string(list.size()) +
                               " points follow",
                           p.where("count"));
    if (list.size() < 3) throw ParameterError("a polygon needs at least three points", p.where("count"));
    // Sub-polygons: closed where a point repeats the sub-polygon's first.
    std::vector<Vec3> loop;
    std::vector<std::pair<Vec3, Vec3>> edges;
    Vec3 first = list[0];
    loop.push_back(first);
    bool closed = false;
    for (std::size_t i = 1; i < list.size(); ++i) {
      closed = false;
      edges.emplace_back(loop.back(), same_point(list[i], first) ? first : list[i]);
      if (same_point(list[i], first)) {
        closed = true;
        loop.clear();
        if (++i < list.size()) {
          first = list[i];
          loop.push_back(first);
        }
        continue;
      }
      loop.push_back(list[i]);
    }
    if (!closed) {
      p.warn("polygon not closed: closing it", p.where("points"));
      edges.emplace_back(loop.back(), first);
    }
    // Newell's normal over all edges.
    Vec3 n{0};
    for (const auto& [a, b] : edges) {
      n.x += (a.y - b.y) * (a.z + b.z);
      n.y += (a.z - b.z) * (a.x + b.x);
      n.z += (a.x - b.x) * (a.y + b.y);
    }
    const double len = glm::length(n);
    if (!(len > 0) || !std::isfinite(len)) throw ParameterError("the polygon's points are collinear", p.where("points"));
    normal_ = n / len;
    origin_ = edges[0].first;
    double size = 0;
    for (const auto& [a, b] : edges) size = std::max(size, glm::length(a - origin_));
    for (const auto& [a, b] : edges)
      if (std::abs(glm::dot(a - origin_, normal_)) > 1e-9 * std::max(size, 1e-300))
        throw ParameterError("the polygon's points are not in one plane", p.where("points"));
    // 2D coordinates: drop the normal's largest axis.
    axis_ = 0;
    for (int a = 1; a < 3; ++a)
      if (std::abs(normal_[a]) > std::abs(normal_[axis_])) axis_ = a;
    for (const auto& [a, b] : edges) {
      edges_.push_back({project(a), project(b)});
      bounds_.extend(a);
      bounds_.extend(b);
    }
    const Vec3 pad = gamma_bound(8) * (glm::abs(bounds_.lower) + glm::abs(bounds_.upper));
    bounds_.lower -= pad;
    bounds_.upper += pad;
  }

  Bounds3 bounds() const override { return bounds_; }

  bool intersect(const Ray& ray, double t_min, double t_max, SurfaceHit& hit) const noexcept override {
    double t;
    Vec3 p;
    if (!solve(ray, t_min, t_max, t, p)) return false;
    hit.t = t;
    hit.point = p;
    hit.point_error = gamma_bound(6) * (glm::abs(p) + glm::abs(origin_));
    hit.normal = normal_;
    const Vec2 q = project(p);
    hit.uv = q;
    return true;
  }
  bool occluded(const Ray& ray, double t_min, double t_max) const noexcept override {
    double t;
    Vec3 p;
    return solve(ray, t_min, t_max, t, p);
  }
  bool inside(const Vec3&) const noexcept override { return false; }

 private:
  Vec2 project(const Vec3& v) const {
    return axis_ == 0 ? Vec2{v.y, v.z} : axis_ == 1 ? Vec2{v.z, v.x} : Vec2{v.x, v.y};
  }

  bool solve(const Ray& ray, double t_min, double t_max, double& t, Vec3& p) const noexcept {
    const double denom = glm::dot(normal_, ray.direction);
    if (denom == 0.0) return false;
    const double height = glm::dot(normal_, origin_ - ray.origin);
    t = height / denom;
    const double height_error = gamma_bound(5) * glm::dot(glm::abs(normal_), glm::abs(origin_) + glm::abs(ray.origin));
    const double t_error = height_error / std::abs(denom) + gamma_bound(2) * std::abs(t);
    if (!(t > t_min + t_error && t < t_max)) return false;
    p = ray.origin + t * ray.direction;
    p -= glm::dot(normal_, p - origin_) * normal_;
    // Even-odd: edges crossing the line v = q.y at u > q.x (half-open in v,
    // so a vertex on the line counts once).
    const Vec2 q = project(p);
    bool in = false;
    for (const auto& e : edges_) {
      const Vec2 &a = e[0], &b = e[1];
      if ((a.y > q.y) == (b.y > q.y)) continue;
      const double u = a.x + (q.y - a.y) * (b.x - a.x) / (b.y - a.y);
      if (u > q.x) in = !in;
    }
    return in;
  }

  Vec3 normal_{0, 0, 1}, origin_{0};
  int axis_ = 2;
  std::vector<std::array<Vec2, 2>> edges_;
  Bounds3 bounds_;
};

const vm_param_decl kParams[] = {
    required("count", VM_PARAM_INT, "how many points follow (at least 3)", Positional),
    required("points", VM_PARAM_VECTOR_LIST, "the points, in one plane", Positional),
};

}  // namespace

VERMEER_PRIMITIVE_PLUGIN(Polygon, "polygon", "a flat polygon with holes (even-odd)", kParams)
