/// @file
/// Arrays in memory as validate's rows: the shape checked, one row gathered at a time (the
/// arrays themselves are never copied), and chunks of rows worked on several threads and
/// merged in order. Shared by validate_arrays and detect_arrays.
#pragma once

#include "validate/arrays.hpp"
#include "validate/validation.hpp"

#include <functional>

namespace rotproof::validate {

/// The schema of what the arrays give, the convention's angle names for the angles. Throws
/// array_error for a negative or zero row count, a matrix size other than 3 or 4, or no
/// representation.
schema array_schema(const rotation_arrays& input, const convention& conv);

/// Row i of the arrays into r (r.line = i, r.family from input.families). Throws array_error
/// naming the first value that is NaN or infinite.
void gather_row(const rotation_arrays& input, const schema& s, long i, row& r);

/// per_chunk(begin, end) for consecutive chunks of rows on up to `threads` threads (0:
/// thread_budget()); the merge steps it returns run on the calling thread in row order, given
/// offset 0. An exception from a chunk reaches the caller at its chunk's turn, so the first bad
/// row in order is the one reported.
void for_each_array_chunk(long rows, unsigned threads, const std::function<merge_step(long begin, long end)>& per_chunk);

}  // namespace rotproof::validate
