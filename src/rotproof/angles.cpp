/// @file
/// Exact angle recognition by search over the 24 multiples of 15 degrees in a turn.
#include "rotproof/angles.hpp"

namespace rotproof {

int wrap_degrees(int degrees) {
  int d = ((degrees % 360) + 360) % 360;  // [0, 360)
  return d > 180 ? d - 360 : d;
}

std::optional<int> atan2_degrees(const exact& y, const exact& x) {
  if (x.is_zero() && y.is_zero()) return std::nullopt;
  for (int d = -165; d <= 180; d += 15) {
    const exact c = cos_degrees(d);
    const exact s = sin_degrees(d);
    // (x, y) is a positive multiple of (c, s): parallel, and pointing the same way.
    if (x * s == y * c && (x * c + y * s).sign() > 0) return d;
  }
  return std::nullopt;
}

std::optional<int> asin_degrees(const exact& s) {
  for (int d = -90; d <= 90; d += 15)
    if (sin_degrees(d) == s) return d;
  return std::nullopt;
}

std::optional<int> acos_degrees(const exact& c) {
  for (int d = 0; d <= 180; d += 15)
    if (cos_degrees(d) == c) return d;
  return std::nullopt;
}

}  // namespace rotproof
