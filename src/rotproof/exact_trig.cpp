/// @file
/// Exact cosines and sines of multiples of 15 degrees and of their halves, tabulated once.
#include "rotproof/exact.hpp"

#include <array>
#include <stdexcept>
#include <string>

namespace rotproof {
namespace {

// cos of k * 15 degrees for k = 0..23, from the first quadrant by symmetry.
const std::array<exact, 24>& cos_table() {
  static const std::array<exact, 24> table = [] {
    const exact r2 = exact::sqrt_of(2);
    const exact r3 = exact::sqrt_of(3);
    const exact r6 = exact::sqrt_of(6);
    // cos 0, 15, ..., 90: cos 15 = (sqrt 6 + sqrt 2)/4, cos 75 = (sqrt 6 - sqrt 2)/4.
    const std::array<exact, 7> quadrant{exact(1),          (r6 + r2) * rational(1, 4), r3 * rational(1, 2),
                                        r2 * rational(1, 2), rational(1, 2),             (r6 - r2) * rational(1, 4),
                                        exact(0)};
    std::array<exact, 24> out;
    for (int k = 0; k < 24; ++k) {
      const int d = k <= 12 ? k : 24 - k;  // cos is even: fold (180, 360) onto (0, 180)
      out[static_cast<std::size_t>(k)] = d <= 6 ? quadrant[static_cast<std::size_t>(d)] : -quadrant[static_cast<std::size_t>(12 - d)];
    }
    return out;
  }();
  return table;
}

// cos of k * 7.5 degrees for k = 0..47; odd k via cos(a + 22.5) with a a multiple of 15.
const std::array<exact, 48>& half_cos_table() {
  static const std::array<exact, 48> table = [] {
    // cos 22.5 = t/2 and sin 22.5 = t (sqrt(2) - 1)/2 for t = sqrt(2 + sqrt(2)).
    const exact t = exact::nested_root();
    const exact c = t * rational(1, 2);
    const exact s = t * (exact::sqrt_of(2) - exact(1)) * rational(1, 2);
    std::array<exact, 48> out;
    for (int k = 0; k < 48; ++k) {
      if (k % 2 == 0) {
        out[static_cast<std::size_t>(k)] = cos_degrees(k / 2 * 15);
      } else {
        const int a = (k - 3) * 15 / 2;  // k * 7.5 = a + 22.5
        out[static_cast<std::size_t>(k)] = cos_degrees(a) * c - sin_degrees(a) * s;
      }
    }
    return out;
  }();
  return table;
}

int turn_index(int value, int per_turn) { return ((value % per_turn) + per_turn) % per_turn; }

void require_multiple_of_15(int degrees, const char* function) {
  if (degrees % 15 != 0) {
    throw std::domain_error(std::string(function) + ": " + std::to_string(degrees) + " is not a multiple of 15 degrees");
  }
}

}  // namespace

exact cos_degrees(int degrees) {
  require_multiple_of_15(degrees, "cos_degrees()");
  return cos_table()[static_cast<std::size_t>(turn_index(degrees / 15, 24))];
}

exact sin_degrees(int degrees) {
  require_multiple_of_15(degrees, "sin_degrees()");
  return cos_degrees(90 - degrees);  // sin t = cos(90 - t)
}

exact cos_half_degrees(int half_of) {
  require_multiple_of_15(half_of, "cos_half_degrees()");
  return half_cos_table()[static_cast<std::size_t>(turn_index(half_of / 15, 48))];
}

exact sin_half_degrees(int half_of) {
  require_multiple_of_15(half_of, "sin_half_degrees()");
  return cos_half_degrees(180 - half_of);  // sin(x/2) = cos(90 - x/2) = cos((180 - x)/2)
}

}  // namespace rotproof
