/// @file
/// Runs numbered jobs in a few forked worker processes and writes their outputs in index order.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace rotproof::cli {

/// What a job made: its text in pieces, and its exit code.
struct job_output {
  std::vector<std::string> pieces;
  int code = 0;
};

/// Runs job(0) ... job(n - 1) in `workers` (at least 1) child processes forked from this one,
/// each worker taking the next job not yet taken whenever it is free, and calls write(pieces)
/// of every job in index order (in the worker that ran it, on a descriptor all of them share).
/// A worker holds a finished job's output until the jobs before it are written, and goes on
/// with the next job meanwhile.
///
/// Returns each job's exit code: its code; what report_current_exception() returned for an
/// exception from job or write; 128 + the signal when its worker was killed by one; -1 for a
/// job not run, or not written, because of an earlier failure. Codes 0 and 1 are results (a
/// verdict); any other is a failure: every job before the failed one is still written, none
/// after it. Each worker is a copy of this process made by fork(), which copies only the
/// calling thread: call this before this process starts any thread, with its stdio buffers
/// flushed. Throws std::logic_error when the workers cannot be started.
std::vector<int> run_ordered_in_children(std::size_t n, std::size_t workers,
                                         const std::function<job_output(std::size_t index)>& job,
                                         const std::function<void(const std::vector<std::string>& pieces)>& write);

}  // namespace rotproof::cli
