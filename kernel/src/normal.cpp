// Normal perturbation as POV-Ray 3.7 computes it (documentation "Normal",
// "Bump_Size", "Slope Maps", "Normal Maps", "Accuracy"; normal.cpp's
// Perturb_Normal, Do_Slope_Map, Hermite_Cubic and the normal-only
// patterns bumps, dents, ripples, waves, wrinkles, quilted).
#include "normal.hpp"

#include "function_binding.hpp"
#include "image_map.hpp"
#include "noise.hpp"

#include <cmath>

namespace vermeer {
namespace {

using description::Pattern;

/// POV-Ray's cycloidal(): a sine of the fractional part, one period per unit.
double cycloidal(double v) {
  if (v >= 0.0) return std::sin((v - std::floor(v)) * 2.0 * kPi);
  return -std::sin((-(v + std::floor(-v))) * 2.0 * kPi);
}

/// Four directions to a regular tetrahedron's corners (Pyramid_Vect): the
/// slope of any value pattern is sampled there.
constexpr double kPyramid[4][3] = {{0.942809041, -0.333333333, 0.0},
                                   {-0.471404521, -0.333333333, 0.816496581},
                                   {-0.471404521, -0.333333333, -0.816496581},
                                   {0.0, 1.0, 0.0}};

/// The Hermite cubic through (0, h1) and (1, h2) with slopes s1 and s2.
double hermite(double t, double h1, double s1, double h2, double s2) {
  const double tt = t * t, ttt = tt * t;
  return ttt * (s1 + s2 + 2.0 * (h1 - h2)) - tt * (2.0 * s1 + s2 + 3.0 * (h1 - h2)) + t * s1 + h1;
}

/// The first entry not below the value and the one before it (Search_Blend_Map).
template <class Map>
void search(const Map& map, double value, size_t& prev, size_t& cur) {
  cur = map.size() - 1;
  prev = cur;
  if (value < map.back().value) {
    cur = prev = 0;
    while (value > map[cur].value) prev = cur++;
  }
  if (value == map[cur].value) prev = cur;
}

bool normal_only(Pattern p) {
  return p == Pattern::Bumps || p == Pattern::Dents || p == Pattern::Ripples || p == Pattern::Waves ||
         p == Pattern::Wrinkles || p == Pattern::Quilted;
}

}  // namespace

CompiledNormal::CompiledNormal(const description::Normal& normal, const Mat4& pattern_to_outer,
                               int scene_noise_generator, int number_of_waves, const Mat4& uv_frame)
    : normal_(normal) {
  if (normal_.pattern.noise_generator == 0) normal_.pattern.noise_generator = scene_noise_generator;
  normal_.pattern.number_of_waves = number_of_waves;
  description::GlobalSettings globals;
  globals.noise_generator = scene_noise_generator;
  globals.number_of_waves = number_of_waves;
  normal_.pattern.function = bind_function(normal_.pattern.function, globals);
  if (normal_.pattern.pattern == Pattern::ImageMap) image_ = ImageMapImage::load(normal_.pattern.image, globals);
  outer_to_pattern_ = glm::inverse(pattern_to_outer);
  const glm::dmat3 linear(uv_frame * pattern_to_outer);
  normal_to_pattern_ = glm::transpose(linear);
  normal_from_pattern_ = glm::inverse(normal_to_pattern_);
  waves_ = &wave_sources(number_of_waves);
  for (const auto& e : normal.normal_map)
    map_.push_back({e.value, std::make_shared<CompiledNormal>(e.normal, e.normal.pattern.transform,
                                                              scene_noise_generator, number_of_waves)});
}

double CompiledNormal::slope_value(double v) const {
  // Do_Slope_Map: without a map the value is the height.
  const auto& map = normal_.slope_map;
  if (map.empty()) return v;
  size_t prev, cur;
  search(map, v, prev, cur);
  if (prev == cur) return map[cur].height;
  const double t = (v - map[prev].value) / (map[cur].value - map[prev].value);
  return hermite(t, map[prev].height, map[prev].slope, map[cur].height, map[cur].slope);
}

Vec3 CompiledNormal::perturb(const Vec3& n, const Vec3& point, const Vec2& uv) const {
  // uv_mapping (Perturb_Normal's UV_MAP_PATTERN): the pattern lies in the
  // surface's uv space, and the normal is tilted there as if that space
  // were the outer one, as POV-Ray does.
  const Vec3 p = normal_.pattern.uv_mapping ? Vec3(uv.x, uv.y, 0.0) : point;
  // Warp_Normal / UnWarp_Normal: into pattern space by the transpose of the
  // pattern's transform, back by its inverse, normalised on either side
  // unless no_bump_scale asks that the transform's scale tilt the bumps.
  const bool scale = !normal_.no_bump_scale;
  Vec3 np = normal_to_pattern_ * n;
  if (scale) np = glm::normalize(np);
  const Vec3 pp = Vec3(outer_to_pattern_ * Vec4(p, 1.0));
  np = tilt(np, pp);
  Vec3 out = normal_from_pattern_ * np;
  return glm::normalize(out);
}

Vec3 CompiledNormal::tilt(Vec3 n, const Vec3& point) const {
  const description::Pigment& pg = normal_.pattern;
  const Vec3 p = warp_pattern_point(pg, point);
  const double amount = normal_.amount;
  if (!map_.empty() && pg.pattern == Pattern::Average) {
    // average: every entry's normal, weighed by its value.
    Vec3 sum{0.0};
    double total = 0.0;
    for (const auto& e : map_) {
      sum += e.value * e.normal->perturb(n, p);
      total += e.value;
    }
    return total != 0.0 ? sum / total : n;
  }
  if (!map_.empty()) {
    // normal_map: the pattern's value blends the entries' normals, each
    // read in this pattern's space.
    const double v = shaped_warped_value(pg, p);
    size_t prev, cur;
    search(map_, v, prev, cur);
    Vec3 a = map_[cur].normal->perturb(n, p);
    if (prev != cur) {
      const Vec3 b = map_[prev].normal->perturb(n, p);
      const double w = (v - map_[prev].value) / (map_[cur].value - map_[prev].value);
      a = (1.0 - w) * b + w * a;
    }
    return a;
  }
  if (pg.pattern == Pattern::ImageMap) return bump_map(n, p);
  if (normal_only(pg.pattern)) {
    switch (pg.pattern) {
      case Pattern::Bumps: n += amount * pov_dnoise(p); break;
      case Pattern::Dents: {
        const double v = pov_noise(p, pg.noise_generator);
        n += v * v * v * amount * pov_dnoise(p);
        break;
      }
      case Pattern::Wrinkles: {
        Vec3 sum{0.0};
        double s = 1.0;
        for (int i = 0; i < 10; ++i, s *= 2.0) sum += glm::abs(pov_dnoise(p * s) / s);
        n += amount * sum;
        break;
      }
      case Pattern::Ripples: case Pattern::Waves: {
        const bool ripples = pg.pattern == Pattern::Ripples;
        const auto count = static_cast<double>(waves_->centres.size());
        for (size_t i = 0; i < waves_->centres.size(); ++i) {
          const Vec3 d = p - waves_->centres[i];
          double length = glm::length(d);
          if (length == 0.0) length = 1.0;
          const double f = ripples ? 1.0 : waves_->frequencies[i];
          const double scalar = cycloidal(length * pg.frequency * f + pg.phase) * amount / f;
          n += d * (scalar / (length * count));
        }
        break;
      }
      case Pattern::Quilted: {
        Vec3 v = p - glm::floor(p) - Vec3(0.5);
        const double t = glm::length(v), it = 1.0 - t;
        const double q = (t * t * t + 3.0 * t * it * it * pg.control0 + 3.0 * t * t * it * pg.control1) * 1.154700538;
        n += amount * (v * q);
        break;
      }
      default: break;
    }
    return n;
  }
  // Any value pattern: its slope from four samples around the point,
  // each through the slope map, scaled by POV-Ray's fudge factor -5 and
  // by 0.02 / accuracy.
  const double scaled = amount * -5.0 * (0.02 / normal_.accuracy);
  for (const auto& d : kPyramid) {
    const Vec3 dir(d[0], d[1], d[2]);
    const double v = slope_value(shaped_warped_value(pg, p + normal_.accuracy * dir));
    n += (v * scaled) * dir;
  }
  return n;
}

Vec3 CompiledNormal::bump_map(const Vec3& n, const Vec3& p) const {
  // Three heights of the image: at the point, one pixel left and down, one
  // right and down (wrapped); each the grey of its colour (`use_color`) or
  // with `use_index` its palette index, times bump_size. Outside a `once`
  // image the normal is left as it is.
  if (!image_) return n;
  const description::ImageMap& m = normal_.pattern.image;
  const ImageMapImage& img = *image_;
  double x, y;
  if (!image_map_position(m, img, p, x, y)) return n;
  const double w = img.width(), h = img.height();
  auto rewrap = [](double v, double limit) { return v < 0.0 ? v + limit : v >= limit ? v - limit : v; };
  auto height = [&](double hx, double hy, bool& indexed) {
    int index = -1;
    const Color5 c = image_map_sample(m, img, hx, hy, index);
    indexed = indexed && index != -1;
    return std::pair<double, int>(0.297 * c.red + 0.589 * c.green + 0.114 * c.blue, index);
  };
  bool indexed = m.use_index;
  const auto h1 = height(x, y, indexed);
  const double x2 = rewrap(x - 1.0, w), y2 = rewrap(y + 1.0, h);
  const auto h2 = height(x2, y2, indexed);
  const auto h3 = height(rewrap(x2 + 2.0, w), y2, indexed);
  const double a = normal_.amount;
  auto value = [&](const std::pair<double, int>& v) { return a * (indexed ? static_cast<double>(v.second) : v.first); };
  const Vec3 p1(0.0, value(h1), 0.0), p2(-1.0, value(h2), 1.0), p3(1.0, value(h3), 1.0);
  const Vec3 bump = glm::normalize(glm::cross(p3 - p2, p1 - p2));
  // A frame about the normal: x' across it and the y axis, z' completing it.
  Vec3 yp = n;
  Vec3 xp = glm::cross(yp, Vec3(0.0, 1.0, 0.0));
  double length = glm::length(xp);
  if (length < 1e-10) {
    yp = std::abs(n.y - 1.0) < 1e-10 ? Vec3(0.0, 1.0, 0.0) : Vec3(0.0, -1.0, 0.0);
    xp = Vec3(1.0, 0.0, 0.0);
    length = 1.0;
  }
  xp /= length;
  const Vec3 zp = glm::normalize(glm::cross(xp, yp));
  return xp * bump.x + yp * bump.y - zp * bump.z;
}

}  // namespace vermeer
