/// @file
/// The likely causes of a failing row: each hypothesis is applied to the row (or to the
/// convention it is read with), and kept only when the altered row passes every check at the
/// tolerance. For diagnosis only: no verdict depends on it.
#pragma once

#include "validate/causes.hpp"
#include "validate/checks.hpp"
#include "validate/columns.hpp"

#include <array>
#include <vector>

namespace rotproof::validate {

/// Each cause that explains every numeric failure of the row, nearest mistakes first; empty
/// when none does, or when the failures are only --canonical ones. A hypothesis speaks only of
/// representations the row has; a row failing only validity gets only validity causes
/// (reflection, scale, not normalised, rounded or float32 output).
/// allowed: allowed_error of each check_kind at options.tolerance.
std::vector<cause> diagnose(const row& r, const schema& s, const check_options& options,
                            const std::vector<failure>& failures, const std::array<double, 13>& allowed);

}  // namespace rotproof::validate
