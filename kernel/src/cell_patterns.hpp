#pragma once
// Crackle and cells: patterns made of one random point or value per unit
// cube (POV-Ray 3.7 documentation "Crackle", "Cells").

#include <vermeer/description/texture.hpp>

#include <cstddef>

namespace vermeer {

/// POV-Ray's PatternRands: a fixed table of 32768 numbers in [0, 1),
/// indexed modulo its size.
double pattern_random(std::size_t index);

/// The random point of the unit cube whose lowest corner is (x, y, z).
Vec3 crackle_cell_point(int x, int y, int z);

/// "Cells": one random value in [0, 1) per unit cube.
double cells_value(const Vec3& p);

/// "Crackle": the form's weighted distances to the three nearest cell
/// points under the metric, clipped to [0, 1]; with `solid`, the noise at
/// the nearest point, so each cell is one colour.
double crackle_value(const description::Pigment& pigment, const Vec3& p);

}  // namespace vermeer
