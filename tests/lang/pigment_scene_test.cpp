// Pigment patterns, colour maps and texture transforms to scene description
// (POV-Ray 3.7 documentation "Patterns", "Color Maps", "Transformations").
#include "test_support.hpp"

namespace vermeer::lang {
namespace {

using description::Pattern;
using test::all_diagnostics;
using test::load;
using test::scene;

const description::Pigment& pigment_of(const description::Scene& s, std::size_t i = 0) {
  return s.objects.at(i).texture->pigment;
}

Vec3 apply(const Mat4& m, const Vec3& p) { return Vec3(m * Vec4(p, 1.0)); }

void expect_near(const Vec3& a, const Vec3& b) {
  EXPECT_NEAR(a.x, b.x, 1e-12);
  EXPECT_NEAR(a.y, b.y, 1e-12);
  EXPECT_NEAR(a.z, b.z, 1e-12);
}

TEST(PigmentScene, CheckerListFormAndDefaults) {
  auto s = scene("sphere { 0, 1 pigment { checker rgb <1, 0, 0>, rgb <0, 0, 1> } }\n"
                 "sphere { 0, 1 pigment { checker rgb 1 } }\n"
                 "sphere { 0, 1 pigment { hexagon } }\n"
                 "sphere { 0, 1 pigment { brick brick_size <1, 2, 3> mortar 0.1 } }");
  const auto& a = pigment_of(s, 0);
  EXPECT_EQ(a.pattern, Pattern::Checker);
  EXPECT_EQ(a.frequency, 0.0);
  ASSERT_EQ(a.color_map.size(), 2u);
  EXPECT_EQ(a.color_map[0].color, (Color5{1, 0, 0, 0, 0}));
  EXPECT_EQ(a.color_map[1].value, 1.0);
  EXPECT_EQ(a.color_map[1].color, (Color5{0, 0, 1, 0, 0}));
  // One colour given: the second is POV-Ray's default (green).
  EXPECT_EQ(pigment_of(s, 1).color_map[1].color, (Color5{0, 1, 0, 0, 0}));
  EXPECT_EQ(pigment_of(s, 2).color_map, description::default_color_map(Pattern::Hexagon));
  EXPECT_EQ(pigment_of(s, 3).brick_size, Vec3(1, 2, 3));
  EXPECT_EQ(pigment_of(s, 3).mortar, 0.1);
}

TEST(PigmentScene, ColorMapWaveAndGradient) {
  auto s = scene("sphere { 0, 1 pigment { gradient <0, 2, 0> colour_map { [0 rgb 0] [0.5, rgbt <1, 0, 0, 0.5>] [1 rgb 1] }"
                 " triangle_wave frequency 3 phase 0.25 } }\n"
                 "sphere { 0, 1 pigment { onion poly_wave 2.5 } }");
  const auto& p = pigment_of(s);
  EXPECT_EQ(p.pattern, Pattern::Gradient);
  EXPECT_EQ(p.gradient, Vec3(0, 1, 0));  // normalised
  ASSERT_EQ(p.color_map.size(), 3u);
  EXPECT_EQ(p.color_map[1].value, 0.5);
  EXPECT_EQ(p.color_map[1].color.transmit, 0.5);
  EXPECT_EQ(p.wave, description::WaveType::Triangle);
  EXPECT_EQ(p.frequency, 3.0);
  EXPECT_EQ(p.phase, 0.25);
  EXPECT_TRUE(p.transparent());
  EXPECT_EQ(pigment_of(s, 1).wave, description::WaveType::Poly);
  EXPECT_EQ(pigment_of(s, 1).wave_exponent, 2.5);
  EXPECT_EQ(pigment_of(s, 1).color_map, description::default_color_map(Pattern::Onion));
}

TEST(PigmentScene, TransformsAfterTheTextureMoveIt) {
  // The pattern transform is kept relative to the object: world =
  // object.transform * pigment.transform * pattern point.
  auto s = scene("sphere { 0, 1 translate <5, 0, 0> pigment { checker scale 2 } translate <0, 3, 0> }\n"
                 "sphere { 0, 1 texture { pigment { checker translate <1, 0, 0> } scale 2 } }\n"
                 "#declare P = pigment { checker scale 3 }\n"
                 "sphere { 0, 1 pigment { P translate <0, 0, 1> } }");
  const auto& o = s.objects[0];
  // The pattern was written in world space after the first translate: its
  // origin sits at <0, 3, 0> in the end, not at the sphere's centre.
  expect_near(apply(o.transform * o.texture->pigment.transform, {0, 0, 0}), {0, 3, 0});
  expect_near(apply(o.transform * o.texture->pigment.transform, {1, 0, 0}), {2, 3, 0});
  // A texture's transform applies after its pigment's.
  expect_near(apply(pigment_of(s, 1).transform, {0, 0, 0}), {2, 0, 0});
  // A declared pigment's transforms come first.
  expect_near(apply(pigment_of(s, 2).transform, {1, 0, 0}), {3, 0, 1});
}

TEST(PigmentScene, UnionTextureGoesToChildrenInTheirOwnSpace) {
  auto s = scene("union { sphere { 0, 1 translate <2, 0, 0> } sphere { 0, 1 } pigment { checker scale 0.5 } rotate y * 90 }");
  for (const auto& o : s.objects) {
    expect_near(apply(o.transform * o.texture->pigment.transform, {1, 0, 0}), {0, 0, -0.5});
  }
}

TEST(PigmentScene, ColourAfterAPatternMakesItPlain) {
  auto s = scene("#declare P = pigment { checker }\nsphere { 0, 1 pigment { P color rgb <0.1, 0.2, 0.3> } }");
  EXPECT_EQ(pigment_of(s).pattern, Pattern::Plain);
  EXPECT_EQ(pigment_of(s).color, (Color5{0.1, 0.2, 0.3, 0, 0}));
}

TEST(PigmentScene, BadPatternInputIsAnErrorAtItsPosition) {
  auto r = load("sphere { 0, 1 pigment { checker mortar 0.2 } }");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(all_diagnostics(r).find("scene.pov:1:33: error: 'mortar' is only allowed with brick"), std::string::npos)
      << all_diagnostics(r);
  // Out-of-order map values are taken as written, as POV-Ray does.
  EXPECT_TRUE(load("sphere { 0, 1 pigment { gradient y color_map { [0.5 rgb 1] [0.2 rgb 0] } } }").ok());
  r = load("sphere { 0, 1 pigment { checker rgb 1, rgb 0, rgb 0.5 } }");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(all_diagnostics(r).find("'checker' takes at most 2 colours"), std::string::npos) << all_diagnostics(r);
}

TEST(PigmentScene, TheOldFourValueColourMapEntryIsTwoEntries) {
  auto s = scene("sphere { 0, 1 pigment { gradient y color_map { [0.0 0.5 rgb 1 rgb 0] [0.5 1.0 rgb 0 rgb <1, 0, 0>] } } }");
  const auto& p = pigment_of(s, 0);
  ASSERT_EQ(p.color_map.size(), 4u);
  EXPECT_DOUBLE_EQ(p.color_map[0].value, 0.0);
  EXPECT_EQ(p.color_map[0].color, (Color5{1, 1, 1, 0, 0}));
  EXPECT_DOUBLE_EQ(p.color_map[1].value, 0.5);
  EXPECT_EQ(p.color_map[1].color, (Color5{0, 0, 0, 0, 0}));
  EXPECT_DOUBLE_EQ(p.color_map[3].value, 1.0);
  EXPECT_EQ(p.color_map[3].color, (Color5{1, 0, 0, 0, 0}));
}

TEST(PigmentScene, NoisePatternsAndTurbulence) {
  auto s = scene("sphere { 0, 1 pigment { bozo turbulence 0.5 octaves 3 omega 0.7 lambda 3 noise_generator 1 } }\n"
                 "sphere { 0, 1 pigment { marble turbulence <1, 2, 3> } }\n"
                 "sphere { 0, 1 pigment { agate agate_turb 0.4 } }\n"
                 "sphere { 0, 1 pigment { wood } }");
  const auto& b = pigment_of(s, 0);
  EXPECT_EQ(b.pattern, Pattern::Bozo);
  EXPECT_TRUE(b.turbulent);
  EXPECT_EQ(b.turbulence, Vec3(0.5));
  EXPECT_EQ(b.octaves, 3);
  EXPECT_EQ(b.omega, 0.7);
  EXPECT_EQ(b.lambda, 3.0);
  EXPECT_EQ(b.noise_generator, 1);
  EXPECT_EQ(b.color_map, description::default_color_map(Pattern::Bozo));
  EXPECT_EQ(pigment_of(s, 1).turbulence, Vec3(1, 2, 3));
  EXPECT_EQ(pigment_of(s, 1).wave, description::WaveType::Triangle);  // marble's default
  EXPECT_EQ(pigment_of(s, 2).agate_turb, 0.4);
  EXPECT_EQ(pigment_of(s, 2).noise_generator, 0);  // the scene's
  EXPECT_EQ(s.globals.noise_generator, 2);
  EXPECT_EQ(scene("global_settings { noise_generator 1 }").globals.noise_generator, 1);
  EXPECT_FALSE(pigment_of(s, 3).turbulent);
  EXPECT_EQ(pigment_of(s, 3).wave, description::WaveType::Triangle);
  auto r = load("sphere { 0, 1 pigment { bozo agate_turb 1 } }");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(all_diagnostics(r).find("'agate_turb' is only allowed with agate"), std::string::npos);
}

TEST(PigmentScene, DeclaredColourMaps) {
  auto s = scene("#declare M = color_map { [0 rgb <1, 0, 0>] [1 rgb <0, 0, 1>] }\n"
                 "sphere { 0, 1 pigment { gradient x color_map { M } } }\n"
                 "#declare P = pigment { onion colour_map { M } }\n"
                 "sphere { 0, 1 pigment { P } }");
  ASSERT_EQ(pigment_of(s, 0).color_map.size(), 2u);
  EXPECT_EQ(pigment_of(s, 0).color_map[0].color, (Color5{1, 0, 0, 0, 0}));
  EXPECT_EQ(pigment_of(s, 1).color_map, pigment_of(s, 0).color_map);
  auto r = load("#declare M = color_map { [0 rgb 1] }\ncolor_map { M }");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(all_diagnostics(r).find("'color_map' must be inside"), std::string::npos) << all_diagnostics(r);
}

TEST(PigmentScene, PatternsNotRenderedWarnAndStandIn) {
  auto r = load("sphere { 0, 1 pigment { pavement color_map { [0 rgb 1] [1 rgb 0] } } }");
  ASSERT_TRUE(r.ok()) << all_diagnostics(r);
  EXPECT_NE(all_diagnostics(r).find("pavement"), std::string::npos);
}

TEST(PigmentScene, PigmentPatternIsTheGreyOfItsPigment) {
  // pigment_pattern { P }: a function pattern reading P's .gray.
  auto s = scene("sphere { 0, 1 pigment { pigment_pattern { checker rgb 1, rgb <1, 0, 0> scale 0.5 } "
                 "color_map { [0 rgb 0] [1 rgb <0, 0, 1>] } } }\n"
                 "sphere { 0, 1 normal { pigment_pattern { bozo } 0.7 } }");
  const auto& a = pigment_of(s, 0);
  EXPECT_EQ(a.pattern, Pattern::Function);
  ASSERT_NE(a.function, nullptr);
  ASSERT_EQ(a.function->pigment_reads.size(), 1u);
  EXPECT_EQ(a.function->pigment_reads[0].component, FunctionPigmentRead::Gray);
  EXPECT_EQ(a.function->pigment_reads[0].pigment->pattern, Pattern::Checker);
  EXPECT_DOUBLE_EQ(a.function->pigment_reads[0].pigment->transform[0][0], 0.5);
  EXPECT_EQ(a.color_map.back().color, (Color5{0, 0, 1, 0, 0}));
  const auto& n = s.objects.at(1).texture->normal;
  EXPECT_EQ(n.pattern.pattern, Pattern::Function);
  EXPECT_DOUBLE_EQ(n.amount, 0.7);
}

TEST(PigmentScene, LooksLikeObjectsStandAtTheLightAndCastNoShadow) {
  auto s = scene("light_source { <1, 2, 3> rgb 1 looks_like { sphere { 0, 0.5 pigment { rgb 1 } } } }\n"
                 "#declare L = light_source { <0, 1, 0> rgb 1 looks_like { box { -1, 1 } } }\n"
                 "union { sphere { 0, 1 } light_source { L } translate <5, 0, 0> }");
  ASSERT_EQ(s.lights.size(), 2u);
  EXPECT_TRUE(s.lights[0].looks_like.empty());  // handed to the scene's objects
  ASSERT_EQ(s.objects.size(), 3u);
  const auto& ball = s.objects.at(0);
  EXPECT_TRUE(ball.no_shadow);
  expect_near(apply(ball.transform, Vec3(0)), Vec3(1, 2, 3));
  // The declared light's box moved with the union it was placed in.
  const auto& box = s.objects.at(2);
  EXPECT_TRUE(box.no_shadow);
  expect_near(apply(box.transform, Vec3(0)), Vec3(5, 1, 0));
  auto through = scene("light_source { <0, 5, 0> rgb 1 projected_through { sphere { 0, 1 } } translate x }");
  ASSERT_EQ(through.lights.size(), 1u);
  ASSERT_EQ(through.lights[0].projected_through.size(), 1u);  // in light space: the kernel places it
  expect_near(apply(through.lights[0].projected_through[0].transform, Vec3(0)), Vec3(0));
  EXPECT_TRUE(through.objects.empty());
  auto twice = load("light_source { 0 rgb 1 looks_like { sphere { 0, 1 } } looks_like { sphere { 0, 1 } } }");
  EXPECT_FALSE(twice.ok());
  EXPECT_NE(all_diagnostics(twice).find("Only one looks_like"), std::string::npos) << all_diagnostics(twice);
}

TEST(PigmentScene, MagnetAndFractalExponents) {
  auto s = scene("sphere { 0, 1 pigment { magnet 2 mandel 30 } }\n"
                 "sphere { 0, 1 pigment { magnet 1 julia <0.2, 0.3>, 40 } }\n"
                 "sphere { 0, 1 pigment { mandel 20 exponent 5 } }\n"
                 "sphere { 0, 1 normal { magnet 1 mandel 50 .2 } }");
  EXPECT_EQ(pigment_of(s, 0).pattern, Pattern::Mandel);
  EXPECT_EQ(pigment_of(s, 0).magnet, 2);
  EXPECT_EQ(pigment_of(s, 0).iterations, 30);
  EXPECT_EQ(pigment_of(s, 1).magnet, 1);
  EXPECT_EQ(pigment_of(s, 1).julia_c, Vec2(0.2, 0.3));
  EXPECT_EQ(pigment_of(s, 2).magnet, 0);
  EXPECT_EQ(pigment_of(s, 2).fractal_exponent, 5);
  const auto& n = s.objects.at(3).texture->normal;
  EXPECT_EQ(n.pattern.magnet, 1);
  EXPECT_DOUBLE_EQ(n.amount, 0.2);
  auto bad = load("sphere { 0, 1 pigment { magnet 3 mandel 30 } }");
  EXPECT_FALSE(bad.ok());
  auto warned = load("sphere { 0, 1 pigment { mandel 20 exponent 40 } }");
  EXPECT_TRUE(warned.ok());
  EXPECT_NE(all_diagnostics(warned).find("Supported exponents are 2 to 33"), std::string::npos) << all_diagnostics(warned);
}

TEST(PigmentScene, OnlyThePlainMandelbrotSetHasPovraysMandelColourMap) {
  auto s = scene("sphere { 0, 1 pigment { mandel 256 } }\n"
                 "sphere { 0, 1 pigment { mandel 20 exponent 3 } }\n"
                 "sphere { 0, 1 pigment { magnet 1 mandel 30 } }\n"
                 "sphere { 0, 1 pigment { julia <0.2, 0.3>, 40 } }");
  ASSERT_EQ(pigment_of(s, 0).color_map.size(), 5u);  // pigment.cpp's Mandel_Entries
  EXPECT_DOUBLE_EQ(pigment_of(s, 0).color_map[1].value, 0.001);
  EXPECT_EQ(pigment_of(s, 0).color_map[1].color, (Color5{0, 1, 1, 0, 0}));
  for (std::size_t i = 1; i < 4; ++i)
    EXPECT_EQ(pigment_of(s, i).color_map, description::default_color_map(Pattern::Julia)) << i;  // black to white
}

TEST(PigmentScene, CrackleAndCells) {
  auto s = scene("sphere { 0, 1 pigment { crackle } }\n"
                 "sphere { 0, 1 pigment { crackle form <1, 0, 0> metric <3, 0, 0> offset 0.2 solid } }\n"
                 "sphere { 0, 1 pigment { cells } }");
  const auto& a = pigment_of(s, 0);
  EXPECT_EQ(a.pattern, Pattern::Crackle);
  EXPECT_EQ(a.crackle_form, Vec3(-1, 1, 0));  // Parse_Pattern's defaults
  EXPECT_EQ(a.crackle_metric, 2.0);
  EXPECT_FALSE(a.crackle_solid);
  const auto& b = pigment_of(s, 1);
  EXPECT_EQ(b.crackle_form, Vec3(1, 0, 0));
  EXPECT_EQ(b.crackle_metric, 3.0);  // a vector's x, as POV-Ray
  EXPECT_EQ(b.crackle_offset, 0.2);
  EXPECT_TRUE(b.crackle_solid);
  EXPECT_EQ(pigment_of(s, 2).pattern, Pattern::Cells);
  auto r = load("sphere { 0, 1 pigment { bozo form <1, 0, 0> } }");
  EXPECT_FALSE(r.ok());
  EXPECT_NE(all_diagnostics(r).find("only allowed with crackle"), std::string::npos);
}

TEST(PigmentScene, ImageMapAndItsModifiers) {
  auto s = scene("sphere { 0, 1 pigment { image_map { png \"/usr/share/povray-3.7/include/test.png\" map_type 1\n"
                 "  interpolate 2 once filter all 0.25 transmit all 0.5 } scale 2 } }");
  const auto& p = pigment_of(s);
  EXPECT_EQ(p.pattern, Pattern::ImageMap);
  EXPECT_EQ(p.image.file, "/usr/share/povray-3.7/include/test.png");
  EXPECT_EQ(p.image.map_type, 1);
  EXPECT_EQ(p.image.interpolate, 2);
  EXPECT_TRUE(p.image.once);
  EXPECT_EQ(p.image.filter_all, 0.25);
  EXPECT_EQ(p.image.transmit_all, 0.5);
  EXPECT_TRUE(p.transparent());  // known only once the file is read
  auto missing = load("sphere { 0, 1 pigment { image_map { png \"no-such-file.png\" } } }");
  EXPECT_FALSE(missing.ok());
  EXPECT_NE(all_diagnostics(missing).find("1:41: error: cannot find image file 'no-such-file.png'"), std::string::npos)
      << all_diagnostics(missing);
  auto bad = load("sphere { 0, 1 pigment { image_map { png \"/usr/share/povray-3.7/include/test.png\" map_type 3 } } }");
  EXPECT_FALSE(bad.ok());
  EXPECT_NE(all_diagnostics(bad).find("Invalid map_type"), std::string::npos);
}

TEST(PigmentScene, UvMappingKeepsOnlyThePigmentsOwnTransforms) {
  // The texture's and the object's transforms move 3-D patterns, never a
  // uv-mapped one: its space is the surface's (u, v).
  auto s = scene("sphere { 0, 1 texture { pigment { uv_mapping checker scale 0.5 } scale 3 } translate x * 4 }\n"
                 "sphere { 0, 1 texture { uv_mapping pigment { checker scale 0.5 } } scale 2 }\n"
                 "sphere { 0, 1 pigment { checker scale 0.5 } scale 2 }");
  const auto& a = pigment_of(s, 0);
  EXPECT_TRUE(a.uv_mapping);
  expect_near(apply(a.transform, {1, 1, 0}), {0.5, 0.5, 0});
  const auto& b = pigment_of(s, 1);
  EXPECT_TRUE(b.uv_mapping);
  expect_near(apply(b.transform, {1, 1, 0}), {0.5, 0.5, 0});
  EXPECT_FALSE(pigment_of(s, 2).uv_mapping);
}

}  // namespace
}  // namespace vermeer::lang

namespace vermeer::lang {
namespace {

TEST(PigmentScene, WarpsKeepTheSpaceTheyWereWrittenIn) {
  auto s = test::scene(
      "sphere { 0, 1 pigment { bozo scale 2 warp { repeat x * 3 offset <0, 1, 0> flip z } translate y "
      "warp { black_hole <1, 0, 0>, 0.5 strength 2 falloff 3 inverse repeat <4, 0, 0> turbulence <1, 0, 0> } } }");
  const auto& p = s.objects.at(0).texture->pigment;
  ASSERT_EQ(p.warps.size(), 2u);
  const auto& r = p.warps[0];
  EXPECT_EQ(r.kind, description::WarpKind::Repeat);
  EXPECT_EQ(r.axis, 0);
  EXPECT_EQ(r.width, 3.0);
  EXPECT_EQ(r.flip, Vec3(1, 1, -1));
  EXPECT_EQ(Vec3(r.space * Vec4(1, 1, 1, 1)), Vec3(2, 2, 2));  // after scale 2 only
  const auto& b = p.warps[1];
  EXPECT_EQ(b.kind, description::WarpKind::BlackHole);
  EXPECT_EQ(b.radius, 0.5);
  EXPECT_EQ(b.strength, 2.0);
  EXPECT_EQ(b.falloff, 3.0);
  EXPECT_TRUE(b.inverse);
  EXPECT_EQ(b.repeat, Vec3(4, 0, 0));
  EXPECT_EQ(b.uncertainty, Vec3(1, 0, 0));
  EXPECT_EQ(Vec3(b.space * Vec4(1, 1, 1, 1)), Vec3(2, 3, 2));
  auto bad = test::load("sphere { 0, 1 pigment { bozo warp { repeat <1, 1, 0> } } }");
  EXPECT_FALSE(bad.ok());
  EXPECT_NE(test::all_diagnostics(bad).find("Can only repeat along 1 axis."), std::string::npos);
  auto empty = test::load("sphere { 0, 1 pigment { bozo warp { octaves 3 } } }");
  EXPECT_FALSE(empty.ok());
  EXPECT_NE(test::all_diagnostics(empty).find("only allowed after 'turbulence'"), std::string::npos);
}

TEST(PigmentScene, ARepeatedBlackHoleIsCheckedAsPovraysCheckBhParameters) {
  // blkhole.pov's first hole: the centre moves out to the radius on each
  // repeated axis; the repeat already holds centre + radius + uncertainty.
  auto s = test::scene(
      "sphere { 0, 1 pigment { bozo warp { black_hole <0, 0, 0>, 0.5 repeat <2, 1.5, 0> turbulence <1.0, 0.5, 0> } } }\n"
      "sphere { 0, 1 pigment { bozo warp { black_hole <0, 0.2, 3>, 0.5 repeat <1, 1, 0> turbulence <1, 0, 0> } } }\n"
      "sphere { 0, 1 pigment { bozo warp { black_hole <0, 0, 0>, 0.5 turbulence <1, 0, 0> } } }");
  const auto& a = s.objects.at(0).texture->pigment.warps.at(0);
  EXPECT_EQ(a.center, Vec3(0.5, 0.5, 0));
  EXPECT_EQ(a.repeat, Vec3(2, 1.5, 0));
  const auto& b = s.objects.at(1).texture->pigment.warps.at(0);
  EXPECT_EQ(b.center, Vec3(0.5, 0.5, 3));  // z does not repeat: kept
  EXPECT_EQ(b.repeat, Vec3(2, 1, 0));      // x grown to 0.5 + 0.5 + 1
  const auto& c = s.objects.at(2).texture->pigment.warps.at(0);
  EXPECT_EQ(c.center, Vec3(0));  // no repeat: nothing checked
  auto warned = test::load("sphere { 0, 1 pigment { bozo warp { black_hole 0, 1 repeat <1, 0, 0> } } }");
  ASSERT_TRUE(warned.ok());
  EXPECT_NE(test::all_diagnostics(warned).find("repeat vector X too small"), std::string::npos);
}

}  // namespace
}  // namespace vermeer::lang

namespace vermeer::lang {
namespace {

TEST(PigmentScene, PigmentMapsListsAndAverage) {
  auto s = test::scene(
      "#declare P = pigment { bozo }\n"
      "sphere { 0, 1 pigment { gradient y pigment_map { [0 P] [0.5 rgb <1, 0, 0>] [1 checker scale 2] } } }\n"
      "sphere { 0, 1 pigment { checker pigment { P } pigment { rgb 1 } } }\n"
      "sphere { 0, 1 pigment { average pigment_map { [1 P] [3 P] } } }");
  const auto& a = s.objects.at(0).texture->pigment;
  ASSERT_EQ(a.pigment_map.size(), 3u);
  EXPECT_EQ(a.pigment_map[0].pigment.pattern, Pattern::Bozo);
  EXPECT_EQ(a.pigment_map[1].value, 0.5);
  EXPECT_EQ(a.pigment_map[1].pigment.color, (Color5{1, 0, 0, 0, 0}));
  EXPECT_EQ(a.pigment_map[2].pigment.pattern, Pattern::Checker);
  const auto& b = s.objects.at(1).texture->pigment;
  ASSERT_EQ(b.pigment_map.size(), 2u);
  EXPECT_EQ(b.pigment_map[1].value, 1.0);
  EXPECT_EQ(b.pigment_map[1].pigment.color, (Color5{1, 1, 1, 0, 0}));
  const auto& c = s.objects.at(2).texture->pigment;
  EXPECT_EQ(c.pattern, Pattern::Average);
  EXPECT_EQ(c.pigment_map[1].value, 3.0);
}

}  // namespace
}  // namespace vermeer::lang
