/// @file
/// The exact Euler decoder for every convention.
#include "rotproof/euler.hpp"

#include "rotproof/angles.hpp"

#include <optional>
#include <stdexcept>

namespace rotproof {
namespace {

int require_angle(const std::optional<int>& angle, const char* what, const exact_matrix& m) {
  if (!angle) {
    throw std::invalid_argument(std::string("to_canonical_angles(): ") + what + " angle of " + to_string(m) +
                                " is not a multiple of 15 degrees");
  }
  return *angle;
}

// +1 when (i, j, k) is a cyclic order of (x, y, z), -1 otherwise.
int parity(int i, int j) { return (j - i + 3) % 3 == 1 ? 1 : -1; }

struct decoded {
  std::array<int, 3> angles;
  bool singular;
};

// R = R_i(a) R_j(b) R_k(c) (k = i for proper Euler); c = 0 when singular.
decoded decode_intrinsic(const exact_matrix& m, const std::array<axis, 3>& seq) {
  const int i = static_cast<int>(seq[0]);
  const int j = static_cast<int>(seq[1]);
  const int k = 3 - i - j;  // the axis that is neither i nor j
  const exact e = parity(i, j);
  const bool proper = seq[0] == seq[2];
  if (proper) {
    const int b = require_angle(acos_degrees(m[i][i]), "middle", m);
    if (b == 0 || b == 180) return {{require_angle(atan2_degrees(e * m[k][j], m[j][j]), "first", m), b, 0}, true};
    return {{require_angle(atan2_degrees(m[j][i], -e * m[k][i]), "first", m), b,
             require_angle(atan2_degrees(m[i][j], e * m[i][k]), "third", m)},
            false};
  }
  const int b = require_angle(asin_degrees(e * m[i][k]), "middle", m);
  if (b == 90 || b == -90) return {{require_angle(atan2_degrees(e * m[k][j], m[j][j]), "first", m), b, 0}, true};
  return {{require_angle(atan2_degrees(-e * m[j][k], m[k][k]), "first", m), b,
           require_angle(atan2_degrees(-e * m[i][j], m[i][i]), "third", m)},
          false};
}

}  // namespace

bool in_canonical_ranges(const convention& conv, const std::array<int, 3>& d) {
  const auto outer = [](int a) { return a > -180 && a <= 180; };
  if (!outer(d[0]) || !outer(d[2])) return false;
  if (conv.is_proper_euler()) {
    if (d[1] < 0 || d[1] > 180) return false;
    return (d[1] != 0 && d[1] != 180) || d[2] == 0;
  }
  if (d[1] < -90 || d[1] > 90) return false;
  return (d[1] != 90 && d[1] != -90) || d[2] == 0;
}

std::array<int, 3> to_canonical_angles(const exact_matrix& active_or_passive, const convention& conv) {
  const exact_matrix m = conv.passive ? transpose(active_or_passive) : active_or_passive;
  if (conv.kind == frame::intrinsic) return decode_intrinsic(m, conv.sequence).angles;
  // Extrinsic (i, j, k) with angles (t1, t2, t3) is intrinsic (k, j, i) with (t3, t2, t1).
  const decoded reversed = decode_intrinsic(m, {conv.sequence[2], conv.sequence[1], conv.sequence[0]});
  if (!reversed.singular) return {reversed.angles[2], reversed.angles[1], reversed.angles[0]};
  // Singular: make t3 (the extrinsic third angle) the zero one. R^T = R_i(-t1) R_j(-t2) R_k(-t3)
  // is intrinsic (i, j, k), whose decoder zeroes its last angle -t3.
  const decoded transposed = decode_intrinsic(transpose(m), conv.sequence);
  const int y = transposed.angles[1];
  // t2 = -y, except that a half turn is its own inverse: -180 is written 180.
  const int middle = y == 180 ? 180 : -y;
  return {wrap_degrees(-transposed.angles[0]), middle, 0};
}

std::optional<std::array<int, 3>> canonical_among(const std::vector<std::array<int, 3>>& triples, const convention& conv) {
  std::optional<std::array<int, 3>> found;
  for (const std::array<int, 3>& t : triples) {
    const std::array<int, 3> wrapped{wrap_degrees(t[0]), wrap_degrees(t[1]), wrap_degrees(t[2])};
    if (!in_canonical_ranges(conv, wrapped)) continue;
    if (found) return std::nullopt;  // canonical angles are unique: two means a wrong input
    found = wrapped;
  }
  return found;
}

}  // namespace rotproof
