// normal, layered textures, texture_map, material and sky_sphere blocks to
// scene description (POV-Ray 3.7 documentation "Normal", "Layered
// Textures", "Texture Maps", "Material", "Sky Sphere").
#include "test_support.hpp"

namespace vermeer::lang {
namespace {

using description::Pattern;
using test::all_diagnostics;
using test::error_of;
using test::load;
using test::scene;

TEST(TextureScene, NormalPatternsTakeTheirBumpSize) {
  auto s = scene("sphere { 0, 1 normal { bumps 0.7 scale 0.2 } }\n"
                 "sphere { 0, 1 normal { gradient x, 0.3 accuracy 0.01 } }\n"
                 "sphere { 0, 1 normal { wrinkles bump_size 0.9 no_bump_scale } }\n"
                 "sphere { 0, 1 normal { ripples } }");
  const auto& a = s.objects[0].texture->normal;
  EXPECT_EQ(a.pattern.pattern, Pattern::Bumps);
  EXPECT_DOUBLE_EQ(a.amount, 0.7);
  EXPECT_DOUBLE_EQ(a.pattern.transform[1][1], 0.2);
  const auto& b = s.objects[1].texture->normal;
  EXPECT_EQ(b.pattern.pattern, Pattern::Gradient);
  EXPECT_EQ(b.pattern.gradient, Vec3(1, 0, 0));
  EXPECT_DOUBLE_EQ(b.amount, 0.3);
  EXPECT_DOUBLE_EQ(b.accuracy, 0.01);
  EXPECT_TRUE(s.objects[2].texture->normal.no_bump_scale);
  EXPECT_DOUBLE_EQ(s.objects[2].texture->normal.amount, 0.9);
  EXPECT_DOUBLE_EQ(s.objects[3].texture->normal.amount, 0.5);  // POV-Ray's default
  EXPECT_TRUE(s.objects[3].texture->normal.present());
}

TEST(TextureScene, SlopeAndNormalMaps) {
  auto s = scene("#declare N = normal { dents 2 }\n"
                 "sphere { 0, 1 normal { gradient y slope_map { [0 <0, 1>] [0.5 <1, 0>] [1 <0, -1>] } } }\n"
                 "sphere { 0, 1 normal { bozo normal_map { [0.3 bumps 0.4 scale 0.1] [0.7 normal { N }] } } }");
  const auto& sm = s.objects[0].texture->normal.slope_map;
  ASSERT_EQ(sm.size(), 3u);
  EXPECT_DOUBLE_EQ(sm[1].value, 0.5);
  EXPECT_DOUBLE_EQ(sm[1].height, 1.0);
  EXPECT_DOUBLE_EQ(sm[2].slope, -1.0);
  const auto& nm = s.objects[1].texture->normal.normal_map;
  ASSERT_EQ(nm.size(), 2u);
  EXPECT_EQ(nm[0].normal.pattern.pattern, Pattern::Bumps);
  EXPECT_DOUBLE_EQ(nm[0].normal.amount, 0.4);
  EXPECT_EQ(nm[1].normal.pattern.pattern, Pattern::Dents);
  EXPECT_DOUBLE_EQ(nm[1].normal.amount, 2.0);
}

TEST(TextureScene, BumpMapsReadTheirImageAsDataWithBumpSizeAndUseIndex) {
  auto s = scene("sphere { 0, 1 normal { bump_map { png \"/usr/share/povray-3.7/include/test.png\" bump_size 3 use_index once } scale 2 } }\n"
                 "sphere { 0, 1 normal { bump_map { png \"/usr/share/povray-3.7/include/test.png\" interpolate 2 } bump_size 0.4 } }\n"
                 "sphere { 0, 1 normal { bump_map { png \"/usr/share/povray-3.7/include/test.png\" use_index use_color } } }");
  const auto& a = s.objects[0].texture->normal;
  EXPECT_EQ(a.pattern.pattern, Pattern::ImageMap);
  EXPECT_TRUE(a.pattern.image.data);
  EXPECT_TRUE(a.pattern.image.use_index);
  EXPECT_TRUE(a.pattern.image.once);
  EXPECT_DOUBLE_EQ(a.amount, 3.0);
  EXPECT_DOUBLE_EQ(a.pattern.transform[1][1], 2.0);
  const auto& b = s.objects[1].texture->normal;
  EXPECT_EQ(b.pattern.image.interpolate, 2);
  EXPECT_FALSE(b.pattern.image.use_index);
  EXPECT_DOUBLE_EQ(b.amount, 0.4);
  EXPECT_FALSE(s.objects[2].texture->normal.pattern.image.use_index);  // the last word wins
  // An image_map takes neither.
  auto r = load("sphere { 0, 1 pigment { image_map { png \"/usr/share/povray-3.7/include/test.png\" bump_size 1 } } }");
  EXPECT_FALSE(r.ok());
  EXPECT_NE(all_diagnostics(r).find("'bump_size' is not allowed in 'image_map'"), std::string::npos) << all_diagnostics(r);
}

TEST(TextureScene, UvMappedNormalsAndTheNormalListForm) {
  auto s = scene("sphere { 0, 1 normal { scale 5 uv_mapping bumps 0.3 scale 0.1 } }\n"
                 "sphere { 0, 1 texture { uv_mapping pigment { checker } normal { dents } } scale 2 }\n"
                 "sphere { 0, 1 normal { checker normal { bumps 0.2 } normal { dents 0.6 } } }");
  const auto& a = s.objects[0].texture->normal;
  EXPECT_TRUE(a.pattern.uv_mapping);
  EXPECT_DOUBLE_EQ(a.pattern.transform[0][0], 0.1);  // transforms before uv_mapping do not count
  const auto& b = *s.objects[1].texture;
  EXPECT_TRUE(b.pigment.uv_mapping);
  EXPECT_TRUE(b.normal.pattern.uv_mapping);
  EXPECT_DOUBLE_EQ(b.normal.pattern.transform[0][0], 1.0);  // the object's scale does not move it
  const auto& c = s.objects[2].texture->normal;
  EXPECT_EQ(c.pattern.pattern, Pattern::Checker);
  ASSERT_EQ(c.normal_map.size(), 2u);
  EXPECT_DOUBLE_EQ(c.normal_map[1].value, 1.0);
  EXPECT_EQ(c.normal_map[1].normal.pattern.pattern, Pattern::Dents);
  EXPECT_DOUBLE_EQ(c.normal_map[1].normal.amount, 0.6);
}

TEST(TextureScene, SecondTextureLiesOnTopAndPigmentChangesTheTop) {
  auto s = scene("sphere { 0, 1 texture { pigment { rgb 1 } } texture { pigment { rgbt <1, 0, 0, 0.5> } }\n"
                 "  texture { pigment { rgbt <0, 0, 1, 0.9> } } pigment { rgbt <0, 1, 0, 0.8> } }");
  const auto& t = *s.objects[0].texture;
  EXPECT_EQ(t.pigment.color, (Color5{0, 1, 0, 0, 0.8}));  // the top layer, changed by the pigment
  ASSERT_EQ(t.layers.size(), 2u);
  EXPECT_EQ(t.layers[0].pigment.color, (Color5{1, 0, 0, 0, 0.5}));
  EXPECT_EQ(t.layers[1].pigment.color, (Color5{1, 1, 1, 0, 0}));  // the first written is at the bottom
  EXPECT_TRUE(t.layers[1].layers.empty());
}

TEST(TextureScene, TextureMapsAndLists) {
  auto s = scene("sphere { 0, 1 texture { gradient x texture_map { [0.2 pigment { rgb 1 } finish { phong 1 }]"
                 " [0.8 texture { pigment { rgb 0 } }] } scale 2 } }\n"
                 "sphere { 0, 1 texture { checker texture { pigment { rgb 1 } } texture { pigment { rgb <1, 0, 0> } } } }");
  const auto& t = *s.objects[0].texture;
  ASSERT_TRUE(t.patterned());
  EXPECT_EQ(t.map_pattern.pattern, Pattern::Gradient);
  EXPECT_DOUBLE_EQ(t.map_pattern.transform[0][0], 2.0);
  ASSERT_EQ(t.texture_map.size(), 2u);
  EXPECT_DOUBLE_EQ(t.texture_map[0].value, 0.2);
  EXPECT_DOUBLE_EQ(t.texture_map[0].texture.finish.phong, 1.0);
  EXPECT_DOUBLE_EQ(t.texture_map[0].texture.pigment.transform[0][0], 1.0);  // moves with the map's pattern
  const auto& c = *s.objects[1].texture;
  ASSERT_EQ(c.texture_map.size(), 2u);
  EXPECT_EQ(c.map_pattern.pattern, Pattern::Checker);
  EXPECT_DOUBLE_EQ(c.texture_map[1].value, 1.0);
  EXPECT_EQ(c.texture_map[1].texture.pigment.color, (Color5{1, 0, 0, 0, 0}));
}

TEST(TextureScene, MaterialMapsNumberTheirTexturesAndReadTheImageAsData) {
  auto s = scene("sphere { 0, 1 texture { material_map { png \"/usr/share/povray-3.7/include/povmap.png\" once map_type 1\n"
                 "  texture { pigment { rgb 1 } } texture { pigment { rgb <1, 0, 0> } finish { phong 1 } }\n"
                 "  texture { pigment { rgb <0, 0, 1> } } } scale 3 } }");
  const auto& t = *s.objects[0].texture;
  ASSERT_TRUE(t.material_map());
  EXPECT_EQ(t.map_pattern.image.map_type, 1);
  EXPECT_TRUE(t.map_pattern.image.once);
  EXPECT_TRUE(t.map_pattern.image.data);       // no gamma: the numbers as stored
  EXPECT_TRUE(t.map_pattern.image.use_index);  // a palette's index, not its colour
  EXPECT_DOUBLE_EQ(t.map_pattern.transform[1][1], 3.0);
  ASSERT_EQ(t.texture_map.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_DOUBLE_EQ(t.texture_map[i].value, static_cast<double>(i));
  EXPECT_DOUBLE_EQ(t.texture_map[1].texture.finish.phong, 1.0);
  EXPECT_EQ(t.texture_map[2].texture.pigment.color, (Color5{0, 0, 1, 0, 0}));
  // Only transforms may follow the map, and it needs a texture.
  auto r = load("sphere { 0, 1 texture { material_map { png \"/usr/share/povray-3.7/include/povmap.png\"\n"
                "  texture { pigment { rgb 1 } } } pigment { rgb 1 } } }");
  EXPECT_FALSE(r.ok());
  EXPECT_NE(all_diagnostics(r).find("scene.pov:2:35: error: 'pigment' is not allowed in a texture with a 'material_map'"),
            std::string::npos)
      << all_diagnostics(r);
  r = load("sphere { 0, 1 texture { material_map { png \"/usr/share/povray-3.7/include/povmap.png\" } } }");
  EXPECT_NE(all_diagnostics(r).find("'material_map' needs at least one texture"), std::string::npos) << all_diagnostics(r);
}

TEST(TextureScene, APatternedTextureCannotBeLayeredAsInPovray) {
  // POV-Ray's Link_Textures: nothing over a patterned texture, and a
  // patterned texture over nothing else (in objects and in declarations).
  const char* map = "texture { checker texture { pigment { rgb 1 } } texture { pigment { rgb 0 } } }";
  auto r = load(std::string("sphere { 0, 1 texture { pigment { rgb 1 } }\n  ") + map + " }");
  EXPECT_NE(all_diagnostics(r).find("scene.pov:2:3: error: cannot layer a patterned texture over another"),
            std::string::npos)
      << all_diagnostics(r);
  r = load(std::string("sphere { 0, 1 ") + map + "\n  texture { pigment { rgb 1 } } }");
  EXPECT_NE(all_diagnostics(r).find("scene.pov:2:3: error: cannot layer over a patterned texture"), std::string::npos)
      << all_diagnostics(r);
  r = load(std::string("sphere { 0, 1 ") + map + "\n  pigment { rgb 1 } }");
  EXPECT_NE(all_diagnostics(r).find("scene.pov:2:3: error: cannot layer over a patterned texture"), std::string::npos)
      << all_diagnostics(r);
  r = load(std::string("#declare T = texture { pigment { rgb 1 } }\n  ") + map + "\nsphere { 0, 1 texture { T } }");
  EXPECT_NE(all_diagnostics(r).find("scene.pov:2:3: error: cannot layer a patterned texture over another"),
            std::string::npos)
      << all_diagnostics(r);
  // A union's texture does not layer over its children's own.
  EXPECT_TRUE(load(std::string("union { sphere { 0, 1 ") + map + " } sphere { 1, 1 } pigment { rgb 1 } }").ok());
}

TEST(TextureScene, MaterialGivesTextureAndInterior) {
  auto s = scene("#declare M = material { texture { pigment { rgbf <1, 1, 1, 0.9> } } interior { ior 1.5 } }\n"
                 "sphere { 0, 1 material { M } }");
  EXPECT_DOUBLE_EQ(s.objects[0].interior.ior, 1.5);
  EXPECT_DOUBLE_EQ(s.objects[0].texture->pigment.color.filter, 0.9);
  EXPECT_TRUE(s.objects[0].textured);
}

TEST(TextureScene, SkySphereLayersAndTransforms) {
  auto s = scene("#declare S = sky_sphere { pigment { rgb <0, 0, 1> } }\n"
                 "sky_sphere { S pigment { bozo } rotate x*90 emission 2 }");
  ASSERT_EQ(s.sky_sphere.pigments.size(), 2u);
  EXPECT_EQ(s.sky_sphere.pigments[0].color, (Color5{0, 0, 1, 0, 0}));
  EXPECT_EQ(s.sky_sphere.pigments[1].pattern, Pattern::Bozo);
  EXPECT_EQ(s.sky_sphere.emission, Rgb(2.0));
  EXPECT_NEAR(s.sky_sphere.transform[1][2], 1.0, 1e-12);  // y goes to z
  auto r = load("sky_sphere { rotate x*90 }");
  EXPECT_FALSE(r.ok());
  EXPECT_NE(error_of(r).message.find("empty sky_sphere"), std::string::npos) << all_diagnostics(r);
  EXPECT_NE(error_of(load("sky_sphere { pigment { rgb 1 } phong 1 }")).message.find("not allowed in 'sky_sphere'"),
            std::string::npos);
}

TEST(TextureScene, SlopeInItsShortAndLongForms) {
  auto s = scene("sphere { 0, 1 pigment { slope -z } }\n"
                 "sphere { 0, 1 pigment { slope { y*3, 0.2, 0.6 altitude y, 1, 3 } } }\n"
                 "sphere { 0, 1 pigment { slope { point_at <1, 2, 3>, 0.5 } } }\n"
                 "sphere { 0, 1 texture { slope { -y*3, 0, 0.5 altitude y, 0.005, 0.400 }\n"
                 "  texture_map { [0.4 pigment { rgb 1 }] [0.6 pigment { rgb 0 }] } } }");
  const auto& a = s.objects[0].texture->pigment;
  EXPECT_EQ(a.pattern, Pattern::Slope);
  EXPECT_EQ(a.slope.direction, Vec3(0, 0, -1));
  EXPECT_DOUBLE_EQ(a.slope.slope_weight, 1.0);
  EXPECT_DOUBLE_EQ(a.slope.width, 0.0) << "no range given: no rescaling";
  const auto& b = s.objects[1].texture->pigment.slope;
  EXPECT_EQ(b.direction, Vec3(0, 1, 0)) << "normalised";
  EXPECT_DOUBLE_EQ(b.low, 0.2);
  EXPECT_NEAR(b.width, 0.4, 1e-15);
  EXPECT_EQ(b.altitude, Vec3(0, 1, 0));
  EXPECT_DOUBLE_EQ(b.altitude_low, 1.0);
  EXPECT_DOUBLE_EQ(b.altitude_width, 2.0);
  EXPECT_DOUBLE_EQ(b.slope_weight, 0.75) << "the lengths as weights: 3 and 1";
  EXPECT_DOUBLE_EQ(b.altitude_weight, 0.25);
  const auto& c = s.objects[2].texture->pigment.slope;
  EXPECT_TRUE(c.point_at);
  EXPECT_EQ(c.direction, Vec3(1, 2, 3)) << "a point, not normalised";
  EXPECT_DOUBLE_EQ(c.low, 0.5);
  EXPECT_DOUBLE_EQ(c.width, -0.5) << "high left out: 0";
  const auto& d = *s.objects[3].texture;
  ASSERT_TRUE(d.patterned());
  EXPECT_EQ(d.map_pattern.pattern, Pattern::Slope);
  EXPECT_DOUBLE_EQ(d.map_pattern.slope.altitude_width, 0.395);
  EXPECT_EQ(all_diagnostics(load("sphere { 0, 1 pigment { slope y } }")).find("not rendered"), std::string::npos);
  EXPECT_NE(error_of(load("sphere { 0, 1 pigment { slope { point_at <0, 1, 0> altitude y } } }")).message.find(
                "cannot be used with 'point_at'"),
            std::string::npos);
  EXPECT_NE(error_of(load("sphere { 0, 1 pigment { slope { 0 } } }")).message.find("Zero length"), std::string::npos);
  EXPECT_NE(all_diagnostics(load("sphere { 0, 1 pigment { slope { y, 0.5, 0.5 } } }")).find("Zero slope range"),
            std::string::npos);
}

TEST(TextureScene, InteriorTextureOnObjectsAndInMaterials) {
  auto s = scene("#declare M = material { texture { pigment { rgb 1 } } interior_texture { pigment { rgb <1, 0, 0> } } }\n"
                 "sphere { 0, 1 texture { pigment { rgb 0.5 } } interior_texture { pigment { rgb <0, 0, 1> } } }\n"
                 "sphere { 0, 1 material { M } }\n"
                 "sphere { 0, 1 pigment { rgb 1 } }");
  ASSERT_EQ(s.objects.size(), 3u);
  EXPECT_TRUE(s.objects[0].interior_textured);
  EXPECT_EQ(s.objects[0].interior_texture->pigment.color, (Color5{0, 0, 1, 0, 0}));
  EXPECT_EQ(s.objects[0].texture->pigment.color, (Color5{0.5, 0.5, 0.5, 0, 0}));
  EXPECT_TRUE(s.objects[1].interior_textured);
  EXPECT_EQ(s.objects[1].interior_texture->pigment.color, (Color5{1, 0, 0, 0, 0}));
  EXPECT_FALSE(s.objects[2].interior_textured);
  EXPECT_EQ(all_diagnostics(load("sphere { 0, 1 pigment { rgb 1 } interior_texture { pigment { rgb 0 } } }"))
                .find("not rendered"),
            std::string::npos)
      << "rendered: no 'not rendered yet' warning";
}

}  // namespace
}  // namespace vermeer::lang
