/// @plugin sphereflake
/// Eric Haines' sphere flake ("A Proposal for Standard Graphics
/// Environments", IEEE Computer Graphics and Applications 7(11), 1987; the
/// scene Henrik Wann Jensen rendered with photon maps): a sphere carrying
/// nine spheres of a third of its radius — six around its equator and three
/// on its upper hemisphere — each of which carries nine more, `depth` times.
///
/// | parameter | type   | placement    | default  | meaning                        |
/// |-----------|--------|--------------|----------|--------------------------------|
/// | center    | vector | positional 1 | required | centre of the largest sphere   |
/// | radius    | float  | positional 2 | required | radius of the largest sphere   |
/// | depth     | int    | named        | 3        | levels of child spheres (0–8)  |
///
/// Acceleration of its own: the flake is its own bounding hierarchy. A
/// sphere of radius r and all its descendants lie within 2r of its centre
/// (children sit at 4r/3 and their own flakes reach 2r/3 further, a
/// geometric series), so each subtree is culled with one ray–sphere test
/// and children are visited nearest first. Depth 6 (597,871 spheres) costs
/// a few dozen sphere tests per ray, and no memory per sphere: child
/// positions are recomputed from the parent's frame while descending.
#include <vermeer/float_error.hpp>
#include <vermeer/plugin.hpp>

#include <algorithm>
#include <array>
#include <cmath>

namespace {

using namespace vermeer;

constexpr int kMaxDepth = 8;

const vm_param_decl kParams[] = {
    required("center", VM_PARAM_VECTOR, "centre of the largest sphere", Positional),
    required("radius", VM_PARAM_FLOAT, "radius of the largest sphere", Positional),
    with_default("depth", 3.0, "levels of child spheres (0 to 8)", VM_PARAM_INT),
};

/// A node's frame: children are placed relative to the direction from the
/// parent to the node, so every level looks like the first.
struct Frame {
  Vec3 center;
  double radius;
  Vec3 up;  // unit: away from the parent
};

/// The nine child directions in a frame whose up is +y: six at 60° steps on
/// the equator and three at 120° steps, 45° above it.
std::array<Vec3, 9> unit_children() {
  std::array<Vec3, 9> d{};
  for (int i = 0; i < 6; ++i) {
    const double a = i * kPi / 3;
    d[i] = Vec3{std::cos(a), 0, std::sin(a)};
  }
  for (int i = 0; i < 3; ++i) {
    const double a = kPi / 6 + i * 2 * kPi / 3;
    const double e = kPi / 4;
    d[6 + i] = Vec3{std::cos(a) * std::cos(e), std::sin(e), std::sin(a) * std::cos(e)};
  }
  return d;
}

/// An orthonormal basis with the given unit vector as its y axis
/// (Duff et al., "Building an Orthonormal Basis, Revisited", JCGT 6(1), 2017).
Mat3 basis_with_y(const Vec3& y) {
  const double s = std::copysign(1.0, y.z);
  const double a = -1.0 / (s + y.z);
  const double b = y.x * y.y * a;
  const Vec3 x{1 + s * y.x * y.x * a, s * b, -s * y.x};
  const Vec3 z{b, s + y.y * y.y * a, -y.y};
  return Mat3{x, y, z};
}

class SphereFlake final : public Primitive {
 public:
  explicit SphereFlake(const ParameterMap& p)
      : center_(p.get_vector("center")), radius_(p.get_float("radius")), depth_(p.get_int("depth")) {
    if (!(radius_ > 0.0) || !std::isfinite(radius_))
      throw ParameterError("radius must be positive", p.where("radius"));
    if (depth_ < 0 || depth_ > kMaxDepth)
      throw ParameterError("depth must be between 0 and " + std::to_string(kMaxDepth), p.where("depth"));
  }

  Bounds3 bounds() const override {
    const double reach = 2 * radius_;
    return {center_ - Vec3{reach}, center_ + Vec3{reach}};
  }

  bool intersect(const Ray& ray, double t_min, double t_max, SurfaceHit& hit) const noexcept override {
    Closest best{t_max, {}, 0};
    visit(ray, t_min, Frame{center_, radius_, Vec3{0, 1, 0}}, depth_, best);
    if (!(best.t < t_max)) return false;
    Vec3 local = ray.origin + best.t * ray.direction - best.sphere.center;
    const double len = glm::length(local);
    if (!(len > 0)) return false;
    local *= best.sphere.radius / len;  // reproject onto the sphere hit
    hit.t = best.t;
    hit.point = best.sphere.center + local;
    hit.point_error = gamma_bound(5) * glm::abs(local) + gamma_bound(1) * glm::abs(hit.point) +
                      // the child centres themselves carry the rounding of their construction
                      gamma_bound(6 * (best.level + 1)) * glm::abs(best.sphere.center);
    hit.normal = local / best.sphere.radius;
    hit.uv = Vec2{0.5 + std::atan2(local.x, local.z) / (2 * kPi), 0.5 + local.y / (2 * best.sphere.radius)};
    return true;
  }

  bool inside(const Vec3& p) const noexcept override { return inside_flake(p, Frame{center_, radius_, Vec3{0, 1, 0}}, depth_); }

 private:
  struct Closest {
    double t;
    Frame sphere;
    int level;
  };

  /// The nearer root of |o + t d - c|^2 = r^2 in (t_min, t_max), computed
  /// without cancellation (as the built-in sphere does).
  static bool sphere_hit(const Ray& ray, const Vec3& c, double r, double t_min, double t_max, double& t) {
    const Vec3 oc = ray.origin - c;
    const double a = glm::dot(ray.direction, ray.direction);
    const double b = glm::dot(oc, ray.direction);
    const Vec3 f = oc - (b / a) * ray.direction;
    const double fl = glm::length(f);
    const double disc = a * (r - fl) * (r + fl);
    if (disc < 0) return false;
    const double q = -(b + std::copysign(std::sqrt(disc), b));
    double t0 = q / a, t1 = (glm::dot(oc, oc) - r * r) / q;
    if (t0 > t1) std::swap(t0, t1);
    // A root closer than its own rounding error to t_min is the surface the ray left.
    const double slack = gamma_bound(8) * (std::abs(t0) + std::abs(t1));
    if (t0 > t_min + slack && t0 < t_max) { t = t0; return true; }
    if (t1 > t_min + slack && t1 < t_max) { t = t1; return true; }
    return false;
  }

  /// Whether the ray's segment (t_min, t_max) passes through the ball: a
  /// conservative test (the roots are widened by their rounding error).
  static bool segment_meets_sphere(const Ray& ray, const Vec3& c, double r, double t_min, double t_max) {
    const Vec3 oc = ray.origin - c;
    const double a = glm::dot(ray.direction, ray.direction);
    const double b = glm::dot(oc, ray.direction);
    const Vec3 f = oc - (b / a) * ray.direction;
    const double fl = glm::length(f);
    const double disc = a * (r - fl) * (r + fl);
    if (disc < 0) return false;
    const double half = std::sqrt(disc) / a, mid = -b / a;
    const double slack = gamma_bound(8) * (std::abs(mid) + half);
    return mid + half + slack > t_min && mid - half - slack < t_max;
  }

  void children(const Frame& f, std::array<Frame, 9>& out) const {
    const Mat3 b = basis_with_y(f.up);
    for (int i = 0; i < 9; ++i) {
      const Vec3 dir = b * directions_[i];
      out[i] = Frame{f.center + dir * (f.radius * 4.0 / 3.0), f.radius / 3.0, dir};
    }
  }

  void visit(const Ray& ray, double t_min, const Frame& f, int levels, Closest& best) const {
    // Cull the whole subtree by its bounding sphere first.
    if (levels > 0 && !segment_meets_sphere(ray, f.center, 2 * f.radius, t_min, best.t)) return;
    double t;
    if (sphere_hit(ray, f.center, f.radius, t_min, best.t, t)) best = Closest{t, f, depth_ - levels};
    if (levels == 0) return;
    std::array<Frame, 9> kids;
    children(f, kids);
    // Nearest first, so later subtrees are culled by a shorter best.t.
    std::array<std::pair<double, int>, 9> order;
    for (int i = 0; i < 9; ++i) order[i] = {glm::dot(kids[i].center - ray.origin, ray.direction), i};
    std::sort(order.begin(), order.end());
    for (const auto& [ignored, i] : order) visit(ray, t_min, kids[i], levels - 1, best);
  }

  static bool inside_sphere(const Vec3& p, const Vec3& c, double r) { return glm::dot(p - c, p - c) < r * r; }

  bool inside_flake(const Vec3& p, const Frame& f, int levels) const {
    if (inside_sphere(p, f.center, f.radius)) return true;
    if (levels == 0 || !inside_sphere(p, f.center, 2 * f.radius)) return false;
    std::array<Frame, 9> kids;
    children(f, kids);
    for (const Frame& k : kids)
      if (inside_flake(p, k, levels - 1)) return true;
    return false;
  }

  Vec3 center_;
  double radius_;
  int depth_;
  std::array<Vec3, 9> directions_ = unit_children();
};

}  // namespace

VERMEER_PRIMITIVE_PLUGIN(SphereFlake, "sphereflake", "Haines' sphere flake: a sphere with nine smaller spheres on it, recursively", kParams)
