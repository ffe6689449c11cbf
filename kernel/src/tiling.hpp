#pragma once
// The `tiling N` pattern (POV-Ray 3.7 documentation, "Tiling"): periodic
// tilings of the x-z plane by convex polygons. Each tile's value tells its
// kind and how far the point is inside it: with K kinds of tile, a tile of
// kind k takes values in [k / K, (k + 1) / K], k / K at its most inside
// point, (k + 1) / K on its edges.

#include <vermeer/math.hpp>

namespace vermeer {

/// Whether this file holds tiling number n (1 to 27); the language asks
/// description::tiling_rendered, which a test keeps the same.
bool tiling_drawn(int n);

/// The pattern's value at p (its x and z); 0 for a tiling not drawn.
double tiling_value(int n, const Vec3& p);

}  // namespace vermeer
