/// @file
/// Output to stdout or to an atomically replaced file.
#include "output.hpp"

#include "exit_codes.hpp"

#include "report/atomic_file.hpp"

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <stdexcept>

#if defined(__SANITIZE_ADDRESS__)
#define ROTPROOF_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define ROTPROOF_SANITIZED 1
#endif
#endif

namespace rotproof::cli {

void emit(const std::string& path, const std::string& content) {
  if (path.empty() || path == "-") {
    std::cout << content << std::flush;
    if (!std::cout) throw std::runtime_error("cannot write to standard output");
    return;
  }
  write_file_atomically(path, content);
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
