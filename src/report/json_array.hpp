/// @file
/// The JSON array that `--convention all` writes: one element per convention, each laid out as
/// that convention's own document, one after another.
#pragma once

#include <string_view>

namespace rotproof {

// The elements are not indented further than their single-convention documents, so that each
// element is that document's text (plus what the array adds, such as "convention"), and a
// reader comparing the two needs no JSON parser. An element ends at its closing brace, without
// the document's final newline: the separator's comma goes right after it.

/// Before the first element: "[" on a line of its own.
inline constexpr std::string_view json_array_opening = "[\n";
/// Between two elements.
inline constexpr std::string_view json_array_separator = ",\n";
/// After the last element: "]" on a line of its own, and the document's final newline.
inline constexpr std::string_view json_array_closing = "\n]\n";

}  // namespace rotproof
