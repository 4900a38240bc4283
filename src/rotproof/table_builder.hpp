/// @file
/// Builds the orientation table of a convention on the exact angle grid.
#pragma once

#include "rotproof/convention.hpp"
#include "rotproof/orientation_table.hpp"

#include <functional>

namespace rotproof {

/// The distinct orientations of the grid with the given step, each with canonical angles,
/// exact matrix, quaternion, axis-angle, singular flag and the grid triples that reach it.
/// Table order: by canonical angles taken in [0, 360), the last angle most significant
/// (for heading-attitude-bank: heading 0, 90, 180, -90 for each (attitude, bank) of
/// (0, 0), (90, 0), (-90, 0), (0, 90), (0, 180), (0, -90)).
/// Precondition: step is a multiple of 15 that divides 360 (else std::invalid_argument). Only
/// step 90 gives a group; its table also carries the composition table and conjugacy classes.
orientation_table build_orientation_table(const convention& conv, int step = 90);

/// The same, running beside() once on this thread while the other cores compute the
/// orientations' encodings: for work that only this thread may do (GiNaC) and that does not
/// need the table, which would otherwise leave those cores idle. An exception from beside is
/// rethrown, and no table returned, once the encodings are done.
orientation_table build_orientation_table(const convention& conv, int step, const std::function<void()>& beside);

}  // namespace rotproof
