/// @file
/// Exact angle recognition by search over the 24 multiples of 15 degrees in a turn.
#include "rotproof/angles.hpp"

#include <cmath>

namespace rotproof {

int wrap_degrees(int degrees) {
  int d = ((degrees % 360) + 360) % 360;  // [0, 360)
  return d > 180 ? d - 360 : d;
}

namespace {

// (x, y) is a positive multiple of (cos d, sin d): parallel, and pointing the same way.
bool points_at(const exact& y, const exact& x, int d) {
  const exact c = cos_degrees(d);
  const exact s = sin_degrees(d);
  return x * s == y * c && (x * c + y * s).sign() > 0;
}

}  // namespace

std::optional<int> atan2_degrees(const exact& y, const exact& x) {
  if (x.is_zero() && y.is_zero()) return std::nullopt;
  // Lattice angles are 15 degrees apart and the rounding error of atan2 is far below that, so
  // the nearest lattice angle is the only candidate; it is still decided exactly. Only when it
  // fails (an angle off the lattice) are all 24 tried, so the answer never rests on rounding.
  const double guess = std::atan2(y.to_double(), x.to_double()) * 180.0 / 3.14159265358979323846;
  int nearest = static_cast<int>(std::lround(guess / 15.0)) * 15;
  if (nearest <= -180) nearest += 360;
  if (points_at(y, x, nearest)) return nearest;
  for (int d = -165; d <= 180; d += 15)
    if (points_at(y, x, d)) return d;
  return std::nullopt;
}

std::optional<int> asin_degrees(const exact& s) {
  // The decoder asks this of lattice sines: the nearest lattice angle to the rounded asin is
  // tried first (decided exactly), and the full search runs only when it fails.
  const double x = std::fmax(-1.0, std::fmin(1.0, s.to_double()));
  const int nearest = static_cast<int>(std::lround(std::asin(x) * 180.0 / 3.14159265358979323846 / 15.0)) * 15;
  if (nearest >= -90 && nearest <= 90 && sin_degrees(nearest) == s) return nearest;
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
