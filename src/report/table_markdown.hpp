/// @file
/// The orientation table as GitHub markdown, for people reading it in a browser or editor.
#pragma once

#include "rotproof/orientation_table.hpp"

#include <string>

namespace rotproof {

/// A heading, one paragraph on the convention and counts, then one table row per orientation.
std::string table_to_markdown(const orientation_table& table);

}  // namespace rotproof
