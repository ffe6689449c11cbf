// The `tiling N` pattern (POV-Ray 3.7 documentation, "Tiling").
//
// Each tiling is written as data: two lattice vectors in the x-z plane and
// the convex tiles of one lattice cell, each with its kind. A point is
// brought into the base cell, and the tile of the cell or of a neighbour
// that holds it is the one whose nearest edge is furthest away (the
// others' are behind it). Its value is (kind + 1 - d / r) / kinds, d the
// distance to the tile's nearest edge and r the tile's inradius (the
// largest such distance): 0 at its most inside point, 1 on its edges, as
// pattern.cpp's tilings grade them. The tiles' positions, kinds and
// numbering are POV-Ray's (measured against its pattern: tests/kernel/
// tiling_test.cpp holds the values it gives at chosen points).

#include "tiling.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace vermeer {
namespace {

constexpr double kSqrt3 = 1.7320508075688772935;
constexpr double kSqrt2 = 1.4142135623730950488;

struct Edge {
  Vec2 start{0};
  Vec2 inward{0};      ///< unit normal pointing into the tile
  double steep = 1.0;  ///< how fast the value falls with depth from this edge (1 / the tile's grade)
};

struct Tile {
  std::vector<Edge> edges;
  int kind = 0;

  /// The least fraction of the kind's range: POV-Ray keeps the flat inside
  /// of some tiles a hair above the kind's start (k + 1e-7 in 3.7's code),
  /// so a colour map entry at exactly k / kinds is not the inside's.
  double floor = 0.0;
};

/// The depth over which the value falls from the edges' to the inside's
/// (the inradius unless given): some of POV-Ray's tiles fall faster and are
/// flat inside.
Tile graded(Tile t, double grade, double floor) {
  for (Edge& e : t.edges) e.steep = 1.0 / grade;
  t.floor = floor;
  return t;
}

struct Tiling {
  Vec2 a{1, 0}, b{0, 1};  ///< lattice vectors
  int kinds = 1;
  std::vector<Tile> tiles;
};

/// A convex tile from its corners in either winding; its inradius given
/// (the polygons used here have simple ones).
Tile polygon(std::vector<Vec2> corners, int kind, double inradius) {
  double area = 0.0;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const Vec2& p = corners[i];
    const Vec2& q = corners[(i + 1) % corners.size()];
    area += p.x * q.y - p.y * q.x;
  }
  if (area < 0.0) std::reverse(corners.begin(), corners.end());
  Tile t;
  t.kind = kind;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const Vec2 e = glm::normalize(corners[(i + 1) % corners.size()] - corners[i]);
    t.edges.push_back({corners[i], Vec2(-e.y, e.x), 1.0 / inradius});  // left of a counter-clockwise edge
  }
  return t;
}

Tile rect(double x0, double z0, double x1, double z1, int kind) {
  return polygon({{x0, z0}, {x1, z0}, {x1, z1}, {x0, z1}}, kind, 0.5 * std::min(x1 - x0, z1 - z0));
}

/// A regular n-gon of circumradius R about c, its first corner at angle a0 (degrees).
Tile regular(int n, Vec2 c, double R, double a0, int kind) {
  std::vector<Vec2> corners;
  for (int i = 0; i < n; ++i) {
    const double a = glm::radians(a0 + 360.0 * i / n);
    corners.push_back(c + R * Vec2(std::cos(a), std::sin(a)));
  }
  return polygon(corners, kind, R * std::cos(kPi / n));
}

/// A rhombus about c, its long diagonal at angle a (degrees), half diagonals hl and hs.
Tile rhombus(Vec2 c, double a, double hl, double hs, int kind) {
  const Vec2 u(std::cos(glm::radians(a)), std::sin(glm::radians(a)));
  const Vec2 v(-u.y, u.x);
  return polygon({c + hl * u, c + hs * v, c - hl * u, c - hs * v}, kind, hl * hs / std::sqrt(hl * hl + hs * hs));
}

/// The tiling drawn f times larger.
Tiling scaled(Tiling t, double f) {
  t.a *= f;
  t.b *= f;
  for (Tile& tile : t.tiles) {
    for (Edge& e : tile.edges) {
      e.start *= f;
      e.steep /= f;
    }
  }
  return t;
}

/// A tile moved by d, or mirrored in x or z about the origin.
Tile moved(Tile t, Vec2 d) {
  for (Edge& e : t.edges) e.start += d;
  return t;
}
/// (A tile is the meet of its edges' half-planes: mirroring each edge's
/// point and inward normal mirrors the tile, whatever the winding.)
Tile mirrored(Tile t, bool in_x, bool in_z) {
  const Vec2 m(in_x ? -1.0 : 1.0, in_z ? -1.0 : 1.0);
  for (Edge& e : t.edges) {
    e.start *= m;
    e.inward *= m;
  }
  return t;
}

/// Tiling 11's 3 x 3 block: a unit square (kind 0) with 2 x 1 rectangles
/// about it, along x (kind 1) and along z (kind 2).
std::vector<Tile> square_rectangle_block() {
  return {rect(0, 0, 1, 2, 2), rect(1, 0, 3, 1, 1), rect(1, 1, 2, 2, 0), rect(2, 1, 3, 3, 2), rect(0, 2, 2, 3, 1)};
}

/// Tilings 13 and 14 in their own units (x sqrt 2): a square of side 2
/// about (2, 2) with four trapezoids round it out to the 4 x 4 block's
/// edges; the kinds of the square, of the trapezoids at +x, -x, -z, +z.
std::vector<Tile> square_internal_block(int square, int right, int left, int below, int above, double floor) {
  return {graded(rect(1, 1, 3, 3, square), 0.5, floor), polygon({{3, 1}, {4, 0}, {4, 4}, {3, 3}}, right, 0.5),
          polygon({{1, 1}, {0, 0}, {0, 4}, {1, 3}}, left, 0.5), polygon({{1, 1}, {3, 1}, {4, 0}, {0, 0}}, below, 0.5),
          polygon({{1, 3}, {3, 3}, {4, 4}, {0, 4}}, above, 0.5)};
}

/// Tilings 16 and 17 (3.4.6.4): a hexagon of side 1 about c, a corner
/// towards +x, with a unit square on each side and a triangle at each
/// corner; the squares' kinds for the sides facing 90 (and 270), 30 (210)
/// and 150 (330) degrees, the triangles' for the corners at 0, 120, 240 and
/// at 60, 180, 300 degrees. Squares and the hexagon fall over a triangle's
/// inradius and are flat inside.
std::vector<Tile> hexagon_ring(Vec2 c, const int square_kind[3], const int triangle_kind[2], int hexagon_kind,
                               double square_floor, double hexagon_floor) {
  std::vector<Tile> ring{graded(regular(6, c, 1.0, 0.0, hexagon_kind), kSqrt3 / 6, hexagon_floor)};
  const double to_square = kSqrt3 / 2 + 0.5, to_triangle = 1.0 + 1.0 / kSqrt3;
  for (int i = 0; i < 6; ++i) {
    const double side = 30.0 + 60.0 * i, corner = 60.0 * i;
    static constexpr int side_group[3] = {1, 0, 2};  // 30, 90, 150 degrees (and opposite)
    const int sk = square_kind[side_group[i % 3]];
    const double floor = sk == square_kind[0] ? 0.0 : square_floor;
    const Vec2 sc = c + to_square * Vec2(std::cos(glm::radians(side)), std::sin(glm::radians(side)));
    ring.push_back(graded(regular(4, sc, kSqrt2 / 2, side + 45.0, sk), kSqrt3 / 6, floor));
    const Vec2 tc = c + to_triangle * Vec2(std::cos(glm::radians(corner)), std::sin(glm::radians(corner)));
    ring.push_back(regular(3, tc, 1.0 / kSqrt3, corner + 180.0, triangle_kind[i % 2]));
  }
  return ring;
}

/// Tilings 23 and 24 (4.6.12): a dodecagon of side 1 about c, a side
/// facing +x, with unit squares beyond its sides at 0, 60, ... degrees
/// (their kinds for 0, 60 and 120 degrees and the opposite ones) and
/// hexagons of side 1 beyond those at 30, 90, ... degrees; every tile
/// falls over 0.5, the hexagons and the dodecagon flat inside.
std::vector<Tile> dodecagon_ring(Vec2 c, const int square_kind[3], int hexagon_kind, int dodecagon_kind) {
  const double r = 1.0 + kSqrt3 / 2;  // the dodecagon's inradius
  std::vector<Tile> ring{graded(regular(12, c, 0.5 / std::sin(kPi / 12), 15.0, dodecagon_kind), 0.5, 1e-6)};
  for (int i = 0; i < 6; ++i) {
    const double a = 60.0 * i, h = a + 30.0;
    const Vec2 sc = c + (r + 0.5) * Vec2(std::cos(glm::radians(a)), std::sin(glm::radians(a)));
    ring.push_back(regular(4, sc, kSqrt2 / 2, a + 45.0, square_kind[i % 3]));
    const Vec2 hc = c + (r + kSqrt3 / 2) * Vec2(std::cos(glm::radians(h)), std::sin(glm::radians(h)));
    ring.push_back(graded(regular(6, hc, 1.0, h + 30.0, hexagon_kind), 0.5, 0.0));
  }
  return ring;
}

/// Tilings 19 and 20 (3.3.3.3.6): the triangles of tiling 3 (up kind 0,
/// down kind 1) with a hexagon of side 1 (kind 2, falling over a
/// triangle's inradius, flat inside) in place of the six about the grid
/// point c; the triangles listed are those near it, which with the
/// neighbouring cells' cover the plane.
std::vector<Tile> snub_hexagonal(Vec2 c) {
  std::vector<Tile> tiles{graded(regular(6, c, 1.0, 0.0, 2), kSqrt3 / 6, 1e-6)};
  for (int j = -4; j <= 4; ++j) {
    for (int i = -4; i <= 4; ++i) {
      const Vec2 corner = c + Vec2(i + 0.5 * j, j * kSqrt3 / 2);  // a grid point
      const Tile up = polygon({corner, corner + Vec2(1, 0), corner + Vec2(0.5, kSqrt3 / 2)}, 0, kSqrt3 / 6);
      const Tile down = polygon({corner + Vec2(1, 0), corner + Vec2(1.5, kSqrt3 / 2), corner + Vec2(0.5, kSqrt3 / 2)}, 1, kSqrt3 / 6);
      for (const auto& [tile, centroid] : {std::pair{up, corner + Vec2(0.5, kSqrt3 / 6)}, std::pair{down, corner + Vec2(1, kSqrt3 / 3)}}) {
        const double d = glm::length(centroid - c);
        if (d > 0.6 && d < 2.0) tiles.push_back(tile);  // not in the hexagon; not in a neighbour's (2.07 away or more)
      }
    }
  }
  return tiles;
}

std::vector<Tiling> make_tilings() {
  std::vector<Tiling> t(28);
  // 1: squares of side 1, corners on the integers.
  t[1] = {{1, 0}, {0, 1}, 1, {rect(0, 0, 1, 1, 0)}};
  // 2: hexagons of side 1, a corner towards +x, one centred at (0.5, sqrt3/2).
  t[2] = {{1.5, kSqrt3 / 2}, {0, kSqrt3}, 1, {regular(6, {0.5, kSqrt3 / 2}, 1.0, 0.0, 0)}};
  // 3: triangles of side 1, pointing up (kind 0) and down (kind 1).
  t[3] = {{1, 0}, {0.5, kSqrt3 / 2}, 2,
          {polygon({{0, 0}, {1, 0}, {0.5, kSqrt3 / 2}}, 0, kSqrt3 / 6),
           polygon({{1, 0}, {1.5, kSqrt3 / 2}, {0.5, kSqrt3 / 2}}, 1, kSqrt3 / 6)}};
  // 4: 60-degree rhombi of side 1, all alike.
  t[4] = {{1, 0}, {0.5, kSqrt3 / 2}, 1, {rhombus({0.75, kSqrt3 / 4}, 30, kSqrt3 / 2, 0.5, 0)}};
  // 5: the same rhombi in three directions, three to a hexagon.
  t[5] = {{1.5, kSqrt3 / 2},
          {0, kSqrt3},
          3,
          {rhombus({0.75, kSqrt3 / 4}, 30, kSqrt3 / 2, 0.5, 0), rhombus({1.5, 0}, 90, kSqrt3 / 2, 0.5, 1),
           rhombus({2.25, kSqrt3 / 4}, 150, kSqrt3 / 2, 0.5, 2)}};
  // 6: 2 x 1 rectangles, lying along x (kind 0) and along z (kind 1), in a
  // 4 x 4 block.
  t[6] = {{4, 0},
          {0, 4},
          2,
          {rect(0, 0, 1, 2, 1), rect(1, 0, 3, 1, 0), rect(3, -1, 4, 1, 1), rect(1, 1, 2, 3, 1), rect(2, 1, 4, 2, 0),
           rect(-1, 2, 1, 3, 0), rect(2, 2, 3, 4, 1), rect(0, 3, 2, 4, 0)}};
  // 7: octagons of side 1 about the lattice points (kind 1, falling over
  // 0.5 only, flat inside) and squares on end between them (kind 0).
  constexpr double s7 = 1.0 + kSqrt2;
  t[7] = {{s7, 0},
          {0, s7},
          2,
          {polygon({{s7 / 2 - kSqrt2 / 2, s7 / 2}, {s7 / 2, s7 / 2 - kSqrt2 / 2}, {s7 / 2 + kSqrt2 / 2, s7 / 2},
                    {s7 / 2, s7 / 2 + kSqrt2 / 2}},
                   0, 0.5),
           graded(regular(8, {0, 0}, 0.5 / std::sin(kPi / 8), 22.5, 1), 0.5, 2e-12)}};
  // 8: rows of unit squares (kind 2, falling over a triangle's inradius)
  // and of triangles up (0) and down (1), each row of squares half a
  // square on from the one before.
  constexpr double h8 = 1.0 + kSqrt3 / 2;
  t[8] = {{1, 0},
          {0.5, h8},
          3,
          {graded(rect(0, 0, 1, 1, 2), kSqrt3 / 6, 1e-7), polygon({{0, 1}, {1, 1}, {0.5, h8}}, 0, kSqrt3 / 6),
           polygon({{0.5, h8}, {-0.5, h8}, {0, 1}}, 1, kSqrt3 / 6)}};
  // 9: hexagons of side 1 (kind 2, falling over a triangle's inradius)
  // with triangles up (0) and down (1) between them.
  t[9] = {{2, 0},
          {1, kSqrt3},
          3,
          {polygon({{-1, 0}, {0, 0}, {-0.5, kSqrt3 / 2}}, 0, kSqrt3 / 6),
           polygon({{-1, kSqrt3}, {0, kSqrt3}, {-0.5, kSqrt3 / 2}}, 1, kSqrt3 / 6),
           graded(regular(6, {0.5, kSqrt3 / 2}, 1.0, 0.0, 2), kSqrt3 / 6, 1e-7)}};
  // 10: unit squares in rows, each row half a square on.
  t[10] = {{1, 0}, {0.5, 1}, 1, {rect(0, 0, 1, 1, 0)}};
  // 11: a unit square in each 3 x 3 block, 2 x 1 rectangles turning about it.
  t[11] = {{3, 0}, {0, 3}, 3, square_rectangle_block()};
  // 12: the same block mirrored into the four quarters of a 6 x 6 one, so
  // the rectangles turn both ways.
  t[12] = {{6, 0}, {0, 6}, 3, {}};
  for (const Tile& tile : square_rectangle_block())
    for (int m = 0; m < 4; ++m) t[12].tiles.push_back(moved(mirrored(tile, m & 1, m & 2), {3, 3}));
  // 13, 14: squares set on the grid of a 4 x 4 block (in units of
  // 1 / sqrt 2), each inside a ring of four trapezoids; the square's
  // inside, beyond half a unit, is flat. 14 gives each side its own kind.
  t[13] = scaled({{4, 0}, {0, 4}, 3, square_internal_block(0, 2, 2, 1, 1, 0.0)}, 1.0 / kSqrt2);
  t[14] = scaled({{4, 0}, {0, 4}, 5, square_internal_block(4, 0, 1, 2, 3, 1e-6)}, 1.0 / kSqrt2);
  // 15: unit squares (kind 0) and squares of side 2 (kind 1, falling over
  // 0.5 and flat inside) in a 5 x 5 block.
  auto big = [](double x, double z) { return graded(rect(x - 1, z - 1, x + 1, z + 1, 1), 0.5, 2e-8); };
  t[15] = {{5, 0},
           {0, 5},
           2,
           {rect(0, 0, 1, 1, 0), rect(2, 1, 3, 2, 0), rect(4, 2, 5, 3, 0), rect(1, 3, 2, 4, 0), rect(3, 4, 4, 5, 0),
            big(2, 0), big(4, 1), big(1, 2), big(3, 3), big(0, 4)}};
  // 16, 17: hexagons, squares and triangles (3.4.6.4), hexagons 1 + sqrt 3
  // apart; 16 gives each shape a kind, 17 each shape and direction.
  const double c16 = (1.0 + kSqrt3) / 2;
  const Vec2 a16(0, 1.0 + kSqrt3), b16((3.0 + kSqrt3) / 2, c16);
  const int same_squares[3] = {0, 0, 0}, same_triangles[2] = {1, 1};
  t[16] = {a16, b16, 3, hexagon_ring({c16, c16}, same_squares, same_triangles, 2, 0.0, 1e-7)};
  const int turned_squares[3] = {0, 1, 2}, turned_triangles[2] = {4, 3};
  t[17] = {a16, b16, 6, hexagon_ring({c16, c16}, turned_squares, turned_triangles, 5, 1e-6, 1e-6)};
  // 18: pairs of 2 x 1 rectangles, along x (kind 0) and along z (kind 1),
  // in a 4 x 4 block (a basket weave).
  t[18] = {{4, 0},
           {0, 4},
           2,
           {rect(0, 0, 1, 2, 1), rect(1, 0, 2, 2, 1), rect(2, 0, 4, 1, 0), rect(2, 1, 4, 2, 0), rect(0, 2, 2, 3, 0),
            rect(0, 3, 2, 4, 0), rect(2, 2, 3, 4, 1), rect(3, 2, 4, 4, 1)}};
  // 23, 24: dodecagons, hexagons and squares (4.6.12), dodecagons 3 + sqrt 3
  // apart; 24 gives the squares a kind for each direction.
  {
    const Vec2 c(1.5 + kSqrt3 / 2, 1.0 + kSqrt3), a(3.0 + kSqrt3, 0), b(1.5 + kSqrt3 / 2, 1.5 * kSqrt3 + 1.5);
    const int same[3] = {1, 1, 1}, turned[3] = {1, 2, 3};
    t[23] = {a, b, 3, dodecagon_ring(c, same, 0, 2)};
    t[24] = {a, b, 5, dodecagon_ring(c, turned, 0, 4)};
  }
  // 19, 20: hexagons among triangles (3.3.3.3.6), turning right and left.
  t[19] = {{2.5, -kSqrt3 / 2}, {-0.5, 1.5 * kSqrt3}, 3, snub_hexagonal({1, kSqrt3})};
  t[20] = {{2.5, kSqrt3 / 2}, {0.5, 1.5 * kSqrt3}, 3, snub_hexagonal({1, kSqrt3})};
  // 21: unit squares turned 15 degrees one way (kind 4) and the other
  // (kind 5) with triangles between (3.3.4.3.4), in a block 1 + sqrt 3
  // square; the triangles pointing +x, -z, -x, +z are kinds 0 to 3. All fall
  // over a triangle's inradius, the squares flat inside.
  {
    const double h = (1.0 + kSqrt3) / 2, e = kSqrt3 / 6, q = h / 2;
    auto square = [&](Vec2 c, double turn, int kind) { return graded(regular(4, c, kSqrt2 / 2, turn, kind), e, 1e-6); };
    auto triangle = [&](Vec2 c, int kind) { return regular(3, c, 1.0 / kSqrt3, 90.0 * ((4 - kind) % 4), kind); };
    t[21] = {{2 * h, 0},
             {0, 2 * h},
             6,
             {square({q, q}, 15.0, 4), square({3 * q, 3 * q}, 15.0, 4), square({q, 3 * q}, -15.0, 5),
              square({3 * q, q}, -15.0, 5), triangle({e, 0}, 0), triangle({h + e, h}, 0), triangle({0, h - e}, 1),
              triangle({h, 2 * h - e}, 1), triangle({-e, 0}, 2), triangle({h - e, h}, 2), triangle({0, h + e}, 3),
              triangle({h, e}, 3)}};
  }
  // 22: dodecagons of side 1 (kind 2, falling over 1/3, flat inside), a
  // side facing +x, 2 + sqrt 3 apart, with triangles between them: those
  // beyond the sides at 90, 210 and 330 degrees kind 0, at 30, 150 and 270
  // degrees kind 1.
  {
    const double r = 1.0 + kSqrt3 / 2;
    Tiling& d = t[22];
    d = {{2.0 + kSqrt3, 0}, {r, 1.5 + kSqrt3}, 3, {}};
    // POV-Ray grades its sides at 0, 180 and 270 degrees over 1/3, the
    // others over 1 / (2 sqrt 3) (they are folded onto slanted lines).
    Tile dodecagon = graded(regular(12, {r, r}, 0.5 / std::sin(kPi / 12), 15.0, 2), 1.0 / (2.0 * kSqrt3), 1e-7);
    for (int side : {11, 5, 8}) dodecagon.edges[side].steep = 3.0;  // side i faces 30 (i + 1) degrees
    d.tiles.push_back(dodecagon);
    for (int i = 0; i < 6; ++i) {
      const double a = 30.0 + 60.0 * i;
      const Vec2 c = Vec2(r, r) + (2.0 + kSqrt3) / kSqrt3 * Vec2(std::cos(glm::radians(a)), std::sin(glm::radians(a)));
      d.tiles.push_back(regular(3, c, 1.0 / kSqrt3, a, i % 2 == 0 ? 1 : 0));
    }
  }
  return t;
}

const std::vector<Tiling>& tilings() {
  static const std::vector<Tiling> all = make_tilings();
  return all;
}

}  // namespace

bool tiling_drawn(int n) { return n >= 1 && n < static_cast<int>(tilings().size()) && !tilings()[n].tiles.empty(); }

double tiling_value(int n, const Vec3& p) {
  if (!tiling_drawn(n)) return 0.0;
  const Tiling& t = tilings()[n];
  const Vec2 q(p.x, p.z);
  // The lattice cell holding q, and q in it.
  const double det = t.a.x * t.b.y - t.a.y * t.b.x;
  const double u = std::floor((q.x * t.b.y - q.y * t.b.x) / det);
  const double w = std::floor((t.a.x * q.y - t.a.y * q.x) / det);
  const Vec2 r = q - u * t.a - w * t.b;
  const Tile* best = nullptr;
  Vec2 best_local(0);
  double best_depth = -std::numeric_limits<double>::infinity();
  for (int i = -1; i <= 1; ++i) {
    for (int j = -1; j <= 1; ++j) {
      const Vec2 local = r - static_cast<double>(i) * t.a - static_cast<double>(j) * t.b;
      for (const Tile& tile : t.tiles) {
        double depth = std::numeric_limits<double>::infinity();
        for (const Edge& e : tile.edges) depth = std::min(depth, glm::dot(local - e.start, e.inward));
        if (depth > best_depth) {
          best_depth = depth;
          best = &tile;
          best_local = local;
        }
      }
    }
  }
  if (best == nullptr) return 0.0;  // a point that is not a number
  double fallen = std::numeric_limits<double>::infinity();
  for (const Edge& e : best->edges) fallen = std::min(fallen, e.steep * glm::dot(best_local - e.start, e.inward));
  const double fraction = std::clamp(1.0 - fallen, best->floor, 1.0);
  return (best->kind + fraction) / t.kinds;
}

}  // namespace vermeer
