/// @file
/// Writing a file so that readers see either the old content or the whole new content.
#pragma once

#include <string>

namespace rotproof {

/// Writes content to a new temporary file beside path, flushes it to disk, then renames it
/// over path. The new file gets mode 0666 minus the umask. On any failure the temporary file
/// is removed, path is untouched, and std::runtime_error("write_file_atomically(): <path>:
/// <reason>") is thrown.
void write_file_atomically(const std::string& path, const std::string& content);

}  // namespace rotproof
