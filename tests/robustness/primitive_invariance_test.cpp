// Scale and shift invariance of the iterative primitives (issue 8's
// spirit for the geometry of issue 5): each scene, camera and light
// included, built at scale 1e-4 and 1e4 and moved by 1e5 renders the image
// it renders at unit scale, shadows and self-shadowing included (spawned
// rays leave from outside each hit's error box at every scale).
#include "render_support.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <sstream>

namespace vermeer::robustness {
namespace {

constexpr int kWidth = 160, kHeight = 120;

std::string number(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

/// `objects` (POV-Ray text in unit coordinates) over a floor, everything
/// scaled by S and moved by T.
std::string placed(const std::string& objects, double scale, double shift) {
  std::ostringstream s;
  s << "#declare S = " << number(scale) << ";\n#declare T = <" << number(shift) << ", " << number(shift / 2) << ", "
    << number(-shift) << ">;\n";
  s << "camera { location <0, 2.5, -6> * S + T look_at <0, 0.3, 0> * S + T angle 50 }\n"
       "light_source { <-4, 8, -5> * S + T color rgb 1 }\n"
       "background { rgb <0.2, 0.3, 0.5> }\n"
       "union {\n  plane { y, -1.2 pigment { checker rgb 1 rgb 0.5 } }\n"
    << objects << "\n  scale S translate T\n}\n";
  return s.str();
}

void expect_invariant(const char* name, const std::string& objects) {
  const Rendered unit = render_scene(placed(objects, 1, 0), kWidth, kHeight, std::string(name) + "-unit");
  ASSERT_TRUE(unit.ok) << unit.messages;
  struct Placement {
    const char* name;
    double scale, shift;
  };
  const Placement placements[] = {{"scale-1e-4", 1e-4, 0}, {"scale-1e4", 1e4, 0}, {"shift-1e5", 1, 1e5}};
  for (const Placement& p : placements) {
    const std::string label = std::string(name) + "-" + p.name;
    const Rendered r = render_scene(placed(objects, p.scale, p.shift), kWidth, kHeight, label);
    ASSERT_TRUE(r.ok) << label << "\n" << r.messages;
    const double psnr = compare::psnr(unit.image, r.image);
    std::printf("[invariance] %s: PSNR against unit scale %.1f dB\n", label.c_str(), psnr);
    EXPECT_GT(psnr, 38.0) << label;
    EXPECT_EQ(r.non_finite_pixels, 0u) << label;
  }
}

TEST(PrimitiveInvariance, JuliaFractalsRenderTheSameAtEveryScale) {
  expect_invariant("julia", R"(
  julia_fractal { <-0.083, 0.0, -0.83, -0.025> max_iteration 8 precision 50
    pigment { rgb <1, 0.6, 0.2> } finish { phong 0.6 } rotate y * 40 translate <-1.6, 0, 0> }
  julia_fractal { <-0.745, 0, 0.113, 0.05> hypercomplex max_iteration 9
    pigment { rgb <0.9, 0.5, 0.6> } rotate <135, -30, 0> translate <1.6, 0.2, 0.5> })");
}

TEST(PrimitiveInvariance, HeightFieldsRenderTheSameAtEveryScale) {
  // Natively (Embree's triangles refined in double) and walked (clipped).
  expect_invariant("height-field", R"(
  height_field { png "plasma3.png" smooth pigment { rgb <1, 0.7, 0.4> }
    translate <-0.5, -1.2, -0.5> scale <3, 1, 3> translate <-1.6, 0, 0.5> }
  height_field { png "plasma3.png" clipped_by { sphere { <0.5, 0, 0.5>, 0.45 } }
    pigment { rgb <0.4, 0.9, 0.5> } translate <-0.5, -1.2, -0.5> scale <3, 1.5, 3> translate <1.6, 0, 0.5> })");
}

TEST(PrimitiveInvariance, SphereSweepsRenderTheSameAtEveryScale) {
  expect_invariant("sphere-sweep", R"(
  sphere_sweep { linear_spline 4, <-3, -1, 0>, 0.3, <-2, 0.5, 0>, 0.5, <-1, -0.5, 0.5>, 0.2, <-1.5, 0, 2>, 0.4
    pigment { rgb <1, 0.6, 0.2> } finish { phong 0.6 } }
  sphere_sweep { cubic_spline 5, <0, -1, 0>, 0.2, <0.5, 0, -0.5>, 0.3, <1.2, 1, 0>, 0.45, <2, 0, 0.5>, 0.2,
    <2.5, 0.5, 1.5>, 0.35 pigment { rgb <0.3, 0.8, 0.4> } finish { phong 0.6 } })");
}

TEST(PrimitiveInvariance, OvoidsRenderTheSameAtEveryScale) {
  expect_invariant("ovus", R"(
  ovus { 1, 0.6 pigment { rgb <1, 0.6, 0.2> } finish { phong 0.6 } translate <-1.6, -0.2, 0> }
  ovus { 0.6, 1.1 pigment { rgb <0.3, 0.8, 0.4> } finish { phong 0.6 } rotate z * 30 translate <1.4, -0.5, 0.5> })");
}

}  // namespace
}  // namespace vermeer
