// Watertight images (issue 8): triangle grids whose vertices and edges
// fall exactly on the rays through pixel centres, seen orthographically and
// in perspective, near the origin and a million units from it. Every
// pixel's ray goes through an edge or a vertex shared by several
// triangles; a test that is not watertight lets the background through.
#include "render_support.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <functional>
#include <sstream>

namespace vermeer::robustness {
namespace {

constexpr int kWidth = 64, kHeight = 48;

/// A mesh2 over grid points (i, j), i in [-1, W], j in [-1, H], placed by
/// `at`, each cell cut along a diagonal that alternates like a checker.
std::string grid_mesh(const std::function<Vec3(int, int)>& at) {
  std::ostringstream s;
  s.precision(17);
  const int nx = kWidth + 2, ny = kHeight + 2;
  s << "mesh2 {\n vertex_vectors { " << nx * ny;
  for (int j = -1; j <= kHeight; ++j)
    for (int i = -1; i <= kWidth; ++i) {
      const Vec3 p = at(i, j);
      s << ", <" << p.x << ", " << p.y << ", " << p.z << ">";
    }
  s << " }\n face_indices { " << 2 * (nx - 1) * (ny - 1);
  for (int j = 0; j + 1 < ny; ++j)
    for (int i = 0; i + 1 < nx; ++i) {
      const int a = j * nx + i, b = a + 1, c = a + nx, d = c + 1;
      if ((i + j) % 2) s << ", <" << a << ", " << b << ", " << d << ">, <" << a << ", " << d << ", " << c << ">";
      else s << ", <" << a << ", " << b << ", " << c << ">, <" << b << ", " << d << ", " << c << ">";
    }
  s << " }\n pigment { rgb 1 } finish { ambient 1 diffuse 0 }\n}\n";
  return s.str();
}

struct Case {
  const char* name;
  std::string scene;
};

Case orthographic(const char* name, Vec3 shift) {
  std::ostringstream s;
  s.precision(17);
  // POV-Ray's orthographic camera: the image spans right x up around the
  // location, so pixel (i, j)'s centre ray passes through (i + 1/2, H - j - 1/2).
  s << "camera { orthographic location <" << shift.x + kWidth / 2.0 << ", " << shift.y + kHeight / 2.0 << ", "
    << shift.z - 10 << "> direction z right <" << kWidth << ", 0, 0> up <0, " << kHeight << ", 0> }\n"
    << "background { rgb <1, 0, 0> }\n"
    << grid_mesh([&](int i, int j) { return shift + Vec3(i + 0.5, kHeight - j - 0.5, 0); });
  return {name, s.str()};
}

Case perspective(const char* name, Vec3 shift, double distance) {
  std::ostringstream s;
  s.precision(17);
  const double aspect = static_cast<double>(kWidth) / kHeight;
  s << "camera { perspective location <" << shift.x << ", " << shift.y << ", " << shift.z
    << "> direction z right <" << aspect << ", 0, 0> up y }\n"
    << "background { rgb <1, 0, 0> }\n"
    << grid_mesh([&](int i, int j) {
         // The pixel centre's ray, scaled to meet the plane z = distance.
         const Vec3 d{((i + 0.5) / kWidth - 0.5) * aspect, 0.5 - (j + 0.5) / kHeight, 1.0};
         return shift + d * distance;
       });
  return {name, s.str()};
}

TEST(WatertightImages, NoBackgroundShowsThroughTriangleGridsOnPixelCentres) {
  const Case cases[] = {
      orthographic("watertight-orthographic", Vec3(0)),
      orthographic("watertight-orthographic-far", Vec3(1e6, -1e6, 1e6)),
      perspective("watertight-perspective", Vec3(0), 10),
      perspective("watertight-perspective-far", Vec3(-1e6, 1e5, 1e6), 1e3),
      perspective("watertight-perspective-tiny", Vec3(1e-3, 0, 0), 1e-5),
  };
  for (const Case& c : cases) {
    const Rendered r = render_scene(c.scene, kWidth, kHeight, c.name);
    ASSERT_TRUE(r.ok) << c.name << "\n" << r.messages;
    const std::size_t holes = pixels_of(r.image, 1, 0, 0);
    std::size_t povray_holes = 0;
    const auto pov = render_povray(c.scene, kWidth, kHeight, c.name);
    if (pov) povray_holes = pixels_of(*pov, 1, 0, 0);
    write_side_by_side(c.name, r.image, pov);
    std::printf("[watertight] %s: %zu background pixels (POV-Ray 3.7: %s)\n", c.name, holes,
                pov ? std::to_string(povray_holes).c_str() : "not run");
    EXPECT_EQ(holes, 0u) << c.name;
    EXPECT_EQ(pixels_of(r.image, 1, 1, 1), static_cast<std::size_t>(kWidth * kHeight)) << c.name;
  }
}

}  // namespace
}  // namespace vermeer::robustness
