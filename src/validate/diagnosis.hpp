/// @file
/// The likely cause of a failing row: the mistake that, made on the reference, gives exactly
/// the values found (within the tolerance). For diagnosis only: no verdict depends on it.
#pragma once

#include "validate/checks.hpp"
#include "validate/columns.hpp"

#include <string>

namespace rotproof::validate {

/// Each cause that explains the row, "; "-separated, or "" when none does. Tried: the
/// transposed matrix or conjugate quaternion (active and passive mixed up), the same axes in
/// reversed order (intrinsic read as extrinsic), another of the 24 conventions, degrees read
/// as radians or the reverse, a reflection, a uniform scale, a quaternion in (x, y, z, w)
/// order, angles snapped at a pole by a tolerance-based decoder.
std::string diagnose(const row& r, const schema& s, const check_options& options);

}  // namespace rotproof::validate
