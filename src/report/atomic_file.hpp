/// @file
/// Writing a file so that readers see either the old content or the whole new content.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace rotproof {

/// Writes content to a new temporary file beside path, flushes it to disk, then renames it
/// over path. The new file gets mode 0666 minus the umask. On any failure the temporary file
/// is removed, path is untouched, and rotproof::io_error("write_file_atomically(): <path>:
/// <reason>") is thrown.
void write_file_atomically(const std::string& path, const std::string& content);

/// The same for content in pieces, written one after another: a report of megabytes need not
/// be joined into one string first. The pieces must outlive the call.
void write_file_atomically(const std::string& path, const std::vector<std::string_view>& pieces);

/// A file being written in place of path, for output that is produced a part at a time (by this
/// process or by children sharing the descriptor): created as a temporary file beside path,
/// it replaces path only on commit(). A device or pipe path (/dev/null, /dev/stdout, a FIFO) is
/// opened and written in place instead. Destroyed uncommitted, the temporary file is removed and
/// path is untouched. Errors throw rotproof::io_error("write_file_atomically(): <path>: <reason>").
class file_replacement {
 public:
  explicit file_replacement(const std::string& path);
  ~file_replacement();
  file_replacement(const file_replacement&) = delete;
  file_replacement& operator=(const file_replacement&) = delete;

  /// The open descriptor (its offset is shared with children forked after construction).
  int fd() const noexcept { return fd_; }
  /// Appends the pieces (write_pieces) or throws.
  void write(const std::vector<std::string_view>& pieces);
  /// Flushes the file to disk and renames it over path (a device: closes it), or throws.
  void commit();

 private:
  [[noreturn]] void abandon(int error);

  std::string path_;       // the file replaced: the target of a symbolic link
  std::string temporary_;  // empty when writing a device or pipe in place
  int fd_ = -1;
};

/// Writes the pieces to an open descriptor in order, whole (a short write continues where it
/// stopped, several pieces go in one writev); returns 0, or the errno of the failed write.
int write_pieces(int fd, const std::vector<std::string_view>& pieces);

}  // namespace rotproof
