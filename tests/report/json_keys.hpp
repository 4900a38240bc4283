/// @file
/// The keys of a JSON object in document order, for the emitters' key-order tests.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace rotproof::test {

inline std::vector<std::string> keys(const nlohmann::ordered_json& object) {
  std::vector<std::string> out;
  for (const auto& item : object.items()) out.push_back(item.key());
  return out;
}

}  // namespace rotproof::test
