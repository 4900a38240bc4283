/// @file
/// `--convention all`: one subcommand's output for each of the 24 conventions, computed two (or as many as there are cores) at a time.
#pragma once

#include "convention_part.hpp"

#include "rotproof/convention.hpp"

#include <functional>
#include <string>
#include <vector>

namespace rotproof::cli {

/// How the parts are framed: opening, then the parts with separator between them, then
/// closing(codes) made from the parts' exit codes (index-aligned with all_conventions()).
struct part_framing {
  std::string opening;
  std::string separator;
  std::function<std::string(const std::vector<int>& codes)> closing;
};

/// The framing of a JSON array of the report layer's array elements (report/json_array.hpp).
part_framing json_array_framing();

/// Writes make_part(c) for every convention c of all_conventions() (passive when asked) to
/// output (stdout when empty or "-", else a file replaced atomically once all is written),
/// framed as asked. The parts are computed in forked child processes, as many at a time as
/// parallel_for has threads, each child computing one part on one thread of its own; the text
/// is the same as when they are computed one after another. Returns the exit code: the largest
/// part code, or the first failure's (a message for it is already on stderr), in which case
/// output gets the parts before the failed one and no closing, and a file is not replaced.
/// Call it before anything starts a thread.
int write_every_convention(bool passive, const std::string& output, const part_framing& framing,
                           const std::function<convention_part(const convention&)>& make_part);

}  // namespace rotproof::cli
