/// @file
/// Runs numbered jobs in a few forked worker processes and writes their outputs in index order.
#pragma once

#include "convention_part.hpp"

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace rotproof::cli {

/// Runs job(0) ... job(n - 1), each making one convention's part (its text and its exit code),
/// in `workers` (at least 1) child processes forked from this one, each worker given the next
/// job not yet started whenever it is free. Each finished output is streamed back to this
/// process, which calls write(pieces) for every job in index order, holding an output until the
/// jobs before it are written.
///
/// Returns each job's exit code. Codes 0 and 1 are results (a verdict); any other is a
/// failure: an exception from job or write (what report_current_exception() returned for it),
/// another code returned by job, or a worker that ended with the job in hand (128 + the signal
/// that killed it). After a failure no job is started or written past the failed one, and every
/// job before it is still written. The written jobs have their codes; the first job not written
/// has the failure's code; the ones after it have -1. Each worker is a copy of this process made
/// by fork(), which copies only the calling thread: call this before this process starts any
/// thread. Throws std::logic_error when no worker can be started.
std::vector<int> run_ordered_in_children(std::size_t n, std::size_t workers,
                                         const std::function<convention_part(std::size_t index)>& job,
                                         const std::function<void(const std::vector<std::string>& pieces)>& write);

}  // namespace rotproof::cli
