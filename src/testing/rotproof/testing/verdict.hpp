/// @file
/// What every rotproof check in a test gives back, whatever the test framework: pass or fail and
/// validate's own text, so that a failing assertion reads like `rotproof validate`.
#pragma once

#include "validate/arrays.hpp"

#include <cstddef>
#include <sstream>
#include <string>

namespace rotproof::testing {

/// ok, and the text to show: on failure validate's rows (check, expected, found, error, likely
/// cause) and summary; on success its summary line (what a negated matcher shows).
struct verdict {
  bool ok = false;
  std::string text;
};

/// Angles in degrees or radians: what the angles a check is given, and those a function under
/// test takes or returns, are measured in.
enum class angle_unit { degrees, radians };

/// How validate's causes name the options a matcher takes (what to change when the angles' unit
/// is the mistake, the tolerance a row would pass at).
inline constexpr validate::option_words matcher_option_words{
    "a tolerance of ", "if the angles are radians, pass angle_unit::radians",
    "if the angles are degrees, pass angle_unit::degrees (the default)"};

namespace detail {

/// A tolerance as a description prints it: 1e-09.
inline std::string tolerance_string(double tolerance) {
  std::ostringstream s;
  s << tolerance;
  return s.str();
}

/// Numbers as a description prints them: (0.5, -0.5, 0.5, 0.5), 17 significant digits.
template <class Array>
std::string numbers_string(const Array& numbers, int count) {
  std::ostringstream s;
  s.precision(17);
  for (int k = 0; k < count; ++k) s << (k == 0 ? "(" : ", ") << numbers[std::size_t(k)];
  s << ")";
  return s.str();
}

/// validate_arrays on the arrays, its text prefixed with what the rows hold (the check's own
/// words for which representation is the value tested and which the expected one). Bad input
/// (a NaN, an infinity) is a failing verdict naming the entry, not an exception in the test.
inline verdict run_validate(const validate::rotation_arrays& arrays, const validate::check_options& options,
                            const std::string& layout_note, unsigned threads = 1, long show_rows = 5) {
  verdict v;
  try {
    const validate::array_validation result = validate::validate_arrays(arrays, options, threads);
    v.ok = result.ok();
    v.text = validate::verdict_text(result, options, show_rows);
  } catch (const validate::array_error& e) {
    v.ok = false;
    v.text = std::string("not checked: ") + e.what();
  }
  if (!layout_note.empty()) v.text = layout_note + "\n" + v.text;
  return v;
}

}  // namespace detail
}  // namespace rotproof::testing
