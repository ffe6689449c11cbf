// The text plugin (POV-Ray 3.7 "Text") on POV-Ray's own fonts: hits on
// the caps and sides with outward normals, misses, holes, the inside rule
// against every crossing of many rays, grazing rays in the cap plane,
// spawned rays, the layout (offset, first glyph at x = 0) and bad fonts.
#include "primitive_test_support.hpp"

#include <vermeer/kernel/error.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace vermeer {
namespace {

using test::call;
using test::param;
using Collect = test::CollectHits;
using test::plugins;

const std::string kFonts = "/usr/share/povray-3.7/include/";

PluginObject<Primitive> text(const std::string& s, double thickness = 0.5, Vec3 offset = Vec3{0},
                             const std::string& font = "timrom.ttf") {
  return plugins().create_primitive(call("text", {param("ttf", kFonts + font), param("string", s),
                                                  param("thickness", thickness), param("offset", offset)}));
}

/// A point of the glyph's cap: scanned along the middle row of the bounds.
Vec3 point_inside(const Primitive& p, double z) {
  const Bounds3 b = p.bounds();
  const double y = 0.5 * (b.lower.y + b.upper.y);
  for (int i = 1; i < 200; ++i) {
    const double x = b.lower.x + (b.upper.x - b.lower.x) * i / 200.0;
    if (p.inside(Vec3{x, y, z})) return Vec3{x, y, z};
  }
  ADD_FAILURE() << "no inside point found";
  return Vec3{0};
}

TEST(Text, FirstGlyphStartsAtTheOriginAndOneEmIsOneUnit) {
  auto t = text("I");
  const Bounds3 b = t->bounds();
  EXPECT_NEAR(b.lower.x, 0.0, 1e-9);
  EXPECT_NEAR(b.lower.z, 0.0, 1e-9);
  EXPECT_NEAR(b.upper.z, 0.5, 1e-9);
  // A capital of Times stands on the baseline and is about two thirds of an em.
  EXPECT_NEAR(b.lower.y, 0.0, 0.02);
  EXPECT_GT(b.upper.y, 0.55);
  EXPECT_LT(b.upper.y, 0.8);
}

TEST(Text, OffsetMovesEachFollowingCharacter) {
  const Bounds3 plain = text("II")->bounds();
  const Bounds3 spaced = text("II", 0.5, Vec3{0.5, 0.25, 0})->bounds();
  EXPECT_NEAR(spaced.upper.x - plain.upper.x, 0.5, 1e-9);
  EXPECT_NEAR(spaced.upper.y - plain.upper.y, 0.25, 1e-9);
  EXPECT_NEAR(spaced.lower.y, plain.lower.y, 1e-9);
}

TEST(Text, CapHitFromFrontAndBackWithOutwardNormals) {
  auto t = text("I", 0.4);
  const Vec3 p = point_inside(*t, 0.2);
  SurfaceHit h;
  ASSERT_TRUE(t->intersect(Ray{Vec3{p.x, p.y, -3}, Vec3{0, 0, 1}}, 0, kInfinity, h));
  EXPECT_NEAR(h.t, 3.0, 1e-12);
  EXPECT_NEAR(glm::normalize(h.normal).z, -1.0, 1e-12);
  ASSERT_TRUE(t->intersect(Ray{Vec3{p.x, p.y, 5}, Vec3{0, 0, -2}}, 0, kInfinity, h));
  EXPECT_NEAR(h.t, (5 - 0.4) / 2, 1e-12);
  EXPECT_NEAR(glm::normalize(h.normal).z, 1.0, 1e-12);
  EXPECT_TRUE(t->inside(p));
  EXPECT_FALSE(t->inside(Vec3{p.x, p.y, 0.41}));
  EXPECT_FALSE(t->inside(Vec3{p.x, p.y, -0.01}));
}

TEST(Text, SideHitHasAnOutwardHorizontalNormal) {
  auto t = text("I", 0.4);
  const Vec3 p = point_inside(*t, 0.2);
  SurfaceHit h;
  ASSERT_TRUE(t->intersect(Ray{Vec3{-2, p.y, 0.2}, Vec3{1, 0, 0}}, 0, kInfinity, h));
  const Vec3 n = glm::normalize(h.normal);
  EXPECT_LT(n.x, -0.9);
  EXPECT_EQ(n.z, 0.0);
  EXPECT_NEAR(h.point.y, p.y, 1e-12);
  EXPECT_NEAR(h.point.x, -2 + h.t, 1e-9);
  // Leaving on the far side: normal towards +x.
  ASSERT_TRUE(t->intersect(Ray{Vec3{5, p.y, 0.2}, Vec3{-1, 0, 0}}, 0, kInfinity, h));
  EXPECT_GT(glm::normalize(h.normal).x, 0.9);
}

TEST(Text, MissesAboveAndBeside) {
  auto t = text("Io");
  SurfaceHit h;
  EXPECT_FALSE(t->intersect(Ray{Vec3{0.2, 3, -3}, Vec3{0, 0, 1}}, 0, kInfinity, h));
  EXPECT_FALSE(t->intersect(Ray{Vec3{-1, 0.3, -3}, Vec3{0, 0, 1}}, 0, kInfinity, h));
  EXPECT_FALSE(t->intersect(Ray{Vec3{-1, 0.3, 0.2}, Vec3{0, 1, 0}}, 0, kInfinity, h));
}

TEST(Text, TheHoleOfAnOIsOutside) {
  auto t = text("o");
  const Bounds3 b = t->bounds();
  const Vec3 centre{0.5 * (b.lower.x + b.upper.x), 0.5 * (b.lower.y + b.upper.y), 0.25};
  EXPECT_FALSE(t->inside(centre));
  SurfaceHit h;
  EXPECT_FALSE(t->intersect(Ray{Vec3{centre.x, centre.y, -2}, Vec3{0, 0, 1}}, 0, kInfinity, h));
  // Through the ring along x: in, out (into the hole), in, out.
  Collect c;
  t->all_hits(Ray{Vec3{-1, centre.y, 0.25}, Vec3{1, 0, 0}}, 0, kInfinity, c);
  ASSERT_EQ(c.hits.size(), 4u);
  EXPECT_TRUE(c.entering[0]);
  EXPECT_FALSE(c.entering[1]);
  EXPECT_TRUE(c.entering[2]);
  EXPECT_FALSE(c.entering[3]);
  EXPECT_LT(c.hits[1].point.x, centre.x);
  EXPECT_GT(c.hits[2].point.x, centre.x);
}

TEST(Text, EveryCrossingAgreesWithTheInsideRule) {
  // Between consecutive crossings the ray is inside exactly when it entered
  // at the first: checks hits, normals and the even-odd rule together.
  auto t = text("AVTo eB8%", 0.3, Vec3{0}, "timrom.ttf");
  auto u = text("Wo!%&", 0.6, Vec3{0.05, 0, 0}, "cyrvetic.ttf");
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0, 1);
  int checked = 0;
  for (const Primitive* p : {t.get(), u.get()}) {
    const Bounds3 b = p->bounds();
    for (int k = 0; k < 400; ++k) {
      const Vec3 target{b.lower.x + unit(rng) * (b.upper.x - b.lower.x), b.lower.y + unit(rng) * (b.upper.y - b.lower.y),
                        b.lower.z + unit(rng) * (b.upper.z - b.lower.z)};
      const Vec3 dir = glm::normalize(Vec3{unit(rng) - 0.5, unit(rng) - 0.5, unit(rng) - 0.5});
      const Ray ray{target - 10.0 * dir, dir};
      Collect c;
      p->all_hits(ray, 0, kInfinity, c);
      ASSERT_EQ(c.hits.size() % 2, 0u) << "ray " << k;
      for (std::size_t i = 0; i + 1 < c.hits.size(); ++i) {
        const double gap = c.hits[i + 1].t - c.hits[i].t;
        if (gap < 1e-6) continue;  // a corner: the midpoint says nothing
        const Vec3 mid = ray.origin + 0.5 * (c.hits[i].t + c.hits[i + 1].t) * ray.direction;
        EXPECT_EQ(p->inside(mid), c.entering[i]) << "ray " << k << " crossing " << i;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 300);
}

TEST(Text, GrazingRayInTheCapPlaneFindsTheSides) {
  auto t = text("I", 0.4);
  const Vec3 p = point_inside(*t, 0.0);
  Collect c;
  t->all_hits(Ray{Vec3{-2, p.y, 0.0}, Vec3{1, 0, 0}}, 0, kInfinity, c);
  ASSERT_GE(c.hits.size(), 2u);
  EXPECT_TRUE(c.entering.front());
  EXPECT_FALSE(c.entering.back());
}

TEST(Text, SpawnedRaysDoNotRehitTheirSurface) {
  {
    auto t = text("B", 0.5, Vec3{0});
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> unit(-1, 1);
    for (int k = 0; k < 200; ++k) {
      const Vec3 dir = glm::normalize(Vec3{unit(rng), unit(rng), 1.0});
      const Ray ray{Vec3{0.3 + 0.2 * unit(rng), 0.3 + 0.2 * unit(rng), -2} - 3.0 * Vec3{dir.x, dir.y, 0}, dir};
      SurfaceHit h;
      if (!t->intersect(ray, 0, kInfinity, h)) continue;
      // Leave the surface outwards: nothing between the point and far away on that side.
      const Vec3 n = glm::normalize(h.normal);
      const Vec3 out_dir = glm::normalize(n + 0.3 * Vec3{unit(rng), unit(rng), unit(rng)});
      if (glm::dot(out_dir, n) <= 0.1) continue;
      SurfaceHit again;
      const Vec3 origin = h.point + 4.0 * glm::length(h.point_error) * n;
      if (t->intersect(Ray{origin, out_dir}, 0, kInfinity, again)) {
        EXPECT_GT(again.t, 1e3 * glm::length(h.point_error)) << "ray " << k;
      }
    }
  }
}

TEST(Text, MissingFontIsAnErrorAtTheFontParameter) {
  try {
    plugins().create_primitive(call("text", {param("ttf", std::string("/nonexistent/font.ttf")), param("string", std::string("x")),
                                             param("thickness", 1.0)}));
    FAIL() << "expected an error";
  } catch (const KernelError& e) {
    EXPECT_NE(std::string(e.what()).find("font"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vermeer
