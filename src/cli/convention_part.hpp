/// @file
/// One convention's part of a `--convention all` output: the one type that the subcommands make
/// and the forked workers carry back.
#pragma once

#include <string>
#include <vector>

namespace rotproof::cli {

/// A convention's text in pieces (as the report layer wrote them, framing left to the caller),
/// and its exit code: 0, or 1 for prove when a theorem is refuted or undecided.
struct convention_part {
  std::vector<std::string> pieces;
  int code = 0;
};

}  // namespace rotproof::cli
