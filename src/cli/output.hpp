/// @file
/// Where a subcommand's text goes: standard output, or a file replaced atomically.
#pragma once

#include "report/atomic_file.hpp"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rotproof::cli {

/// Output written in parts, possibly by forked children sharing fd(): standard output when path
/// is empty or "-", else a file_replacement of path that appears only on commit(). Throws
/// rotproof::io_error naming the path (or standard output) when it cannot be written.
class output_destination {
 public:
  explicit output_destination(const std::string& path);
  int fd() const noexcept;
  void write(const std::vector<std::string_view>& pieces);
  void commit();

 private:
  std::optional<file_replacement> file_;  // empty: standard output
};

/// Writes content to stdout when path is empty or "-", else atomically to path.
/// Throws rotproof::io_error naming the path when the file cannot be written.
void emit(const std::string& path, const std::string& content);

/// The same for a text in pieces, written one after another (never joined).
void emit(const std::string& path, const std::vector<std::string>& pieces);

/// Ends the process with `code` once its output is complete and flushed, without destroying
/// anything: a step-15 prove or table holds hundreds of thousands of exact values, and freeing
/// them one by one after the last byte is written is a noticeable part of the run, while the
/// kernel drops a process's pages at once. Call it last, with nothing left to write. Sanitizer builds return
/// `code` instead, so that their leak checks still see the whole run.
int end_process(int code);

}  // namespace rotproof::cli
