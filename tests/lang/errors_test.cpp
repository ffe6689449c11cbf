// Errors: exact messages, positions, the caret display, the include and
// macro stack, and the limits that keep any input from crashing or hanging.

#include "test_support.hpp"

#include <vermeer/sanitizers.hpp>

#include <filesystem>
#include <fstream>

namespace vermeer::lang::test {
namespace {

struct TempDir {
  std::filesystem::path path;
  TempDir() {
    path = std::filesystem::temp_directory_path() /
           ("vermeer_lang_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(path);
  }
  ~TempDir() { std::filesystem::remove_all(path); }
  std::filesystem::path write(const std::string& name, const std::string& text) const {
    std::ofstream(path / name) << text;
    return path / name;
  }
};

TEST(Errors, MissingFloatAfterKeywordWithCaret) {
  LoadResult r = load("sphere { 0, 1\n  finish { phong }\n}");
  const Diagnostic d = error_of(r);
  EXPECT_EQ(d.message, "expected a float after 'phong', found '}'");
  EXPECT_EQ(d.where.line, 2);
  EXPECT_EQ(d.where.column, 18);
  EXPECT_EQ(format(d),
            "scene.pov:2:18: error: expected a float after 'phong', found '}'\n"
            "      finish { phong }\n"
            "                     ^\n");
}

TEST(Errors, UnclosedBrace) {
  LoadResult r = load("\n\nsphere { <0,0,0>, 1\n  pigment { rgb 1 }\n");
  const Diagnostic d = error_of(r);
  EXPECT_EQ(d.message, "expected '}' to close 'sphere' opened at 3:1, found end of file");
  EXPECT_EQ(d.where.line, 5);
  EXPECT_EQ(d.where.column, 1);
}

TEST(Errors, UndeclaredIdentifier) {
  LoadResult r = load("sphere { 0, 1 pigment { Foo } }");
  const Diagnostic d = error_of(r);
  EXPECT_EQ(d.message, "undeclared identifier 'Foo'");
  EXPECT_EQ(d.where.line, 1);
  EXPECT_EQ(d.where.column, 25);
  EXPECT_EQ(format(d),
            "scene.pov:1:25: error: undeclared identifier 'Foo'\n"
            "    sphere { 0, 1 pigment { Foo } }\n"
            "                            ^\n");
}

TEST(Errors, UnknownKeywordInPluginBlock) {
  LoadResult r = load("sphere { 0, 1 depth 3 }");
  const Diagnostic d = error_of(r);
  EXPECT_EQ(d.message, "'sphere' does not accept 'depth'; it accepts no named parameters, and the object modifiers");
  EXPECT_EQ(d.where.column, 15);
  // A POV-Ray light keyword the point light plugin does not take is
  // reported as not rendered yet (spotlight's radius).
  r = load("#version 3.7; light_source { 0, 1 radius 3 }");
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0].message, "light 'radius' is not rendered yet; ignored (1 use)");
}

TEST(Errors, SyntaxErrorPointsWhereInputWentWrong) {
  LoadResult r = load("#declare A = 1 + ;");
  Diagnostic d = error_of(r);
  EXPECT_EQ(d.message, "expected an expression after the operator, found ';'");
  EXPECT_EQ(d.where.column, 18);
  r = load("#declare = 3;");
  d = error_of(r);
  EXPECT_EQ(d.message, "expected an identifier, found '='");
  EXPECT_EQ(d.where.column, 10);
  r = load("#if (1)\nsphere { 0, 1 }\n");
  EXPECT_EQ(error_of(r).message, "expected '#end', found end of file");
  r = load("#end");
  EXPECT_EQ(error_of(r).message, "unexpected '#end'");
  r = load("#declare S = \"open");
  EXPECT_EQ(error_of(r).message, "unterminated string, found end of file");
  r = load("/* never closed");
  EXPECT_EQ(error_of(r).message, "unterminated comment");
}

TEST(Errors, MissingIncludeFile) {
  LoadResult r = load("\n#include \"nothere.inc\"");
  const Diagnostic d = error_of(r);
  EXPECT_EQ(d.message, "cannot open include file 'nothere.inc'");
  EXPECT_EQ(d.where.line, 2);
  EXPECT_EQ(d.where.column, 10);
}

TEST(Errors, ErrorInsideIncludeHasTheStack) {
  TempDir dir;
  dir.write("bad.inc", "#declare X = 1;\n#declare Y = Nope;\n");
  const auto scene_file = dir.write("scene.pov", "// scene\n#include \"bad.inc\"\n");
  LoadResult r = load_scene(scene_file, options());
  const Diagnostic d = error_of(r);
  EXPECT_EQ(d.message, "undeclared identifier 'Nope'");
  EXPECT_EQ(d.where.line, 2);
  EXPECT_EQ(d.where.column, 14);
  EXPECT_NE(d.where.file.find("bad.inc"), std::string::npos);
  ASSERT_EQ(d.stack.size(), 1u);
  EXPECT_EQ(d.stack[0].what, "included from here");
  EXPECT_EQ(d.stack[0].where.file, scene_file.string());
  EXPECT_EQ(d.stack[0].where.line, 2);
  const std::string text = format(d);
  EXPECT_NE(text.find(scene_file.string() + ":2:1: note: included from here"), std::string::npos) << text;
}

TEST(Errors, SelfIncludingFile) {
  TempDir dir;
  const auto self = dir.write("self.inc", "#include \"self.inc\"\n");
  LoadResult r = load_scene(self, options());
  const Diagnostic d = error_of(r);
  EXPECT_EQ(d.message, "includes nested deeper than 64 levels (does 'self.inc' include itself?)");
  // The ten innermost and ten outermost includes, and how many between.
  ASSERT_EQ(d.stack.size(), 21u);
  EXPECT_EQ(d.stack[10].what, "... 44 more calls ...");
}

TEST(Errors, RunawayMacroRecursion) {
  LoadResult r = load("#macro M(A) M(A + 1) #end\nM(0)");
  const Diagnostic d = error_of(r);
  EXPECT_EQ(d.message, "macros nested deeper than 1000 calls (runaway recursion in 'M'?)");
  EXPECT_EQ(d.where.line, 1);
  EXPECT_EQ(d.where.column, 13);
  ASSERT_EQ(d.stack.size(), 21u);
  EXPECT_EQ(d.stack[10].what, "... 980 more calls ...");
  EXPECT_EQ(d.stack.back().what, "in macro 'M' called from here");
  EXPECT_EQ(d.stack.back().where.line, 2);
}

TEST(Errors, RaisedLimitsDoNotOverflowTheStack) {
  // 300,000 nested macro calls: an error at the default limit, and fine
  // once the limit is raised (the parser thread's stack grows with it).
  // Under AddressSanitizer a call needs 16 times the stack, so 3,000 calls
  // (still past the default) keep that build's stack within memory.
  const int calls = kAddressSanitizer ? 3000 : 300000;
  const std::string scene = "#macro R(N) #if (N > 0) R(N-1) #end #end\nR(" + std::to_string(calls) + ")";
  EXPECT_EQ(error_of(load(scene)).message, "macros nested deeper than 1000 calls (runaway recursion in 'R'?)");
  LoadOptions o = options();
  o.limits.macro_depth = calls + calls / 3;
  EXPECT_TRUE(load(scene, o).ok());
  o.limits.macro_depth = 100'000'000;
  EXPECT_NE(error_of(load(scene, o)).message.find("need more than 16 GiB of stack"), std::string::npos);
}

TEST(Errors, EndlessWhile) {
  LoadOptions o = options();
  o.limits.loop_iterations = 1000;
  LoadResult r = load("#declare I = 0;\n#while (1) #declare I = I + 1; #end", o);
  const Diagnostic d = error_of(r);
  EXPECT_EQ(d.message, "#while loop ran more than 1000 iterations");
  EXPECT_EQ(d.where.line, 2);
  EXPECT_EQ(d.where.column, 1);
}

TEST(Errors, HundredThousandNestedBracesAndParentheses) {
  const std::string unions = [] {
    std::string s;
    for (int i = 0; i < 100000; ++i) s += "union { ";
    return s;
  }();
  Diagnostic d = error_of(load(unions));
  EXPECT_EQ(d.message, "nesting deeper than 1000 levels (braces, parentheses, operators or directives)");
  d = error_of(load("#declare A = " + std::string(100000, '(') + "1" + std::string(100000, ')') + ";"));
  EXPECT_EQ(d.message, "nesting deeper than 1000 levels (braces, parentheses, operators or directives)");
  d = error_of(load(std::string(100000, '{')));
  EXPECT_EQ(d.message, "unexpected '{'");
  d = error_of(load("#declare A = " + std::string(100000, '-') + "1;"));
  EXPECT_NE(d.message.find("nesting deeper"), std::string::npos);
  std::string ifs;
  for (int i = 0; i < 100000; ++i) ifs += "#if (1) ";
  d = error_of(load(ifs));
  EXPECT_NE(d.message.find("nesting deeper"), std::string::npos);
  // Nesting within the limit works.
  std::string deep = "sphere { 0, " + std::string(500, '(') + "1" + std::string(500, ')') + " }";
  EXPECT_TRUE(load(deep).ok());
}

TEST(Errors, LongFlatExpressionsDoNotRecurse) {
  std::string sum = "1";
  for (int i = 0; i < 100000; ++i) sum += "+1";
  EXPECT_DOUBLE_EQ(eval_float(sum), 100001.0);
}

TEST(Errors, BinaryGarbage) {
  std::string garbage;
  unsigned state = 12345;
  for (int i = 0; i < 4096; ++i) {
    state = state * 1103515245u + 12345u;
    garbage += static_cast<char>((state >> 16) & 0xff);
  }
  LoadResult r = load(garbage);
  EXPECT_FALSE(r.ok());
  EXPECT_FALSE(r.diagnostics.empty());
  r = load(std::string("\x00\x01\x02\xff", 4));
  const Diagnostic d = error_of(r);
  EXPECT_EQ(d.message, "unexpected byte 0x00");
  EXPECT_EQ(d.where.line, 1);
  EXPECT_EQ(d.where.column, 1);
}

TEST(Errors, TooManyPositionalValues) {
  LoadResult r = load("sphere { 0, 1, 2 }");
  EXPECT_EQ(error_of(r).message, "too many values in 'sphere': it takes 2 (center, radius)");
}

TEST(Errors, WrongTypeForPositional) {
  LoadResult r = load("sphere { \"a\", 1 }");
  EXPECT_EQ(error_of(r).message, "expected a vector for 'center' of 'sphere', found a string");
}

}  // namespace
}  // namespace vermeer::lang::test
