// Grammar pieces: numbers, strings, comments, precedence, and the grammar's
// own soundness.

#include "parser.hpp"
#include "test_support.hpp"

namespace vermeer::lang::test {
namespace {

TEST(Grammar, AnalyzeFindsNoProblems) { EXPECT_EQ(analyze_grammar(), 0u); }

TEST(Grammar, NumbersInEveryForm) {
  EXPECT_DOUBLE_EQ(eval_float("1"), 1.0);
  EXPECT_DOUBLE_EQ(eval_float(".5"), 0.5);
  EXPECT_DOUBLE_EQ(eval_float("2."), 2.0);
  EXPECT_DOUBLE_EQ(eval_float("1e-3"), 1e-3);
  EXPECT_DOUBLE_EQ(eval_float("1.5E+2"), 150.0);
  EXPECT_DOUBLE_EQ(eval_float("0.25"), 0.25);
}

TEST(Grammar, StringsWithEscapes) {
  Console c;
  scene(R"(#debug "a\"b\\c\n" #debug concat("x", "y"))", options(&c));
  EXPECT_EQ(c.text, "a\"b\\c\nxy");
}

TEST(Grammar, CommentsAreWhitespaceAndBlockCommentsNest) {
  EXPECT_DOUBLE_EQ(eval_float("/* a /* nested */ still comment */ 3 // tail\n"), 3.0);
  EXPECT_DOUBLE_EQ(eval_float("1 + // comment\n 2"), 3.0);
}

TEST(Grammar, AHashWithoutADirectiveIsPassedOver) {
  // POV-Ray's Parse_Directive passes over it (image_size.pov).
  auto s = scene("camera { location <0, 2, -10> look_at <0, 2, 0>#\n }\nsphere { 0, 1 # }");
  EXPECT_EQ(s.objects.size(), 1u);
  EXPECT_FALSE(load("sphere { 0, 1 #nonsense }").ok());
}

TEST(Grammar, Precedence) {
  EXPECT_DOUBLE_EQ(eval_float("1 + 2 * 3"), 7.0);
  EXPECT_DOUBLE_EQ(eval_float("(1 + 2) * 3"), 9.0);
  EXPECT_DOUBLE_EQ(eval_float("10 - 4 - 3"), 3.0);  // left to right
  EXPECT_DOUBLE_EQ(eval_float("12 / 3 / 2"), 2.0);
  EXPECT_DOUBLE_EQ(eval_float("-2 * -3"), 6.0);
  EXPECT_DOUBLE_EQ(eval_float("1 + 2 < 4"), 1.0);
  EXPECT_DOUBLE_EQ(eval_float("1 < 2 & 3 < 2"), 0.0);
  EXPECT_DOUBLE_EQ(eval_float("1 < 2 | 3 < 2"), 1.0);
  EXPECT_DOUBLE_EQ(eval_float("0 | 0 & 1 ? 5 : 6"), 6.0);
  EXPECT_DOUBLE_EQ(eval_float("1 ? 2 : 0 ? 3 : 4"), 2.0);
  EXPECT_DOUBLE_EQ(eval_float("!0 + !5"), 1.0);
  EXPECT_DOUBLE_EQ(eval_float("2 = 2"), 1.0);
  EXPECT_DOUBLE_EQ(eval_float("2 != 2"), 0.0);
  EXPECT_DOUBLE_EQ(eval_float("3 >= 3"), 1.0);
  EXPECT_DOUBLE_EQ(eval_float("(3 > 4)"), 0.0);
}

TEST(Grammar, VectorsCloseOnGreaterThan) {
  EXPECT_EQ(eval_vector("<1, 2, 3> + <1, 1, 1>"), Vec3(2, 3, 4));
  EXPECT_EQ(eval_vector("<1, (2 > 1), 3>"), Vec3(1, 1, 3));
  EXPECT_EQ(eval_vector("<1, (2 < 3), 0>"), Vec3(1, 1, 0));
  EXPECT_DOUBLE_EQ(eval_float("1 < 2"), 1.0);  // `< 2` is not a vector: a comparison
}

TEST(Grammar, CommasBetweenItemsAreOptional) {
  auto s = scene("box { <0,0,0> <1,2,3> }");
  ASSERT_EQ(s.objects.size(), 1u);
  EXPECT_EQ(std::get<Vec3>(find(s.objects[0].shape, "corner2")->value), Vec3(1, 2, 3));
}

TEST(Grammar, EmptyFileIsAnEmptyScene) {
  LoadResult r = load("");
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(r.scene->objects.empty());
  EXPECT_TRUE(r.scene->lights.empty());
  EXPECT_EQ(r.scene->camera.projection.keyword, "perspective");
  r = load("  // only a comment\n /* and another */ ");
  EXPECT_TRUE(r.ok());
}

}  // namespace
}  // namespace vermeer::lang::test
