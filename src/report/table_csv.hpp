/// @file
/// The orientation table as CSV (RFC 4180), one value per column, for spreadsheets and scripts.
#pragma once

#include "rotproof/orientation_table.hpp"

#include <string>

namespace rotproof {

/// A header row, then one row per orientation; exact values as canonical strings, lines end
/// in "\n", fields quoted only when they contain a comma, quote or line break.
std::string table_to_csv(const orientation_table& table);

}  // namespace rotproof
