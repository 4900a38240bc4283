/// @file
/// Where a subcommand's text goes: standard output, or a file replaced atomically.
#pragma once

#include <string>

namespace rotproof::cli {

/// Writes content to stdout when path is empty or "-", else atomically to path.
/// Throws std::runtime_error naming the path when the file cannot be written.
void emit(const std::string& path, const std::string& content);

}  // namespace rotproof::cli
