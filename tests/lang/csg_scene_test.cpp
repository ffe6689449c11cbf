// CSG in the scene description: union, merge, intersection, difference as
// object trees, and the modifiers inverse, hollow, clipped_by, bounded_by.
#include "test_support.hpp"

namespace vermeer::lang::test {
namespace {

using description::ObjectKind;

TEST(Csg, EachKindIsANodeWithItsChildrenInOrder) {
  const std::pair<const char*, ObjectKind> kinds[] = {{"union", ObjectKind::Union},
                                                      {"merge", ObjectKind::Merge},
                                                      {"intersection", ObjectKind::Intersection},
                                                      {"difference", ObjectKind::Difference}};
  for (const auto& [word, kind] : kinds) {
    auto s = scene(std::string(word) + " { sphere { 0, 1 } box { -1, 1 } sphere { x, 2 } }");
    ASSERT_EQ(s.objects.size(), 1u) << word;
    const auto& o = s.objects[0];
    EXPECT_EQ(o.kind, kind) << word;
    ASSERT_EQ(o.children.size(), 3u) << word;
    EXPECT_EQ(o.children[0].shape.keyword, "sphere");
    EXPECT_EQ(o.children[1].shape.keyword, "box");
    EXPECT_EQ(o.children[2].shape.keyword, "sphere");
  }
}

TEST(Csg, NestedAndDeclaredObjects) {
  auto s = scene(R"(#declare Hole = box { <-0.5, -0.5, -2>, <0.5, 0.5, 2> }
    difference { box { -1, 1 } object { Hole } intersection { sphere { 0, 1 } Hole } })");
  ASSERT_EQ(s.objects.size(), 1u);
  const auto& d = s.objects[0];
  ASSERT_EQ(d.children.size(), 3u);
  EXPECT_EQ(d.children[1].shape.keyword, "box");
  EXPECT_EQ(d.children[2].kind, ObjectKind::Intersection);
  ASSERT_EQ(d.children[2].children.size(), 2u);
}

TEST(Csg, AShapeKeywordTakesADeclaredObjectAsObjectDoes) {
  // POV-Ray's `mesh { Declared_Mesh texture { ... } }` (Parse_Object_Id).
  auto s = scene(R"(#declare M = sphere { 0, 2 }
    sphere { M pigment { rgb <1, 0, 0> } translate z })");
  ASSERT_EQ(s.objects.size(), 1u);
  const auto& o = s.objects[0];
  EXPECT_EQ(o.shape.keyword, "sphere");
  EXPECT_TRUE(o.textured);
  EXPECT_NEAR(o.texture->pigment.color.red, 1, 1e-12);
  EXPECT_NEAR(o.transform[3][2], 1, 1e-12);
}

TEST(Csg, InverseHollowAndNoShadowAreFlagsOfTheNode) {
  auto s = scene("intersection { sphere { 0, 1 } sphere { x, 1 inverse } inverse hollow no_shadow }");
  const auto& o = s.objects[0];
  EXPECT_TRUE(o.inverse);
  EXPECT_TRUE(o.hollow);
  EXPECT_TRUE(o.no_shadow);
  EXPECT_FALSE(o.children[0].inverse);
  EXPECT_TRUE(o.children[1].inverse);
  auto twice = scene("sphere { 0, 1 inverse inverse }");
  EXPECT_FALSE(twice.objects[0].inverse);
}

TEST(Csg, ClippedByAndBoundedByHoldObjects) {
  auto s = scene(R"(sphere { 0, 1 clipped_by { plane { y, 0 } box { -1, 1 } } bounded_by { box { -2, 2 } } })");
  const auto& o = s.objects[0];
  ASSERT_EQ(o.clipped_by.size(), 2u);
  EXPECT_EQ(o.clipped_by[0].shape.keyword, "plane");
  ASSERT_EQ(o.bounded_by.size(), 1u);
  EXPECT_EQ(o.bounded_by[0].shape.keyword, "box");
}

TEST(Csg, ClipAndBoundObjectsMoveOnlyWithTheTransformsAfterThem) {
  // POV-Ray transforms an object and its clip list as each transform is
  // read: `scale 3` before the clip leaves the clip alone, `translate x`
  // after it moves both. The description keeps clips in the object's space.
  auto s = scene("sphere { 0, 1 scale 3 clipped_by { box { -1, 1 } } bounded_by { sphere { 0, 2 } } translate x }");
  const auto& o = s.objects[0];
  ASSERT_EQ(o.clipped_by.size(), 1u);
  ASSERT_EQ(o.bounded_by.size(), 1u);
  const Mat4 world_clip = o.transform * o.clipped_by[0].transform;
  const Mat4 world_bound = o.transform * o.bounded_by[0].transform;
  const Vec4 corner = world_clip * Vec4{1, 1, 1, 1};
  EXPECT_NEAR(corner.x, 2, 1e-12);
  EXPECT_NEAR(corner.y, 1, 1e-12);
  EXPECT_NEAR(corner.z, 1, 1e-12);
  const Vec4 centre = world_bound * Vec4{0, 0, 0, 1};
  EXPECT_NEAR(centre.x, 1, 1e-12);
  EXPECT_NEAR((world_bound * Vec4{0, 2, 0, 1}).y, 2, 1e-12);  // not scaled by 3
}

TEST(Csg, ClippedByBoundedByReusesTheBounds) {
  auto s = scene("sphere { 0, 1 bounded_by { box { -0.5, 0.5 } } clipped_by { bounded_by } }");
  const auto& o = s.objects[0];
  ASSERT_EQ(o.clipped_by.size(), 1u);
  EXPECT_EQ(o.clipped_by[0].shape.keyword, "box");
  const auto r = load("sphere { 0, 1 clipped_by { bounded_by } }");
  EXPECT_NE(error_of(r).message.find("needs a bounded_by"), std::string::npos);
}

TEST(Csg, ALightInACsgMovesWithIt) {
  // POV-Ray 3.7, "Light Sources": a light source in a CSG is transformed
  // with it; it is no child (it has no surface).
  auto s = scene(R"(
#declare Lamp = union {
  light_source { <0, 1, 0> color rgb 1 }
  sphere { 0, 0.5 }
  translate x
}
object { Lamp translate 2*z }
object { Lamp }
#declare L = light_source { <0, 0, 0> color rgb 1 }
object { L translate 3*y }
union { light_source { 0 color rgb 1 } scale 2 translate -x }
)");
  ASSERT_EQ(s.objects.size(), 2u);
  EXPECT_EQ(s.objects[0].children.size(), 1u);
  ASSERT_EQ(s.lights.size(), 4u);
  const auto moved = [](const description::Light& l) { return Vec3(l.transform * Vec4(0, 0, 0, 1)); };
  EXPECT_EQ(moved(s.lights[0]), Vec3(1, 0, 2));
  EXPECT_EQ(moved(s.lights[1]), Vec3(1, 0, 0));
  EXPECT_EQ(moved(s.lights[2]), Vec3(0, 3, 0));
  EXPECT_EQ(moved(s.lights[3]), Vec3(-1, 0, 0));
  EXPECT_EQ(s.lights[3].transform[0][0], 2.0);
}

TEST(Csg, EmptyCsgIsAWarningAndNonObjectsAreErrorsAtTheirPosition) {
  // POV-Ray accepts a CSG with fewer than two objects, with a warning; one
  // whose objects no plugin renders (teapot.inc's bicubic patches) draws nothing.
  auto r = load("union {\n  pigment { rgb 1 }\n}");
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(r.scene->objects.empty());
  ASSERT_FALSE(r.diagnostics.empty());
  EXPECT_EQ(r.diagnostics[0].severity, Severity::Warning);
  EXPECT_EQ(r.diagnostics[0].where.line, 1);
  EXPECT_NE(r.diagnostics[0].message.find("with no object that renders"), std::string::npos);
  auto r2 = load("difference { sphere { 0, 1 }\n  3 }");
  EXPECT_EQ(error_of(r2).where.line, 2);
}

}  // namespace
}  // namespace vermeer::lang::test

namespace vermeer::lang::test {
namespace {

// Vector-list parameters (VM_PARAM_VECTOR_LIST): POV-Ray's `name { count, <...>, ... }`.
LoadOptions mesh_options() {
  static const PluginCatalog c = [] {
    PluginCatalog c = catalog();
    PluginDeclaration d;
    d.kind = VM_PLUGIN_PRIMITIVE;
    d.keyword = "mesh2";
    d.parameters = {param("vertex_vectors", VM_PARAM_VECTOR_LIST, false, true),
                    param("face_indices", VM_PARAM_VECTOR_LIST, false, true),
                    param("inside_vector", VM_PARAM_VECTOR, false)};
    c.plugins.push_back(d);
    return c;
  }();
  LoadOptions o = options();
  o.plugins = &c;
  return o;
}

LoadOptions mesh_options_with_uv() {
  static const PluginCatalog c = [] {
    PluginCatalog c = *mesh_options().plugins;
    for (auto& d : c.plugins)
      if (d.keyword == "mesh2") d.parameters.push_back(param("uv_vectors", VM_PARAM_VECTOR_LIST, false));
    return c;
  }();
  LoadOptions o = options();
  o.plugins = &c;
  return o;
}

TEST(VectorList, CountThenVectors) {
  auto s = scene("#declare N = 3;\nmesh2 { vertex_vectors { N, <0,0,0>, <1,0,0>, <0,1,0> } face_indices { 1, <0,1,2> } }",
                 mesh_options());
  ASSERT_EQ(s.objects.size(), 1u);
  const Parameter* v = find(s.objects[0].shape, "vertex_vectors");
  ASSERT_NE(v, nullptr);
  const auto& list = std::get<VectorList>(v->value);
  ASSERT_EQ(list.size(), 3u);
  EXPECT_EQ(list[1], Vec3(1, 0, 0));
  EXPECT_EQ(std::get<VectorList>(find(s.objects[0].shape, "face_indices")->value)[0], Vec3(0, 1, 2));
}

TEST(VectorList, LongLiteralListsComeWholeAndMixWithComputedItems) {
  // A run of literals is read straight into the list; computed entries (a
  // loop, a macro) may stand between runs.
  auto s = scene(R"(#declare V = <9, 9, 9>;
mesh2 {
  vertex_vectors { 7, <0,0,0>, <1,0,0>, <0,1,0>, < - 1, -2.5e1, 3>,
    #for (I, 1, 2) V * I, #end <0, 0, 1> }
  face_indices { 5, <0,1,2>, <0,1,3>, <0,2,3>, <1,2,3>, <4, 5, 6> }
  uv_vectors { 4, <0,0>, <1,0>, <0,1>, <1,1> }
})",
                 mesh_options_with_uv());
  ASSERT_EQ(s.objects.size(), 1u);
  const auto& v = std::get<VectorList>(find(s.objects[0].shape, "vertex_vectors")->value);
  ASSERT_EQ(v.size(), 7u);
  EXPECT_EQ(v[3], Vec3(-1, -25, 3));
  EXPECT_EQ(v[5], Vec3(18, 18, 18));
  EXPECT_EQ(v[6], Vec3(0, 0, 1));
  EXPECT_EQ(std::get<VectorList>(find(s.objects[0].shape, "face_indices")->value)[4], Vec3(4, 5, 6));
  EXPECT_EQ(std::get<VectorList>(find(s.objects[0].shape, "uv_vectors")->value)[3], Vec3(1, 1, 0));
  // Errors inside a run point at the entry.
  auto r = load("mesh2 { vertex_vectors { 4, <0,0,0>, <1,0,0>,\n  <0,1,0>, 5, <0,0,1> }\n face_indices { 1, <0,1,2> } }",
                mesh_options());
  const Diagnostic e = error_of(r);
  EXPECT_EQ(e.where.line, 2);
  EXPECT_EQ(e.where.column, 12);
  EXPECT_NE(e.message.find("expected a vector"), std::string::npos);
  auto c = load("mesh2 { vertex_vectors { 5, <0,0,0>, <1,0,0>, <0,1,0>, <0,0,1> }\n face_indices { 1, <0,1,2> } }",
                mesh_options());
  EXPECT_NE(error_of(c).message.find("says 5 items but has 4"), std::string::npos);
  // Texture indices after the faces index a texture_list; without one
  // they are out of range, an error as in POV-Ray's Parse_Mesh2.
  auto t = load("mesh2 { vertex_vectors { 4, <0,0,0>, <1,0,0>, <0,1,0>, <0,0,1> }\n face_indices { 2, <0,1,2>, 7, <0,1,3>, 8 } }",
                mesh_options());
  EXPECT_NE(error_of(t).message.find("not in the texture_list"), std::string::npos) << all_diagnostics(t);
  // A declared mesh's lists are shared by its copies, not copied.
  auto d = scene("#declare M = mesh2 { vertex_vectors { 4, <0,0,0>, <1,0,0>, <0,1,0>, <0,0,1> }\n"
                 " face_indices { 1, <0,1,2> } }\nobject { M }\nobject { M translate x }",
                 mesh_options());
  ASSERT_EQ(d.objects.size(), 2u);
  EXPECT_TRUE(std::get<VectorList>(find(d.objects[0].shape, "vertex_vectors")->value)
                  .shares(std::get<VectorList>(find(d.objects[1].shape, "vertex_vectors")->value)));
}

TEST(VectorList, WrongCountAndNonVectorsAreErrors) {
  auto r = load("mesh2 {\n vertex_vectors { 4, <0,0,0>, <1,0,0>, <0,1,0> }\n face_indices { 1, <0,1,2> } }", mesh_options());
  const Diagnostic e = error_of(r);
  EXPECT_EQ(e.where.line, 2);
  EXPECT_NE(e.message.find("says 4 items but has 3"), std::string::npos);
  auto r2 = load("mesh2 { vertex_vectors { 2, <0,0,0>,\n 7 } face_indices { 1, <0,1,2> } }", mesh_options());
  EXPECT_EQ(error_of(r2).where.line, 2);
  auto r3 = load("mesh2 { vertex_vectors 3 face_indices { 1, <0,1,2> } }", mesh_options());
  EXPECT_NE(error_of(r3).message.find("is a list"), std::string::npos);
}

}  // namespace
}  // namespace vermeer::lang::test
