// Motion blur syntax (a Vermeer extension): an object's `motion { ... }`
// and the camera's `shutter <open, close>` into the scene description.
#include "test_support.hpp"
#include "transforms.hpp"

namespace vermeer::lang::test {
namespace {

using Kind = description::MotionStep::Kind;

TEST(MotionScene, StepsInOrderWithTheTransformsAfterIt) {
  auto s = scene("sphere { 0, 1 translate <1, 0, 0> motion { translate <0, 2, 0> rotate <0, 90, 0> scale 2 } "
                 "rotate <0, 0, 45> }");
  ASSERT_EQ(s.objects.size(), 1u);
  const description::Motion& m = s.objects[0].motion;
  ASSERT_TRUE(m.moves());
  ASSERT_EQ(m.steps.size(), 3u);
  EXPECT_EQ(m.steps[0].kind, Kind::Translate);
  EXPECT_EQ(m.steps[0].amount, Vec3(0, 2, 0));
  EXPECT_EQ(m.steps[1].kind, Kind::Rotate);
  EXPECT_EQ(m.steps[1].amount, Vec3(0, 90, 0));
  EXPECT_EQ(m.steps[2].kind, Kind::Scale);
  EXPECT_EQ(m.steps[2].amount, Vec3(2, 2, 2));
  EXPECT_EQ(m.where.line, 1);
  EXPECT_EQ(m.where.column, 35);
  // Only the rotate written after the motion is in `after`; the object's
  // transform has both.
  const Mat4 after = rotate_matrix({0, 0, 45});
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) {
      EXPECT_NEAR(m.after[c][r], after[c][r], 1e-15);
      EXPECT_NEAR(s.objects[0].transform[c][r], (after * translate_matrix({1, 0, 0}))[c][r], 1e-15);
    }
}

TEST(MotionScene, AStaticObjectHasNoMotionAndACopyKeepsIt) {
  auto s = scene("#declare Ball = sphere { 0, 1 motion { translate x } }\n"
                 "sphere { 0, 1 translate y }\n"
                 "object { Ball translate z }");
  ASSERT_EQ(s.objects.size(), 2u);
  EXPECT_FALSE(s.objects[0].motion.moves());
  ASSERT_TRUE(s.objects[1].motion.moves());
  EXPECT_EQ(s.objects[1].motion.after[3], Vec4(0, 0, 1, 1)) << "the copy's translate comes after the motion";
}

TEST(MotionScene, Shutter) {
  auto d = scene("camera { location -5*z look_at 0 }");
  EXPECT_EQ(d.camera.shutter_open, 0.0);
  EXPECT_EQ(d.camera.shutter_close, 1.0);
  auto s = scene("camera { location -5*z shutter <0.25, 0.75> look_at 0 }");
  EXPECT_EQ(s.camera.shutter_open, 0.25);
  EXPECT_EQ(s.camera.shutter_close, 0.75);
  EXPECT_EQ(s.camera.shutter_where.column, 24);
}

TEST(MotionScene, BadMotionAndShutterAreErrorsAtTheirPlace) {
  struct Case {
    const char* text;
    const char* message;
    int column;
  };
  const Case cases[] = {
      {"sphere { 0, 1 motion { pigment { rgb 1 } } }", "'motion' takes translate, rotate and scale, found 'pigment'", 24},
      {"sphere { 0, 1 motion { } }", "'motion' needs at least one translate, rotate or scale", 15},
      {"sphere { 0, 1 motion { scale <1, 0, 1> } }", "a motion's scale factors must be above 0", 30},
      {"sphere { 0, 1 motion { translate x } motion { translate y } }", "an object has one 'motion'", 38},
      {"camera { shutter <0.8, 0.2> }", "'shutter' needs 0 <= open <= close <= 1", 18},
      {"camera { shutter <0, 2> }", "'shutter' needs 0 <= open <= close <= 1", 18},
      {"camera { shutter 0.5 }", "expected <open, close> after 'shutter'", 18},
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
