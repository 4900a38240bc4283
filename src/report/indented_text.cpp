/// @file
/// Appending multi-line text with indented continuation lines, in place (certificates and the
/// table JSON run to megabytes at step 15).
#include "report/indented_text.hpp"

namespace rotproof {

void append_indented(std::string& out, const std::string& text, const std::string& indent) {
  std::size_t start = 0;
  for (std::size_t newline = text.find('\n'); newline != std::string::npos; newline = text.find('\n', start)) {
    out.append(text, start, newline + 1 - start);
    out += indent;
    start = newline + 1;
  }
  out.append(text, start, std::string::npos);
}

}  // namespace rotproof
