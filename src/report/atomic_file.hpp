/// @file
/// Writing a file so that readers see either the old content or the whole new content.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace rotproof {

/// Writes content to a new temporary file beside path, flushes it to disk, then renames it
/// over path. The new file gets mode 0666 minus the umask. On any failure the temporary file
/// is removed, path is untouched, and std::runtime_error("write_file_atomically(): <path>:
/// <reason>") is thrown.
void write_file_atomically(const std::string& path, const std::string& content);

/// The same for content in pieces, written one after another: a report of megabytes need not
/// be joined into one string first. The pieces must outlive the call.
void write_file_atomically(const std::string& path, const std::vector<std::string_view>& pieces);

/// Writes the pieces to an open descriptor in order, whole (a short write continues where it
/// stopped, several pieces go in one writev); returns 0, or the errno of the failed write.
int write_pieces(int fd, const std::vector<std::string_view>& pieces);

}  // namespace rotproof
