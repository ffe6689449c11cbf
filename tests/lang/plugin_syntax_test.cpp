// Plugin parameter kinds whose syntax goes beyond one value: file names
// found as #include files are (VM_PARAM_FILE, text's `ttf`), user functions
// compiled for plugins (VM_PARAM_FUNCTION, isosurface's `function`), a
// keyword whose further values continue the positionals (`ttf "f" "s" 1, 0`),
// and a shape given as a modifier (`contained_by { box { a, b } }`).
#include "test_support.hpp"

#include <vermeer/function.hpp>

namespace vermeer::lang::test {
namespace {

const PluginCatalog& shapes() {
  static const PluginCatalog c = [] {
    PluginCatalog c = catalog();
    PluginDeclaration text;
    text.kind = VM_PLUGIN_PRIMITIVE;
    text.keyword = "text";
    text.parameters = {param("string", VM_PARAM_STRING, true, true), param("thickness", VM_PARAM_FLOAT, true, true),
                       param("offset", VM_PARAM_VECTOR, true), param("ttf", VM_PARAM_FILE, false, true)};
    text.parameters.back().default_value = std::string(".ttf");  // the extension tried
    PluginDeclaration prism;
    prism.kind = VM_PLUGIN_PRIMITIVE;
    prism.keyword = "prism";
    prism.parameters = {param("height1", VM_PARAM_FLOAT, true, true), param("height2", VM_PARAM_FLOAT, true, true),
                        param("count", VM_PARAM_INT, true, true), param("points", VM_PARAM_VECTOR_LIST, true, true),
                        param("linear_spline", VM_PARAM_BOOL, false), param("open", VM_PARAM_BOOL, false)};
    c.plugins.push_back(prism);
    c.plugins.push_back(text);
    PluginDeclaration iso;
    iso.kind = VM_PLUGIN_PRIMITIVE;
    iso.keyword = "isosurface";
    iso.parameters = {param("function", VM_PARAM_FUNCTION, false, true), param("contained_by_box", VM_PARAM_VECTOR_LIST, false),
                      param("contained_by_sphere", VM_PARAM_VECTOR_LIST, false), param("threshold", VM_PARAM_FLOAT, false)};
    c.plugins.push_back(iso);
    PluginDeclaration poly;
    poly.kind = VM_PLUGIN_PRIMITIVE;
    poly.keyword = "poly";
    poly.parameters = {param("order", VM_PARAM_INT, true, true), param("coefficients", VM_PARAM_VECTOR_LIST, true, true),
                       param("sturm", VM_PARAM_BOOL, false)};
    c.plugins.push_back(poly);
    PluginDeclaration blob;
    blob.kind = VM_PLUGIN_PRIMITIVE;
    blob.keyword = "blob";
    blob.parameters = {param("threshold", VM_PARAM_FLOAT, false), param("component_sphere", VM_PARAM_VECTOR_LIST, false),
                       param("component", VM_PARAM_VECTOR_LIST, false)};
    c.plugins.push_back(blob);
    PluginDeclaration mesh2;
    mesh2.kind = VM_PLUGIN_PRIMITIVE;
    mesh2.keyword = "mesh2";
    mesh2.parameters = {param("vertex_vectors", VM_PARAM_VECTOR_LIST, false), param("face_indices", VM_PARAM_VECTOR_LIST, false)};
    c.plugins.push_back(mesh2);
    PluginDeclaration hf;
    hf.kind = VM_PLUGIN_PRIMITIVE;
    hf.keyword = "height_field";
    hf.parameters = {param("file", VM_PARAM_IMAGE, true, false), param("png", VM_PARAM_BOOL, false),
                     param("smooth", VM_PARAM_BOOL, false), param("function", VM_PARAM_FUNCTION, false),
                     param("function_resolution", VM_PARAM_VECTOR, false)};
    c.plugins.push_back(hf);
    PluginDeclaration par;
    par.kind = VM_PLUGIN_PRIMITIVE;
    par.keyword = "parametric";
    par.parameters = {param("uv_min", VM_PARAM_VECTOR, true, true), param("uv_max", VM_PARAM_VECTOR, true, true),
                      param("function_x", VM_PARAM_FUNCTION, false, true), param("function_y", VM_PARAM_FUNCTION, false, true),
                      param("function_z", VM_PARAM_FUNCTION, false, true), param("max_gradient", VM_PARAM_FLOAT, false),
                      param("precompute", VM_PARAM_VECTOR_LIST, false)};
    c.plugins.push_back(par);
    return c;
  }();
  return c;
}

LoadOptions shape_options() {
  LoadOptions o = options();
  o.plugins = &shapes();
  return o;
}

description::PluginCall only_call(const std::string& text) {
  auto s = scene(text, shape_options());
  if (s.objects.size() != 1) {
    ADD_FAILURE() << "expected one object";
    return {};
  }
  return s.objects[0].shape;
}

const Function& function_of(const description::PluginCall& c) {
  static const Function none;
  const Parameter* p = find(c, "function");
  if (!p || !std::holds_alternative<FunctionRef>(p->value) || !std::get<FunctionRef>(p->value)) {
    ADD_FAILURE() << "no function";
    return none;
  }
  return *std::get<FunctionRef>(p->value);
}

TEST(PluginSyntax, TextTakesTheFontThenItsPositionalsWithOrWithoutCommas) {
  for (const char* src : {R"(text { ttf "timrom.ttf" "Hi" 0.5, <0.1, 0, 0> })",
                          R"(text { ttf "timrom.ttf", "Hi", 0.5, <0.1, 0, 0> })"}) {
    const auto c = only_call(src);
    ASSERT_NE(find(c, "string"), nullptr) << src;
    EXPECT_EQ(std::get<std::string>(find(c, "string")->value), "Hi");
    EXPECT_EQ(std::get<double>(find(c, "thickness")->value), 0.5);
    EXPECT_EQ(std::get<Vec3>(find(c, "offset")->value), Vec3(0.1, 0, 0));
    // Found on the library path, as an #include file would be.
    EXPECT_EQ(std::get<std::string>(find(c, "ttf")->value), (default_library_path() / "timrom.ttf").string());
  }
}

TEST(PluginSyntax, AFileNameWithoutExtensionGetsTheDeclaredOne) {
  const auto c = only_call(R"(text { ttf "cyrvetic" "Hi" 0.5, 0 })");
  EXPECT_EQ(std::get<std::string>(find(c, "ttf")->value), (default_library_path() / "cyrvetic.ttf").string());
}

TEST(PluginSyntax, APositionalListTakesTheValuesLeftAfterAFlag) {
  const auto c = only_call(R"(prism { linear_spline 0, 1, 3, <0, 0>, <1, 0>, <0, 1> open })");
  EXPECT_EQ(std::get<bool>(find(c, "linear_spline")->value), true);
  EXPECT_EQ(std::get<double>(find(c, "height2")->value), 1.0);
  EXPECT_EQ(std::get<double>(find(c, "count")->value), 3.0);
  const auto& points = std::get<VectorList>(find(c, "points")->value);
  ASSERT_EQ(points.size(), 3u);
  EXPECT_EQ(points[2], Vec3(0, 1, 0));
  EXPECT_EQ(std::get<bool>(find(c, "open")->value), true);
  // Written as separate values too.
  const auto d = only_call("prism { 0 1 2 <0, 0> <1, 1> }");
  EXPECT_EQ(std::get<VectorList>(find(d, "points")->value).size(), 2u);
}

TEST(PluginSyntax, ALongVectorFillsAPositionalListWithItsNumbers) {
  // POV-Ray's `poly { 2, <10 coefficients> }`: each number joins the list as <f, f, f>.
  const auto c = only_call("#declare K = -1; poly { 2, <1, 0, 0, 0, 1, 0, 0, 1, 0, K> sturm }");
  EXPECT_EQ(std::get<double>(find(c, "order")->value), 2.0);
  const auto& k = std::get<VectorList>(find(c, "coefficients")->value);
  ASSERT_EQ(k.size(), 10u);
  EXPECT_EQ(k[0], Vec3(1));
  EXPECT_EQ(k[1], Vec3(0));
  EXPECT_EQ(k[9], Vec3(-1));
  EXPECT_EQ(std::get<bool>(find(c, "sturm")->value), true);
}

TEST(PluginSyntax, ComponentBlocksAndListKeywordsAppendEntries) {
  // blob's `sphere { ... }` blocks: value count, values (`strength S` is
  // its value), then the component's transformation as four vectors.
  const auto c = only_call(R"(blob { threshold 0.5
    sphere { <1, 2, 3>, 0.5, strength 2 scale 2 }
    sphere { 0, 1, -1 }
    component 1, 0.7, <0, 1, 0> })");
  const auto& s = std::get<VectorList>(find(c, "component_sphere")->value);
  ASSERT_EQ(s.size(), 16u);
  EXPECT_EQ(s[0], Vec3(3));
  EXPECT_EQ(s[1], Vec3(1, 2, 3));
  EXPECT_EQ(s[2], Vec3(0.5));
  EXPECT_EQ(s[3], Vec3(2));
  EXPECT_EQ(s[4], Vec3(2, 0, 0));  // the image of x under scale 2
  EXPECT_EQ(s[7], Vec3(0));        // no translation
  EXPECT_EQ(s[8], Vec3(3));
  EXPECT_EQ(s[11], Vec3(-1));
  EXPECT_EQ(s[12], Vec3(1, 0, 0));
  const auto& k = std::get<VectorList>(find(c, "component")->value);
  ASSERT_EQ(k.size(), 3u);
  EXPECT_EQ(k[1], Vec3(0.7));
  EXPECT_EQ(k[2], Vec3(0, 1, 0));
}

TEST(PluginSyntax, AnObjectWhoseFunctionCannotRenderIsLeftOutWithAWarning) {
  // internal(77) is POV-Ray's own f_pattern, which functions.inc does not declare.
  auto r = load(R"(#declare P = function { internal(77) }
    isosurface { function { P(x, y, z) } }
    sphere { 0, 1 })",
                shape_options());
  ASSERT_TRUE(r.ok()) << all_diagnostics(r);
  EXPECT_EQ(r.scene->objects.size(), 1u);
  EXPECT_NE(all_diagnostics(r).find("cannot be evaluated while rendering"), std::string::npos) << all_diagnostics(r);
}

TEST(PluginSyntax, ParametricsThreeFunctionsFillItsFunctionParametersInOrder) {
  // POV-Ray 3.7 "Parametric Object": u and v are the functions' x and y
  // (fncode.cpp's compile_variable), in a function of default parameters
  // and in one that names (u, v).
  const auto c = only_call(R"(#declare R = function(u, v) { u + 10 * v }
    parametric { function { u * 2 }, function { R(u, v) } function { v - x } <0, 1>, <2, 3>
                 max_gradient 3 precompute 10 x, z })");
  const char* names[] = {"function_x", "function_y", "function_z"};
  double at_1_2[3];
  for (int a = 0; a < 3; ++a) {
    const Parameter* p = find(c, names[a]);
    ASSERT_NE(p, nullptr) << names[a];
    const FunctionRef& f = std::get<FunctionRef>(p->value);
    ASSERT_TRUE(f) << names[a];
    at_1_2[a] = (*f)(1, 2, 0);
  }
  EXPECT_DOUBLE_EQ(at_1_2[0], 2.0);
  EXPECT_DOUBLE_EQ(at_1_2[1], 21.0);
  EXPECT_DOUBLE_EQ(at_1_2[2], 1.0);  // v - x with x = u
  EXPECT_EQ(std::get<Vec3>(find(c, "uv_min")->value), Vec3(0, 1, 0));
  EXPECT_EQ(std::get<Vec3>(find(c, "uv_max")->value), Vec3(2, 3, 0));
  EXPECT_EQ(std::get<double>(find(c, "max_gradient")->value), 3.0);
  const VectorList& pre = std::get<VectorList>(find(c, "precompute")->value);
  ASSERT_EQ(pre.size(), 3u);
  EXPECT_EQ(pre[0], Vec3(10));
  EXPECT_EQ(pre[1], Vec3(1, 0, 0));
  EXPECT_EQ(pre[2], Vec3(0, 0, 1));
}

TEST(PluginSyntax, AFourthFunctionInAParametricIsAnError) {
  auto r = load(R"(parametric { function { u } function { v } function { 0 } function { 1 } <0, 0>, <1, 1> })",
                shape_options());
  EXPECT_FALSE(r.ok());
}

TEST(PluginSyntax, APatternFunctionRendersAsAReadOfItsPattern) {
  // `function { pattern { bozo scale 2 } }`: a read of a bozo pigment whose
  // map is the identity ramp, so the kernel gives the pattern's value.
  auto r = load(R"(#declare P = function { pattern { bozo scale 2 } }
    isosurface { function { P(x, y, z) - 0.5 } })",
                shape_options());
  ASSERT_TRUE(r.ok()) << all_diagnostics(r);
  ASSERT_EQ(r.scene->objects.size(), 1u);
  const FunctionRef* f = nullptr;
  for (const auto& p : r.scene->objects[0].shape.parameters)
    if (const auto* g = std::get_if<FunctionRef>(&p.value)) f = g;
  ASSERT_TRUE(f && *f);
  ASSERT_EQ((*f)->pigment_reads.size(), 1u);
  const description::Pigment& pigment = *(*f)->pigment_reads[0].pigment;
  EXPECT_EQ(pigment.pattern, description::Pattern::Bozo);
  EXPECT_EQ((*f)->pigment_reads[0].component, FunctionPigmentRead::PatternValue);
  ASSERT_EQ(pigment.color_map.size(), 2u);
  EXPECT_EQ(pigment.color_map[0].value, 0.0);
  EXPECT_EQ(pigment.color_map[1].color.red, 1.0);
  EXPECT_EQ(pigment.transform[0][0], 2.0);
}

TEST(PluginSyntax, SturmOnAnObjectIsAcceptedWithoutAWord) {
  // Roots are always isolated exactly: `object { Q sturm }` changes nothing.
  auto r = load(R"(#declare Q = poly { 2, <1, 0, 0, 0, 1, 0, 0, 1, 0, -1> }
    object { Q sturm translate x })",
                shape_options());
  ASSERT_TRUE(r.ok()) << all_diagnostics(r);
  EXPECT_EQ(r.scene->objects.size(), 1u);
  EXPECT_EQ(all_diagnostics(r).find("sturm"), std::string::npos) << all_diagnostics(r);
}

TEST(PluginSyntax, AMissingFileIsAnErrorAtItsName) {
  auto r = load(R"(text { ttf "no_such_font.ttf" "Hi" 0.5, 0 })", shape_options());
  ASSERT_FALSE(r.ok());
  const std::string d = all_diagnostics(r);
  EXPECT_NE(d.find("scene.pov:1:12: error: cannot find file 'no_such_font.ttf'"), std::string::npos) << d;
}

TEST(PluginSyntax, TooManyValuesAfterTheFontAreAnError) {
  auto r = load(R"(text { ttf "timrom.ttf" "Hi" 0.5, 0, 7 })", shape_options());
  ASSERT_FALSE(r.ok());
  EXPECT_NE(all_diagnostics(r).find("too many values"), std::string::npos) << all_diagnostics(r);
}

TEST(PluginSyntax, FunctionCapturesDeclaredValuesWhereItIsWritten) {
  const auto c = only_call(R"(#declare R = 2;
    #declare F = function { x*x + y*y + z*z - R*R }
    #declare R = 5;
    isosurface { function { F(x, y, z) } threshold 0.5 })");
  const Function& f = function_of(c);
  EXPECT_EQ(f.arity(), 3);
  EXPECT_DOUBLE_EQ(f(0, 0, 0), -4.0);
  EXPECT_DOUBLE_EQ(f(2, 0, 0), 0.0);
  EXPECT_DOUBLE_EQ(f(1, 2, 3), 10.0);
}

TEST(PluginSyntax, FunctionsWithParametersBuiltinsAndChoicesInline) {
  const auto c = only_call(R"(#declare G = function(a, b, c) { a*a + b - c }
    isosurface { function { G(x, y*2, 3) + abs(-z) + max(x, y, 4) + select(x, 10, 20) + (y > 1 ? 100 : 0)
                            + pow(2, 3) - mod(7, 4) + min(1) } })");
  const Function& f = function_of(c);
  // G(1, 4, 3) = 2; abs = 1; max = 4; select(1) = 20; (2 > 1) = 100; 8 - 3 + 1
  EXPECT_DOUBLE_EQ(f(1, 2, -1), 2 + 1 + 4 + 20 + 100 + 8 - 3 + 1);
  // G(-1, 0, 3) = -2; abs = 0; max = 4; select(-1) = 10; 0; 8 - 3 + 1
  EXPECT_DOUBLE_EQ(f(-1, 0, 0), -2 + 0 + 4 + 10 + 0 + 8 - 3 + 1);
}

TEST(PluginSyntax, FunctionsIncInternalsAreEvaluated) {
  const auto c = only_call(R"(#include "functions.inc"
    isosurface { function { f_sphere(x, y, z, 2) + f_torus(x, y, z, 3, 1) * 0 + f_r(x, y, z) } })");
  const Function& f = function_of(c);
  EXPECT_DOUBLE_EQ(f(3, 0, 4), (5 - 2) + 5);
}

TEST(PluginSyntax, PigmentFunctionsAreReadByComponentThroughInlinedCalls) {
  // `F(x, y, z).red` of a pigment function: a Read of that component at the
  // point the operands give, its pigment described; inlined through G.
  const auto c = only_call(R"(#declare P = pigment { gradient x color_map { [0 rgb 0] [1 rgb <1, 0.5, 0>] } }
    #declare F = function { pigment { P } }
    #declare G = function { F(x, 2 * y, z).gray }
    isosurface { function { F(x, y, z).red + G(x, y, z) * 3 + F(z, y, x).t } })");
  const Function& f = function_of(c);
  ASSERT_EQ(f.pigment_reads.size(), 3u);
  EXPECT_EQ(f.pigment_reads[0].component, FunctionPigmentRead::Red);
  EXPECT_EQ(f.pigment_reads[1].component, FunctionPigmentRead::Gray);
  EXPECT_EQ(f.pigment_reads[2].component, FunctionPigmentRead::Filter);
  ASSERT_NE(f.pigment_reads[0].pigment, nullptr);
  EXPECT_EQ(f.pigment_reads[0].pigment->pattern, description::Pattern::Gradient);
  EXPECT_EQ(f.pigment_reads[0].pigment, f.pigment_reads[1].pigment);
  // Unbound (no kernel yet), every read gives 0.
  EXPECT_TRUE(f.sources.empty());
  EXPECT_DOUBLE_EQ(f(0.5, 0, 0), 0.0);
}

TEST(PluginSyntax, APigmentFunctionsMemberMustBeAColourComponent) {
  auto r = load(R"(#declare F = function { pigment { rgb 1 } }
    isosurface { function { F(x, y, z).hue } })", shape_options());
  EXPECT_NE(all_diagnostics(r).find("Invalid member access"), std::string::npos) << all_diagnostics(r);
}

TEST(PluginSyntax, AShapeModifierFillsTheListParameterNamedAfterIt) {
  const auto c = only_call(R"(isosurface { function { x } contained_by { box { -2, <1, 2, 3> } } })");
  const Parameter* p = find(c, "contained_by_box");
  ASSERT_NE(p, nullptr);
  const auto& l = std::get<VectorList>(p->value);
  ASSERT_EQ(l.size(), 2u);
  EXPECT_EQ(l[0], Vec3(-2));
  EXPECT_EQ(l[1], Vec3(1, 2, 3));
  const auto s = only_call(R"(isosurface { function { x } contained_by { sphere { <0, 1, 0>, 3 } } })");
  ASSERT_NE(find(s, "contained_by_sphere"), nullptr);
  EXPECT_EQ(std::get<VectorList>(find(s, "contained_by_sphere")->value)[1], Vec3(3));
}

TEST(PluginSyntax, Mesh2FacesThatAllNameOneTextureOfTheListWearIt) {
  const std::string mesh = R"(mesh2 { vertex_vectors { 3, <0, 0, 0>, x, y }
    texture_list { 2, texture { pigment { rgb <1, 0, 0> } } texture { pigment { rgb <0, 0, 1> } } }
    face_indices { 1, <0, 1, 2>, 1 } })";
  auto s = scene(mesh, shape_options());
  ASSERT_EQ(s.objects.size(), 1u);
  EXPECT_TRUE(s.objects[0].textured);
  EXPECT_NEAR(s.objects[0].texture->pigment.color.blue, 1, 1e-12);
  EXPECT_EQ(find(s.objects[0].shape, "face_indices") != nullptr, true);
  // Faces with different textures: reported once as not rendered.
  const auto r = load(R"(mesh2 { vertex_vectors { 4, <0, 0, 0>, x, y, z }
    texture_list { 2, texture { pigment { rgb <1, 0, 0> } } texture { pigment { rgb <0, 0, 1> } } }
    face_indices { 2, <0, 1, 2>, 0, <0, 2, 3>, 1 } })", shape_options());
  EXPECT_TRUE(r.ok()) << all_diagnostics(r);
  EXPECT_NE(all_diagnostics(r).find("different textures"), std::string::npos) << all_diagnostics(r);
  // A count that does not match is an error.
  const auto bad = load(R"(mesh2 { vertex_vectors { 3, <0, 0, 0>, x, y } texture_list { 3, texture { pigment { rgb 1 } } } })",
                        shape_options());
  EXPECT_FALSE(bad.ok());
}

LoadOptions face_texture_options() {
  static const PluginCatalog c = [] {
    PluginCatalog c = shapes();
    for (auto& d : c.plugins)
      if (d.keyword == "mesh2") d.parameters.push_back(param("face_textures", VM_PARAM_VECTOR_LIST, false));
    PluginDeclaration mesh;
    mesh.kind = VM_PLUGIN_PRIMITIVE;
    mesh.keyword = "mesh";
    mesh.parameters = {param("component_triangle", VM_PARAM_VECTOR_LIST, false),
                       param("triangle_textures", VM_PARAM_VECTOR_LIST, false)};
    c.plugins.push_back(mesh);
    return c;
  }();
  LoadOptions o = options();
  o.plugins = &c;
  return o;
}

TEST(PluginSyntax, Mesh2FacesWithDifferentTexturesNameThemInFaceTextures) {
  // POV-Ray 3.7 "Mesh2": one index per face, three (the corners', blended),
  // or none (the object's texture).
  auto s = scene(R"(mesh2 { vertex_vectors { 4, <0, 0, 0>, x, y, z }
    texture_list { 3, texture { pigment { rgb <1, 0, 0> } } texture { pigment { rgb <0, 0, 1> } }
                      texture { pigment { rgb <0, 1, 0> } } }
    face_indices { 4, <0, 1, 2>, 2, <0, 2, 3>, 0, 1, 2, <1, 2, 3>, <0, 1, 3>, 1 }
    pigment { rgb 0.5 } })",
                 face_texture_options());
  ASSERT_EQ(s.objects.size(), 1u);
  const description::Object& o = s.objects[0];
  ASSERT_EQ(o.texture_list.size(), 3u);
  EXPECT_NEAR(o.texture_list[2].pigment.color.green, 1, 1e-12);
  EXPECT_NEAR(o.texture->pigment.color.red, 0.5, 1e-12);  // the object's own, for the face without
  const Parameter* f = find(o.shape, "face_textures");
  ASSERT_NE(f, nullptr);
  const auto& t = std::get<VectorList>(f->value);
  ASSERT_EQ(t.size(), 4u);
  EXPECT_EQ(t[0], Vec3(2, 2, 2));
  EXPECT_EQ(t[1], Vec3(0, 1, 2));
  EXPECT_EQ(t[2], Vec3(-1, -1, -1));
  EXPECT_EQ(t[3], Vec3(1, 1, 1));
  // Out of the list, and two indices, are errors at the faces.
  const auto out = load(R"(mesh2 { vertex_vectors { 3, <0, 0, 0>, x, y }
    texture_list { 1, texture { pigment { rgb 1 } } } face_indices { 1, <0, 1, 2>, 1 } })",
                        face_texture_options());
  EXPECT_NE(error_of(out).message.find("not in the texture_list of 1"), std::string::npos) << all_diagnostics(out);
  EXPECT_EQ(error_of(out).where.line, 2);
  const auto two = load(R"(mesh2 { vertex_vectors { 3, <0, 0, 0>, x, y }
    texture_list { 2, texture { pigment { rgb 1 } } texture { pigment { rgb 0 } } } face_indices { 1, <0, 1, 2>, 1, 0 } })",
                        face_texture_options());
  EXPECT_NE(error_of(two).message.find("one or three"), std::string::npos) << all_diagnostics(two);
}

TEST(PluginSyntax, AMeshTrianglesOwnTextureJoinsTheTextureList) {
  auto s = scene(R"(#declare T = texture { pigment { rgb <0, 1, 0> } }
    mesh { triangle { <0, 0, 0>, x, y texture { T } } triangle { x, y, z }
           triangle { <0, 0, 0>, y, z texture { pigment { rgb <0, 0, 1> } } } pigment { rgb 1 } })",
                 face_texture_options());
  ASSERT_EQ(s.objects.size(), 1u);
  const description::Object& o = s.objects[0];
  ASSERT_EQ(o.texture_list.size(), 2u);
  EXPECT_NEAR(o.texture_list[0].pigment.color.green, 1, 1e-12);
  EXPECT_NEAR(o.texture_list[1].pigment.color.blue, 1, 1e-12);
  const auto& t = std::get<VectorList>(find(o.shape, "triangle_textures")->value);
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[0], Vec3(0));
  EXPECT_EQ(t[1], Vec3(-1));
  EXPECT_EQ(t[2], Vec3(1));
}

TEST(PluginSyntax, AFileTypeFlagBeforeTheImageNameGoesOnToIt) {
  // `height_field { png "plasma3.png" smooth }`: the flag is on and the name
  // is the positional image (found on the library path).
  auto c = only_call(R"(height_field { png "plasma3.png" smooth })");
  const Parameter* file = find(c, "file");
  ASSERT_NE(file, nullptr);
  EXPECT_NE(std::get<std::string>(file->value).find("plasma3.png"), std::string::npos);
  ASSERT_NE(find(c, "png"), nullptr);
  EXPECT_TRUE(std::get<bool>(find(c, "png")->value));
}

TEST(PluginSyntax, AHeightFieldFunctionGivesItsResolution) {
  // POV-Ray 3.7 "Height Field": `function W, H { ... }` samples the function
  // on a W x H grid (Parse_Image).
  const auto c = only_call("height_field { function 5, 4 { x * 0.5 } smooth }");
  ASSERT_NE(find(c, "function_resolution"), nullptr);
  EXPECT_EQ(std::get<Vec3>(find(c, "function_resolution")->value), Vec3(5, 4, 0));
  EXPECT_NEAR(function_of(c)(0.6, 0, 0), 0.3, 1e-12);
  EXPECT_TRUE(std::get<bool>(find(c, "smooth")->value));
  // A pigment function (as every example scene writes it): its grey is read.
  const auto p = only_call("#declare N = 300;\nheight_field { function N, N { pigment { gradient x } } }");
  EXPECT_EQ(std::get<Vec3>(find(p, "function_resolution")->value), Vec3(300, 300, 0));
  const Function& grey = function_of(p);
  ASSERT_EQ(grey.pigment_reads.size(), 1u);
  EXPECT_EQ(grey.pigment_reads[0].component, FunctionPigmentRead::Gray);
  ASSERT_NE(grey.pigment_reads[0].pigment, nullptr);
  // Without a resolution, or a resolution where none is taken: errors at the function.
  const auto bare = load("height_field {\n function { x } }", shape_options());
  EXPECT_NE(error_of(bare).message.find("needs its resolution"), std::string::npos) << all_diagnostics(bare);
  EXPECT_EQ(error_of(bare).where.line, 2);
  const auto iso = load("isosurface { function 5, 5 { x } }", shape_options());
  EXPECT_NE(error_of(iso).message.find("takes no resolution"), std::string::npos) << all_diagnostics(iso);
  const auto word = load("height_field { function \"a\", 5 { x } }", shape_options());
  EXPECT_FALSE(word.ok());
}

TEST(PluginSyntax, AMeshTrianglesTextureListGivesEachCornerItsTexture) {
  // POV-Ray 3.7 "Mesh" (Parse_Mesh_Texture): `texture_list { T1, T2, T3 }`.
  auto s = scene(R"(#declare R = texture { pigment { rgb <1, 0, 0> } }
    #declare G = texture { pigment { rgb <0, 1, 0> } }
    mesh { triangle { <0, 0, 0>, x, y texture_list { R, G, R } } triangle { x, y, z texture { G } } })",
                 face_texture_options());
  ASSERT_EQ(s.objects.size(), 1u);
  const description::Object& o = s.objects[0];
  ASSERT_EQ(o.texture_list.size(), 4u);
  EXPECT_NEAR(o.texture_list[1].pigment.color.green, 1, 1e-12);
  const auto& t = std::get<VectorList>(find(o.shape, "triangle_textures")->value);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0], Vec3(0, 1, 2));
  EXPECT_EQ(t[1], Vec3(3));
  const auto two = load("#declare R = texture { pigment { rgb 1 } }\nmesh { triangle { <0, 0, 0>, x, y\n texture_list { R, R } } }",
                        face_texture_options());
  EXPECT_NE(error_of(two).message.find("takes three textures"), std::string::npos) << all_diagnostics(two);
  EXPECT_EQ(error_of(two).where.line, 3);
  const auto both = load("#declare R = texture { pigment { rgb 1 } }\nmesh { triangle { <0, 0, 0>, x, y texture { R }\n texture_list { R, R, R } } }",
                         face_texture_options());
  EXPECT_NE(error_of(both).message.find("one 'texture' or one 'texture_list'"), std::string::npos) << all_diagnostics(both);
}

}  // namespace
}  // namespace vermeer::lang::test
