/// @file
/// Large texts kept in pieces (written out one after another), and joined only when asked.
#pragma once

#include <string>
#include <vector>

namespace rotproof {

/// The pieces one after another, in one string of the final size.
inline std::string joined(const std::vector<std::string>& pieces) {
  std::size_t size = 0;
  for (const std::string& p : pieces) size += p.size();
  std::string out;
  out.reserve(size);
  for (const std::string& p : pieces) out += p;
  return out;
}

}  // namespace rotproof
