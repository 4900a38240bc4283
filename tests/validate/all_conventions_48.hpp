/// @file
/// The 24 conventions, active then passive: what the validate tests loop over.
#pragma once

#include "rotproof/convention.hpp"

#include <vector>

namespace rotproof_test {

inline std::vector<rotproof::convention> all_48() {
  std::vector<rotproof::convention> out;
  for (bool passive : {false, true})
    for (rotproof::convention c : rotproof::all_conventions()) {
      c.passive = passive;
      out.push_back(c);
    }
  return out;
}

}  // namespace rotproof_test
