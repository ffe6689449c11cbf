// Glossy syntax (a Vermeer extension): `reflection { C blur B samples N }`
// and `interior { ior I blur B samples N }`.
#include "test_support.hpp"

namespace vermeer::lang::test {
namespace {

TEST(GlossyScene, ReflectionAndInteriorBlur) {
  auto s = scene("sphere { 0, 1 finish { reflection { 0.6 blur 0.1 samples 16 } } "
                 "interior { ior 1.5 blur 0.05 samples 4 } }");
  ASSERT_EQ(s.objects.size(), 1u);
  const auto& f = s.objects[0].texture->finish;
  EXPECT_EQ(f.reflection_min, Rgb(0.6));
  EXPECT_EQ(f.reflection_blur, 0.1);
  EXPECT_EQ(f.reflection_samples, 16);
  EXPECT_EQ(s.objects[0].interior.ior, 1.5);
  EXPECT_EQ(s.objects[0].interior.blur, 0.05);
  EXPECT_EQ(s.objects[0].interior.blur_samples, 4);
}

TEST(GlossyScene, BlurZeroIsTheMirrorAndANewReflectionClearsTheBlur) {
  auto s = scene("#declare F = finish { reflection { 0.6 blur 0.2 } }\n"
                 "sphere { 0, 1 finish { reflection { 0.6 blur 0 } } }\n"
                 "sphere { 0, 1 finish { reflection 0.6 } }\n"
                 "sphere { 0, 1 finish { F reflection { 0.3 } } }");
  ASSERT_EQ(s.objects.size(), 3u);
  EXPECT_EQ(s.objects[0].texture->finish.reflection_blur, 0.0);
  EXPECT_EQ(s.objects[1].texture->finish.reflection_blur, 0.0);
  EXPECT_EQ(s.objects[0].texture->finish.reflection_samples, 8) << "the default";
  EXPECT_EQ(s.objects[2].texture->finish.reflection_blur, 0.0);
  EXPECT_EQ(s.objects[2].texture->finish.reflection_min, Rgb(0.3));
}

TEST(GlossyScene, BadBlurAndSamplesAreErrorsAtTheValue) {
  struct Case {
    const char* text;
    const char* message;
    int column;
  };
  const Case cases[] = {
      {"sphere { 0, 1 finish { reflection { 0.6 blur 1.5 } } }", "'blur' must be between 0", 46},
      {"sphere { 0, 1 finish { reflection { 0.6 blur -0.1 } } }", "'blur' must be between 0", 46},
      {"sphere { 0, 1 finish { reflection { 0.6 samples 0 } } }", "'samples' must be a whole number from 1 to 1024", 49},
      {"sphere { 0, 1 finish { reflection { 0.6 samples 2.5 } } }", "'samples' must be a whole number", 49},
      {"sphere { 0, 1 finish { reflection { blur 0.1 } } }", "'reflection' needs a colour before 'blur'", 37},
      {"sphere { 0, 1 interior { ior 1.5 blur 2 } }", "'blur' must be between 0", 39},
  };
  for (const Case& c : cases) {
    const LoadResult r = load(c.text);
    ASSERT_FALSE(r.ok()) << c.text;
    const std::string all = all_diagnostics(r);
    EXPECT_NE(all.find(c.message), std::string::npos) << c.text << "\n" << all;
    EXPECT_EQ(r.diagnostics[0].where.column, c.column) << c.text << "\n" << all;
  }
}

}  // namespace
}  // namespace vermeer::lang::test
