/// @file
/// The conventions rotproof knows (today: heading-attitude-bank).
#include "rotproof/convention.hpp"

namespace rotproof {

std::string convention::sequence_string() const {
  std::string letters;
  for (const axis a : sequence) letters += "XYZ"[static_cast<int>(a)];
  return letters;
}

std::string convention::product_string() const {
  // Intrinsic rotations multiply left to right in application order, extrinsic right to left.
  std::string out;
  for (int k = 0; k < 3; ++k) {
    const int i = kind == frame::intrinsic ? k : 2 - k;
    if (k > 0) out += " ";
    out += std::string("R") + "xyz"[static_cast<int>(sequence[i])] + "(" + angle_names[i] + ")";
  }
  return out;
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
