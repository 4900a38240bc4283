/// @file
/// The text and JSON of `rotproof convert`: which parts --to asks for, and how each is written.
#pragma once

#include "validate/convert.hpp"

#include <string>
#include <vector>

namespace rotproof::cli {

/// What --to selects: each representation, and which conventions' angles (all by default).
struct convert_selection {
  bool matrix = true, quaternion = true, axis_angle = true, rotvec = true;
  bool all_conventions = true;
  std::vector<std::string> convention_ids;  ///< the ids named by euler:NAME (both frames each)
  bool wants(const validate::converted_euler& e) const;
};

/// Parses --to ("matrix,quaternion,axis-angle,rotvec,euler,euler:NAME"); throws usage_error.
convert_selection parse_selection(const std::string& list);

/// `input` describes the input as given (for the first line).
std::string convert_text(const validate::conversion& c, const convert_selection& s, const std::string& input);
std::string convert_json(const validate::conversion& c, const convert_selection& s, const std::string& input);

}  // namespace rotproof::cli
