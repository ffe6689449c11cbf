// Invariance, near-coincident surfaces and distance (issue 8): the same
// scene built at scale 1e-4, 1 and 1e4 and shifted by 1e5 and 1e6 renders
// the same image as at unit scale; a transparent box 1e-4 to 1e-6 above a
// floor and CSG boxes whose faces touch render as they do with a clear
// gap; thin tori and spheres seen from 1e3 to 1e7 units away, with the view
// angle narrowed to keep the framing, look as they do nearby. POV-Ray
// 3.7's figures for the same files are printed beside ours (never
// asserted) for docs/robustness.md.
#include "render_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <utility>

namespace vermeer::robustness {
namespace {

constexpr int kWidth = 160, kHeight = 120;

std::string number(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

/// Spheres, a torus, a box and a glass ball on a reflective checkered
/// floor, with shadows; everything (camera and light too) scaled by S and
/// then moved by T.
std::string placed_scene(double scale, double shift) {
  std::ostringstream s;
  s << "#declare S = " << number(scale) << ";\n#declare T = <" << number(shift) << ", " << number(shift / 2) << ", "
    << number(-shift) << ">;\n";
  s << R"(
camera { location <0, 2, -6> * S + T look_at <0, 0.6, 0> * S + T angle 45 }
light_source { <5, 8, -4> * S + T color rgb 1 }
background { rgb <0.2, 0.3, 0.5> }
union {
  plane { y, 0 pigment { checker rgb 1 rgb 0.4 scale 0.5 } finish { reflection 0.2 } }
  sphere { <0, 1, 0>, 1 pigment { rgb <1, 0.3, 0.2> } finish { phong 0.6 reflection 0.3 } }
  torus { 0.8, 0.15 translate <2, 0.15, 1> pigment { rgb <0.2, 0.5, 1> } }
  box { <-0.5, 0, -0.5>, <0.5, 1, 0.5> rotate y * 30 translate <-2, 0, 0.5> pigment { rgb <0.3, 0.9, 0.3> } }
  sphere { <0.9, 0.35, -1.6>, 0.35 pigment { rgbf <1, 1, 1, 0.9> } interior { ior 1.5 } }
  scale S translate T
}
)";
  return s.str();
}

struct Placement {
  const char* name;
  double scale, shift;
};

TEST(Invariance, ScaleAndShiftRenderTheSameImage) {
  const Rendered unit = render_scene(placed_scene(1, 0), kWidth, kHeight, "invariance-unit");
  ASSERT_TRUE(unit.ok) << unit.messages;
  const auto pov_unit = render_povray(placed_scene(1, 0), kWidth, kHeight, "invariance-unit");
  const Placement placements[] = {
      {"scale-1e-4", 1e-4, 0}, {"scale-1e4", 1e4, 0},          {"shift-1e5", 1, 1e5},
      {"shift-1e6", 1, 1e6},   {"scale-1e-4-shift-1e5", 1e-4, 1e5}, {"scale-1e4-shift-1e6", 1e4, 1e6},
  };
  for (const Placement& p : placements) {
    const std::string name = std::string("invariance-") + p.name;
    const std::string text = placed_scene(p.scale, p.shift);
    const Rendered r = render_scene(text, kWidth, kHeight, name);
    ASSERT_TRUE(r.ok) << p.name << "\n" << r.messages;
    const double ours = compare::psnr(unit.image, r.image);
    const auto pov = render_povray(text, kWidth, kHeight, name);
    const double theirs = pov && pov_unit ? compare::psnr(*pov_unit, *pov) : 0;
    write_side_by_side(name, r.image, pov);
    std::printf("[invariance] %s: PSNR against unit scale %.1f dB, %zu speckles (POV-Ray 3.7: %.1f dB, %zu speckles)\n",
                p.name, ours, speckles(r.image), theirs, pov ? speckles(*pov) : 0);
    EXPECT_GT(ours, 40.0) << p.name;
    EXPECT_EQ(r.non_finite_pixels, 0u);
  }
}

/// A glass box `gap` above a floor, seen from above at an angle, with a
/// light behind the camera (its shadow and the floor seen through it).
std::string box_over_floor(double gap) {
  return "#declare G = " + number(gap) + ";\n" + R"(
camera { location <0, 3, -4> look_at <0, 0, 0> angle 40 }
light_source { <2, 6, -5> color rgb 1 }
background { rgb 0 }
plane { y, 0 pigment { rgb <0.9, 0.8, 0.6> } }
box { <-1, G, -1>, <1, 0.5 + G, 1> pigment { rgbf <0.6, 0.8, 1, 0.8> } interior { ior 1.3 } }
)";
}

/// Two CSG boxes whose faces touch (or stand `gap` apart).
std::string touching_boxes(const char* csg, double gap) {
  return std::string("#declare G = ") + number(gap) + ";\n" + R"(
camera { location <1, 2.5, -4> look_at <0, 0.5, 0> angle 40 }
light_source { <3, 6, -5> color rgb 1 }
background { rgb 0 }
plane { y, 0 pigment { rgb 0.8 } }
)" + csg + R"( {
  box { <-1, 0, -1>, <0, 1, 1> pigment { rgb <1, 0.2, 0.2> } }
  box { <G, 0, -1>, <1 + G, 1, 1> pigment { rgb <0.2, 0.4, 1> } }
}
)";
}

/// A box with a square pocket cut into its front face, the cutter's front
/// face `overshoot` in front of the box's (0: the two coincide, POV-Ray's
/// classic "coincident surfaces" case).
std::string pocket(double overshoot) {
  std::ostringstream s;
  s.precision(17);
  s << "camera { location <1, 1.5, -4> look_at <0, 0, 0> angle 45 }\n"
    << "light_source { <-3, 5, -6> color rgb 1 }\nbackground { rgb 0.2 }\n"
    << "difference {\n  box { -1, 1 pigment { rgb <1, 0.8, 0.3> } }\n"
    << "  box { <-0.5, -0.5, " << -1 - overshoot << ">, <0.5, 0.5, 0> pigment { rgb <0.3, 0.6, 1> } }\n}\n";
  return s.str();
}

// Before the CSG walk classified crossings by points nudged past their
// error box (csg.cpp's nudged_point), the flush cut left the face closed
// (17.6 dB against the overshoot); POV-Ray opens it.
TEST(NearCoincidentSurfaces, ACsgCutFlushWithAFaceRendersAsWithAnOvershoot) {
  const Rendered clear = render_scene(pocket(1e-3), kWidth, kHeight, "coincident-pocket-overshoot");
  const Rendered flush = render_scene(pocket(0), kWidth, kHeight, "coincident-pocket-flush");
  ASSERT_TRUE(clear.ok && flush.ok) << clear.messages << flush.messages;
  const auto pov = render_povray(pocket(0), kWidth, kHeight, "coincident-pocket-flush");
  const auto pov_clear = render_povray(pocket(1e-3), kWidth, kHeight, "coincident-pocket-overshoot");
  write_side_by_side("coincident-pocket-flush", flush.image, pov);
  std::printf("[coincident] pocket cut flush with the face: PSNR against a 1e-3 overshoot %.1f dB, %zu speckles "
              "(POV-Ray 3.7: %.1f dB, %zu speckles)\n",
              compare::psnr(clear.image, flush.image), speckles(flush.image),
              pov && pov_clear ? compare::psnr(*pov_clear, *pov) : 0.0, pov ? speckles(*pov) : 0);
  EXPECT_GT(compare::psnr(clear.image, flush.image), 40.0);
  EXPECT_EQ(speckles(flush.image), 0u) << where_speckles(flush.image);
}

TEST(NearCoincidentSurfaces, RenderAsWithAClearGap) {
  const Rendered clear = render_scene(box_over_floor(1e-3), kWidth, kHeight, "coincident-box-gap-1e-3");
  ASSERT_TRUE(clear.ok) << clear.messages;
  const auto pov_clear = render_povray(box_over_floor(1e-3), kWidth, kHeight, "coincident-box-gap-1e-3");
  for (const auto& [gap, label] : {std::pair{1e-4, "1e-4"}, std::pair{1e-5, "1e-5"}, std::pair{1e-6, "1e-6"}}) {
    const std::string name = std::string("coincident-box-gap-") + label;
    const Rendered r = render_scene(box_over_floor(gap), kWidth, kHeight, name);
    ASSERT_TRUE(r.ok) << r.messages;
    const auto pov = render_povray(box_over_floor(gap), kWidth, kHeight, name);
    const double ours = compare::psnr(clear.image, r.image);
    write_side_by_side(name, r.image, pov);
    std::printf("[coincident] glass box %g above the floor: PSNR against a 1e-3 gap %.1f dB, %zu speckles "
                "(POV-Ray 3.7: %.1f dB, %zu speckles)\n",
                gap, ours, speckles(r.image), pov && pov_clear ? compare::psnr(*pov_clear, *pov) : 0.0,
                pov ? speckles(*pov) : 0);
    EXPECT_GT(ours, 35.0) << gap;
    EXPECT_EQ(speckles(r.image), 0u) << gap;
  }
  for (const char* csg : {"union", "merge"}) {
    const std::string name = std::string("coincident-") + csg;
    const Rendered gap = render_scene(touching_boxes(csg, 1e-3), kWidth, kHeight, name + "-gap");
    const Rendered touch = render_scene(touching_boxes(csg, 0), kWidth, kHeight, name + "-touching");
    ASSERT_TRUE(gap.ok && touch.ok) << gap.messages << touch.messages;
    const auto pov_gap = render_povray(touching_boxes(csg, 1e-3), kWidth, kHeight, name + "-gap");
    const auto pov_touch = render_povray(touching_boxes(csg, 0), kWidth, kHeight, name + "-touching");
    const double ours = compare::psnr(gap.image, touch.image);
    write_side_by_side(name + "-touching", touch.image, pov_touch);
    std::printf("[coincident] %s of touching boxes: PSNR against a 1e-3 gap %.1f dB, %zu speckles "
                "(POV-Ray 3.7: %.1f dB, %zu speckles)\n",
                csg, ours, speckles(touch.image), pov_gap && pov_touch ? compare::psnr(*pov_gap, *pov_touch) : 0.0,
                pov_touch ? speckles(*pov_touch) : 0);
    EXPECT_GT(ours, 35.0) << csg;
    EXPECT_EQ(speckles(touch.image), 0u) << csg << ": " << where_speckles(touch.image);
  }
}

/// Thin tori and small spheres seen from `distance`, the view angle
/// narrowed so they fill the frame as from 10 units; distance 0 is the
/// limit, an orthographic view from 10 units with the same framing.
std::string seen_from(double distance) {
  const double width = 2 * 10 * std::tan(30.0 * kPi / 180.0);  // of the view at the look_at point
  std::ostringstream s;
  s.precision(17);
  const Vec3 towards = glm::normalize(Vec3(0.3, 0.5, -1));
  if (distance > 0) {
    const Vec3 from = towards * distance;
    const double angle = 2 * std::atan(width / 2 / distance) * 180.0 / kPi;
    s << "camera { location <" << from.x << ", " << from.y << ", " << from.z << "> look_at <0, 0, 0> angle " << angle
      << " }\n";
  } else {
    const Vec3 from = towards * 10.0;
    s << "camera { orthographic location <" << from.x << ", " << from.y << ", " << from.z
      << "> look_at <0, 0, 0> right <" << width << ", 0, 0> up <0, " << width * kHeight / kWidth << ", 0> }\n";
  }
  s << R"(
light_source { <3, 5, -4> color rgb 1 }
background { rgb <0.1, 0.1, 0.2> }
torus { 2, 0.08 rotate x * 70 pigment { rgb <1, 0.8, 0.2> } finish { phong 0.5 } }
torus { 1.2, 0.05 rotate z * 60 pigment { rgb <0.2, 1, 0.4> } }
sphere { <0.5, 0.3, 0>, 0.2 pigment { rgb <1, 0.3, 0.3> } finish { phong 0.5 } }
sphere { <-0.8, -0.5, 0.2>, 0.06 pigment { rgb 1 } }
)";
  return s.str();
}

TEST(Distance, ThinToriAndSpheresLookTheSameFromFarAway) {
  // Nearby with the perspective taken out: the orthographic limit.
  const Rendered limit = render_scene(seen_from(0), kWidth, kHeight, "distance-limit");
  ASSERT_TRUE(limit.ok) << limit.messages;
  const auto pov_limit = render_povray(seen_from(0), kWidth, kHeight, "distance-limit");
  for (const auto& [distance, label] :
       {std::pair{1e3, "1e3"}, std::pair{1e4, "1e4"}, std::pair{1e5, "1e5"}, std::pair{1e6, "1e6"}, std::pair{1e7, "1e7"}}) {
    const std::string name = std::string("distance-") + label;
    const Rendered r = render_scene(seen_from(distance), kWidth, kHeight, name);
    ASSERT_TRUE(r.ok) << r.messages;
    const auto pov = render_povray(seen_from(distance), kWidth, kHeight, name);
    const double ours = compare::psnr(limit.image, r.image);
    write_side_by_side(name, r.image, pov);
    std::printf("[distance] %g: PSNR against the nearby orthographic view %.1f dB, %zu speckles (POV-Ray 3.7: %.1f dB, "
                "%zu speckles)\n",
                distance, ours, speckles(r.image), pov && pov_limit ? compare::psnr(*pov_limit, *pov) : 0.0,
                pov ? speckles(*pov) : 0);
    EXPECT_GT(ours, 40.0) << distance;
    EXPECT_EQ(speckles(r.image), 0u) << distance << ": " << where_speckles(r.image);
  }
}

}  // namespace
}  // namespace vermeer::robustness
