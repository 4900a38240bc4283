/// @file
/// The exit codes of every rotproof subcommand (the CLI is the only place that maps errors).
#pragma once

#include <stdexcept>

namespace rotproof::cli {

/// Thrown by a subcommand for a bad combination of options found after parsing; exit 2.
struct usage_error : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

enum exit_code : int {
  exit_ok = 0,          ///< success; for prove: every theorem proven
  exit_refuted = 1,     ///< prove: some theorem refuted or undecided
  exit_usage = 2,       ///< bad command line
  exit_io = 3,          ///< an output file could not be written
  exit_internal = 4,    ///< an unexpected internal error (a bug: please report it)
};

/// Shown at the end of `rotproof --help`.
inline constexpr const char* exit_code_help =
    "Exit status: 0 success (prove: all theorems proven), 1 a theorem refuted or undecided,\n"
    "2 bad command line, 3 an output file could not be written, 4 internal error.\n";

}  // namespace rotproof::cli
