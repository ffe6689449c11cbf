/// @plugin height_field
/// A surface of heights read from an image (POV-Ray 3.7 documentation,
/// "Height Field"): `height_field { [png | gif | tga | ppm | pgm | ...] "file"
///   [smooth] [water_level L] [hierarchy on|off] }`, or sampled from a
/// function, `height_field { function W, H { F } ... }`, in the unit cube:
/// x and z from 0 to 1 across the image (z = 0 at its bottom row), y the
/// height.
///
/// | parameter           | type     | placement    | default | meaning                                        |
/// |---------------------|----------|--------------|---------|------------------------------------------------|
/// | file                | image    | positional 1 | none    | the image; the kernel reads it (OpenImageIO)   |
/// | function            | function | named        | none    | F(x, y, z), sampled instead of an image         |
/// | function_resolution | vector   | named        | <0,0,0> | <W, H>: the grid F is sampled on (the language's `function W, H`) |
/// | png, gif, … | bool  | named        | off      | the file's type: accepted, the file tells      |
/// | smooth      | bool  | named        | off      | normals interpolated over each cell            |
/// | water_level | float | named        | 0        | the part below this height (0..1) is cut away  |
/// | hierarchy   | bool  | named        | on       | accepted; the grid walk needs no hierarchy     |
///
/// Heights are POV-Ray's (image_height_at): a palette image's index × 256
/// (the kernel reads palette PNGs' indices), a grey image's value × 65535,
/// an 8-bit colour image's red × 256 + green (in 8-bit steps), a deeper
/// colour image's grey (0.297 r + 0.589 g + 0.114 b) × 65535; the unit cube
/// holds 0..65536. Each cell of four pixels is two triangles (split from
/// (x+1, z) to (x, z+1)); `smooth` interpolates vertex normals (POV-Ray's
/// smooth_height_field: the four neighbouring triangles' normals, kept to
/// 1/32767) bilinearly over the cell.
///
/// A function is sampled as POV-Ray's function image (Make_Pattern_Image,
/// parstxtr.cpp): a W x H grey image of 16 bits whose column j and row i
/// (from the top) hold F(j / (W - 1), i / (H - 1), 0), stored as F times
/// 65535 truncated to 16 bits in float (so values wrap: 1.25 is 0.25, -0.25
/// is 0.75, as POV-Ray's build does), then read as any grey image. A
/// pigment function (`function W, H { pigment { ... } }`) comes from the
/// language as the read of its grey (0.297 r + 0.589 g + 0.114 b), which
/// POV-Ray computes from channels it first rounds to 16 bits each: heights
/// may differ from POV-Ray's by one step of 1/65536.
///
/// Without a water level the triangles go to the kernel, which intersects
/// them natively (Embree, refined by the watertight test in double). Else,
/// and in CSG, the ray is clipped to the bounding box (the water level cuts
/// it, as in POV-Ray: there is no water surface) and walks the cells it
/// crosses (a 2D grid traversal), each cell's two triangles tested with
/// the same watertight test.
///
/// Inside (POV-Ray's HField::Inside): within the image's x and z, below
/// the top of the box, and below the cell's triangle or the water level.
#include "support/first_hit.hpp"
#include "support/hit_list.hpp"
#include "support/triangle_math.hpp"

#include <vermeer/float_error.hpp>
#include <vermeer/function.hpp>
#include <vermeer/image.hpp>
#include <vermeer/plugin.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace {

using namespace vermeer;
using plugin_support::TriangleHit;
using plugin_support::watertight_triangle_hit;

constexpr const char* kFileTypes[] = {"png", "gif", "tga", "iff", "ppm", "pgm", "jpeg", "tiff", "bmp", "exr", "hdr", "sys", "pot"};
constexpr double kOffset = 0.001;  // POV-Ray's HFIELD_OFFSET, in height units (1/65536)
constexpr double kTop = 65536.0;   // the heights' range in the unit cube

/// A function's value as a pixel of POV-Ray's 16-bit function image: the
/// float product with 65535 truncated to an integer and kept modulo 2^16,
/// as the conversion does on the platforms POV-Ray is built for (a product
/// beyond the 32-bit range converts to INT_MIN there, whose low bits are 0).
std::uint16_t function_height(double value) {
  const float scaled = static_cast<float>(value) * 65535.0f;
  if (!(std::abs(scaled) < 2147483648.0f)) return 0;
  return static_cast<std::uint16_t>(static_cast<std::int32_t>(scaled));
}

/// POV-Ray's image_height_at, one pixel (x, y from the top row).
std::uint16_t image_height(const Image& image, int x, int y) {
  const std::size_t i = static_cast<std::size_t>(y) * image.width + x;
  if (!image.palette_indices.empty()) return static_cast<std::uint16_t>(image.palette_indices[i] * 256);
  const auto clamp = [](double v) { return static_cast<std::uint16_t>(std::clamp(v, 0.0, 65535.0)); };
  if (image.channels <= 2) return clamp(image.at(x, y, 0) * 65535.0f);
  const float r = image.at(x, y, 0), g = image.at(x, y, 1), b = image.at(x, y, 2);
  if (image.bits_per_sample > 8) return clamp((0.297 * r + 0.589 * g + 0.114 * b) * 65535.0f);
  return clamp((r * 256.0 + g) * 255.0);
}

class HeightField final : public Primitive {
 public:
  explicit HeightField(const ParameterMap& p) : smooth_(p.get_bool("smooth")) {
    for (const char* type : kFileTypes) (void)p.get_bool(type);
    (void)p.get_bool("hierarchy");
    const bool from_file = p.given("file"), from_function = p.given("function");
    if (from_file == from_function)
      throw ParameterError(from_file ? "height_field takes an image file or a function, not both"
                                     : "height_field needs an image file or 'function W, H { ... }'",
                           from_file ? p.where("function") : p.owner());
    if (from_file) read_image(p);
    else sample_function(p);
    double low = 65535, high = 0;
    for (const double h : heights_) {
      low = std::min(low, h);
      high = std::max(high, h);
    }
    const double water = p.get_float("water_level");
    water_ = kTop * water;
    // Only a water level above the lowest height cuts anything away (the
    // box bottom is max(low, water) - offset either way).
    clipped_by_water_ = water_ > low;
    bottom_ = std::max(low, water_) - kOffset;
    top_ = high + kOffset;
    scale_ = Vec3{width_ - 1.0, kTop, depth_ - 1.0};
    if (smooth_) smooth_normals();
    build_triangles();
  }

  Bounds3 bounds() const override {
    const Vec3 lo{0, bottom_ / kTop, 0}, hi{1, top_ / kTop, 1};
    const Vec3 pad = gamma_bound(4) * Vec3{1, 1, 1};
    return {lo - pad, hi + pad};
  }

  bool triangles(TriangleArrays& out) const noexcept override {
    // The water level cuts triangles, which native triangles cannot show.
    if (clipped_by_water_) return false;
    out.positions = positions_.data();
    out.vertex_count = positions_.size() / 3;
    out.indices = indices_.data();
    out.triangle_count = indices_.size() / 3;
    return true;
  }

  bool intersect_triangle(const Ray& ray, std::size_t index, double t_min, double t_max,
                          SurfaceHit& hit) const noexcept override {
    if (index >= indices_.size() / 3) return false;
    return triangle_hit(ray, index, t_min, t_max, hit);
  }

  bool intersect(const Ray& ray, double t_min, double t_max, SurfaceHit& hit) const noexcept override {
    plugin_support::FirstHit first(hit);
    walk(ray, t_min, t_max, first);
    return first.found();
  }

  void all_hits(const Ray& ray, double t_min, double t_max, HitSink& sink) const noexcept override {
    walk(ray, t_min, t_max, sink);
  }

  bool inside(const Vec3& point) const noexcept override {
    const Vec3 g = point * scale_;
    if (g.x < 0 || g.x >= scale_.x || g.z < 0 || g.z >= scale_.z) return false;
    if (g.y >= top_) return false;
    const double water = bottom_;  // POV-Ray compares with the box's bottom
    if (g.y < water) return true;
    int px = static_cast<int>(g.x), pz = static_cast<int>(g.z);
    const double fx = g.x - px, fz = g.z - pz;
    Vec3 origin, normal;
    if (fx + fz < 1.0) {
      const double y1 = std::max(height(px, pz), water), y2 = std::max(height(px + 1, pz), water),
                   y3 = std::max(height(px, pz + 1), water);
      origin = Vec3{double(px), y1, double(pz)};
      normal = Vec3{y1 - y2, 1.0, y1 - y3};
    } else {
      px = static_cast<int>(std::ceil(g.x));
      pz = static_cast<int>(std::ceil(g.z));
      const double y1 = std::max(height(px, pz), water), y2 = std::max(height(px - 1, pz), water),
                   y3 = std::max(height(px, pz - 1), water);
      origin = Vec3{double(px), y1, double(pz)};
      normal = Vec3{y2 - y1, 1.0, y3 - y1};
    }
    return glm::dot(g, normal) < glm::dot(origin, normal);
  }

 private:
  void read_image(const ParameterMap& p) {
    const ImageRef& image = p.get_image("file");
    if (!image || image->width < 2 || image->height < 2)
      throw ParameterError("height_field: the image must be at least 2 x 2 pixels", p.where("file"));
    width_ = image->width;
    depth_ = image->height;
    heights_.resize(static_cast<std::size_t>(width_) * depth_);
    for (int z = 0; z < depth_; ++z)
      for (int x = 0; x < width_; ++x) heights_[static_cast<std::size_t>(z) * width_ + x] = image_height(*image, x, depth_ - z - 1);
  }

  /// POV-Ray's function image (Make_Pattern_Image): W x H samples, row i
  /// from the top at y = i / (H - 1); the height field's row z is the
  /// image's row H - 1 - z, as for a file.
  void sample_function(const ParameterMap& p) {
    const FunctionRef& f = p.get_function("function");
    if (!f || f->arity() > 3)
      throw ParameterError("the height_field function takes at most three parameters (x, y, z)", p.where("function"));
    if (!p.given("function_resolution"))
      throw ParameterError("a height_field function needs its resolution: 'function W, H { ... }'", p.where("function"));
    const Vec3 resolution = p.get_vector("function_resolution");
    // POV-Ray rounds the resolution to the nearest integer (int(W + 0.5)).
    const double w = std::floor(resolution.x + 0.5), h = std::floor(resolution.y + 0.5);
    constexpr double kMaxSamples = 1 << 28;  // 2 GB of heights: beyond that a typo, not a terrain
    if (!(w >= 2 && h >= 2) || w * h > kMaxSamples)
      throw ParameterError("the height_field function's resolution must be at least 2 x 2 and at most 2^28 samples",
                           p.where("function_resolution"));
    width_ = static_cast<int>(w);
    depth_ = static_cast<int>(h);
    heights_.resize(static_cast<std::size_t>(width_) * depth_);
    for (int i = 0; i < depth_; ++i) {
      const double y = static_cast<double>(i) / (depth_ - 1);
      const int z = depth_ - 1 - i;
      for (int j = 0; j < width_; ++j)
        heights_[static_cast<std::size_t>(z) * width_ + j] = function_height((*f)(static_cast<double>(j) / (width_ - 1), y, 0.0));
    }
  }

  double height(int x, int z) const {
    x = std::clamp(x, 0, width_ - 1);
    z = std::clamp(z, 0, depth_ - 1);
    return heights_[static_cast<std::size_t>(z) * width_ + x];
  }
  std::uint32_t vertex(int x, int z) const { return static_cast<std::uint32_t>(z * width_ + x); }

  void build_triangles() {
    positions_.reserve(heights_.size() * 3);
    for (int z = 0; z < depth_; ++z)
      for (int x = 0; x < width_; ++x) {
        positions_.push_back(x / scale_.x);
        positions_.push_back(height(x, z) / kTop);
        positions_.push_back(z / scale_.z);
      }
    indices_.reserve(static_cast<std::size_t>(width_ - 1) * (depth_ - 1) * 6);
    for (int z = 0; z + 1 < depth_; ++z)
      for (int x = 0; x + 1 < width_; ++x) {
        // Lower triangle (x, z), (x+1, z), (x, z+1); upper (x+1, z+1), (x, z+1), (x+1, z).
        const std::uint32_t lower[3] = {vertex(x, z), vertex(x + 1, z), vertex(x, z + 1)};
        const std::uint32_t upper[3] = {vertex(x + 1, z + 1), vertex(x, z + 1), vertex(x + 1, z)};
        indices_.insert(indices_.end(), lower, lower + 3);
        indices_.insert(indices_.end(), upper, upper + 3);
      }
  }

  /// POV-Ray's smooth_height_field: each vertex's normal the normalised sum
  /// of its four neighbouring triangles' (in grid units), stored as POV-Ray
  /// stores it, to 1/32767.
  void smooth_normals() {
    normals_.resize(heights_.size());
    const int xs = width_ - 1, zs = depth_ - 1;
    auto add = [&](int x0, int z0, int x1, int z1, int x2, int z2, Vec3& sum) {
      if (x0 < 0 || z0 < 0 || x1 < 0 || z1 < 0 || x2 < 0 || z2 < 0 || x0 > xs || z0 > zs || x1 > xs || z1 > zs ||
          x2 > xs || z2 > zs)
        return 0;
      const Vec3 v0{double(x0), height(x0, z0), double(z0)}, v1{double(x1), height(x1, z1), double(z1)},
          v2{double(x2), height(x2, z2), double(z2)};
      Vec3 n = glm::cross(v2 - v0, v1 - v0);
      const double l = glm::length(n);
      n = l > 1e-10 ? n / l : Vec3{0, 1, 0};
      if (n.y < 0) n = -n;
      sum += n;
      return 1;
    };
    for (int z = 0; z <= zs; ++z)
      for (int x = 0; x <= xs; ++x) {
        Vec3 n{0};
        add(x, z, x + 1, z, x, z + 1, n);
        add(x, z, x, z + 1, x - 1, z, n);
        add(x, z, x - 1, z, x, z - 1, n);
        add(x, z, x, z - 1, x + 1, z, n);
        const double l = glm::length(n);
        n = l > 1e-10 ? n / l : Vec3{0, 1, 0};
        normals_[vertex(x, z)] = Vec3{double(static_cast<short>(32767 * n.x)), double(static_cast<short>(32767 * n.y)),
                                      double(static_cast<short>(32767 * n.z))};
      }
  }

  Vec3 position(std::uint32_t v) const { return Vec3{positions_[3 * v], positions_[3 * v + 1], positions_[3 * v + 2]}; }

  /// Triangle `index` (two per cell, lower first) against the ray in the
  /// unit cube's space.
  bool triangle_hit(const Ray& ray, std::size_t index, double t_min, double t_max, SurfaceHit& hit) const noexcept {
    const std::uint32_t* v = &indices_[3 * index];
    const Vec3 p0 = position(v[0]), p1 = position(v[1]), p2 = position(v[2]);
    TriangleHit h;
    if (!watertight_triangle_hit(ray, t_min, t_max, p0, p1, p2, h)) return false;
    hit.t = h.t;
    hit.point = plugin_support::triangle_point(h, p0, p1, p2, hit.point_error);
    const std::size_t cell = index / 2;
    const int cx = static_cast<int>(cell % (width_ - 1)), cz = static_cast<int>(cell / (width_ - 1));
    hit.normal = normal_at(hit.point, cx, cz, index % 2 == 1);
    hit.uv = Vec2{hit.point.x, hit.point.z};
    return true;
  }

  /// The normal at p (unit space) in cell (cx, cz): POV-Ray's HField::Normal.
  Vec3 normal_at(const Vec3& p, int cx, int cz, bool upper) const noexcept {
    if (smooth_) {
      const Vec3 g = p * scale_;
      const double fx = std::clamp(g.x - cx, 0.0, 1.0), fz = std::clamp(g.z - cz, 0.0, 1.0);
      auto unit = [&](int x, int z) {
        const Vec3 n = normals_[vertex(x, z)] * scale_;  // grid normal to the unit cube (inverse transpose)
        return glm::normalize(n);
      };
      const Vec3 n0 = unit(cx, cz), n1 = unit(cx + 1, cz), n2 = unit(cx, cz + 1), n3 = unit(cx + 1, cz + 1);
      const double u = 1.0 - fx, w = 1.0 - fz;
      const Vec3 n = w * (u * n0 + fx * n1) + fz * (u * n2 + fx * n3);
      if (glm::dot(n, n) > 0) return n;
    }
    Vec3 g;
    if (!upper) {
      const double y1 = height(cx, cz), y2 = height(cx + 1, cz), y3 = height(cx, cz + 1);
      g = Vec3{y1 - y2, 1.0, y1 - y3};
    } else {
      const double y1 = height(cx + 1, cz + 1), y2 = height(cx, cz + 1), y3 = height(cx + 1, cz);
      g = Vec3{y2 - y1, 1.0, y3 - y1};
    }
    return g * scale_;
  }

  /// The crossings in increasing t: the ray clipped to the box, then the
  /// cells it passes over in order (Amanatides and Woo's grid traversal in
  /// x and z), each cell's triangles tested.
  void walk(const Ray& ray, double t_min, double t_max, HitSink& sink) const noexcept {
    // In grid units (x, z in cells, y in heights); t is the same.
    const Vec3 o = ray.origin * scale_, d = ray.direction * scale_;
    double t0 = t_min, t1 = t_max;
    const Vec3 lo{0, bottom_, 0}, hi{scale_.x, top_, scale_.z};
    for (int a = 0; a < 3; ++a) {
      if (d[a] == 0) {
        if (o[a] < lo[a] || o[a] > hi[a]) return;
        continue;
      }
      double ta = (lo[a] - o[a]) / d[a], tb = (hi[a] - o[a]) / d[a];
      if (ta > tb) std::swap(ta, tb);
      // Widened by their rounding so a ray along a face keeps its hits.
      ta -= gamma_bound(3) * std::abs(ta);
      tb += gamma_bound(3) * std::abs(tb);
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
      if (t0 > t1) return;
    }
    const int cells_x = width_ - 1, cells_z = depth_ - 1;
    const Vec3 start = o + t0 * d;
    int cx = std::clamp(static_cast<int>(std::floor(start.x)), 0, cells_x - 1);
    int cz = std::clamp(static_cast<int>(std::floor(start.z)), 0, cells_z - 1);
    const int step_x = d.x > 0 ? 1 : -1, step_z = d.z > 0 ? 1 : -1;
    const double inf = kInfinity;
    const double delta_x = d.x != 0 ? std::abs(1.0 / d.x) : inf, delta_z = d.z != 0 ? std::abs(1.0 / d.z) : inf;
    double next_x = d.x != 0 ? ((cx + (step_x > 0 ? 1 : 0)) - o.x) / d.x : inf;
    double next_z = d.z != 0 ? ((cz + (step_z > 0 ? 1 : 0)) - o.z) / d.z : inf;
    // Hits from one cell may lie beyond a later cell's (a triangle's
    // rounding at the shared edge); a short sorted list keeps them in order.
    plugin_support::HitList<4> pending;
    // A ray through an edge two triangles share may hit both (the test is
    // watertight, so at least one): the same crossing, reported once.
    bool emitted = false, last_entering = false;
    SurfaceHit last;
    auto emit = [&](const SurfaceHit& h, bool entering) {
      if (emitted && entering == last_entering) {
        const Vec3 gap = glm::abs(h.point - last.point), allowed = h.point_error + last.point_error;
        if (gap.x <= allowed.x && gap.y <= allowed.y && gap.z <= allowed.z) return true;
      }
      emitted = true;
      last = h;
      last_entering = entering;
      return sink.add(h, entering);
    };
    double cell_start = t0;
    for (;;) {
      const double cell_end = std::min({next_x, next_z, t1});
      // The ray's height over this cell against the cell's heights.
      const double ya = o.y + cell_start * d.y, yb = o.y + cell_end * d.y;
      const double ray_lo = std::min(ya, yb), ray_hi = std::max(ya, yb);
      const double h1 = height(cx, cz), h2 = height(cx + 1, cz), h3 = height(cx, cz + 1), h4 = height(cx + 1, cz + 1);
      const double cell_lo = std::min({h1, h2, h3, h4}), cell_hi = std::max({h1, h2, h3, h4});
      const double slack = 1e-9 * (std::abs(ray_lo) + std::abs(ray_hi) + kTop);
      if (ray_hi + slack >= cell_lo && ray_lo - slack <= cell_hi) {
        const std::size_t first = 2 * (static_cast<std::size_t>(cz) * cells_x + cx);
        for (std::size_t k = first; k < first + 2; ++k) {
          SurfaceHit h;
          if (triangle_hit(ray, k, t_min, t_max, h) && h.t >= t0 && h.t <= t1)
            pending.insert(h, glm::dot(h.normal, ray.direction) < 0);
        }
      }
      // Everything pending before this cell's end is final.
      while (pending.size() > 0 && (pending[0].t <= cell_end || cell_end >= t1)) {
        if (!emit(pending[0], pending.entering(0))) return;
        pending.pop_front();
      }
      if (cell_end >= t1) break;
      if (next_x < next_z) {
        cx += step_x;
        cell_start = next_x;
        next_x += delta_x;
      } else {
        cz += step_z;
        cell_start = next_z;
        next_z += delta_z;
      }
      if (cx < 0 || cx >= cells_x || cz < 0 || cz >= cells_z) break;
    }
    for (int i = 0; i < pending.size(); ++i)
      if (!emit(pending[i], pending.entering(i))) return;
  }

  bool smooth_;
  int width_ = 0, depth_ = 0;
  std::vector<double> heights_;  ///< row z = 0 is the image's bottom row
  std::vector<Vec3> normals_;    ///< smooth: per vertex, grid units, POV-Ray's 1/32767 steps
  double water_ = 0, bottom_ = 0, top_ = 0;
  bool clipped_by_water_ = false;
  Vec3 scale_{1};  ///< grid units per unit-cube unit
  std::vector<double> positions_;
  std::vector<std::uint32_t> indices_;
};

const vm_param_decl kParams[] = {
    {"file", VM_PARAM_IMAGE, 1, 0, {0, 0, 0, 0, 0}, nullptr, "the image whose pixels are the heights"},
    vm_param_decl{"function", VM_PARAM_FUNCTION, 0, 0, {0, 0, 0, 0, 0}, nullptr,
                  "F(x, y, z) sampled at x, y in [0, 1], z = 0, instead of an image: `function W, H { F }`"},
    with_default("function_resolution", Vec3{0}, "<W, H>: the function's grid (the language's `function W, H`)"),
    flag("png", "the file is a PNG (accepted: the file itself says)"),
    flag("gif", "the file is a GIF (accepted: the file itself says)"),
    flag("tga", "the file is a TGA (accepted: the file itself says)"),
    flag("iff", "the file is an IFF (accepted: the file itself says)"),
    flag("ppm", "the file is a PPM (accepted: the file itself says)"),
    flag("pgm", "the file is a PGM (accepted: the file itself says)"),
    flag("jpeg", "the file is a JPEG (accepted: the file itself says)"),
    flag("tiff", "the file is a TIFF (accepted: the file itself says)"),
    flag("bmp", "the file is a BMP (accepted: the file itself says)"),
    flag("exr", "the file is an OpenEXR (accepted: the file itself says)"),
    flag("hdr", "the file is a Radiance HDR (accepted: the file itself says)"),
    flag("sys", "the platform's default format (accepted: the file itself says)"),
    flag("pot", "a POT file (accepted: the file itself says)"),
    flag("smooth", "interpolate vertex normals over each cell"),
    with_default("water_level", 0.0, "the part below this height (0 to 1) is cut away"),
    with_default("hierarchy", 1.0, "accepted for POV-Ray compatibility (the grid walk needs no hierarchy)",
                 VM_PARAM_BOOL),
};

}  // namespace

VERMEER_PRIMITIVE_PLUGIN(HeightField, "height_field", "a surface of heights read from an image or sampled from a function", kParams)
