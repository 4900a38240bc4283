/// @file
/// The object validate and the conformance driver return to Python: the C++ verdicts kept as they
/// are, turned into Python values only when asked (a million passing rows cost nothing to return).
#pragma once

#include "validate/conformance.hpp"

#include <cstdint>
#include <map>
#include <string>

namespace rotproof::python {

struct validation_result {
  /// vectors is empty for a plain validate call; the driver's text then names each row's vector.
  validate::conformance_report report;
  std::map<std::string, std::uintptr_t> pointers;  ///< input_arrays::pointers of the call
  std::string text(long show_rows) const;
};

}  // namespace rotproof::python
