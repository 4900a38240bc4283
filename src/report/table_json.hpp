/// @file
/// The orientation table as JSON: exact values as canonical strings, for other programs.
#pragma once

#include "rotproof/orientation_table.hpp"

#include <string>
#include <vector>

namespace rotproof {

/// The table as a JSON document (two-space indent, trailing newline); keys keep a fixed order
/// so that the output is byte-identical across runs and compilers.
std::string table_to_json(const orientation_table& table);

/// The same text in pieces, in order (their concatenation is table_to_json's): written out one
/// after another, a fine step's table is never copied into one string.
std::vector<std::string> table_to_json_pieces(const orientation_table& table);

/// The table as an element of `table --convention all`'s array (json_array.hpp): the pieces of
/// table_to_json_pieces without the final newline (the object names its convention already).
std::vector<std::string> table_to_json_element_pieces(const orientation_table& table);

}  // namespace rotproof
