/// @file
/// Texts built in a per-thread buffer and returned in a string of exactly their size.
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace rotproof {

/// What write(buffer) appends to an empty buffer, in a string holding exactly that many bytes:
/// for the many texts (printed matrices, JSON orientations, certificate steps) whose length is
/// known only once written and which are kept, so that each keeps no unwritten capacity. The
/// growing happens in a buffer each thread keeps (one per nesting depth, so write may itself
/// call this), and each text is then copied once into its own allocation.
template <typename Write>
std::string exact_size_text(const Write& write) {
  thread_local std::vector<std::unique_ptr<std::string>> buffers;  // unique_ptr: stable across growth
  thread_local std::size_t depth = 0;
  if (buffers.size() <= depth) buffers.push_back(std::make_unique<std::string>());
  std::string& buffer = *buffers[depth];
  buffer.clear();
  struct level {  // one deeper while write runs, however it ends
    std::size_t& count;
    explicit level(std::size_t& c) : count(c) { ++count; }
    ~level() { --count; }
    level(const level&) = delete;
    level& operator=(const level&) = delete;
  } nested(depth);
  write(buffer);
  return std::string(buffer);
}

}  // namespace rotproof
