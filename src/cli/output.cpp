/// @file
/// Output to stdout or to an atomically replaced file.
#include "output.hpp"

#include "exit_codes.hpp"
#include "rotproof/io_error.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <stdexcept>
#include <string_view>

#if defined(__SANITIZE_ADDRESS__)
#define ROTPROOF_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define ROTPROOF_SANITIZED 1
#endif
#endif

namespace rotproof::cli {

output_destination::output_destination(const std::string& path) {
  if (!path.empty() && path != "-") file_.emplace(path);
}

int output_destination::fd() const noexcept { return file_ ? file_->fd() : STDOUT_FILENO; }

void output_destination::write(const std::vector<std::string_view>& pieces) {
  if (file_) {
    file_->write(pieces);
    return;
  }
  std::cout.flush();  // anything written through the stream goes first
  if (!std::cout || write_pieces(STDOUT_FILENO, pieces) != 0) throw io_error("cannot write to standard output");
}

void output_destination::commit() {
  if (file_) file_->commit();
}

void emit(const std::string& path, const std::string& content) {
  output_destination out(path);
  out.write({content});
  out.commit();
}

void emit(const std::string& path, const std::vector<std::string>& pieces) {
  output_destination out(path);
  out.write(std::vector<std::string_view>(pieces.begin(), pieces.end()));
  out.commit();
}

int end_process(int code) {
#ifdef ROTPROOF_SANITIZED
  return code;
#else
  std::cout.flush();
  std::cerr.flush();
  if (std::fflush(nullptr) != 0 || !std::cout) {
    std::fputs("rotproof: cannot write to standard output\n", stderr);
    std::_Exit(exit_io);
  }
  std::_Exit(code);
#endif
}

}  // namespace rotproof::cli
