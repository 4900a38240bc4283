/// @file
/// An Euler-angle convention: which axes, in which order, about which frame, and the angle names.
#pragma once

#include <array>
#include <string>

namespace rotproof {

enum class axis { x = 0, y = 1, z = 2 };

/// intrinsic: each rotation is about the body's axes as already rotated (R = R1 * R2 * R3);
/// extrinsic: each is about the fixed world axes (R = R3 * R2 * R1).
enum class frame { intrinsic, extrinsic };

struct convention {
  std::string name;                      ///< e.g. "heading-attitude-bank"
  std::array<axis, 3> sequence;          ///< axes in the order the rotations are applied
  frame kind;                            ///< intrinsic or extrinsic
  std::array<std::string, 3> angle_names;    ///< in application order
  std::array<std::string, 3> angle_letters;  ///< one letter per angle, for symbols (ch, sa, ...)

  /// The axis sequence as letters, e.g. "YZX".
  std::string sequence_string() const;
  /// The matrix as a product, e.g. "Ry(heading) Rz(attitude) Rx(bank)".
  std::string product_string() const;
  std::string frame_string() const { return kind == frame::intrinsic ? "intrinsic" : "extrinsic"; }
};

/// Baker's heading-attitude-bank: x through the nose, y up, z along the right wing; heading
/// about y, then attitude about the new z, then bank about the newest x (intrinsic Y-Z'-X''),
/// so R = Ry(heading) * Rz(attitude) * Rx(bank). Canonical ranges: heading and bank in
/// (-180, 180], attitude in [-90, 90]; singular where cos(attitude) = 0, with bank = 0 there.
const convention& heading_attitude_bank();

}  // namespace rotproof
