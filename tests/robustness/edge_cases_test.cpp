// Grazing rays, refraction and degenerate input (issue 8).
//  - Grazing and tangent rays on spheres, tori, planes and meshes: no
//    speckles (isolated pixels unlike all eight neighbours).
//  - Refraction: total internal reflection exactly when Snell's law has no
//    solution; a closed glass scene (nested and touching dielectrics)
//    never gains energy.
//  - Degenerate input (zero-area triangles, zero radius, zero scale, NaN in
//    a scene value): a warning or an error, never a crash or a NaN pixel;
//    a sample that comes out NaN or infinite is counted, never filmed.
#include "render_support.hpp"

#include "reflectance.hpp"

#include <vermeer/float_error.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

namespace vermeer::robustness {
namespace {

constexpr int kWidth = 160, kHeight = 120;

// Light from the side, so every object's terminator runs through the view
// and the light grazes the floor; the camera looks along the floor so it
// meets it at grazing angles; a torus is seen edge on; the smooth mesh
// sphere's terminator crosses its facets (where shadow rays from
// interpolated normals can start inside the flat facets).
const char* kGrazing = R"(
camera { location <0, 0.3, -6> look_at <0, 0.3, 0> angle 50 }
light_source { <-60, -0.9, -40> color rgb 1 }
background { rgb <0.1, 0.2, 0.4> }
plane { y, -1 pigment { rgb <0.8, 0.7, 0.5> } }
sphere { <-1.8, 0, 0>, 0.8 pigment { rgb 1 } finish { phong 0.5 } }
torus { 0.7, 0.2 rotate x * 89.9 translate <0, 0.2, 0> pigment { rgb <0.4, 1, 0.4> } }
torus { 0.7, 0.2 translate <0, -0.8, 0> pigment { rgb <1, 0.4, 0.4> } }
#declare Sub = 24;
mesh2 {
  vertex_vectors { (Sub + 1) * (Sub + 1),
    #for (J, 0, Sub) #for (I, 0, Sub)
      <sin(pi * J / Sub) * cos(2 * pi * I / Sub), cos(pi * J / Sub), sin(pi * J / Sub) * sin(2 * pi * I / Sub)> * 0.8,
    #end #end }
  normal_vectors { (Sub + 1) * (Sub + 1),
    #for (J, 0, Sub) #for (I, 0, Sub)
      <sin(pi * J / Sub) * cos(2 * pi * I / Sub), cos(pi * J / Sub), sin(pi * J / Sub) * sin(2 * pi * I / Sub)>,
    #end #end }
  face_indices { Sub * Sub * 2,
    #for (J, 0, Sub - 1) #for (I, 0, Sub - 1)
      #local A = J * (Sub + 1) + I;
      <A, A + 1, A + Sub + 2>, <A, A + Sub + 2, A + Sub + 1>,
    #end #end }
  translate <1.8, 0, 0> pigment { rgb <1, 1, 0.6> } finish { phong 0.5 }
}
)";

TEST(GrazingRays, NoSpecklesOnSpheresToriPlanesAndMeshes) {
  const Rendered r = render_scene(kGrazing, kWidth, kHeight, "grazing");
  ASSERT_TRUE(r.ok) << r.messages;
  const auto pov = render_povray(kGrazing, kWidth, kHeight, "grazing");
  write_side_by_side("grazing", r.image, pov);
  std::printf("[grazing] %zu speckles (POV-Ray 3.7: %s)\n", speckles(r.image),
              pov ? std::to_string(speckles(*pov)).c_str() : "not run");
  EXPECT_EQ(speckles(r.image), 0u) << where_speckles(r.image);
  EXPECT_EQ(r.non_finite_pixels, 0u);
}

TEST(GrazingRays, TheSpeckleCounterFindsAnIsolatedPixel) {
  const Rendered r = render_scene(kGrazing, kWidth, kHeight);
  ASSERT_TRUE(r.ok);
  compare::RgbImage image = r.image;
  // A pixel of the even floor flipped to its opposite.
  for (int c = 0; c < 3; ++c) image.at(80, 115, c) = image.at(80, 115, c) > 0.5f ? 0.0f : 1.0f;
  EXPECT_EQ(speckles(image), speckles(r.image) + 1);
}

// Snell's law n1 sin(a) = n2 sin(b) has no solution exactly when
// (n1/n2)^2 (1 - cos^2 a) > 1. The renderer's refract() decides it in
// double; the exact sign, from the same double inputs, is computed in
// __float128 (the products of doubles are exact there). They may differ
// only within the rounding of the double evaluation.
TEST(Refraction, TotalInternalReflectionExactlyWhenSnellHasNoSolution) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  int tir = 0, differ = 0, checked = 0;
  for (int i = 0; i < 200000; ++i) {
    const double ior = i % 2 ? 1.0 / (1 + 1.5 * (u(rng) + 1)) : 1 + 1.5 * (u(rng) + 1);
    const Vec3 normal{0, 0, 1};
    // Half of the directions within a hair of the critical angle.
    double c;
    if (i % 4 < 2 && ior > 1) {
      const double critical = std::sqrt(1 - 1 / (ior * ior));
      c = critical * (1 + 1e-15 * u(rng) * 100);
    } else {
      c = std::abs(u(rng));
    }
    const Vec3 dir = glm::normalize(Vec3(std::sqrt(std::max(0.0, 1 - c * c)), 0, -c));
    Vec3 out{0};
    const bool refracted = refract(dir, normal, ior, out);
    using Q = __float128;
    const Q n = static_cast<Q>(dir.x) * normal.x + static_cast<Q>(dir.y) * normal.y + static_cast<Q>(dir.z) * normal.z;
    const Q eta = ior;
    const Q exact = 1 + eta * eta * (n * n - 1);
    const double bound = gamma_bound(6) * (1 + ior * ior);
    ++checked;
    if (!refracted) ++tir;
    if (refracted != (exact >= 0)) {
      ++differ;
      EXPECT_LE(std::abs(static_cast<double>(exact)), bound) << "ior " << ior << " cos " << static_cast<double>(n);
    }
    if (refracted) {
      // Snell's law holds: eta sin(a) = sin(b), and the ray goes through.
      const double sin_a = std::sqrt(std::max(0.0, 1 - dir.z * dir.z));
      const Vec3 o = glm::normalize(out);
      EXPECT_NEAR(ior * sin_a, std::sqrt(std::max(0.0, 1 - o.z * o.z)), 1e-6);
      EXPECT_LE(o.z, 0.0);
    }
  }
  std::printf("[refraction] %d directions, %d totally reflected, %d decided differently within rounding\n", checked,
              tir, differ);
  EXPECT_GT(tir, checked / 10);
}

// Glass only (no ambient, no diffuse, Fresnel reflection with
// conserve_energy) in front of a glowing checkered wall (ambient 1, at most
// 1) and a white background: what reaches the camera is that light split
// between reflection and transmission, so no pixel may exceed 1. Nested (a
// sphere of another ior inside) and touching (two balls meeting)
// dielectrics included.
const char* kGlass = R"(
#declare Clear = texture { pigment { rgbf <1, 1, 1, 1> } finish { ambient 0 diffuse 0 reflection { 0, 1 fresnel on } conserve_energy } }
global_settings { max_trace_level 20 }
camera { location <0, 0, -6> look_at <0, 0, 0> angle 50 }
background { rgb 1 }
plane { z, 4 pigment { checker rgb 1 rgb 0.1 scale 0.5 } finish { ambient 1 diffuse 0 } }
sphere { <-1.5, 0, 0>, 1 texture { Clear } interior { ior 1.5 } }
sphere { <-1.5, 0, 0>, 0.5 texture { Clear } interior { ior 1.33 } }
sphere { <0.7, 0.5, 0>, 0.7 texture { Clear } interior { ior 1.5 } }
sphere { <1.9, 0.5, 0>, 0.5 texture { Clear } interior { ior 1.33 } }
box { <0, -1.5, -0.5>, <2.5, -0.2, 0.5> rotate y * 20 texture { Clear } interior { ior 1.5 } }
)";

double brightest(const Film& film) {
  double b = 0;
  for (int y = 0; y < film.height(); ++y)
    for (int x = 0; x < film.width(); ++x) {
      const Rgb c = film.mean(x, y);
      b = std::max({b, c.x, c.y, c.z});
    }
  return b;
}

TEST(Refraction, ClosedGlassSceneNeverGainsEnergy) {
  const Rendered r = render_scene(kGlass, kWidth, kHeight, "glass-energy");
  ASSERT_TRUE(r.ok) << r.messages;
  write_side_by_side("glass-energy", r.image, render_povray(kGlass, kWidth, kHeight, "glass-energy"));
  const double brightest = robustness::brightest(r.film);
  std::printf("[refraction] brightest pixel behind glass: %.17g (background 1)\n", brightest);
  EXPECT_LE(brightest, 1.0 + 1e-12);
  EXPECT_EQ(r.non_finite_pixels, 0u);
  EXPECT_EQ(r.stats.rays.non_finite, 0u);
  EXPECT_GT(r.stats.rays.refraction, 0u);
  EXPECT_GT(r.stats.rays.reflection, 0u);
}

TEST(Refraction, TheEnergyCheckCatchesGlassThatAddsItsReflection) {
  // POV-Ray's own default: reflection added on top of full transmission
  // (no conserve_energy) - a scene that does gain energy.
  std::string text = kGlass;
  const std::string from = "reflection { 0, 1 fresnel on } conserve_energy";
  text.replace(text.find(from), from.size(), "reflection 0.3");
  const Rendered r = render_scene(text, kWidth, kHeight);
  ASSERT_TRUE(r.ok) << r.messages;
  EXPECT_GT(brightest(r.film), 1.1);
}

// A sample that comes out NaN (here from a NaN pigment put into the scene
// description directly; the language refuses to make one) is counted in the
// statistics and never reaches the film.
TEST(NonFiniteSamples, AreCountedAndNeverFilmed) {
  description::Scene s;
  s.camera = test::camera({0, 0, -5}, {0, 0, 0});
  s.lights.push_back(test::point_light({2, 3, -4}, test::rgb(1, 1, 1)));
  s.objects.push_back(test::sphere({0, 0, 0}, 1, test::rgb(1, std::nan(""), 1)));
  s.objects.push_back(test::sphere({1.5, 0, 0}, 0.5, test::rgb(1, 1, std::numeric_limits<double>::infinity())));
  RenderOptions o;
  o.width = 33;
  o.height = 33;
  auto scene = build_scene(s, test::plugins(), o);
  RenderStatistics stats;
  const Film film = scene->render(o, stats);
  std::size_t unfilmed = 0;
  for (int y = 0; y < film.height(); ++y)
    for (int x = 0; x < film.width(); ++x) {
      const Rgb c = film.mean(x, y);
      EXPECT_TRUE(std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z)) << x << ", " << y;
      if (film.sample_count(x, y) == 0) ++unfilmed;
    }
  std::printf("[non-finite] %llu samples dropped and counted, %zu pixels without a sample\n",
              static_cast<unsigned long long>(stats.rays.non_finite), unfilmed);
  EXPECT_GT(stats.rays.non_finite, 100u);
  EXPECT_EQ(stats.rays.non_finite, unfilmed);
  EXPECT_EQ(stats.rays.samples + stats.rays.non_finite, static_cast<uint64_t>(o.width * o.height));
}

struct Degenerate {
  const char* name;
  const char* object;
};

const Degenerate kDegenerate[] = {
    {"zero-area triangle", "triangle { <0, 0, 0>, <1, 1, 0>, <2, 2, 0> pigment { rgb 1 } }"},
    {"zero-area triangle at one point", "triangle { <1, 1, 1>, <1, 1, 1>, <1, 1, 1> pigment { rgb 1 } }"},
    {"mesh2 with a zero-area face",
     "mesh2 { vertex_vectors { 4, <0,0,0>, <1,0,0>, <2,0,0>, <0,1,0> } face_indices { 2, <0,1,2>, <0,1,3> } "
     "pigment { rgb 1 } }"},
    {"zero radius sphere", "sphere { <0, 0, 0>, 0 pigment { rgb 1 } }"},
    {"zero radius torus", "torus { 0, 0 pigment { rgb 1 } }"},
    {"zero radius disc", "disc { <0, 0, 0>, z, 0 pigment { rgb 1 } }"},
    {"zero-volume box", "box { <1, 1, 1>, <1, 1, 1> pigment { rgb 1 } }"},
    {"cone with coincident end points", "cone { <0, 0, 0>, 1, <0, 0, 0>, 0.5 pigment { rgb 1 } }"},
    {"cylinder with coincident end points", "cylinder { <0, 1, 0>, <0, 1, 0>, 1 pigment { rgb 1 } }"},
    {"zero scale", "sphere { <0, 0, 0>, 1 scale 0 pigment { rgb 1 } }"},
    {"zero scale on one axis", "box { -1, 1 scale <1, 0, 1> pigment { rgb 1 } }"},
    {"NaN radius", "sphere { <0, 0, 0>, sqrt(-1) pigment { rgb 1 } }"},
    {"NaN centre", "sphere { <0, 0/0, 0>, 1 pigment { rgb 1 } }"},
    {"NaN colour", "sphere { <0, 0, 0>, 1 pigment { rgb <1, 0/0, 1> } }"},
    {"NaN transform", "sphere { <0, 0, 0>, 1 translate <0/0, 0, 0> pigment { rgb 1 } }"},
    {"infinite light", "sphere { <0, 0, 0>, 1 pigment { rgb 1 } } light_source { <0, 0, -10> color rgb 1/0 }"},
};

TEST(DegenerateInput, WarnsOrFailsAndNeverWritesANaNPixel) {
  for (const Degenerate& d : kDegenerate) {
    const std::string text = std::string("camera { location <0, 0, -5> look_at 0 }\n"
                                         "light_source { <2, 3, -4> color rgb 1 }\n") +
                             d.object + "\n";
    const Rendered r = render_scene(text, 32, 24);
    const bool said_something = r.messages.find("warning") != std::string::npos ||
                                r.messages.find("error") != std::string::npos;
    std::printf("[degenerate] %s: %s%s", d.name, r.ok ? "rendered" : "refused", r.messages.empty() ? "\n" : ": ");
    if (!r.messages.empty()) std::printf("%s", r.messages.c_str());
    EXPECT_TRUE(said_something) << d.name;
    if (r.ok) {
      EXPECT_EQ(r.non_finite_pixels, 0u) << d.name;
    }
  }
}

}  // namespace
}  // namespace vermeer::robustness
