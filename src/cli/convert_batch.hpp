/// @file
/// `rotproof convert --from euler:CONVENTION|quaternion|matrix --to LIST FILE|-`: every row of a
/// CSV or JSON Lines file converted, written as CSV or JSON Lines with the requested columns.
#pragma once

#include "convert_command.hpp"

namespace rotproof::cli {

/// Runs batch mode (options.from is set). Exit 0, 2 for bad options or input (the message
/// names the line and column), 3 when the output cannot be written.
int run_convert_batch(const convert_options& options);

}  // namespace rotproof::cli
