// Directives, scopes, macros, loops, colours and built-in functions.

#include "test_support.hpp"

#include <cmath>

namespace vermeer::lang::test {
namespace {

TEST(Evaluator, DeclareAndUndef) {
  EXPECT_DOUBLE_EQ(eval_float("A * 2", "#declare A = 21;"), 42.0);
  LoadResult r = load("#declare A = 1; #undef A sphere { 0, A }");
  EXPECT_EQ(error_of(r).message, "undeclared identifier 'A'");
}

TEST(Evaluator, IfElseifElse) {
  const char* prelude = "#declare V = 2; #if (V = 1) #declare R = 10; #elseif (V = 2) #declare R = 20; #else #declare R = 30; #end";
  EXPECT_DOUBLE_EQ(eval_float("R", prelude), 20.0);
  EXPECT_DOUBLE_EQ(eval_float("R", "#if (0) #declare R = 1; #else #declare R = 2; #end"), 2.0);
  EXPECT_DOUBLE_EQ(eval_float("R", "#declare R = 5; #if (0) #declare R = 1; #end"), 5.0);
}

TEST(Evaluator, IfdefIfndef) {
  EXPECT_DOUBLE_EQ(eval_float("R", "#declare A = 1; #ifdef (A) #declare R = 1; #else #declare R = 2; #end"), 1.0);
  EXPECT_DOUBLE_EQ(eval_float("R", "#ifdef (A) #declare R = 1; #else #declare R = 2; #end"), 2.0);
  EXPECT_DOUBLE_EQ(eval_float("R", "#ifndef (A) #declare R = 3; #end"), 3.0);
  EXPECT_DOUBLE_EQ(eval_float("defined(A) + 2 * defined(B)", "#declare B = 1;"), 2.0);
}

TEST(Evaluator, SwitchCaseRangeBreak) {
  const std::string sw = "#switch (V) #case (1) #declare R = 10; #break #range (2, 4) #declare R = 20; #break #else #declare R = 30; #end";
  EXPECT_DOUBLE_EQ(eval_float("R", "#declare V = 1;" + sw), 10.0);
  EXPECT_DOUBLE_EQ(eval_float("R", "#declare V = 3.5;" + sw), 20.0);
  EXPECT_DOUBLE_EQ(eval_float("R", "#declare V = 7;" + sw), 30.0);
  // Without #break a case falls through into the next.
  EXPECT_DOUBLE_EQ(eval_float("R", "#declare R = 0; #switch (1) #case (1) #declare R = R + 1; #case (2) #declare R = R + 10; #break #case (3) #declare R = 100; #end"), 11.0);
}

TEST(Evaluator, WhileLoop) {
  EXPECT_DOUBLE_EQ(eval_float("S", "#declare I = 0; #declare S = 0; #while (I < 10) #declare S = S + I; #declare I = I + 1; #end"), 45.0);
  auto s = scene("#declare I = 0; #while (I < 5) sphere { <I,0,0>, 1 } #declare I = I + 1; #end");
  ASSERT_EQ(s.objects.size(), 5u);
  EXPECT_EQ(std::get<Vec3>(find(s.objects[4].shape, "center")->value), Vec3(4, 0, 0));
}

TEST(Evaluator, ForLoop) {
  EXPECT_DOUBLE_EQ(eval_float("S", "#declare S = 0; #for (I, 1, 4) #declare S = S + I; #end"), 10.0);
  EXPECT_DOUBLE_EQ(eval_float("S", "#declare S = 0; #for (I, 10, 0, -5) #declare S = S + I; #end"), 15.0);
}

TEST(Evaluator, MacroWithParametersAsStatement) {
  auto s = scene("#macro Ball(P, R) sphere { P, R } #end Ball(<1,2,3>, 4) Ball(<0,0,0>, 1)");
  ASSERT_EQ(s.objects.size(), 2u);
  EXPECT_EQ(std::get<Vec3>(find(s.objects[0].shape, "center")->value), Vec3(1, 2, 3));
  EXPECT_DOUBLE_EQ(std::get<double>(find(s.objects[0].shape, "radius")->value), 4.0);
}

TEST(Evaluator, MacroAsExpression) {
  EXPECT_DOUBLE_EQ(eval_float("Twice(4) + 1", "#macro Twice(A) (A * 2) #end"), 9.0);
  EXPECT_DOUBLE_EQ(eval_float("Sq(3)", "#macro Sq(A) #local B = A * A; B #end"), 9.0);
}

TEST(Evaluator, LocalInMacroDoesNotLeak) {
  const char* prelude = "#declare B = 1; #macro M() #local B = 50; #declare C = B; #end M()";
  EXPECT_DOUBLE_EQ(eval_float("B + C", prelude), 51.0);
}

TEST(Evaluator, RecursiveMacroWithinLimit) {
  EXPECT_DOUBLE_EQ(eval_float("Fact(5)", "#macro Fact(N) #if (N <= 1) 1 #else N * Fact(N - 1) #end #end"), 120.0);
}

TEST(Evaluator, MacroBodySkipsNestedDirectivesAndStrings) {
  const char* prelude = "#macro M(A) #if (A) #while (0) #end \"#end\" #end 7 #end";
  EXPECT_DOUBLE_EQ(eval_float("M(0)", prelude), 7.0);
}

TEST(Evaluator, DebugAndWarningGoToConsole) {
  Console c;
  LoadResult r = load("#version 3.7;\n#debug \"hello\\n\" #warning \"careful\"", options(&c));
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(c.text, "hello\ncareful");
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0].severity, Severity::Warning);
  EXPECT_EQ(r.diagnostics[0].message, "careful");
  EXPECT_EQ(r.diagnostics[0].where.line, 2);
  EXPECT_EQ(r.diagnostics[0].where.column, 18);
}

TEST(Evaluator, ErrorDirectiveStops) {
  LoadResult r = load("\n  #error \"stop here\"");
  const Diagnostic d = error_of(r);
  EXPECT_EQ(d.message, "stop here");
  EXPECT_EQ(d.where.line, 2);
  EXPECT_EQ(d.where.column, 3);
}

TEST(Evaluator, DeclaresFromOptionsAndClock) {
  LoadOptions o = options();
  o.declares.push_back({"Size", 2.5});
  o.clock = 0.75;
  o.image_width = 640;
  o.image_height = 480;
  auto s = scene("sphere { <clock, image_width / image_height, 0>, Size }", o);
  ASSERT_EQ(s.objects.size(), 1u);
  EXPECT_DOUBLE_EQ(std::get<double>(find(s.objects[0].shape, "radius")->value), 2.5);
  EXPECT_EQ(std::get<Vec3>(find(s.objects[0].shape, "center")->value), Vec3(0.75, 640.0 / 480.0, 0));
}

TEST(Evaluator, BuiltinFunctions) {
  EXPECT_DOUBLE_EQ(eval_float("abs(-3) + sqrt(16) + pow(2, 3)"), 15.0);
  EXPECT_DOUBLE_EQ(eval_float("min(3, 1, 2) + max(1, 5)"), 6.0);
  EXPECT_DOUBLE_EQ(eval_float("mod(7, 3) + mod(-7, 3)"), 0.0);
  EXPECT_DOUBLE_EQ(eval_float("int(-2.7) + floor(-2.5) + ceil(1.2)"), -3.0);
  EXPECT_NEAR(eval_float("sin(pi / 2) + cos(0) + tan(0)"), 2.0, 1e-12);
  EXPECT_NEAR(eval_float("degrees(radians(30))"), 30.0, 1e-12);
  EXPECT_NEAR(eval_float("atan2(1, 1)"), kPi / 4, 1e-12);
  EXPECT_NEAR(eval_float("exp(1) - exp(ln(2)) + log(100)"), std::exp(1.0) - 2 + 2, 1e-12);
  EXPECT_DOUBLE_EQ(eval_float("vlength(<3, 4, 0>)"), 5.0);
  EXPECT_DOUBLE_EQ(eval_float("vdot(<1, 2, 3>, <4, 5, 6>)"), 32.0);
  EXPECT_EQ(eval_vector("vcross(x, y)"), Vec3(0, 0, 1));
  EXPECT_EQ(eval_vector("vnormalize(<0, 0, 5>)"), Vec3(0, 0, 1));
  EXPECT_DOUBLE_EQ(eval_float("select(-1, 10, 20) + select(1, 1, 2, 3)"), 13.0);
  EXPECT_DOUBLE_EQ(eval_float("strlen(concat(\"ab\", str(12, 0, 0)))"), 4.0);
}

TEST(Evaluator, VectorArithmeticAndDots) {
  EXPECT_EQ(eval_vector("2 * <1, 2, 3>"), Vec3(2, 4, 6));
  EXPECT_EQ(eval_vector("<1, 2, 3> * <2, 2, 2>"), Vec3(2, 4, 6));
  EXPECT_EQ(eval_vector("y * 3 + x"), Vec3(1, 3, 0));
  EXPECT_EQ(eval_vector("-<1, 2, 3>"), Vec3(-1, -2, -3));
  EXPECT_EQ(eval_vector("5"), Vec3(5, 5, 5));  // float promoted to <f,f,f>
  EXPECT_DOUBLE_EQ(eval_float("V.x + V.y * 10 + V.z * 100", "#declare V = <1, 2, 3>;"), 321.0);
  EXPECT_DOUBLE_EQ(eval_float("<4, 5, 6>.y"), 5.0);
}

TEST(Evaluator, ColourExpressions) {
  EXPECT_EQ(eval_color("rgb <1, 0.5, 0>"), (Color5{1, 0.5, 0, 0, 0}));
  EXPECT_EQ(eval_color("rgb 1"), (Color5{1, 1, 1, 0, 0}));
  EXPECT_EQ(eval_color("rgbf <1, 1, 1, 0.5>"), (Color5{1, 1, 1, 0.5, 0}));
  EXPECT_EQ(eval_color("rgbt <1, 1, 1, 0.25>"), (Color5{1, 1, 1, 0, 0.25}));
  EXPECT_EQ(eval_color("rgbft <1, 0, 1, 0.1, 0.2>"), (Color5{1, 0, 1, 0.1, 0.2}));
  EXPECT_EQ(eval_color("color red 1 green 0.5"), (Color5{1, 0.5, 0, 0, 0}));
  EXPECT_EQ(eval_color("colour rgb <0, 0, 1> filter 0.5"), (Color5{0, 0, 1, 0.5, 0}));
  EXPECT_EQ(eval_color("C * 0.5", "#declare C = rgb <1, 1, 0>;"), (Color5{0.5, 0.5, 0, 0, 0}));
  EXPECT_EQ(eval_color("color C transmit 0.3", "#declare C = rgb <1, 1, 0>;"), (Color5{1, 1, 0, 0, 0.3}));
  // `color` left out: the components modify the named colour (a second,
  // black colour before; POV-Ray's interior/crystal.pov).
  EXPECT_EQ(eval_color("C filter 0.95", "#declare C = rgb <1, 1, 0>;"), (Color5{1, 1, 0, 0.95, 0}));
  EXPECT_EQ(eval_color("C red 0.5 transmit 0.1", "#declare C = rgb <1, 1, 0>;"), (Color5{0.5, 1, 0, 0, 0.1}));
  EXPECT_EQ(eval_color("C", "#declare C = rgb <1, 1, 0>;"), (Color5{1, 1, 0, 0, 0}));
  // Inside an expression a component ends the value before it.
  EXPECT_EQ(eval_color("color red V blue V filter V", "#declare V = 0.25;"), (Color5{0.25, 0, 0.25, 0.25, 0}));
  EXPECT_EQ(eval_color("color red V green V * 2", "#declare V = 0.25;"), (Color5{0.25, 0.5, 0, 0, 0}));
  // A vector after `color` is promoted to rgb; a bare one in a pigment is an
  // error, as in POV-Ray 3.7 (tests/bad/float_for_pigment).
  EXPECT_EQ(eval_color("color <0.2, 0.4, 0.6>"), (Color5{0.2, 0.4, 0.6, 0, 0}));
  EXPECT_EQ(eval_color("rgb 1 + <1, 0, 0>"), (Color5{2, 1, 1, 0, 0}));
  EXPECT_NEAR(eval_color("srgb 0.5").red, 0.214041, 1e-6);
  EXPECT_DOUBLE_EQ(eval_float("C.red + C.green * 10 + C.filter * 100", "#declare C = rgbf <1, 2, 0, 3>;"), 321.0);
}

TEST(Evaluator, IncludeColorsInc) {
  auto s = scene(R"(#include "colors.inc"
    sphere { 0, 1 pigment { Red } }
    sphere { 0, 1 pigment { White } }
    sphere { 0, 1 pigment { color Gray50 } }
    sphere { 0, 1 pigment { DimGray } }
    sphere { 0, 1 pigment { Clear } }
    sphere { 0, CH2RGB(60).x + CH2RGB(60).y * 10 })");
  ASSERT_EQ(s.objects.size(), 6u);
  EXPECT_EQ(s.objects[0].texture->pigment.color, (Color5{1, 0, 0, 0, 0}));
  EXPECT_EQ(s.objects[1].texture->pigment.color, (Color5{1, 1, 1, 0, 0}));
  EXPECT_EQ(s.objects[2].texture->pigment.color, (Color5{0.5, 0.5, 0.5, 0, 0}));
  EXPECT_NEAR(s.objects[3].texture->pigment.color.red, 0.329412, 1e-9);
  EXPECT_EQ(s.objects[4].texture->pigment.color, (Color5{1, 1, 1, 1, 0}));
  // CH2RGB(60) = <1, 1, 0> through colors.inc's #switch/#range macro.
  EXPECT_DOUBLE_EQ(std::get<double>(find(s.objects[5].shape, "radius")->value), 11.0);
  // colors.inc restores the #version it found: 3.7, so linear gamma.
  EXPECT_DOUBLE_EQ(s.globals.assumed_gamma, 1.0);
}

TEST(Evaluator, VersionAndAssumedGamma) {
  // Without #version POV-Ray 3.7 takes a scene as 3.62: no gamma correction.
  EXPECT_DOUBLE_EQ(scene("").globals.assumed_gamma, 1.0);
  EXPECT_FALSE(scene("").globals.gamma_correction);
  EXPECT_TRUE(scene("#version 3.7;").globals.gamma_correction);
  EXPECT_TRUE(scene("global_settings { assumed_gamma 1 }").globals.gamma_correction);
  EXPECT_DOUBLE_EQ(scene("#version 3.7;").globals.assumed_gamma, 1.0);
  EXPECT_DOUBLE_EQ(scene("#version 3.5; global_settings { assumed_gamma 1.8 }").globals.assumed_gamma, 1.8);
  EXPECT_TRUE(scene("#version 3.5; global_settings { assumed_gamma 1.8 }").globals.gamma_correction);
  // A pre-3.7 scene without assumed_gamma: POV-Ray 3.7 turns gamma correction off.
  LoadResult r = load("#version 3.6;");
  ASSERT_TRUE(r.ok());
  EXPECT_FALSE(r.scene->globals.gamma_correction);
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0].severity, Severity::Warning);
  EXPECT_NE(r.diagnostics[0].message.find("assumed_gamma"), std::string::npos);
  EXPECT_DOUBLE_EQ(eval_float("version", "#version 3.5;"), 3.5);
}

TEST(Evaluator, DefaultFinish) {
  auto s = scene("#default { finish { ambient 0.3 phong 0.7 } } sphere { 0, 1 } sphere { 0, 1 finish { phong 0.1 } }");
  ASSERT_EQ(s.objects.size(), 2u);
  EXPECT_EQ(s.objects[0].texture->finish.ambient, Rgb(0.3));
  EXPECT_DOUBLE_EQ(s.objects[0].texture->finish.phong, 0.7);
  EXPECT_DOUBLE_EQ(s.objects[1].texture->finish.phong, 0.1);
  EXPECT_EQ(s.objects[1].texture->finish.ambient, Rgb(0.3));
}

TEST(Evaluator, AMacroAfterAKeywordsValuesGivesItemsOfTheBlock) {
  // shapes.inc: `translate y*R Point_At_Trans(B - A)`; stackerday.pov:
  // `rotate y*90 txtBox(COL)`. A macro that gives one value stays an argument.
  auto s = scene(R"(
#macro Up() translate y #end
sphere { 0, 1 translate x Up() }
)");
  ASSERT_EQ(s.objects.size(), 1u);
  EXPECT_EQ(s.objects[0].transform[3][0], 1.0);
  EXPECT_EQ(s.objects[0].transform[3][1], 1.0);
  auto r = load("#macro Two() 2 #end\nsphere { 0, 1 scale 1 Two() }");
  EXPECT_NE(error_of(r).message.find("too many values after 'scale'"), std::string::npos);
}

TEST(Evaluator, AMacroAfterAnObjectFlagGivesItemsOfTheBlock) {
  // meshcam_persp_demo.pov: `hollow no_shadow meshcam_placement(...)`.
  // POV-Ray's no_shadow takes no boolean, hollow an optional one: the
  // macro's items belong to the object; a macro giving a number is the flag.
  auto s = scene(R"(
#macro Up(D) translate D*y #end
#macro Off() 0 #end
sphere { 0, 1 hollow no_shadow Up(2) }
sphere { 0, 1 no_shadow Off() }
)");
  ASSERT_EQ(s.objects.size(), 2u);
  EXPECT_TRUE(s.objects[0].no_shadow);
  EXPECT_TRUE(s.objects[0].hollow);
  EXPECT_EQ(s.objects[0].transform[3][1], 2.0);
  EXPECT_FALSE(s.objects[1].no_shadow);
}

TEST(Evaluator, AMacroArgumentAfterAnObjectNeedsNoComma) {
  // shapes.pov: `Align_Object(Center_Object(O, x) -y, <0, 0, 0>)`: POV-Ray
  // reads an object argument whole and its comma is optional, so `-y` is
  // the next argument, not a difference.
  auto s = scene(R"(
#macro Place(Obj, Axis, Pt) object { Obj translate Axis + Pt } #end
#macro Same(Obj) object { Obj } #end
#declare Ball = sphere { 0, 1 }
object { Place(Same(Ball) -y, <0, 0, 3>) }
object { Place(Same(Ball) +x*2 - z, <0, 0, 3>) }
)");
  ASSERT_EQ(s.objects.size(), 2u);
  EXPECT_EQ(s.objects[0].transform[3][0], 0.0);
  EXPECT_EQ(s.objects[0].transform[3][1], -1.0);
  EXPECT_EQ(s.objects[0].transform[3][2], 3.0);
  EXPECT_EQ(s.objects[1].transform[3][0], 2.0);
  EXPECT_EQ(s.objects[1].transform[3][2], 2.0);
  // Numbers still add up: too few arguments stay an error.
  auto r = load("#macro Two(A, B) sphere { 0, A + B } #end\n#macro One() 1 #end\nTwo(One() - 2)");
  EXPECT_NE(error_of(r).message.find("macro 'Two' takes 2 parameter(s), 1 given"), std::string::npos)
      << error_of(r).message;
}

}  // namespace
}  // namespace vermeer::lang::test
