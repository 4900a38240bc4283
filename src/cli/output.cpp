/// @file
/// Output to stdout or to an atomically replaced file.
#include "output.hpp"

#include "report/atomic_file.hpp"

#include <iostream>
#include <stdexcept>

namespace rotproof::cli {

void emit(const std::string& path, const std::string& content) {
  if (path.empty() || path == "-") {
    std::cout << content << std::flush;
    if (!std::cout) throw std::runtime_error("cannot write to standard output");
    return;
  }
  write_file_atomically(path, content);
}

}  // namespace rotproof::cli
