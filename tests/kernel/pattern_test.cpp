// Pigment patterns and colour maps at chosen points, against values worked
// out by hand from POV-Ray 3.7's definitions ("Patterns", "Color Maps").
#include "function_binding.hpp"
#include "pigment.hpp"
#include "surface_context.hpp"
#include "tiling.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>

namespace vermeer {
namespace {

using description::Pattern;
using description::Pigment;

Pigment with(Pattern p) {
  Pigment pg;
  pg.pattern = p;
  pg.color_map = description::default_color_map(p);
  return pg;
}

TEST(Pattern, CheckerAlternatesByUnitCubes) {
  const Pigment pg = with(Pattern::Checker);
  EXPECT_EQ(pattern_value(pg, {0.5, 0.5, 0.5}), 0.0);
  EXPECT_EQ(pattern_value(pg, {1.5, 0.5, 0.5}), 1.0);
  EXPECT_EQ(pattern_value(pg, {1.5, 1.5, 0.5}), 0.0);
  EXPECT_EQ(pattern_value(pg, {-0.5, 0.5, 0.5}), 1.0);
  // POV-Ray nudges by EPSILON: a point a hair below an integer counts as on it.
  EXPECT_EQ(pattern_value(pg, {1.0 - 1e-12, 0.5, 0.5}), 1.0);
}

TEST(Pattern, GradientWrapsAboveOneButKeepsOne) {
  Pigment pg = with(Pattern::Gradient);
  pg.gradient = {1, 0, 0};
  EXPECT_DOUBLE_EQ(pattern_value(pg, {0.25, 7, 7}), 0.25);
  EXPECT_DOUBLE_EQ(pattern_value(pg, {1.0, 0, 0}), 1.0);
  EXPECT_NEAR(pattern_value(pg, {2.75, 0, 0}), 0.75, 1e-12);
  // Frequency 1 wraps negatives into [0, 1).
  EXPECT_NEAR(shaped_pattern_value(pg, {-0.25, 0, 0}), 0.75, 1e-4);
}

TEST(Pattern, HexagonCentresAndNeighbours) {
  const Pigment pg = with(Pattern::Hexagon);
  EXPECT_EQ(pattern_value(pg, {0, 0, 0}), 0.0);
  // The hexagons round the one at the origin take the other two colours,
  // alternating: centres at distance sqrt(3) along +-z, 1.5 in x.
  const double z = std::sqrt(3.0);
  const double up = pattern_value(pg, {0, 0, z});
  const double side = pattern_value(pg, {1.5, 0, z / 2});
  EXPECT_NE(up, 0.0);
  EXPECT_NE(side, 0.0);
  EXPECT_NE(up, side);
  EXPECT_EQ(pattern_value(pg, {3.0, 0, 0}), 0.0);  // the next same-coloured centre
}

TEST(Pattern, BrickHasMortarBetweenCoursesAndOffsetEnds) {
  Pigment pg = with(Pattern::Brick);
  pg.frequency = 0;
  EXPECT_EQ(pattern_value(pg, {4, 1.5, 1}), 1.0);        // inside a brick (8 x 3 x 4.5)
  EXPECT_EQ(pattern_value(pg, {4, -0.25, 1}), 0.0);      // the mortar under the first course
  EXPECT_EQ(pattern_value(pg, {-0.25, 1.5, 1}), 0.0);    // an end joint of the first course
  EXPECT_EQ(pattern_value(pg, {-0.25, 4.5, 1}), 1.0);    // the next course is offset by half a brick
  EXPECT_EQ(pattern_value(pg, {3.75, 4.5, 1}), 0.0);     // ... and has its joint there
  pg.mortar = 0.1;
  EXPECT_EQ(pattern_value(pg, {2, -0.25, 1}), 1.0);  // thinner mortar: brick there
}

TEST(Pattern, TilingsGiveTheKindAndDepthOfTheTileAsPovrays) {
  // POV-Ray 3.7's own values (pattern.cpp's tiling_* functions, run at
  // these x, z): which tile holds the point and how far inside it it is.
  struct Expected {
    int tiling;
    double values[5];
  };
  const Vec2 points[5] = {{0.3, 0.2}, {-1.7, 2.45}, {2.2, -0.9}, {5.05, 3.3}, {-3.4, -7.1}};
  const Expected expected[] = {
      {1, {0.600000000000, 0.400000000000, 0.800000000000, 0.900000000000, 0.800000000000}},
      {2, {0.769059892324, 0.885491840485, 0.960769515459, 0.189488223348, 0.699186911246}},
      {3, {0.223205080757, 0.828237760728, 0.941154273188, 0.432883832489, 0.702439266261}},
      {4, {0.630940107676, 0.770983680971, 0.921539030917, 0.710511776652, 0.603252355015}},
      {5, {0.210313369225, 0.256994560324, 0.973846343639, 0.236837258884, 0.201084118338}},
      {6, {0.800000000000, 0.700000000000, 0.800000000000, 0.200000000000, 0.600000000000}},
      {7, {0.500000000001, 0.507106781187, 0.692893218813, 0.678679656440, 0.778679656440}},
      {8, {0.769059925657, 0.769059925657, 0.960769548792, 0.133888683280, 0.666666700000}},
      {9, {0.769059892324, 0.885491840485, 0.719615242271, 0.855255888326, 0.468292844174}},
      {10, {0.600000000000, 0.400000000000, 0.800000000000, 0.400000000000, 0.800000000000}},
      {11, {0.866666666667, 0.366666666667, 0.866666666667, 0.466666666667, 0.733333333333}},
      {12, {0.866666666667, 0.466666666667, 0.600000000000, 0.466666666667, 0.933333333333}},
      {13, {0.600000000000, 0.356784514791, 0.925820108519, 0.576479083841, 0.872217408046}},
      {14, {0.560000000000, 0.614070708874, 0.155492065112, 0.545887450305, 0.123330444827}},
      {15, {0.300000000000, 0.550000010000, 0.900000010000, 0.700000010000, 0.900000010000}},
      {16, {0.306538414090, 0.862842109675, 0.230298844794, 0.000000000000, 0.666666700000}},
      {17, {0.319936040378, 0.931421054838, 0.281816255730, 0.166666833333, 0.833333500000}},
      {18, {0.800000000000, 0.700000000000, 0.800000000000, 0.200000000000, 0.600000000000}},
      {19, {0.148803387171, 0.666667000000, 0.719615242271, 0.855255888326, 0.468292844174}},
      {20, {0.148803387171, 0.552158507152, 0.627436182125, 0.288589221659, 0.666667000000}},
      {21, {0.103269207045, 0.331741686279, 0.682777983387, 0.846484564299, 0.913546265191}},
      {23, {0.800000333333, 0.666667000000, 0.644016935856, 0.288033871713, 0.621539030917}},
      {24, {0.880000200000, 0.800000200000, 0.386410161514, 0.172820323028, 0.572923418550}},
  };
  for (const auto& e : expected) {
    Pigment pg = with(Pattern::Tiling);
    pg.tiling = e.tiling;
    for (int i = 0; i < 5; ++i) {
      // (1e-6: POV-Ray adds 1e-7 to 1e-6 here and there, its "magic numbers".)
      EXPECT_NEAR(tiling_value(e.tiling, {points[i].x, 7.0, points[i].y}), e.values[i], 1e-6) << e.tiling << " " << i;
      EXPECT_NEAR(pattern_value(pg, {points[i].x, -3.0, points[i].y}), e.values[i], 1e-6);  // y plays no part
    }
  }
  // Tiling 22's dodecagons are flat inside: points nearer their edges.
  const Vec2 near_edges[5] = {{0.3, 0.2}, {0.1, 0.75}, {3.5, 1.6}, {1.866, 3.6}, {-2.0, 2.9}};
  const double tiling22[5] = {0.666666700000, 0.077670900631, 0.767949225764, 0.847520894740, 0.666666700000};
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(tiling_value(22, {near_edges[i].x, 0, near_edges[i].y}), tiling22[i], 1e-6) << i;
  for (int n = 0; n <= 28; ++n) EXPECT_EQ(tiling_drawn(n), description::tiling_rendered(n)) << n;
  EXPECT_EQ(tiling_value(27, {0.3, 0, 0.2}), 0.0);  // Penrose: not drawn
}

TEST(Pattern, BrickMortarIsSinglePrecisionSoAFaceOnAJointIsMortar) {
  // x = 7.5 is a joint plane less the mortar (8 - 0.5): POV-Ray's mortar, an
  // SNGL, rounds 0.5 - 2e-10 back to 0.5, so x + mortar + EPSILON is just past
  // the joint, in the mortar of the odd courses (patterns/brick.pov's box).
  Pigment pg = with(Pattern::Brick);
  pg.frequency = 0;
  EXPECT_EQ(pattern_value(pg, {7.5, 1.5, 1}), 0.0);
  EXPECT_EQ(pattern_value(pg, {7.5, 4.5, 1}), 1.0);  // the even course's joint is half a brick on
}

TEST(Pattern, RadialOnionAndDensityShapes) {
  EXPECT_DOUBLE_EQ(pattern_value(with(Pattern::Radial), {0, 0, 1}), 0.75);
  EXPECT_DOUBLE_EQ(pattern_value(with(Pattern::Radial), {1, 0, 0}), 1.0);
  EXPECT_DOUBLE_EQ(pattern_value(with(Pattern::Radial), {0, 5, 0}), 0.25);
  EXPECT_NEAR(pattern_value(with(Pattern::Onion), {0, 2.3, 0}), 0.3, 1e-12);
  EXPECT_DOUBLE_EQ(pattern_value(with(Pattern::Spherical), {0.6, 0, 0.8}), 0.0);
  EXPECT_DOUBLE_EQ(pattern_value(with(Pattern::Spherical), {0.25, 0, 0}), 0.75);
  EXPECT_DOUBLE_EQ(pattern_value(with(Pattern::Cylindrical), {0, 9, 0.5}), 0.5);
  EXPECT_DOUBLE_EQ(pattern_value(with(Pattern::Planar), {9, -0.25, 9}), 0.75);
  EXPECT_DOUBLE_EQ(pattern_value(with(Pattern::Boxed), {0.1, -0.5, 0.2}), 0.5);
  EXPECT_DOUBLE_EQ(pattern_value(with(Pattern::Boxed), {2, 0, 0}), 0.0);
  const double s = std::sin(1.0) / 3.0;
  EXPECT_NEAR(pattern_value(with(Pattern::Leopard), {1, 0, 0}), s * s, 1e-15);
}

TEST(Pattern, QuiltedIsZeroAtCellCentres) {
  Pigment pg = with(Pattern::Quilted);
  EXPECT_DOUBLE_EQ(pattern_value(pg, {0.5, 3.5, -1.5}), 0.0);
  const double corner = pattern_value(pg, {0.1, 0.1, 0.1});
  pg.control0 = 0.2;
  EXPECT_NE(pattern_value(pg, {0.1, 0.1, 0.1}), corner);
}

TEST(Pattern, WaveTypesShapeTheValue) {
  Pigment pg = with(Pattern::Gradient);
  pg.gradient = {1, 0, 0};
  pg.wave = description::WaveType::Triangle;
  EXPECT_NEAR(shaped_pattern_value(pg, {0.25, 0, 0}), 0.5, 1e-4);
  EXPECT_NEAR(shaped_pattern_value(pg, {0.75, 0, 0}), 0.5, 1e-4);
  pg.wave = description::WaveType::Sine;
  EXPECT_NEAR(shaped_pattern_value(pg, {0.25, 0, 0}), 1.0, 1e-3);
  pg.wave = description::WaveType::Cubic;
  EXPECT_NEAR(shaped_pattern_value(pg, {0.5, 0, 0}), 0.5, 1e-4);
  pg.wave = description::WaveType::Poly;
  pg.wave_exponent = 2;
  EXPECT_NEAR(shaped_pattern_value(pg, {0.5, 0, 0}), 0.25, 1e-4);
  pg.wave = description::WaveType::Ramp;
  pg.frequency = 2;
  pg.phase = 0.1;
  EXPECT_NEAR(shaped_pattern_value(pg, {0.3, 0, 0}), 0.7, 1e-4);
}

TEST(ColorMap, BlendsBetweenEntriesAndClampsAtTheEnds) {
  const std::vector<description::ColorMapEntry> map = {
      {0.2, Color5{1, 0, 0, 0, 0}}, {0.6, Color5{0, 0, 1, 0, 1}}, {0.6, Color5{0, 1, 0, 0, 0}}, {1.0, Color5{1, 1, 1, 0, 0}}};
  EXPECT_EQ(color_map_at(map, 0.0), (Color5{1, 0, 0, 0, 0}));
  const Color5 mid = color_map_at(map, 0.4);
  EXPECT_NEAR(mid.red, 0.5, 1e-12);
  EXPECT_NEAR(mid.blue, 0.5, 1e-12);
  EXPECT_NEAR(mid.transmit, 0.5, 1e-12);
  // At a repeated value the first of the pair is found: a sharp step.
  EXPECT_EQ(color_map_at(map, 0.6), (Color5{0, 0, 1, 0, 1}));
  const Color5 above = color_map_at(map, 0.8);
  EXPECT_NEAR(above.red, 0.5, 1e-12);
  EXPECT_NEAR(above.green, 1.0, 1e-12);
  EXPECT_EQ(above.transmit, 0.0);
  EXPECT_EQ(color_map_at(map, 1.0), (Color5{1, 1, 1, 0, 0}));
  EXPECT_EQ(color_map_at(map, 7.0), (Color5{1, 1, 1, 0, 0}));
}

TEST(PatternedPigment, EvaluatesInPatternSpace) {
  Pigment pg;
  pg.pattern = Pattern::Checker;
  pg.frequency = 0;
  // Pattern space scaled by 2 in the object: cubes of side 2.
  pg.transform = Mat4(1.0);
  pg.transform[0][0] = pg.transform[1][1] = pg.transform[2][2] = 2.0;
  const PatternedPigment p(pg);
  EXPECT_EQ(p.at({1.5, 0.5, 0.5}), (Color5{0, 0, 1, 0, 0}));  // default map: blue ...
  EXPECT_EQ(p.at({2.5, 0.5, 0.5}), (Color5{0, 1, 0, 0, 0}));  // ... and green
}

TEST(PatternedPigment, PigmentMapBlendsEntriesAndAverageWeighsThem) {
  auto plain = [](double r) {
    Pigment p;
    p.color = Color5{r, 0, 0, 0, 0};
    return p;
  };
  Pigment g = with(Pattern::Gradient);
  g.gradient = Vec3(1, 0, 0);
  g.pigment_map = {{0.0, plain(0.0)}, {1.0, plain(1.0)}};
  const description::GlobalSettings globals;
  const CompiledPigment c = compile_pigment(g, globals);
  EXPECT_NEAR(c.at({0.25, 0, 0}).red, 0.25, 1e-12);
  EXPECT_NEAR(c.at({0.75, 0, 0}).red, 0.75, 1e-12);
  // An entry that is itself patterned is read at the map's point.
  Pigment inner = with(Pattern::Checker);
  inner.color_map = {{0, Color5{0, 0, 0, 0, 0}}, {1, Color5{0, 1, 0, 0, 0}}};
  g.pigment_map = {{0.0, inner}, {1.0, inner}};
  EXPECT_EQ(compile_pigment(g, globals).at({0.5, 0.5, 0.5}).green, 0.0);
  EXPECT_EQ(compile_pigment(g, globals).at({0.5, 1.5, 0.5}).green, 1.0);
  // average: weights 1 and 3.
  Pigment a = with(Pattern::Average);
  a.pigment_map = {{1.0, plain(0.0)}, {3.0, plain(1.0)}};
  EXPECT_NEAR(compile_pigment(a, globals).at({0.3, 0.1, 0.7}).red, 0.75, 1e-12);
  // Transparent when an entry is.
  Pigment t = plain(1.0);
  t.color.transmit = 0.5;
  a.pigment_map.push_back({1.0, t});
  EXPECT_TRUE(a.transparent());
}

TEST(Pattern, FunctionPatternWrapsAboveOne) {
  // A function x + y, as a stack program: push x, push y, add.
  auto f = std::make_shared<Function>();
  f->parameters = {"x", "y", "z"};
  f->code = {{FunctionOpCode::Argument, 0}, {FunctionOpCode::Argument, 1}, {FunctionOpCode::Add, 0}};
  Pigment pg = with(Pattern::Function);
  pg.function = f;
  EXPECT_NEAR(pattern_value(pg, {0.25, 0.5, 9}), 0.75, 1e-12);
  EXPECT_NEAR(pattern_value(pg, {1.0, 0.5, 0}), 0.5, 1e-12);   // 1.5 wraps
  EXPECT_NEAR(pattern_value(pg, {0.5, 0.5, 0}), 1.0, 1e-12);   // 1 itself stays
  EXPECT_NEAR(pattern_value(pg, {-0.5, 0.25, 0}), -0.25, 1e-12);  // below 0: the wave's modulus wraps it
}

TEST(Pattern, MandelAndJuliaCountIterationsOutsideAndGiveTheFactorInside) {
  Pigment m = with(Pattern::Mandel);
  m.iterations = 10;
  EXPECT_EQ(pattern_value(m, {0, 0, 0}), 1.0);   // in the set: interior type 0, factor 1
  // c = 1: z runs 1, 2, 5: |z|^2 = 25 > 4 at the second step (index 1).
  EXPECT_NEAR(pattern_value(m, {1, 0, 0}), 0.1, 1e-12);
  m.exterior_type = 6;   // |z| at escape times the factor
  m.exterior_factor = 0.5;
  EXPECT_NEAR(pattern_value(m, {1, 0, 0}), 2.5, 1e-12);
  m.interior_type = 1;   // the nearest |z| reached, times the factor
  m.interior_factor = 2.0;
  EXPECT_NEAR(pattern_value(m, {0, 0, 0}), 0.0, 1e-12);
  Pigment j = with(Pattern::Julia);
  j.iterations = 10;
  j.julia_c = Vec2(1, 0);
  EXPECT_NEAR(pattern_value(j, {0, 0, 0}), 0.2, 1e-12);  // z runs 0, 1, 2, 5: one step behind mandel at c = 1
}

/// The iteration count at escape (exterior type 1 gives it over the
/// iterations), by complex arithmetic: z -> z^e + c, |z| > 2.
double escape_by_complex(std::complex<double> z, std::complex<double> c, int e, int iterations) {
  for (int i = 0; i < iterations; ++i) {
    z = std::pow(z, e) + c;
    if (std::norm(z) > 4.0) return static_cast<double>(i) / iterations;
  }
  return 1.0;  // interior type 0, factor 1
}

TEST(Pattern, FractalExponentsIterateHigherPowers) {
  // exponent 3 and 4 have their own formulas, others the binomial form;
  // all must agree with complex arithmetic (z from the point).
  for (int e : {2, 3, 4, 5, 7}) {
    Pigment m = with(Pattern::Mandel);
    m.iterations = 30;
    m.fractal_exponent = e;
    Pigment j = with(Pattern::Julia);
    j.iterations = 30;
    j.fractal_exponent = e;
    j.julia_c = Vec2(-0.4, 0.55);
    for (const Vec3 p : {Vec3(0.3, 0.2, 0), Vec3(-0.7, 0.45, 0), Vec3(0.05, -0.9, 0), Vec3(0.6, 0.6, 0)}) {
      const std::complex<double> z(p.x, p.y);
      EXPECT_NEAR(pattern_value(m, p), escape_by_complex(z, z, e, 30), 1e-9) << "mandel exponent " << e;
      EXPECT_NEAR(pattern_value(j, p), escape_by_complex(z, {-0.4, 0.55}, e, 30), 1e-9) << "julia exponent " << e;
    }
  }
}

TEST(Pattern, MagnetMapsConvergeToOneOrEscape) {
  // magnet 1: z -> ((z^2 + c - 1) / (2z + c - 2))^2; mandel from 0 with c
  // the point; it stops when |z| > 100 or z is within 0.01 of 1.
  auto reference = [](std::complex<double> z, std::complex<double> c, int type, int iterations) {
    for (int i = 0; i < iterations; ++i) {
      const std::complex<double> num = type == 1 ? z * z + c - 1.0 : z * z * z + 3.0 * (c - 1.0) * z + (c - 1.0) * (c - 2.0);
      const std::complex<double> den = type == 1 ? 2.0 * z + c - 2.0 : 3.0 * z * z + 3.0 * (c - 2.0) * z + (c - 1.0) * (c - 2.0) + 1.0;
      z = num / den;
      z *= z;
      if (std::norm(z) > 10000.0 || std::norm(z - 1.0) < 1.0 / 10000.0) return static_cast<double>(i) / iterations;
    }
    return 1.0;
  };
  for (int type : {1, 2}) {
    Pigment m = with(Pattern::Mandel);
    m.iterations = 40;
    m.magnet = type;
    Pigment j = with(Pattern::Julia);
    j.iterations = 40;
    j.magnet = type;
    j.julia_c = Vec2(0.3, 0.4);
    for (const Vec3 p : {Vec3(0.0, 0.0, 0), Vec3(1.5, 0.2, 0), Vec3(-0.7, 1.1, 0), Vec3(3.0, -0.5, 0)}) {
      const std::complex<double> z(p.x, p.y);
      EXPECT_NEAR(pattern_value(m, p), reference(0.0, z, type, 40), 1e-9) << "magnet " << type << " mandel";
      EXPECT_NEAR(pattern_value(j, p), reference(z, {0.3, 0.4}, type, 40), 1e-9) << "magnet " << type << " julia";
    }
  }
}

TEST(Pattern, SpiralsWindAboutZ) {
  // spiral1: z + distance from z + arms * angle / turn, the angle from -y
  // (0) through +x (a quarter turn); each arm one unit of value.
  Pigment s = with(Pattern::Spiral1);
  s.arms = 4;
  EXPECT_NEAR(pattern_value(s, {0, -2, 0}), 2.0, 1e-12);
  EXPECT_NEAR(pattern_value(s, {2, 0, 0}), 2.0 + 1.0, 1e-12);
  EXPECT_NEAR(pattern_value(s, {0, 2, 0.5}), 0.5 + 2.0 + 2.0, 1e-12);
  EXPECT_NEAR(pattern_value(s, {-2, 0, 0}), 2.0 + 3.0, 1e-12);
  // spiral2: the triangle waves of the distance and of spiral1's value.
  Pigment t = s;
  t.pattern = Pattern::Spiral2;
  EXPECT_NEAR(pattern_value(t, {0.25, 0, 0}), 0.5 + 0.5, 1e-12);  // wave(0.25), wave(0.25 + 1)
  EXPECT_NEAR(pattern_value(t, {0.5, 0, 0}), 1.0 + 1.0, 1e-12);   // wave(0.5), wave(0.5 + 1)
}

TEST(Pattern, BoundPigmentReadsEvaluateTheirPigmentsComponents) {
  // function { P(x, y, z).green + P(x, y, z).gray } with P a gradient from
  // black to <1, 0.5, 0.25>: the kernel binds both reads to one pigment.
  Pigment p = with(Pattern::Gradient);
  p.gradient = Vec3(1, 0, 0);
  p.color_map = {{0.0, Color5{0, 0, 0, 0, 0}}, {1.0, Color5{1, 0.5, 0.25, 0, 0.5}}};
  auto described = std::make_shared<const Pigment>(p);
  auto f = std::make_shared<Function>();
  f->parameters = {"x", "y", "z"};
  using C = FunctionOpCode;
  f->code = {{C::Argument, 0}, {C::Argument, 1}, {C::Argument, 2}, {C::Read, 0},
             {C::Argument, 0}, {C::Argument, 1}, {C::Argument, 2}, {C::Read, 1}, {C::Add, 0}};
  f->pigment_reads = {{described, FunctionPigmentRead::Green}, {described, FunctionPigmentRead::Gray}};
  EXPECT_EQ((*f)(0.5, 0, 0), 0.0);  // unbound: reads give 0
  const FunctionRef bound = bind_function(f, description::GlobalSettings{});
  ASSERT_NE(bound, f);
  ASSERT_EQ(bound->sources.size(), 2u);
  const double gray = 0.297 * 0.5 + 0.589 * 0.25 + 0.114 * 0.125;
  EXPECT_NEAR((*bound)(0.5, 3, -2), 0.25 + gray, 1e-12);
  EXPECT_NEAR((*bound)(0.0, 0, 0), 0.0, 1e-12);
  // A function that reads no pigment is returned as it is.
  auto plain = std::make_shared<const Function>();
  EXPECT_EQ(bind_function(plain, description::GlobalSettings{}), plain);
}

TEST(Pattern, BoundPatternValueReadsAreUnclamped) {
  // function { pattern { hexagon } }: fnintern.cpp's f_pattern gives
  // Evaluate_TPat's value, 2 in hexagon's third colour, not a colour map's 1;
  // with frequency 2 the value wraps as Evaluate_TPat's modulus does.
  Pigment p = with(Pattern::Hexagon);
  p.frequency = 0.0;  // as the language sets it for list patterns
  p.color_map = {{0.0, Color5{0, 0, 0, 0, 0}}, {1.0, Color5{1, 1, 1, 0, 0}}};
  auto f = std::make_shared<Function>();
  f->parameters = {"x", "y", "z"};
  using C = FunctionOpCode;
  f->code = {{C::Argument, 0}, {C::Argument, 1}, {C::Argument, 2}, {C::Read, 0}};
  f->pigment_reads = {{std::make_shared<const Pigment>(p), FunctionPigmentRead::PatternValue}};
  const FunctionRef bound = bind_function(f, description::GlobalSettings{});
  double most = 0.0;
  for (double x = -2; x <= 2; x += 0.05) most = std::max(most, (*bound)(x, 0, 0.3));
  EXPECT_EQ(most, 2.0);
  Pigment g = with(Pattern::Gradient);
  g.gradient = Vec3(1, 0, 0);
  g.frequency = 2.0;
  g.color_map = p.color_map;
  f->pigment_reads = {{std::make_shared<const Pigment>(g), FunctionPigmentRead::PatternValue}};
  EXPECT_NEAR((*bind_function(f, description::GlobalSettings{}))(0.3, 0, 0), 0.6, 1e-12);
  EXPECT_NEAR((*bind_function(f, description::GlobalSettings{}))(0.7, 0, 0), std::fmod(1.4, 1.00001), 1e-12);
}

TEST(Pattern, SlopeIsTheNormalsAngleToTheDirection) {
  // POV-Ray's slope_pattern: asin(N.d) mapped from -90..90 degrees to 0..1.
  Pigment pg = with(Pattern::Slope);
  EXPECT_EQ(pattern_value(pg, {0, 0, 0}), 0.0) << "no surface (a sky sphere's pigment): 0";
  {
    const ScopedSurface up({0, 1, 0}, {0, 0, 0});
    EXPECT_NEAR(pattern_value(pg, {5, 5, 5}), 1.0, 1e-9) << "facing the direction: just below 1, not wrapped to 0";
    EXPECT_LT(pattern_value(pg, {5, 5, 5}), 1.0);
  }
  {
    const ScopedSurface side({1, 0, 0}, {0, 0, 0});
    EXPECT_DOUBLE_EQ(pattern_value(pg, {0, 0, 0}), 0.5);
    {
      // A nested surface (a shadow ray's hit) is stated and then undone.
      const ScopedSurface down({0, -1, 0}, {0, 0, 0});
      EXPECT_DOUBLE_EQ(pattern_value(pg, {0, 0, 0}), 0.0);
    }
    EXPECT_DOUBLE_EQ(pattern_value(pg, {0, 0, 0}), 0.5);
  }
  const Vec3 n = glm::normalize(Vec3(1, 1, 0));  // 45 degrees up
  const ScopedSurface tilted(n, {0, 0, 0});
  EXPECT_NEAR(pattern_value(pg, {0, 0, 0}), 0.75, 1e-12);
  // Low and high ends rescale: 0.75 within 0.5..1 is 0.5.
  pg.slope.low = 0.5;
  pg.slope.width = 0.5;
  EXPECT_NEAR(pattern_value(pg, {0, 0, 0}), 0.5, 1e-12);
  // Below the low end the value wraps (POV-Ray's fmod), as gradients do.
  pg.slope.low = 0.8;
  pg.slope.width = 0.1;
  EXPECT_NEAR(pattern_value(pg, {0, 0, 0}), 0.5, 1e-9);  // (0.75 - 0.8) / 0.1 = -0.5 -> 0.5
}

TEST(Pattern, SlopeTowardsAPointAndMixedWithAltitude) {
  Pigment pg = with(Pattern::Slope);
  pg.slope.point_at = true;
  pg.slope.direction = {0, 10, 0};  // the point
  {
    const ScopedSurface s({0, 1, 0}, {0, 0, 0});
    EXPECT_NEAR(pattern_value(pg, {0, 0, 0}), 1.0, 1e-9);
  }
  {
    // At (10, 0, 0) facing +x the point lies 45 degrees off the normal.
    const ScopedSurface s({1, 0, 0}, {10, 0, 0});
    EXPECT_NEAR(pattern_value(pg, {0, 0, 0}), 0.5 * (1.0 - 0.5), 1e-12);
  }
  // `slope { y altitude y*3, 0, 6 }`: weights 1/4 and 3/4 (the lengths),
  // the height rescaled by 0..6, read in pattern space.
  pg = with(Pattern::Slope);
  pg.slope.altitude = {0, 1, 0};
  pg.slope.altitude_width = 6.0;
  pg.slope.slope_weight = 0.25;
  pg.slope.altitude_weight = 0.75;
  const ScopedSurface side({1, 0, 0}, {0, 0, 0});
  EXPECT_NEAR(pattern_value(pg, {0, 3, 0}), 0.25 * 0.5 + 0.75 * 0.5, 1e-12);
  EXPECT_NEAR(pattern_value(pg, {0, 0, 0}), 0.125, 1e-12);
  // A transform moves the altitude (the point), not the slope (the normal).
  pg.transform = Mat4(1.0);
  pg.transform[3] = Vec4(0, -3, 0, 1);  // pattern space lies 3 below the object's
  EXPECT_NEAR(compile_pigment(pg, {}).pattern->at({0, 0, 0}).red, color_map_at(pg.color_map, 0.5).red, 1e-9);
}

}  // namespace
}  // namespace vermeer
