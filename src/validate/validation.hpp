/// @file
/// A whole validation run: read the input (CSV or JSON Lines), check every row on several
/// threads, hand each row worth reporting to a sink in file order, and sum up.
#pragma once

#include "validate/checks.hpp"
#include "validate/columns.hpp"

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace rotproof::validate {

enum class input_format { csv, jsonl };

struct validation_summary {
  long rows = 0;
  long passed = 0;
  long failed = 0;
  double max_error = 0;
  long max_error_line = 0;     ///< 0 when there are no rows
  long notes = 0;
  long precise_rows = 0;       ///< rows with a verdict decided in CLN
  long translation_rows = 0;   ///< 4x4 rows with a non-zero translation column
  int matrix_size = 0;
  /// Files with a "family" column: per family in order of first appearance, its rows and failed rows.
  struct family_count {
    std::string family;
    long rows = 0, failed = 0;
  };
  std::vector<family_count> families;
};

struct validation_request {
  std::string path;             ///< "-" for standard input
  check_options options;
  std::array<std::string, 3> angle_columns;  ///< with angles_named: the angle columns' names
  bool angles_named = false;    ///< else by the convention's names, or by position when no column has one
  unsigned threads = 2;
  std::function<void(double fraction)> progress;  ///< called per block when set (regular files only)
};

/// Runs the checks. sink gets every row that failed or has notes, in file order; schema_ready
/// (when set) gets the schema and format before the first row. Throws input_error for bad input.
validation_summary run_validation(const validation_request& request,
                                  const std::function<void(const schema&, input_format)>& schema_ready,
                                  const std::function<void(const row_outcome&)>& sink);

/// Reads the input's header (CSV) or first object (JSONL) into a schema, then every row in
/// file order on several threads: each gets on_row(row) on a worker thread and must be
/// thread-safe; its results are merged by the caller's callbacks. The building block of
/// run_validation and of detect.
struct row_stream {
  std::string path;
  angle_naming naming;
  unsigned threads = 2;
  std::function<void(double)> progress;
};
/// Parses every row. per_block(rows) runs on a worker thread with one block's rows, numbered
/// from 1 within the block, and returns a merge step; the merge steps run on the calling
/// thread in file order, each given the offset to add to the block's line numbers.
/// Returns the schema. Throws input_error (with the line in the file) for bad input.
using merge_step = std::function<void(long line_offset)>;
schema for_each_row_block(const row_stream& stream, input_format& format,
                          const std::function<void(const schema&)>& schema_ready,
                          const std::function<merge_step(std::vector<row>&&)>& per_block);

}  // namespace rotproof::validate
