// Finish, reflection and interior blocks to scene description
// (POV-Ray 3.7 documentation "Finish", "Reflection", "Interior").
#include "test_support.hpp"

#include <cmath>

namespace vermeer::lang {
namespace {

using test::all_diagnostics;
using test::load;
using test::scene;

const description::Finish& finish_of(const description::Scene& s, std::size_t i = 0) {
  return s.objects.at(i).texture->finish;
}

TEST(AppearanceScene, ReflectionBlockTakesMinMaxAndOptions) {
  auto s = scene("sphere { 0, 1 finish { reflection { 0.1, rgb <0.9, 0.8, 0.7> falloff 2 exponent 0.5 metallic 0.3 } } }");
  const auto& f = finish_of(s);
  EXPECT_EQ(f.reflection_min, Rgb(0.1));
  EXPECT_EQ(f.reflection_max, Rgb(0.9, 0.8, 0.7));
  EXPECT_DOUBLE_EQ(f.reflection_falloff, 2);
  EXPECT_DOUBLE_EQ(f.reflection_exponent, 0.5);
  EXPECT_DOUBLE_EQ(f.reflection_metallic, 0.3);
  EXPECT_FALSE(f.reflection_fresnel);
}

TEST(AppearanceScene, FresnelWithOneColourMakesItTheMaximum) {
  // POV-Ray: "if the user didn't specify a min & max, the min is 0".
  auto s = scene("sphere { 0, 1 finish { reflection { 0.8 fresnel on } } }\n"
                 "sphere { 0, 1 finish { reflection { 0.1, 0.8 fresnel } } }\n"
                 "sphere { 0, 1 finish { reflection { 0.5 metallic } reflection_exponent 2 } }");
  EXPECT_TRUE(finish_of(s, 0).reflection_fresnel);
  EXPECT_EQ(finish_of(s, 0).reflection_min, Rgb(0));
  EXPECT_EQ(finish_of(s, 0).reflection_max, Rgb(0.8));
  EXPECT_EQ(finish_of(s, 1).reflection_min, Rgb(0.1));
  EXPECT_DOUBLE_EQ(finish_of(s, 2).reflection_metallic, 1.0);
  EXPECT_DOUBLE_EQ(finish_of(s, 2).reflection_exponent, 2.0);
}

TEST(AppearanceScene, OldReflectionSetsBothEnds) {
  auto s = scene("sphere { 0, 1 finish { reflection rgb <0.1, 0.2, 0.3> } }");
  EXPECT_EQ(finish_of(s).reflection_min, Rgb(0.1, 0.2, 0.3));
  EXPECT_EQ(finish_of(s).reflection_max, Rgb(0.1, 0.2, 0.3));
}

TEST(AppearanceScene, FinishExtras) {
  auto s = scene("sphere { 0, 1 finish { diffuse 0.5, 0.25 metallic crand 0.1 conserve_energy "
                 "irid { 0.35 thickness 0.5 } } }\n"
                 "sphere { 0, 1 finish { metallic 0.4 } }");
  const auto& f = finish_of(s);
  EXPECT_DOUBLE_EQ(f.diffuse, 0.5);
  EXPECT_DOUBLE_EQ(f.diffuse_back, 0.25);
  EXPECT_DOUBLE_EQ(f.metallic, 1.0);
  EXPECT_DOUBLE_EQ(f.crand, 0.1);
  EXPECT_TRUE(f.conserve_energy);
  EXPECT_DOUBLE_EQ(f.irid, 0.35);
  EXPECT_DOUBLE_EQ(f.irid_thickness, 0.5);
  EXPECT_DOUBLE_EQ(finish_of(s, 1).metallic, 0.4);
}

TEST(AppearanceScene, AlbedoRescalesWithTheBlocksFinalValues) {
  // POV-Ray's Parse_Finish: diffuse * (brilliance + 1) / 2, phong *
  // (phong_size + 1) / 2, with the values at the end of the block.
  auto s = scene("sphere { 0, 1 finish { diffuse albedo 0.6 phong albedo 0.5 brilliance 3 phong_size 9 "
                 "specular albedo 1 roughness 0.5 } }");
  const auto& f = finish_of(s);
  EXPECT_DOUBLE_EQ(f.diffuse, 0.6 * 2);
  EXPECT_DOUBLE_EQ(f.phong, 0.5 * 5);
  const double r = 2.0;  // 1 / roughness
  EXPECT_DOUBLE_EQ(f.specular, (r + 2) / (4 * (2 - std::pow(2.0, -r / 2))));
}

TEST(AppearanceScene, InteriorBlockAndDeclaredInterior) {
  auto s = scene("#declare I = interior { ior 1.5 fade_distance 2 fade_power 1001 fade_color rgb <0.1, 0.2, 0.3> caustics 0.5 }\n"
                 "sphere { 0, 1 interior { I } }\n"
                 "sphere { 0, 1 interior { I ior 1.33 dispersion_samples 12 } }\n"
                 "sphere { 0, 1 }");
  ASSERT_EQ(s.objects.size(), 3u);
  const auto& a = s.objects[0].interior;
  EXPECT_DOUBLE_EQ(a.ior, 1.5);
  EXPECT_DOUBLE_EQ(a.fade_distance, 2);
  EXPECT_DOUBLE_EQ(a.fade_power, 1001);
  EXPECT_EQ(a.fade_color, Rgb(0.1, 0.2, 0.3));
  EXPECT_DOUBLE_EQ(a.caustics, 0.5);
  EXPECT_DOUBLE_EQ(s.objects[1].interior.ior, 1.33);
  EXPECT_DOUBLE_EQ(s.objects[1].interior.fade_distance, 2);
  EXPECT_EQ(s.objects[1].interior.dispersion_samples, 12);
  // The default interior: the atmosphere's ior.
  EXPECT_DOUBLE_EQ(s.objects[2].interior.ior, 1.0);
  EXPECT_FALSE(s.objects[2].interior.where.known());
}

TEST(AppearanceScene, UnionKeepsItsInteriorAndEachChildItsOwn) {
  // The union is one CSG node; the kernel gives its interior to the
  // children that have none (kernel/src/scene_builder.cpp).
  auto s = scene("union { sphere { 0, 1 interior { ior 2 } } sphere { 0, 1 } interior { ior 1.5 } }");
  ASSERT_EQ(s.objects.size(), 1u);
  ASSERT_EQ(s.objects[0].children.size(), 2u);
  EXPECT_DOUBLE_EQ(s.objects[0].interior.ior, 1.5);
  EXPECT_DOUBLE_EQ(s.objects[0].children[0].interior.ior, 2);
  EXPECT_FALSE(s.objects[0].children[1].interior.where.known());
}

TEST(AppearanceScene, InteriorOfInteriorAsGlassIncWritesIt) {
  // glass.inc's I_Glass_Fade_Sqr1 = interior { I_Glass1 }.
  auto s = scene("#declare I_Glass1 = interior { ior 1.5 fade_distance 1.0 fade_power 2 }\n"
                 "#declare I_Glass_Fade_Sqr1 = interior { I_Glass1 }\n"
                 "sphere { 0, 1 interior { I_Glass_Fade_Sqr1 } }");
  ASSERT_EQ(s.objects.size(), 1u);
  EXPECT_DOUBLE_EQ(s.objects[0].interior.ior, 1.5);
  EXPECT_DOUBLE_EQ(s.objects[0].interior.fade_power, 2);
}

TEST(AppearanceScene, IridWavelengthIsAGlobalSetting) {
  auto s = scene("global_settings { irid_wavelength rgb <0.25, 0.18, 0.14> }");
  EXPECT_EQ(s.globals.irid_wavelength, Rgb(0.25, 0.18, 0.14));
  EXPECT_EQ(scene("").globals.irid_wavelength, Rgb(0.70, 0.52, 0.48));
}

TEST(AppearanceScene, NumberOfWavesIsTruncatedAndAtLeastOneAsPovraysParser) {
  EXPECT_EQ(scene("").globals.number_of_waves, 10);
  EXPECT_EQ(scene("global_settings { number_of_waves 3.7 }").globals.number_of_waves, 3);
  auto r = load("global_settings { number_of_waves 0 }");
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.scene->globals.number_of_waves, 1);
  EXPECT_NE(all_diagnostics(r).find("number_of_waves must be greater than 0"), std::string::npos);
  EXPECT_FALSE(load("global_settings { number_of_waves 1e9 }").ok());
}

TEST(AppearanceScene, RainbowIsSetUpAsPovraysParseRainbow) {
  auto s = scene("#declare R = rainbow { angle 40 width 4 direction <0, 0, 2> up <0, 1, 1>\n"
                 "  color_map { [0 rgb 1 filter 1] [1 rgb <1, 0, 0>] } }\n"
                 "rainbow { R distance 1e5 jitter 0.01 arc_angle 120 }\n"
                 "rainbow { angle 30 width 2 direction z color_map { [0 rgb 1] } }");
  ASSERT_EQ(s.rainbows.size(), 2u);
  const auto& r = s.rainbows[0];
  const double degree = kPi / 180.0;
  EXPECT_NEAR(r.angle, 38 * degree, 1e-12);  // the band's inner edge: angle - width / 2
  EXPECT_NEAR(r.width, 4 * degree, 1e-12);
  EXPECT_DOUBLE_EQ(r.distance, 1e5);
  EXPECT_DOUBLE_EQ(r.jitter, 0.01);
  EXPECT_NEAR(glm::length(r.direction - Vec3(0, 0, 1)), 0.0, 1e-12);
  EXPECT_NEAR(glm::length(r.up - Vec3(0, 1, 0)), 0.0, 1e-12);  // made perpendicular to the direction
  EXPECT_NEAR(glm::length(r.right - Vec3(1, 0, 0)), 0.0, 1e-12);
  EXPECT_NEAR(r.arc_angle, 60 * degree, 1e-12);       // halved
  EXPECT_NEAR(r.falloff_angle, 60 * degree, 1e-12);   // the arc angle when not given
  EXPECT_DOUBLE_EQ(r.falloff_width, 0.0);
  ASSERT_EQ(r.color_map.size(), 2u);
  // Without arc_angle POV-Ray keeps its raw 180: wider than any angle.
  EXPECT_DOUBLE_EQ(s.rainbows[1].arc_angle, 180.0);
  auto bad = load("rainbow { angle 30 width 2 up z direction z color_map { [0 rgb 1] } }");
  EXPECT_NE(all_diagnostics(bad).find("scene.pov:1:1: error: rainbow's up and direction vectors are co-linear"),
            std::string::npos)
      << all_diagnostics(bad);
  bad = load("rainbow { direction z arc_angle 30 falloff_angle 40 }");
  EXPECT_NE(all_diagnostics(bad).find("arc angle is smaller than falloff angle"), std::string::npos) << all_diagnostics(bad);
  bad = load("rainbow { direction z arc_angle 400 }");
  EXPECT_NE(all_diagnostics(bad).find("scene.pov:1:33: error: illegal arc angle"), std::string::npos) << all_diagnostics(bad);
}

TEST(AppearanceScene, Errors) {
  EXPECT_NE(all_diagnostics(load("sphere { 0, 1 finish { reflection { 0.5 fresnel 2 } } }"))
                .find("fresnel must be true or false"), std::string::npos);
  EXPECT_NE(all_diagnostics(load("sphere { 0, 1 finish { reflection { 0.1, 0.2, 0.3 } } }")).find("too many colours"),
            std::string::npos);
  EXPECT_NE(all_diagnostics(load("sphere { 0, 1 interior { ior 1.5 phong 1 } }")).find("'phong' is not an interior keyword"),
            std::string::npos);
  EXPECT_NE(all_diagnostics(load("sphere { 0, 1 interior { dispersion_samples 1 } }")).find("minimum is 2"),
            std::string::npos);
  const LoadResult r = load("sphere { 0, 1 finish { albedo 0.5 } }");
  EXPECT_FALSE(r.ok());
  EXPECT_NE(all_diagnostics(r).find("scene.pov:1:24: error: 'albedo' must follow diffuse, phong or specular"),
            std::string::npos)
      << all_diagnostics(r);
}

}  // namespace
}  // namespace vermeer::lang
