/// @file
/// Output to stdout or to an atomically replaced file.
#include "output.hpp"

#include "exit_codes.hpp"

#include "report/atomic_file.hpp"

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

namespace {

void emit_views(const std::string& path, const std::vector<std::string_view>& pieces) {
  if (path.empty() || path == "-") {
    std::cout.flush();  // anything written through the stream goes first
    if (!std::cout || write_pieces(STDOUT_FILENO, pieces) != 0) throw std::runtime_error("cannot write to standard output");
    return;
  }
  write_file_atomically(path, pieces);
}

}  // namespace

void emit(const std::string& path, const std::string& content) {
  emit_views(path, {content});
}

void emit(const std::string& path, const std::vector<std::string>& pieces) {
  emit_views(path, std::vector<std::string_view>(pieces.begin(), pieces.end()));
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
