// Conditionals that open or close blocks (`#if (A) merge { #else union {
// #end ... }`): POV-Ray's directives work on tokens, and shapes.inc,
// shapes3.inc and others rely on it.
#include "test_support.hpp"

#include "token_conditionals.hpp"

namespace vermeer::lang::test {
namespace {

using description::ObjectKind;

TEST(TokenConditional, ScannerFindsTheClausesAndWhetherTheyBalance) {
  const std::string text = "#if (A) merge { /* } */ #else union { \"}\" #end sphere { 0, 1 } }";
  const auto layout = scan_conditional(text, 0);
  ASSERT_TRUE(layout.has_value());
  ASSERT_EQ(layout->clauses.size(), 2u);
  EXPECT_EQ(text.substr(layout->clauses[0].body_begin, layout->clauses[0].body_end - layout->clauses[0].body_begin),
            " merge { /* } */ ");
  EXPECT_FALSE(layout->clauses[0].balanced);
  EXPECT_EQ(text.substr(layout->end - 4, 4), "#end");
  EXPECT_TRUE(layout->unbalanced());
  const std::string balanced = "#if (A) #if (B) sphere { 0, 1 } #end #else box { 0, 1 } #end";
  const auto b = scan_conditional(balanced, 0);
  ASSERT_TRUE(b.has_value());
  EXPECT_EQ(b->clauses.size(), 2u);  // the inner #end belongs to the inner #if
  EXPECT_FALSE(b->unbalanced());
  EXPECT_FALSE(scan_conditional("#while (1) #end", 0).has_value());
  EXPECT_FALSE(scan_conditional("#if (A) merge {", 0).has_value());  // no #end
}

TEST(TokenConditional, TheBranchChosenOpensTheBlock) {
  const std::string macro = R"(
#macro Thing(UseMerge)
   #if (UseMerge)
      merge {
   #else
      union {
   #end
      sphere { 0, 1 }
      sphere { x, 1 }
   }
#end
)";
  auto s = scene(macro + "object { Thing(1) }\nobject { Thing(0) translate y }\n#declare T = Thing(yes);\nobject { T }");
  ASSERT_EQ(s.objects.size(), 3u);
  EXPECT_EQ(s.objects[0].kind, ObjectKind::Merge);
  EXPECT_EQ(s.objects[0].children.size(), 2u);
  EXPECT_EQ(s.objects[1].kind, ObjectKind::Union);
  EXPECT_EQ(s.objects[1].children.size(), 2u);
  EXPECT_EQ(s.objects[2].kind, ObjectKind::Merge);
}

TEST(TokenConditional, AtTheTopLevelAndAfterADeclare) {
  // shapes3.inc's form: a nested conditional after `#local X =`, and the
  // closing brace inside a second conditional.
  auto s = scene(R"(
#declare Filled = 1;
#declare Merge_On = 0;
#declare Part =
#if (Filled > 0)
 #if (Merge_On = 1)
 merge {
 #else
 union {
 #end
#end
sphere { 0, 1 }
#if (Filled > 0)
box { -1, 1 }
}
#end
object { Part }
#if (Merge_On) intersection { #else difference { #end box { -1, 1 } sphere { 0, 1.2 } }
)");
  ASSERT_EQ(s.objects.size(), 2u);
  EXPECT_EQ(s.objects[0].kind, ObjectKind::Union);
  ASSERT_EQ(s.objects[0].children.size(), 2u);
  EXPECT_EQ(s.objects[0].children[1].shape.keyword, "box");
  EXPECT_EQ(s.objects[1].kind, ObjectKind::Difference);
  // Not filled: the part is the sphere alone, with no block around it.
  auto t = scene(R"(
#declare Filled = 0;
#declare Part =
#if (Filled > 0) union { #end
sphere { 0, 1 }
#if (Filled > 0) box { -1, 1 } } #end
object { Part }
)");
  ASSERT_EQ(t.objects.size(), 1u);
  EXPECT_EQ(t.objects[0].kind, ObjectKind::Primitive);
}

TEST(TokenConditional, IfdefAndSwitchToo) {
  auto s = scene(R"(
#declare M = 1;
#ifdef (M) merge { #else union { #end sphere { 0, 1 } sphere { x, 1 } }
#ifndef (M) merge { #else union { #end sphere { 0, 1 } sphere { x, 1 } }
#switch (2)
  #case (1) merge {
  #break
  #case (2) intersection {
  #case (3) sphere { 0, 1 }
  #break
  #else union {
#end
  sphere { x, 1 } }
)");
  ASSERT_EQ(s.objects.size(), 3u);
  EXPECT_EQ(s.objects[0].kind, ObjectKind::Merge);
  EXPECT_EQ(s.objects[1].kind, ObjectKind::Union);
  EXPECT_EQ(s.objects[2].kind, ObjectKind::Intersection);
  EXPECT_EQ(s.objects[2].children.size(), 2u);  // case 2 falls through into case 3
}

TEST(TokenConditional, ADeclarationBeforeTheConditionalIsSeen) {
  // The items before the one holding the conditional run first.
  auto s = scene("#declare A = 0;\n#declare A = 1;\n#if (A) merge { #else union { #end sphere { 0, 1 } sphere { x, 1 } }");
  ASSERT_EQ(s.objects.size(), 1u);
  EXPECT_EQ(s.objects[0].kind, ObjectKind::Merge);
}

TEST(TokenConditional, ErrorsKeepTheirPositions) {
  // The re-parsed text is the file's with the other branch blanked, so an
  // error after it points at its own line and column.
  auto r = load("#if (1) union {\n#else merge {\n#end\n  sphere { 0, 1 }\n  sphere { x, 1 + }\n}");
  const Diagnostic e = error_of(r);
  EXPECT_EQ(e.where.line, 5);
  EXPECT_EQ(e.where.column, 19);
  auto u = load("#if (Undeclared) union { #else merge { #end sphere { 0, 1 } }");
  const Diagnostic eu = error_of(u);
  EXPECT_EQ(eu.where.line, 1);
  EXPECT_EQ(eu.where.column, 6);
  EXPECT_NE(eu.message.find("Undeclared"), std::string::npos);
  // A branch that opens a block inside a loop would need a new parse per pass.
  auto loop = load("#declare I = 0;\n#while (I < 2)\n  #if (I) union { #else merge { #end sphere { 0, 1 } }\n  #declare I = I + 1;\n#end");
  EXPECT_NE(error_of(loop).message.find("inside '#while'"), std::string::npos);
  // A missing brace is still a plain syntax error.
  auto open = load("#if (1) union { #else merge { #end sphere { 0, 1 }");
  EXPECT_NE(error_of(open).message.find("expected '}'"), std::string::npos);
}

}  // namespace
}  // namespace vermeer::lang::test
