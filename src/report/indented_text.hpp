/// @file
/// Appending multi-line text so that its continuation lines start with an indent.
#pragma once

#include <string>

namespace rotproof {

/// Appends text to out, with indent after every newline in it (not before its first line).
void append_indented(std::string& out, const std::string& text, const std::string& indent);

}  // namespace rotproof
