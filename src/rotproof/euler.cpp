/// @file
/// The exact heading-attitude-bank decoder and singular test.
#include "rotproof/euler.hpp"

#include "rotproof/angles.hpp"

#include <optional>
#include <stdexcept>

namespace rotproof {
namespace {

void require_heading_attitude_bank(const convention& conv, const char* function) {
  if (conv.sequence != heading_attitude_bank().sequence || conv.kind != frame::intrinsic) {
    throw std::invalid_argument(std::string(function) + ": convention " + conv.name +
                                " is not supported yet");
  }
}

int require_angle(const std::optional<int>& angle, const char* what, const exact_matrix& m) {
  if (!angle) {
    throw std::invalid_argument(std::string("to_canonical_angles(): ") + what + " of " + to_string(m) +
                                " is not a multiple of 15 degrees");
  }
  return *angle;
}

}  // namespace

bool is_singular(const convention& conv, const std::array<int, 3>& degrees) {
  require_heading_attitude_bank(conv, "is_singular()");
  return cos_degrees(degrees[1]).is_zero();
}

std::array<int, 3> to_canonical_angles(const exact_matrix& m, const convention& conv) {
  require_heading_attitude_bank(conv, "to_canonical_angles()");
  // R = Ry(h) Rz(a) Rx(b): m10 = sin a, (m00, -m20) = cos a (cos h, sin h),
  // (m11, -m12) = cos a (cos b, sin b).
  const int attitude = require_angle(asin_degrees(m[1][0]), "attitude", m);
  if (m[1][0] == exact(1) || m[1][0] == exact(-1)) {
    // Gimbal lock: only heading +- bank is determined; bank = 0 leaves
    // (m22, m02) = (cos h, sin h) at both poles.
    return {require_angle(atan2_degrees(m[0][2], m[2][2]), "heading", m), attitude, 0};
  }
  return {require_angle(atan2_degrees(-m[2][0], m[0][0]), "heading", m), attitude,
          require_angle(atan2_degrees(-m[1][2], m[1][1]), "bank", m)};
}

}  // namespace rotproof
