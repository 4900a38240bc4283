/// @file
/// validate and detect on arrays in memory instead of files: what a test (the C++ matchers, the
/// Python module) calls. The file readers turn text into the same rows and feed the same checks,
/// tallies and diagnosis, so both give the same verdicts, causes and summary.
#pragma once

#include "validate/cause_summary.hpp"
#include "validate/checks.hpp"
#include "validate/detect.hpp"
#include "validate/validation.hpp"

#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace rotproof::validate {

/// How a 3x3 (or 4x4) matrix lies in its row of the array: row-major (m00 m01 m02 m10 ...,
/// numpy's and scipy's as_matrix) or column-major (m00 m10 m20 m01 ..., how Eigen and glm store
/// their matrices).
enum class matrix_layout { row_major, column_major };
/// w first (w x y z; Eigen's coeffs are x y z w, its constructor w x y z) or last (x y z w,
/// scipy's as_quat default).
enum class quaternion_layout { scalar_first, scalar_last };

/// n rows of each representation given, every array contiguous and in C order (row i of an
/// array of k columns is data[k i .. k i + k - 1]); nothing is copied, the caller keeps the
/// memory alive during the call. A null pointer is a representation not given.
struct rotation_arrays {
  long rows = 0;
  const double* angles = nullptr;       ///< n x 3, the convention's order, degrees or radians as check_options says
  const double* matrices = nullptr;     ///< n x 9 (matrix_size 3) or n x 16 (4), laid out as `layout` says
  int matrix_size = 3;
  matrix_layout layout = matrix_layout::row_major;
  const double* quaternions = nullptr;  ///< n x 4
  quaternion_layout quaternion_order = quaternion_layout::scalar_first;
  const double* axis_angles = nullptr;  ///< n x 4: axis x, y, z, then the angle (degrees or radians, as the angles)
  const std::string* families = nullptr;  ///< optional: a label per row (a stress family), counted per label
};

/// Bad arrays: a size that is not 3 or 4, no representation at all, too few to compare (validate
/// needs two representations, or one to check on its own), a NaN or infinity. The message names
/// the array, the row and the column (0-based, numpy's indices): "quaternions[12, 3] is nan
/// (expected a finite number)".
struct array_error : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

/// The words of the C++ API for what a cause's text suggests (check_options::words; the
/// default is the command line's). The conformance drivers use these.
inline constexpr option_words api_option_words{
    "a tolerance of ", "if the angles are radians, set check_options::degrees = false",
    "if the angles are degrees, set check_options::degrees = true"};

/// What validate_arrays found. Row numbers are 0-based indices into the arrays: each outcome's
/// `line` and the summary's max_error_line are indices (max_error_line is 0 when there are no rows).
struct array_validation {
  validation_summary summary;
  std::vector<row_outcome> reported;  ///< every failing row and every row with notes, in order (up to keep_rows)
  cause_summary causes;               ///< over every failing row, kept or not
  schema layout;                      ///< which representations were given, with the convention's angle names
  bool ok() const { return summary.failed == 0; }
};

/// The checks of `rotproof validate` on arrays: the same verdicts, certified close calls, causes
/// and tolerance meaning (options.words: how the texts name the options; api_option_words for
/// C++ callers). threads 0: thread_budget(). keep_rows caps `reported` (the summary and
/// causes count every row). Throws array_error for bad arrays.
array_validation validate_arrays(const rotation_arrays& input, const check_options& options, unsigned threads = 0,
                                 long keep_rows = std::numeric_limits<long>::max());

/// The text `rotproof validate` prints for the same rows, with "row N" (0-based) for "line N":
/// the first show_rows failing rows in detail, notes, the causes at a glance, the summary line.
std::string verdict_text(const array_validation& result, const check_options& options, long show_rows = 5);
/// The same, each row named "row N (detail(N))".
std::string verdict_text(const array_validation& result, const check_options& options, long show_rows,
                         const std::function<std::string(long)>& row_detail);

/// `rotproof detect` on arrays: the conventions (active or passive, degrees or radians) that fit
/// every row of angles and a matrix or quaternion within tolerance. Throws array_error.
detect_result detect_arrays(const rotation_arrays& input, double tolerance, unsigned threads = 0);

}  // namespace rotproof::validate
