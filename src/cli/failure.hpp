/// @file
/// How a failed subcommand is reported: one message on stderr and the exit code of its kind.
#pragma once

namespace rotproof::cli {

/// Call inside a catch block: prints the exception being handled as "rotproof: <what>" on
/// stderr and returns its exit code: usage_error 2 (with a pointer to --help),
/// rotproof::io_error 3 (what cannot be written), anything else 4 (an internal error).
int report_current_exception();

}  // namespace rotproof::cli
