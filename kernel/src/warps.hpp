#pragma once
// Warps: changes of a pattern's point (POV-Ray 3.7 documentation "Warp";
// warps.cpp's Warp_EPoint and the cylindrical, spherical, toroidal,
// planar and cubic warps).

#include <vermeer/description/texture.hpp>

namespace vermeer {

/// One warp applied to a point in its own space.
Vec3 apply_warp(const description::Warp& warp, const Vec3& p);

/// The pigment's warps applied to a point in pattern space, the last
/// written first, each in the space it was written in.
Vec3 apply_warps(const std::vector<description::Warp>& warps, Vec3 p);

}  // namespace vermeer
