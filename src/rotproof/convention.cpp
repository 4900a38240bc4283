/// @file
/// The conventions rotproof knows (today: heading-attitude-bank).
#include "rotproof/convention.hpp"

namespace rotproof {

std::string convention::sequence_string() const {
  std::string letters;
  for (const axis a : sequence) letters += "XYZ"[static_cast<int>(a)];
  return letters;
}

const convention& heading_attitude_bank() {
  static const convention value{"heading-attitude-bank",
                                {axis::y, axis::z, axis::x},
                                frame::intrinsic,
                                {"heading", "attitude", "bank"},
                                {"h", "a", "b"}};
  return value;
}

}  // namespace rotproof
