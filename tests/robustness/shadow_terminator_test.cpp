// The shadow terminator on smooth meshes (issue 8; J. Hanika, "Hacking
// the Shadow Terminator", Ray Tracing Gems II, 2021). A coarse sphere of
// triangles with the true sphere's normals at its vertices, lit from the
// side: where the interpolated normal faces the light the point is lit, so
// no pixel whose smooth normal is well turned to the light may be in
// shadow. A shadow ray from the flat facet would be: near the terminator
// the facet itself faces away from the light and the ray runs into the
// mesh, and the facets show as a jagged edge. POV-Ray 3.7 renders the same
// scene with that artifact, which the test counts too: it shows that the
// check sees the artifact when it is there. With the shadow origin left on
// the facet (the kernel's set_shadow_origin returning early), vermeer
// counted 197, 83 and 34 such pixels on the three spheres, POV-Ray 197, 83
// and 33; with it, 0.
#include "render_support.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <optional>
#include <array>
#include <sstream>
#include <utility>
#include <vector>

namespace vermeer::robustness {
namespace {

constexpr int kSize = 160;
constexpr double kAmbient = 0.1;
const Vec3 kToLight = glm::normalize(Vec3(1.0, 0.35, -0.45));

/// A UV sphere of `columns` x `rows` quads (triangles at the poles), unit
/// radius, with the exact normal at each vertex (the vertex itself).
struct CoarseSphere {
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> faces;

  CoarseSphere(int columns, int rows) {
    for (int j = 0; j <= rows; ++j)
      for (int i = 0; i < columns; ++i) {
        const double theta = kPi * j / rows, phi = 2 * kPi * i / columns;
        vertices.emplace_back(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
      }
    for (int j = 0; j < rows; ++j)
      for (int i = 0; i < columns; ++i) {
        const int a = j * columns + i, b = j * columns + (i + 1) % columns, c = a + columns, d = b + columns;
        if (j > 0) faces.push_back({a, b, d});
        if (j + 1 < rows) faces.push_back({a, d, c});
      }
  }

  std::string mesh2() const {
    std::ostringstream s;
    s.precision(17);
    auto list = [&](const char* name) {
      s << " " << name << " { " << vertices.size();
      for (const Vec3& v : vertices) s << ", <" << v.x << ", " << v.y << ", " << v.z << ">";
      s << " }\n";
    };
    s << "mesh2 {\n";
    list("vertex_vectors");
    list("normal_vectors");
    s << " face_indices { " << faces.size();
    for (const auto& f : faces) s << ", <" << f[0] << ", " << f[1] << ", " << f[2] << ">";
    s << " }\n pigment { rgb 1 } finish { ambient " << kAmbient << " diffuse 1 }\n}\n";
    return s.str();
  }

  /// The interpolated unit normal where the camera's ray along +z through
  /// (u, v) first meets the mesh, or nothing when it misses.
  std::optional<Vec3> normal_seen_at(double u, double v) const {
    double nearest = kInfinity;
    std::optional<Vec3> normal;
    for (const auto& f : faces) {
      const Vec3 &a = vertices[f[0]], &b = vertices[f[1]], &c = vertices[f[2]];
      // Barycentric weights of (u, v) in the triangle's projection on z = 0.
      const double det = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
      if (std::abs(det) < 1e-12) continue;
      const double wb = ((u - a.x) * (c.y - a.y) - (c.x - a.x) * (v - a.y)) / det;
      const double wc = ((b.x - a.x) * (v - a.y) - (u - a.x) * (b.y - a.y)) / det;
      const double wa = 1 - wb - wc;
      if (wa < 0 || wb < 0 || wc < 0) continue;
      const double z = wa * a.z + wb * b.z + wc * c.z;
      if (z < nearest) {
        nearest = z;
        normal = glm::normalize(wa * a + wb * b + wc * c);
      }
    }
    return normal;
  }
};

std::string scene(const CoarseSphere& sphere) {
  std::ostringstream s;
  s.precision(17);
  const Vec3 light = kToLight * 1e4;
  s << "camera { orthographic location <0, 0, -10> direction z right <2.4, 0, 0> up <0, 2.4, 0> }\n"
    << "background { rgb <1, 0, 0> }\n"
    << "light_source { <" << light.x << ", " << light.y << ", " << light.z << "> rgb 1 }\n"
    << sphere.mesh2();
  return s.str();
}

double pixel_u(int x) { return ((x + 0.5) / kSize - 0.5) * 2.4; }
double pixel_v(int y) { return (0.5 - (y + 0.5) / kSize) * 2.4; }

/// Pixels whose interpolated normal is turned to the light by more than
/// `min_cosine` (so diffuse adds at least that much to the ambient 0.1)
/// but that show only ambient light: shadowed by the mesh itself.
std::size_t lit_pixels_in_shadow(const compare::RgbImage& image, const CoarseSphere& sphere, double min_cosine) {
  std::size_t count = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const auto n = sphere.normal_seen_at(pixel_u(x), pixel_v(y));
      if (!n || glm::dot(*n, kToLight) < min_cosine) continue;
      const double linear = std::pow(image.at(x, y, 1), 2.2);  // the PNG's sRGB, near enough
      if (linear < kAmbient + 0.5 * min_cosine) ++count;
    }
  return count;
}

TEST(ShadowTerminator, ACoarseSmoothMeshIsLitWhereItsNormalsFaceTheLight) {
  for (const auto& [columns, rows] : {std::pair{10, 5}, std::pair{16, 8}, std::pair{32, 16}}) {
    const std::string name = "terminator-" + std::to_string(columns) + "x" + std::to_string(rows);
    const CoarseSphere sphere(columns, rows);
    const std::string text = scene(sphere);
    const Rendered r = render_scene(text, kSize, kSize, name);
    ASSERT_TRUE(r.ok) << r.messages;
    const auto pov = render_povray(text, kSize, kSize, name);
    ASSERT_TRUE(pov) << "POV-Ray 3.7 did not render " << name;
    write_side_by_side(name, r.image, pov);
    const std::size_t ours = lit_pixels_in_shadow(r.image, sphere, 0.05),
                      theirs = lit_pixels_in_shadow(*pov, sphere, 0.05);
    std::printf("[terminator] %s: %zu lit pixels in shadow (POV-Ray 3.7: %zu)\n", name.c_str(), ours, theirs);
    EXPECT_EQ(ours, 0u) << name;
    // Away from the terminator the lifted origin changes nothing: the
    // pixels agree with POV-Ray's to the 8-bit rounding.
    std::size_t differing = 0;
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) {
        const auto n = sphere.normal_seen_at(pixel_u(x), pixel_v(y));
        if (!n || std::abs(glm::dot(*n, kToLight)) < 0.5) continue;
        if (std::abs(r.image.at(x, y, 1) - pov->at(x, y, 1)) > 2.5 / 255) ++differing;
      }
    EXPECT_EQ(differing, 0u) << name;
  }
}

// The checker sees the artifact: POV-Ray 3.7 starts shadow rays on the
// facet, and on the coarsest sphere that darkens lit pixels.
TEST(ShadowTerminator, TheCheckFindsTheFacetedTerminatorInPovray) {
  const CoarseSphere sphere(10, 5);
  const auto pov = render_povray(scene(sphere), kSize, kSize, "terminator-check");
  ASSERT_TRUE(pov) << "POV-Ray 3.7 did not render the scene";
  EXPECT_GT(lit_pixels_in_shadow(*pov, sphere, 0.05), 100u);
}

}  // namespace
}  // namespace vermeer::robustness
