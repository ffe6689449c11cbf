// The cell patterns: crackle and cells (POV-Ray 3.7 documentation
// "Crackle", "Cells"; pattern.cpp's crackle_pattern, cells_pattern,
// IntPickInCube). Both draw from POV-Ray's table of 32768 uniform numbers
// (PatternRands: boost's mt19937 with its default seed, each draw divided
// by 2^32), indexed by the noise table's hash of the cell, so cells and
// their random points fall where POV-Ray's do.
#include "cell_patterns.hpp"

#include "noise.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>

namespace vermeer {
namespace {

constexpr double kEpsilon = 1.0e-10;  // POV-Ray's EPSILON

struct CellTables {
  std::array<double, 32768> rands{};
  /// Offsets of the 81 cubes around a point's cube that can hold its
  /// nearest points: every offset in -2..2 with at most one component of
  /// magnitude 2 (InitialiseCrackleCubeTable), in POV-Ray's order so
  /// ties resolve alike.
  std::array<std::array<int, 3>, 81> cubes{};
  CellTables() {
    // std::mt19937 default-constructed is boost's (seed 5489); boost's
    // uniform_real on a 32-bit integer engine is draw / 2^32.
    std::mt19937 engine;
    for (double& r : rands) r = static_cast<double>(engine()) / 4294967296.0;
    std::size_t n = 0;
    for (int x = -2; x <= 2; ++x)
      for (int y = -2; y <= 2; ++y)
        for (int z = -2; z <= 2; ++z)
          if ((std::abs(x) == 2) + (std::abs(y) == 2) + (std::abs(z) == 2) <= 1) cubes[n++] = {x, y, z};
  }
};

const CellTables& cell_tables() {
  static const CellTables t;
  return t;
}

/// The random point of the unit cube at (x, y, z) (IntPickInCube).
Vec3 cell_point(int x, int y, int z) {
  const auto& r = cell_tables().rands;
  const auto seed = static_cast<std::size_t>(pov_hash3d(x & 0xFFF, y & 0xFFF, z & 0xFFF));
  return {x + r[seed % 32768], y + r[(seed + 1) % 32768], z + r[(seed + 2) % 32768]};
}

}  // namespace

double pattern_random(std::size_t index) { return cell_tables().rands[index % 32768]; }

Vec3 crackle_cell_point(int x, int y, int z) { return cell_point(x, y, z); }

double cells_value(const Vec3& p) {
  // floor, not truncation, so cells do not repeat across the axes.
  const int x = static_cast<int>(std::floor(p.x + kEpsilon));
  const int y = static_cast<int>(std::floor(p.y + kEpsilon));
  const int z = static_cast<int>(std::floor(p.z + kEpsilon));
  return std::min(pattern_random(static_cast<std::size_t>(pov_hash3d(x, y, z))), 1.0);
}

double crackle_value(const description::Pigment& pg, const Vec3& p) {
  const int fx = static_cast<int>(std::floor(p.x - kEpsilon));
  const int fy = static_cast<int>(std::floor(p.y - kEpsilon));
  const int fz = static_cast<int>(std::floor(p.z - kEpsilon));
  const double metric = pg.crackle_metric;
  const bool square = metric == 2.0, unity = metric == 1.0;
  // The metric's sum (its power of the distance; no root taken yet).
  auto distance = [&](const Vec3& d) {
    if (square) return glm::dot(d, d);
    if (unity) return std::abs(d.x) + std::abs(d.y) + std::abs(d.z);
    return std::pow(std::abs(d.x), metric) + std::pow(std::abs(d.y), metric) + std::pow(std::abs(d.z), metric);
  };
  // The three nearest of the 81 candidate points, kept in order.
  double d1 = INFINITY, d2 = INFINITY, d3 = INFINITY;
  Vec3 nearest{0.0};
  for (const auto& c : cell_tables().cubes) {
    const Vec3 q = cell_point(fx + c[0], fy + c[1], fz + c[2]);
    const double d = distance(q - p);
    if (d < d1) {
      d3 = d2;
      d2 = d1;
      d1 = d;
      nearest = q;
    } else if (d < d2) {
      d3 = d2;
      d2 = d;
    } else if (d < d3) {
      d3 = d;
    }
  }
  if (pg.crackle_offset != 0.0) {
    const double o = square ? pg.crackle_offset * pg.crackle_offset
                     : unity ? pg.crackle_offset
                             : std::pow(pg.crackle_offset, metric);
    d1 += o;
    d2 += o;
    d3 += o;
  }
  double value;
  const Vec3& f = pg.crackle_form;
  if (pg.crackle_solid) {
    value = pov_noise(nearest, pg.noise_generator);
  } else if (square) {
    value = f.x * std::sqrt(d1) + f.y * std::sqrt(d2) + f.z * std::sqrt(d3);
  } else if (unity) {
    value = f.x * d1 + f.y * d2 + f.z * d3;
  } else {
    value = f.x * std::pow(d1, 1.0 / metric) + f.y * std::pow(d2, 1.0 / metric) + f.z * std::pow(d3, 1.0 / metric);
  }
  return std::clamp(value, 0.0, 1.0);
}

}  // namespace vermeer
