// Warps at chosen points, against POV-Ray 3.7's definitions ("Warp").
#include "warps.hpp"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

namespace vermeer {
namespace {

using description::Warp;
using description::WarpKind;

void expect_near(const Vec3& a, const Vec3& b) {
  EXPECT_NEAR(a.x, b.x, 1e-12);
  EXPECT_NEAR(a.y, b.y, 1e-12);
  EXPECT_NEAR(a.z, b.z, 1e-12);
}

Warp of(WarpKind k) {
  Warp w;
  w.kind = k;
  return w;
}

TEST(Warp, RepeatCopiesOneBlockWithOffsetAndFlip) {
  Warp w = of(WarpKind::Repeat);
  w.axis = 0;
  w.width = 2.0;
  expect_near(apply_warp(w, {0.5, 1, 1}), {0.5, 1, 1});
  expect_near(apply_warp(w, {4.5, 1, 1}), {0.5, 1, 1});
  expect_near(apply_warp(w, {-1.5, 1, 1}), {0.5, 1, 1});
  w.offset = Vec3(0, 0, 0.25);
  expect_near(apply_warp(w, {4.5, 1, 1}), {0.5, 1, 1.5});  // two blocks over
  // Odd blocks mirror where flip asks: x within the block, and z.
  w.offset = Vec3(0.0);
  w.flip = Vec3(-1, 1, -1);
  expect_near(apply_warp(w, {2.5, 1, 1}), {1.5, 1, -1});
  expect_near(apply_warp(w, {4.5, 1, 1}), {0.5, 1, 1});
}

TEST(Warp, BlackHolePullsInsideItsRadiusOnly) {
  Warp w = of(WarpKind::BlackHole);
  w.center = Vec3(1, 0, 0);
  w.radius = 2.0;
  expect_near(apply_warp(w, {4, 0, 0}), {4, 0, 0});
  // Half way to the rim: strength (1 - 1/2)^2 = 1/4 of the offset is added.
  expect_near(apply_warp(w, {2, 0, 0}), {2.25, 0, 0});
  w.inverse = true;
  expect_near(apply_warp(w, {2, 0, 0}), {1.75, 0, 0});
  // Strength is clipped at 1.
  w.inverse = false;
  w.strength = 100;
  expect_near(apply_warp(w, {1.5, 0, 0}), {2.0, 0, 0});
  // Repeated holes: one in every block.
  w.strength = 1;
  w.repeat = Vec3(10, 0, 0);
  expect_near(apply_warp(w, {12, 0, 0}), {12.25, 0, 0});
}

TEST(Warp, CylindricalSphericalToroidalMapAnglesAndDistance) {
  // Cylindrical: x becomes the turn about y (0..1), z the distance from the axis.
  Warp c = of(WarpKind::Cylindrical);
  expect_near(apply_warp(c, {2, 0.5, 0}), {0, 0.5, 2});
  expect_near(apply_warp(c, {0, 0.5, 2}), {0.25, 0.5, 2});
  c.dist_exp = 1.0;
  expect_near(apply_warp(c, {0, 0.5, 2}), {0.5, 0.5, 2});
  // Spherical: y the latitude (0 at -y, 1 at +y), z the distance.
  Warp s = of(WarpKind::Spherical);
  expect_near(apply_warp(s, {0, 3, 0}), {0, 1, 3});
  expect_near(apply_warp(s, {-3, 0, 0}), {0.5, 0.5, 3});
  // Toroidal: y the turn around the tube from its inner edge, z the distance from its core.
  Warp t = of(WarpKind::Toroidal);
  expect_near(apply_warp(t, {0.5, 0, 0}), {0, 0, 0.5});    // inner edge
  expect_near(apply_warp(t, {1.5, 0, 0}), {0, 0.5, 0.5});  // outer edge
  // Orientation y: the distance goes to y.
  c = of(WarpKind::Cylindrical);
  c.orientation = Vec3(0, 1, 0);
  expect_near(apply_warp(c, {2, 0.5, 0}), {0, -2, 0.5});
}

TEST(Warp, PlanarAndCubic) {
  Warp p = of(WarpKind::Planar);
  p.plane_offset = 0.3;
  expect_near(apply_warp(p, {1, 2, 3}), {1, 2, 0.3});
  // Cubic: the +z face unfolds to the cross's middle square.
  const Warp c = of(WarpKind::Cubic);
  expect_near(apply_warp(c, {0, 0, 2}), {0.375, 0.5, 2});
  expect_near(apply_warp(c, {2, 0, 0}), {0.625, 0.5, 2});
}

TEST(Warp, EachWarpActsInTheSpaceItWasWrittenIn) {
  // `planar` written after `scale 2`: it sees the point scaled, replaces z
  // by 0.3 there, and the point comes back: z 0.15 in pattern space.
  Warp p = of(WarpKind::Planar);
  p.plane_offset = 0.3;
  p.space = glm::scale(Mat4(1.0), Vec3(2.0));
  p.space_inverse = glm::inverse(p.space);
  expect_near(apply_warps({p}, {1, 1, 1}), {1, 1, 0.15});
  // Two warps: the last written is applied first.
  Warp r = of(WarpKind::Repeat);
  r.axis = 2;
  r.width = 0.1;
  expect_near(apply_warps({r, p}, {1, 1, 1}), {1, 1, 0.05});  // planar, then repeat
  expect_near(apply_warps({p, r}, {1, 1, 1.25}), {1, 1, 0.15});
}

}  // namespace
}  // namespace vermeer
