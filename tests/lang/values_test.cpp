// Arrays, user functions, splines, macro arguments by reference, file
// directives, directives as values, and the blocks kept as generic values.

#include "test_support.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace vermeer::lang::test {
namespace {

namespace fs = std::filesystem;

struct Scratch {
  fs::path path = fs::temp_directory_path() / ("vermeer-values-" + std::to_string(::getpid()));
  Scratch() { fs::create_directories(path); }
  ~Scratch() { fs::remove_all(path); }
  fs::path write(const std::string& name, const std::string& text) const {
    std::ofstream(path / name) << text;
    return path / name;
  }
};

TEST(Values, Arrays) {
  EXPECT_DOUBLE_EQ(eval_float("A[2]", "#declare A = array[3] {1, 2, 7};"), 7.0);
  EXPECT_DOUBLE_EQ(eval_float("B[1][2]", "#declare B = array[2][3] {{1, 2, 3}, {4, 5, 6}};"), 6.0);
  EXPECT_DOUBLE_EQ(eval_float("dimensions(B) * 10 + dimension_size(B, 2)", "#declare B = array[2][3];"), 23.0);
  // Elements are assigned one by one; copies do not share them.
  EXPECT_DOUBLE_EQ(eval_float("A[0] + C[0] * 10", "#declare A = array[2]; #declare A[0] = 1; #declare C = A; #declare C[0] = 2;"), 21.0);
  EXPECT_DOUBLE_EQ(eval_float("R", "#declare A = array[2]; #declare A[1] = 1; #ifdef (A[0]) #declare R = 1; #else #declare R = 2; #end"), 2.0);
  EXPECT_EQ(error_of(load("#declare A = array[2]; #declare X = A[2];")).message, "array index 2 is out of range (size 2)");
  EXPECT_EQ(error_of(load("#declare A = array[2]; #declare X = A[0];")).message, "this array element has no value yet");
  EXPECT_EQ(error_of(load("#declare A = array[2] {1, 2, 3};")).message,
            "array dimension 1 has 2 elements; the initialiser gives 3");
}

TEST(Values, UserFunctions) {
  EXPECT_DOUBLE_EQ(eval_float("F(2, 3)", "#declare F = function (a, b) { a * b + 1 }"), 7.0);
  // Without a parameter list the parameters are x, y, z.
  EXPECT_DOUBLE_EQ(eval_float("G(1, 2, 3)", "#declare G = function { x + 10 * y + 100 * z }"), 321.0);
  EXPECT_DOUBLE_EQ(eval_float("sind(30)", "#include \"math.inc\""), 0.5);
  EXPECT_DOUBLE_EQ(eval_float("sum(i, 1, 4, i * i) + prod(i, 1, 4, i)"), 54.0);
  EXPECT_EQ(error_of(load("#declare F = function (a) { a }\n#declare X = F(1, 2);")).message,
            "function 'F' takes 1 parameter(s), 2 given");
  // functions.inc's internal functions are declared; they run while rendering.
  EXPECT_TRUE(load("#include \"functions.inc\"\n#declare F = function { f_sphere(x, y, z, 1) }").ok());
}

TEST(Values, Splines) {
  const std::string s = "#declare S = spline { linear_spline 0, <0, 0, 0>, 1, <2, 4, 6>, 2, <2, 4, 8> }";
  const Vec3 v = eval_vector("S(0.5)", s);
  EXPECT_DOUBLE_EQ(v.x, 1.0);
  EXPECT_DOUBLE_EQ(v.z, 3.0);
  EXPECT_DOUBLE_EQ(eval_vector("S(1.5)", s).z, 7.0);
  EXPECT_DOUBLE_EQ(eval_vector("S(-1)", s).y, 0.0);  // before the first point: the first point
  // Catmull-Rom passes through the inner points.
  const std::string c = "#declare C = spline { cubic_spline -1, <0,0,0> 0, <1,1,1> 1, <3,0,2> 2, <4,4,4> }";
  EXPECT_NEAR(eval_vector("C(1)", c).x, 3.0, 1e-12);
  // A natural spline through collinear points is the line.
  EXPECT_NEAR(eval_vector("N(1.5)", "#declare N = spline { natural_spline 0, <0,0,0> 1, <1,1,1> 2, <2,2,2> 3, <3,3,3> }").y, 1.5, 1e-12);
  EXPECT_DOUBLE_EQ(eval_vector("F(0.5)", s + "\n#declare F = function { spline { S } }").y, 2.0);
}

TEST(Values, MacroArgumentsByReference) {
  // An identifier argument is an alias of the caller's identifier.
  EXPECT_DOUBLE_EQ(eval_float("V", "#macro Inc(A) #declare A = A + 1; #end #declare V = 1; Inc(V) Inc(V)"), 3.0);
  EXPECT_DOUBLE_EQ(eval_float("V", "#macro Set(A) #local A = 5; #end #declare V = 1; Set(V)"), 5.0);
  // An expression argument is a value.
  EXPECT_DOUBLE_EQ(eval_float("V", "#macro Inc(A) #declare A = A + 1; #end #declare V = 1; Inc(V + 0)"), 1.0);
  // #declare of a name a macro holds locally changes that local.
  EXPECT_DOUBLE_EQ(eval_float("G", "#declare G = 1; #macro M() #local G = 2; #declare G = 3; #end M()"), 1.0);
}

TEST(Values, DirectivesAsDeclaredValues) {
  EXPECT_DOUBLE_EQ(eval_float("R", "#declare A = 1; #declare R = #if (A) 4 #else 5 #end;"), 4.0);
  Scratch dir;
  dir.write("value.inc", "sphere { 0, 3 }\n");
  const fs::path scene = dir.write("scene.pov", "#declare S = #include \"value.inc\"\nobject { S }\n");
  LoadResult r = load_scene(scene, options());
  ASSERT_TRUE(r.ok()) << all_diagnostics(r);
  ASSERT_EQ(r.scene->objects.size(), 1u);
}

TEST(Values, BlocksTheRendererDoesNotDrawAreValues) {
  // Normals, interiors, media, maps, fog: declared, copied, modified and
  // used, with one warning per kind where used.
  LoadResult r = load(
      "#declare N = normal { bumps 0.5 scale 0.2 }\n"
      "#declare I = interior { ior 1.5 media { absorption 1 } }\n"
      "#declare CM = color_map { [0 rgb 0] [1 rgb 1] }\n"
      "#declare M = material { texture { pigment { rgb 1 } normal { N scale 2 } } interior { I } }\n"
      "sphere { 0, 1 material { M } }\n"
      "sphere { 0, 1 texture { pigment { rgb 1 } normal { N } } }\n"
      "fog { distance 10 color rgb 1 }\n");
  ASSERT_TRUE(r.ok()) << all_diagnostics(r);
  EXPECT_EQ(r.scene->objects.size(), 2u);
  // The material's texture (with the declared normal, scaled) and interior reach the object.
  const auto& m = r.scene->objects[0];
  EXPECT_EQ(m.texture->normal.pattern.pattern, description::Pattern::Bumps);
  EXPECT_DOUBLE_EQ(m.texture->normal.amount, 0.5);
  EXPECT_NEAR(m.texture->normal.pattern.transform[0][0], 0.4, 1e-12);  // scale 0.2, then 2
  EXPECT_DOUBLE_EQ(m.interior.ior, 1.5);
  EXPECT_NEAR(r.scene->objects[1].texture->normal.pattern.transform[0][0], 0.2, 1e-12);
  EXPECT_EQ(r.scene->fogs.size(), 1u);
  // A declared layered texture keeps every layer, the last on top.
  LoadResult l = load("#declare T = texture { pigment { rgb 1 } } texture { pigment { rgbt <1, 0, 0, 0.5> } }\n"
                      "sphere { 0, 1 texture { T } }");
  ASSERT_TRUE(l.ok()) << all_diagnostics(l);
  const auto& t = *l.scene->objects[0].texture;
  EXPECT_EQ(t.pigment.color, (Color5{1, 0, 0, 0, 0.5}));
  ASSERT_EQ(t.layers.size(), 1u);
  EXPECT_EQ(t.layers[0].pigment.color, (Color5{1, 1, 1, 0, 0}));
}

TEST(Values, FileDirectivesStayInTheirFolders) {
  Scratch dir;
  const fs::path out = dir.path / "out";
  fs::create_directories(out);
  LoadOptions o = options();
  o.output_folder = out;
  const fs::path scene = dir.write(
      "io.pov",
      "#fopen F \"data.txt\" write\n#write (F, 1.5, \",\", <1, 2, 3>, \",\\\"text\\\"\\n\")\n#fclose F\n"
      "#fopen G \"data.txt\" read\n#read (G, A, B, C)\n#fclose G\n"
      "sphere { B, A }\n");
  LoadResult r = load_scene(scene, o);
  ASSERT_TRUE(r.ok()) << all_diagnostics(r);
  EXPECT_TRUE(fs::exists(out / "data.txt"));  // written to the output folder
  EXPECT_DOUBLE_EQ(std::get<double>(find(r.scene->objects.at(0).shape, "radius")->value), 1.5);
  EXPECT_DOUBLE_EQ(std::get<Vec3>(find(r.scene->objects.at(0).shape, "center")->value).z, 3.0);
  // Reading to the end undefines the file.
  const fs::path loop = dir.write("loop.pov",
                                  "#fopen F \"data.txt\" read\n#declare N = 0;\n"
                                  "#while (defined(F)) #read (F, V) #declare N = N + 1; #end\nsphere { 0, N }\n");
  r = load_scene(loop, o);
  ASSERT_TRUE(r.ok()) << all_diagnostics(r);
  EXPECT_DOUBLE_EQ(std::get<double>(find(r.scene->objects.at(0).shape, "radius")->value), 4.0);
  // Anything outside the scene's folder and the output folder is an error.
  const fs::path bad = dir.write("bad.pov", "#fopen F \"/etc/passwd\" read\n");
  EXPECT_NE(error_of(load_scene(bad, o)).message.find("outside the scene's folder and the output folder"), std::string::npos);
  const fs::path up = dir.write("up.pov", "#fopen F \"../../escape.txt\" write\n");
  EXPECT_NE(error_of(load_scene(up, o)).message.find("outside"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir.path.parent_path() / "escape.txt"));
}

TEST(Values, GeometryFunctionsNeedTheRenderer) {
  EXPECT_EQ(error_of(load("#declare S = sphere { 0, 1 }\n#declare P = trace(S, <0, 0, -5>, z);")).message,
            "'trace' needs the renderer's geometry, which this load was not given");
}

TEST(Values, RunsOfLiteralsEndWhereAnExpressionStarts) {
  // Long lists of literal numbers and vectors take a fast path; a literal
  // that an operator follows belongs to the expression.
  const std::string s1 = "#declare S = spline { 0, <0,0,0>, 1, <1,1,1>, 2, <2,2,2> - <1,1,1>, 3, <3,3,3> }";
  EXPECT_DOUBLE_EQ(eval_vector("S(2)", s1).x, 1.0);
  EXPECT_DOUBLE_EQ(eval_vector("S(3)", s1).x, 3.0);
  // `3 -1` is 2, as in POV-Ray: t = 2 is given again.
  const std::string s2 = "#declare S = spline { 0, <0,0,0> 1, <1,1,1> 2, <2,2,2> 3 -1, <5,5,5> }";
  EXPECT_DOUBLE_EQ(eval_vector("S(2)", s2).y, 5.0);
  EXPECT_DOUBLE_EQ(eval_vector("S(0.5)", "#declare S = spline { 0, < -1, 2.5e1 > 1, <1, -2e-1, 3> 2 <0,0,0> 3, <1, 1, 1> }").y, 12.4);
  // Positions stay exact for errors inside a run.
  const Diagnostic d = error_of(load("#declare S = spline { 0, <0,0,0>, 1, <1,1,1>,\n  2, <2,2,2>, 3 }"));
  EXPECT_EQ(d.where.line, 2);
  EXPECT_EQ(d.where.column, 15);
}

TEST(Values, OptionalCommasAndKeywordsAsPovRayReadsThem) {
  EXPECT_DOUBLE_EQ(eval_vector("< -1 0 2 >").z, 2.0);
  EXPECT_DOUBLE_EQ(eval_vector("<1, .5, 3,>").y, 0.5);
  EXPECT_DOUBLE_EQ(eval_float("M(1 2)", "#macro M(A B,) A + B #end"), 3.0);
  EXPECT_DOUBLE_EQ(eval_float("(\"abc\" < \"abd\") + (\"x\" = \"x\")"), 2.0);
  EXPECT_DOUBLE_EQ(eval_float("bitwise_and(6, 3) + bitwise_or(1, 4) + bitwise_xor(3, 1)"), 9.0);
}

}  // namespace
}  // namespace vermeer::lang::test
