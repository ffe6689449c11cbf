// Scene statements into description data: camera, lights, objects with
// plugin parameters, textures, transforms, global settings.

#include "test_support.hpp"
#include "transforms.hpp"

namespace vermeer::lang::test {
namespace {

void expect_near(const Mat4& a, const Mat4& b) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_NEAR(a[c][r], b[c][r], 1e-12) << "column " << c << " row " << r;
}

Vec3 apply(const Mat4& m, const Vec3& p) { return Vec3(m * Vec4(p, 1.0)); }

TEST(Scene, CameraWithNamedParametersAndTransform) {
  auto s = scene("camera { perspective location <0, 2, -5> look_at <0, 1, 0> angle 60 rotate <0, 90, 0> translate x }");
  const auto& cam = s.camera;
  EXPECT_EQ(cam.projection.keyword, "perspective");
  ASSERT_EQ(cam.projection.parameters.size(), 3u);
  EXPECT_EQ(cam.projection.parameters[0].name, "location");
  EXPECT_EQ(std::get<Vec3>(cam.projection.parameters[0].value), Vec3(0, 2, -5));
  EXPECT_TRUE(cam.projection.parameters[0].given);
  EXPECT_EQ(cam.projection.parameters[0].where.line, 1);
  EXPECT_EQ(cam.projection.parameters[0].where.column, 22);
  EXPECT_EQ(cam.projection.parameters[1].name, "look_at");
  EXPECT_DOUBLE_EQ(std::get<double>(cam.projection.parameters[2].value), 60.0);
  EXPECT_EQ(apply(cam.transform, Vec3(1, 0, 0)).x, 1.0 + apply(rotate_matrix({0, 90, 0}), Vec3(1, 0, 0)).x);
}

TEST(Scene, CameraTypeValuesAreThePluginsPositionals) {
  // `cylinder N`: the type keyword's value fills the plugin's positional parameter.
  auto s = scene("camera { cylinder 3 angle 120 }");
  EXPECT_EQ(s.camera.projection.keyword, "cylinder");
  const Parameter* type = find(s.camera.projection, "type");
  ASSERT_NE(type, nullptr);
  EXPECT_DOUBLE_EQ(std::get<double>(type->value), 3.0);
  EXPECT_EQ(type->where.column, 19);
  const LoadResult missing = load("camera { cylinder angle 120 }");
  EXPECT_FALSE(missing.ok());
  EXPECT_NE(all_diagnostics(missing).find("expected a value for 'type' after 'cylinder'"), std::string::npos)
      << all_diagnostics(missing);
}

TEST(Scene, ASecondCameraValueGoesToTheUnderscoreTwoParameter) {
  // spherical `angle H, V`: V is the plugin's angle_2.
  auto s = scene("camera { spherical angle 200, 80 }");
  ASSERT_NE(find(s.camera.projection, "angle_2"), nullptr);
  EXPECT_DOUBLE_EQ(std::get<double>(find(s.camera.projection, "angle")->value), 200.0);
  EXPECT_DOUBLE_EQ(std::get<double>(find(s.camera.projection, "angle_2")->value), 80.0);
  // A plugin without `angle_2` refuses the second value.
  const LoadResult r = load("camera { cylinder 1 angle 200, 80 }");
  EXPECT_FALSE(r.ok());
  EXPECT_NE(all_diagnostics(r).find("too many values after 'angle'"), std::string::npos) << all_diagnostics(r);
}

TEST(Scene, DefaultCameraIsPerspective) {
  auto s = scene("sphere { 0, 1 }");
  EXPECT_EQ(s.camera.projection.keyword, "perspective");
  EXPECT_TRUE(s.camera.projection.parameters.empty());
}

TEST(Scene, LightSourcePositionalAndShadowless) {
  auto s = scene("light_source { <1, 2, 3>, color rgb <1, 0.5, 0.25> shadowless translate y }\n"
                 "light_source { <0, 0, 0> 1 shadowless off }");
  ASSERT_EQ(s.lights.size(), 2u);
  const auto& l = s.lights[0].emitter;
  EXPECT_EQ(l.keyword, "point");
  ASSERT_EQ(l.parameters.size(), 3u);
  EXPECT_EQ(find(l, "location")->value, ParameterValue{Vec3(1, 2, 3)});
  EXPECT_EQ(std::get<Color5>(find(l, "color")->value), (Color5{1, 0.5, 0.25, 0, 0}));
  EXPECT_EQ(find(l, "shadowless")->value, ParameterValue{true});
  EXPECT_EQ(apply(s.lights[0].transform, Vec3(0)), Vec3(0, 1, 0));
  EXPECT_EQ(find(s.lights[1].emitter, "shadowless")->value, ParameterValue{false});
}

TEST(Scene, PrimitivesFromTheCatalog) {
  auto s = scene("sphere { <0, 1, 0>, 2 }\nplane { y, -1 }\nbox { <-1, -1, -1>, <1, 1, 1> }");
  ASSERT_EQ(s.objects.size(), 3u);
  EXPECT_EQ(s.objects[0].shape.keyword, "sphere");
  EXPECT_EQ(s.objects[0].shape.where.line, 1);
  EXPECT_EQ(find(s.objects[0].shape, "center")->value, ParameterValue{Vec3(0, 1, 0)});
  EXPECT_EQ(find(s.objects[0].shape, "radius")->value, ParameterValue{2.0});
  EXPECT_EQ(find(s.objects[0].shape, "radius")->where.column, 21);
  EXPECT_EQ(s.objects[1].shape.keyword, "plane");
  EXPECT_EQ(find(s.objects[1].shape, "normal")->value, ParameterValue{Vec3(0, 1, 0)});
  EXPECT_EQ(find(s.objects[1].shape, "distance")->value, ParameterValue{-1.0});
  EXPECT_EQ(s.objects[2].shape.keyword, "box");
  // POV-Ray's default pigment is black.
  EXPECT_EQ(s.objects[0].texture->pigment.color, Color5{});
}

TEST(Scene, PluginNamedParameterNeedsNoGrammarChange) {
  auto s = scene("sphereflake { <0, 0, 0>, 1 depth 4 pigment { rgb <1, 0, 0> } }");
  ASSERT_EQ(s.objects.size(), 1u);
  const auto& call = s.objects[0].shape;
  EXPECT_EQ(call.keyword, "sphereflake");
  ASSERT_EQ(call.parameters.size(), 3u);
  EXPECT_EQ(call.parameters[2].name, "depth");
  EXPECT_EQ(call.parameters[2].value, ParameterValue{4.0});
  EXPECT_EQ(s.objects[0].texture->pigment.color, (Color5{1, 0, 0, 0, 0}));
  LoadResult r = load("sphereflake { 0, 1 depth 2.5 }");
  EXPECT_EQ(error_of(r).message, "expected an integer for 'depth' of 'sphereflake', found 2.500000");
}

TEST(Scene, FinishValues) {
  auto s = scene("sphere { 0, 1 finish { ambient rgb <0.1, 0.2, 0.3> diffuse 0.7 brilliance 2 phong 0.5 phong_size 60 "
                 "specular 0.3 roughness 0.01 reflection 0.25 emission 0.5 } }\n"
                 "sphere { 0, 1 finish { ambient 0.2 reflection { rgb <0.1, 0.2, 0.3> } } }");
  ASSERT_EQ(s.objects.size(), 2u);
  const auto& f = s.objects[0].texture->finish;
  EXPECT_EQ(f.ambient, Rgb(0.1, 0.2, 0.3));
  EXPECT_DOUBLE_EQ(f.diffuse, 0.7);
  EXPECT_DOUBLE_EQ(f.brilliance, 2);
  EXPECT_DOUBLE_EQ(f.phong, 0.5);
  EXPECT_DOUBLE_EQ(f.phong_size, 60);
  EXPECT_DOUBLE_EQ(f.specular, 0.3);
  EXPECT_DOUBLE_EQ(f.roughness, 0.01);
  EXPECT_EQ(f.reflection_max, Rgb(0.25));
  EXPECT_EQ(f.reflection_min, Rgb(0.25));
  EXPECT_EQ(f.emission, Rgb(0.5));
  EXPECT_EQ(s.objects[1].texture->finish.ambient, Rgb(0.2));
  EXPECT_EQ(s.objects[1].texture->finish.reflection_max, Rgb(0.1, 0.2, 0.3));
  // POV-Ray's documented defaults where nothing was given.
  EXPECT_DOUBLE_EQ(s.objects[1].texture->finish.diffuse, 0.6);
  EXPECT_DOUBLE_EQ(s.objects[1].texture->finish.phong_size, 40.0);
}

TEST(Scene, DeclaredTexturesAndObjects) {
  auto s = scene(R"(
    #declare P = pigment { rgb <0, 1, 0> }
    #declare F = finish { phong 1 }
    #declare T = texture { pigment { P } finish { F } }
    #declare Ball = sphere { 0, 1 texture { T } }
    object { Ball translate <1, 0, 0> }
    object { Ball pigment { rgb 1 } no_shadow })");
  ASSERT_EQ(s.objects.size(), 2u);
  EXPECT_EQ(s.objects[0].texture->pigment.color, (Color5{0, 1, 0, 0, 0}));
  EXPECT_DOUBLE_EQ(s.objects[0].texture->finish.phong, 1.0);
  EXPECT_EQ(apply(s.objects[0].transform, Vec3(0)), Vec3(1, 0, 0));
  EXPECT_EQ(s.objects[1].texture->pigment.color, (Color5{1, 1, 1, 0, 0}));
  EXPECT_DOUBLE_EQ(s.objects[1].texture->finish.phong, 1.0);
  EXPECT_TRUE(s.objects[1].no_shadow);
  EXPECT_FALSE(s.objects[0].no_shadow);
}

TEST(Scene, UnionIsOneNodeWithItsTransformAndTexture) {
  // The union keeps its children; their transforms are relative to it, and
  // its texture is its own (the kernel gives it to the untextured child).
  auto s = scene(R"(union {
      sphere { 0, 1 translate x }
      sphere { 0, 1 pigment { rgb <0, 0, 1> } }
      pigment { rgb <1, 0, 0> }
      translate <0, 5, 0>
    })");
  ASSERT_EQ(s.objects.size(), 1u);
  const auto& u = s.objects[0];
  EXPECT_EQ(u.kind, description::ObjectKind::Union);
  ASSERT_EQ(u.children.size(), 2u);
  EXPECT_EQ(apply(u.transform * u.children[0].transform, Vec3(0)), Vec3(1, 5, 0));
  EXPECT_EQ(apply(u.transform * u.children[1].transform, Vec3(0)), Vec3(0, 5, 0));
  EXPECT_TRUE(u.textured);
  EXPECT_EQ(u.texture->pigment.color, (Color5{1, 0, 0, 0, 0}));
  EXPECT_FALSE(u.children[0].textured);
  EXPECT_TRUE(u.children[1].textured);
  EXPECT_EQ(u.children[1].texture->pigment.color, (Color5{0, 0, 1, 0, 0}));
}

TEST(Scene, BackgroundAndGlobalSettings) {
  auto s = scene("background { color rgb <0.1, 0.2, 0.3> }\n"
                 "global_settings { assumed_gamma 1.0 max_trace_level 10 adc_bailout 0.01 ambient_light rgb <0.5, 0.5, 0.5> }");
  EXPECT_EQ(s.background, (Color5{0.1, 0.2, 0.3, 0, 0}));
  EXPECT_DOUBLE_EQ(s.globals.assumed_gamma, 1.0);
  EXPECT_EQ(s.globals.max_trace_level, 10);
  EXPECT_DOUBLE_EQ(s.globals.adc_bailout, 0.01);
  EXPECT_EQ(s.globals.ambient_light, Rgb(0.5));
}

TEST(Transforms, RotateOrderAndHandedness) {
  // Left-handed: rotate <0,90,0> takes +x to -z; <90,0,0> takes +y to +z;
  // <0,0,90> takes +x to +y.
  const Vec3 a = apply(rotate_matrix({0, 90, 0}), Vec3(1, 0, 0));
  EXPECT_NEAR(a.x, 0, 1e-12); EXPECT_NEAR(a.y, 0, 1e-12); EXPECT_NEAR(a.z, -1, 1e-12);
  const Vec3 b = apply(rotate_matrix({90, 0, 0}), Vec3(0, 1, 0));
  EXPECT_NEAR(b.x, 0, 1e-12); EXPECT_NEAR(b.y, 0, 1e-12); EXPECT_NEAR(b.z, 1, 1e-12);
  const Vec3 c = apply(rotate_matrix({0, 0, 90}), Vec3(1, 0, 0));
  EXPECT_NEAR(c.x, 0, 1e-12); EXPECT_NEAR(c.y, 1, 1e-12); EXPECT_NEAR(c.z, 0, 1e-12);
  // <90, 90, 0>: x first (+y -> +z), then y (+z -> +x).
  const Vec3 d = apply(rotate_matrix({90, 90, 0}), Vec3(0, 1, 0));
  EXPECT_NEAR(d.x, 1, 1e-12); EXPECT_NEAR(d.y, 0, 1e-12); EXPECT_NEAR(d.z, 0, 1e-12);
}

TEST(Transforms, HandComputedMatrices) {
  // rotate <0, 0, 90>: columns are the images of x, y, z.
  Mat4 rz(1.0);
  rz[0] = Vec4(0, 1, 0, 0);
  rz[1] = Vec4(-1, 0, 0, 0);
  auto s = scene("sphere { 0, 1 rotate <0, 0, 90> }\n"
                 "sphere { 0, 1 scale <2, 3, 4> translate <1, 2, 3> }\n"
                 "sphere { 0, 1 matrix <1,0,0, 0,1,0, 0,0,1, 5,6,7> }\n"
                 "#declare T = transform { translate x scale 2 }\n"
                 "sphere { 0, 1 transform T }\n"
                 "sphere { 0, 1 transform { T inverse } }\n"
                 "sphere { 0, 1 scale 2 }");
  ASSERT_EQ(s.objects.size(), 6u);
  expect_near(s.objects[0].transform, rz);
  Mat4 st(1.0);
  st[0][0] = 2; st[1][1] = 3; st[2][2] = 4; st[3] = Vec4(1, 2, 3, 1);
  expect_near(s.objects[1].transform, st);
  EXPECT_EQ(apply(s.objects[2].transform, Vec3(1, 1, 1)), Vec3(6, 7, 8));
  EXPECT_EQ(apply(s.objects[3].transform, Vec3(0)), Vec3(2, 0, 0));   // translate then scale
  EXPECT_EQ(apply(s.objects[4].transform, Vec3(2, 0, 0)), Vec3(0, 0, 0));
  EXPECT_EQ(apply(s.objects[5].transform, Vec3(1, 1, 1)), Vec3(2, 2, 2));
}

TEST(Transforms, ZeroScaleWarnsAndBecomesOne) {
  LoadResult r = load("#version 3.7; sphere { 0, 1 scale <2, 0, 1> }");
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0].severity, Severity::Warning);
  EXPECT_EQ(r.diagnostics[0].message, "scale by 0 in y changed to 1");
  EXPECT_EQ(apply(r.scene->objects[0].transform, Vec3(1, 1, 1)), Vec3(2, 1, 1));
}

TEST(Scene, UnsupportedStatementsWarnOncePerKind) {
  LoadResult r = load("#version 3.7; media { intervals 10 samples 1, 1 }\n"
                      "sphere { 0, 1 }\nmedia { intervals 5 }\n"
                      "fog { distance 10 color rgb 1 }\n"
                      "sky_sphere { pigment { gradient y color_map { [0 rgb 1] [1 rgb 0] } } }");
  ASSERT_TRUE(r.ok()) << all_diagnostics(r);
  ASSERT_EQ(r.diagnostics.size(), 1u) << all_diagnostics(r);
  EXPECT_EQ(r.diagnostics[0].message, "'media' is not rendered yet; ignored (2 uses)");
  EXPECT_EQ(r.diagnostics[0].where.line, 1);
  EXPECT_EQ(r.scene->objects.size(), 1u);
  EXPECT_EQ(r.scene->sky_sphere.pigments.size(), 1u);  // sky_sphere and fog are rendered
  ASSERT_EQ(r.scene->fogs.size(), 1u);
  EXPECT_DOUBLE_EQ(r.scene->fogs[0].distance, 10.0);
  EXPECT_EQ(r.scene->fogs[0].color, (Color5{1, 1, 1, 0, 0}));
}

TEST(Scene, ObjectsNoPluginRendersAreEvaluatedAndReportedOnce) {
  // POV-Ray objects without a plugin are parsed, evaluated (their
  // expressions must be valid) and reported once per kind with the first
  // position; the scene goes on.
  LoadOptions o = options();
  o.plugins = nullptr;
  LoadResult r = load("#version 3.7; cylinder { 0, y, 1 }\n#declare C = cone { 0, 1, y, 0 }\nobject { C }\ncylinder { 0, x, 2 }", o);
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r.diagnostics.size(), 2u);
  EXPECT_EQ(r.diagnostics[0].message, "'cylinder' is not rendered yet; ignored (2 uses)");
  EXPECT_EQ(r.diagnostics[0].where.line, 1);
  EXPECT_EQ(r.diagnostics[1].message, "'cone' is not rendered yet; ignored (1 use)");
  EXPECT_TRUE(r.scene->objects.empty());
  // Their contents are still checked.
  r = load("cylinder { 0, y, Undeclared }", o);
  EXPECT_EQ(error_of(r).message, "undeclared identifier 'Undeclared'");
}

}  // namespace
}  // namespace vermeer::lang::test
