// The realistic camera (Kolb, Mitchell and Hanrahan 1995): the lens
// system's tracer on the double Gauss of examples/scenes/lenses, and the
// plugin's rays - along the axis at the centre, converging on the plane in
// focus, upright, vignetted only off the axis.
#include "kernel_test_support.hpp"

#include "lens_system.hpp"

#include <vermeer/kernel/error.hpp>

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

namespace vermeer {
namespace {

using test::call;
using test::param;
using test::plugins;

const std::string kLens = std::string(VERMEER_SOURCE_DIR) + "/examples/scenes/lenses/dgauss50.lens";

Parameter file_param(const std::string& path) {
  Parameter p = param("lens_file", path);
  return p;
}

TEST(LensSystem, TheDoubleGaussHasAFiftyMillimetreFocalLength) {
  const lens::LensSystem lens = lens::LensSystem::read(kLens);
  ASSERT_EQ(lens.surfaces.size(), 11u);
  EXPECT_NEAR(lens.surfaces[5].vertex, 3.76 + 0.12 + 4.025 + 3.275 + 5.705, 1e-12);
  // A ray parallel to the axis, low: after the lens it crosses the axis at
  // the back focus; its slope gives the effective focal length h / tan u.
  const double h = 0.5;
  Vec3 o{h, 0, -100}, d{0, 0, 1};
  ASSERT_TRUE(lens.trace(o, d, false));
  const double efl = -h / (d.x / d.z);
  EXPECT_NEAR(efl, 50.0, 1.0) << "the table is scaled to 50 mm";
  // Focusing at infinity puts the film at the back focus; nearer points need more distance.
  const double far = lens.focus(1e9), near = lens.focus(1000);
  EXPECT_GT(far, lens.rear_vertex());
  EXPECT_GT(near, far + 1.0) << "focusing at 1 m moves the film back (about f^2 / 1000 = 2.5 mm)";
  EXPECT_NEAR(near - far, 50.0 * 50.0 / (1000 - 50.0), 0.5);
}

TEST(LensSystem, ApertureStopsAndBadFilesAreErrors) {
  const lens::LensSystem lens = lens::LensSystem::read(kLens);
  Vec3 o{30, 0, -100}, d{0, 0, 1};
  EXPECT_FALSE(lens.trace(o, d, false)) << "outside the front aperture";
  const std::string bad = testing::TempDir() + "bad.lens";
  {
    std::ofstream out(bad);
    out << "# comment\n29.475 3.76 1.67 25.2\n84.83 0.12\n";
  }
  try {
    lens::LensSystem::read(bad);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.lens:3: a surface is four numbers"), std::string::npos) << e.what();
  }
  std::remove(bad.c_str());
}

PluginObject<Camera> camera(std::vector<Parameter> extra = {}) {
  std::vector<Parameter> ps{file_param(kLens), param("location", Vec3{0, 0, 0}), param("look_at", Vec3{0, 0, 2})};
  for (auto& p : extra) ps.push_back(std::move(p));
  return plugins().create_camera(call("realistic", std::move(ps)));
}

TEST(Realistic, TheCentreRayRunsAlongTheAxis) {
  auto cam = camera();
  ASSERT_TRUE(cam->uses_lens());
  CameraSample s;
  Ray r;
  ASSERT_TRUE(cam->generate_ray(s, r));
  EXPECT_NEAR(r.origin.x, 0.0, 1e-12);
  EXPECT_NEAR(r.origin.y, 0.0, 1e-12);
  EXPECT_NEAR(glm::length(glm::normalize(r.direction) - Vec3(0, 0, 1)), 0.0, 1e-9);
  EXPECT_LT(std::abs(r.origin.z), 0.05) << "it leaves the front of the lens, a few cm from location";
}

/// Where the rays from one film point cross the plane z = depth: their spread.
double spread(const Camera& cam, const Vec2& film, double depth, int* passed = nullptr) {
  Bounds3 b;
  int n = 0;
  for (int j = 0; j < 16; ++j)
    for (int i = 0; i < 16; ++i) {
      CameraSample s;
      s.film = film;
      s.lens = Vec2{(i + 0.5) / 16, (j + 0.5) / 16};
      Ray r;
      if (!cam.generate_ray(s, r)) continue;
      ++n;
      b.extend(r.origin + r.direction * ((depth - r.origin.z) / r.direction.z));
    }
  if (passed) *passed = n;
  return n ? glm::length(b.upper - b.lower) : 0.0;
}

TEST(Realistic, RaysFromAFilmPointMeetOnThePlaneInFocus) {
  // Stopped down to 4 mm (about f/12) the lens's spherical aberration is
  // negligible: the rays from the film's centre meet on the plane in focus.
  auto stopped = camera({param("stop_diameter", 4.0)});
  int passed = 0;
  const double in_focus = spread(*stopped, Vec2{0.5, 0.5}, 2.0, &passed);
  EXPECT_EQ(passed, 256) << "the film's centre sees the whole sampled pupil";
  EXPECT_LT(in_focus, 2e-4) << "within 0.2 mm at 2 m (measured 0.11 mm)";
  EXPECT_GT(spread(*stopped, Vec2{0.5, 0.5}, 1.0), 10 * in_focus);
  EXPECT_GT(spread(*stopped, Vec2{0.5, 0.5}, 4.0), 10 * in_focus);
  // Focused at 4 m instead, 4 m is the sharp plane.
  auto deep = camera({param("focus_distance", 4.0), param("stop_diameter", 4.0)});
  EXPECT_LT(spread(*deep, Vec2{0.5, 0.5}, 4.0), spread(*deep, Vec2{0.5, 0.5}, 2.0) / 10);
  // At full aperture (f/2) the marginal rays focus a little nearer than the
  // paraxial ones (measured: 2.1 mm at 2 m, 1 mrad), still far sharper
  // than a plane a metre off; and the blur there grows with the aperture.
  auto open = camera();
  const double open_in_focus = spread(*open, Vec2{0.5, 0.5}, 2.0), open_near = spread(*open, Vec2{0.5, 0.5}, 1.0);
  EXPECT_LT(open_in_focus, 3e-3);
  EXPECT_GT(open_near, 5 * open_in_focus);
  EXPECT_GT(open_near, 3 * spread(*stopped, Vec2{0.5, 0.5}, 1.0));
}

TEST(Realistic, TheImageIsUprightAndVignettedOffTheAxis) {
  auto cam = camera();
  CameraSample s;
  s.film = Vec2{0.8, 0.5};
  Ray r;
  ASSERT_TRUE(cam->generate_ray(s, r));
  EXPECT_GT(r.direction.x, 0.0) << "the right of the image sees to the right";
  s.film = Vec2{0.5, 0.2};
  ASSERT_TRUE(cam->generate_ray(s, r));
  EXPECT_GT(r.direction.y, 0.0) << "the top sees up";
  int corner = 0;
  spread(*cam, Vec2{0.02, 0.02}, 2.0, &corner);
  EXPECT_LT(corner, 256) << "the lens's apertures cut into the corner's pupil";
  EXPECT_GT(corner, 0);
}

TEST(Realistic, BadParametersAreErrorsAtTheirPlace) {
  EXPECT_THROW(camera({param("stop_diameter", 30.0)}), KernelError);
  EXPECT_THROW(camera({param("mm_per_unit", 0.0)}), KernelError);
  try {
    plugins().create_camera(call("realistic", {file_param("/nonexistent.lens"), param("look_at", Vec3{0, 0, 1})}));
    FAIL() << "no error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("cannot open the lens file /nonexistent.lens"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vermeer
