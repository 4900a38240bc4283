/// @file
/// The likely causes validate names for a failing row: a fixed list, each with a stable id (for
/// JSON and tests), a title (for the file's summary) and, per row, a text and one measure.
#pragma once

#include <limits>
#include <string>

namespace rotproof::validate {

enum class cause_kind : int {
  // Consistency: the representations are valid but disagree.
  transposed_matrix,
  conjugate_quaternion,
  quaternion_xyzw,
  degrees_as_radians,
  radians_as_degrees,
  inverse_rotation,           ///< an axis-angle alone of the other frame
  reversed_order,
  another_convention,
  pole_snapped,               ///< middle angle exactly at the pole, the matrix near it
  free_angle_forced_to_zero,  ///< near (not at) the pole, the third angle set to 0
  precision_lost_at_pole,     ///< asin/acos next to +-1: the middle angle off by ~1e-6 degrees
  // Validity (and rounding, which can fail either kind).
  reflection,
  uniform_scale,
  quaternion_not_normalised,
  axis_not_normalised,
  rounded_output,             ///< decimal output with few digits
  float32_output,             ///< every value a float32
};
constexpr int cause_kind_count = static_cast<int>(cause_kind::float32_output) + 1;

/// "transposed-matrix", "free-angle-forced-to-zero", ...
const char* cause_id(cause_kind kind);
/// What the summary calls the rows with this cause: "the transposed matrix (active and passive mixed up)".
const char* cause_title(cause_kind kind);
/// What the cause's measure is, for the summary's range ("degrees from the pole"), or "" when it has none.
const char* cause_measure_name(cause_kind kind);

struct cause {
  cause_kind kind;
  std::string text;  ///< for this row, with its numbers
  double measure = std::numeric_limits<double>::quiet_NaN();  ///< see cause_measure_name; NaN when none
};

}  // namespace rotproof::validate
