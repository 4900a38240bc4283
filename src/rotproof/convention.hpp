/// @file
/// Euler-angle conventions: which axes, in which order, about which frame, active or passive,
/// the angle names, and the spellings other libraries use for each.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace rotproof {

enum class axis { x = 0, y = 1, z = 2 };

/// intrinsic: each rotation is about the body's axes as already rotated (R = R1 * R2 * R3);
/// extrinsic: each is about the fixed world axes (R = R3 * R2 * R1).
enum class frame { intrinsic, extrinsic };

struct convention {
  std::string name;                          ///< display name, e.g. "heading-attitude-bank"
  std::string id;                            ///< canonical spelling, e.g. "intrinsic-YZX"
  std::array<axis, 3> sequence;              ///< axes in the order the rotations are applied
  frame kind = frame::intrinsic;
  bool passive = false;                      ///< frame rotation: the transposed matrix
  std::array<std::string, 3> angle_names;    ///< in application order
  std::array<std::string, 3> angle_letters;  ///< one short tag per angle, for symbols (ch, sa, ...)
  std::vector<std::string> aliases;          ///< other spellings, each checked against its library
  /// Where other libraries use this convention without a spelling --convention could take:
  /// "three.js Euler order 'YZX'", "Eigen eulerAngles(1, 2, 0)", "glm eulerAngleYZX" (each
  /// checked by tests/conventions and tests/package; their decoders may pick other ranges).
  std::vector<std::string> library_labels;

  /// The axis sequence as letters, e.g. "YZX".
  std::string sequence_string() const;
  /// The matrix as a product, e.g. "Ry(heading) Rz(attitude) Rx(bank)" (passive: "(...)^T").
  std::string product_string() const;
  std::string frame_string() const { return kind == frame::intrinsic ? "intrinsic" : "extrinsic"; }
  /// id, with ", passive" appended for frame rotations.
  std::string full_id() const { return passive ? id + ", passive" : id; }
  /// First and last axis equal (ZXZ, ...): the middle angle lies in [0, 180] and the
  /// singular set is sin(middle) = 0. Otherwise Tait-Bryan: middle in [-90, 90], cos(middle) = 0.
  bool is_proper_euler() const { return sequence[0] == sequence[2]; }
};

/// The product of a convention's three elementary rotations, given in application order: R1 R2 R3
/// for intrinsic (each about the already-rotated axes), R3 R2 R1 for extrinsic (each about the
/// fixed axes); mul(a, b) is the product a b. The one place that order is decided; passive (the
/// transpose) is the caller's.
template <class M, class Mul>
M compose(frame kind, const M& r1, const M& r2, const M& r3, Mul&& mul) {
  return kind == frame::intrinsic ? mul(mul(r1, r2), r3) : mul(mul(r3, r2), r1);
}

/// Baker's axis sequence: intrinsic Y-Z-X, active or passive (the passive matrix is the
/// transpose of the active one). Where his written-out formulas apply (the closed form, the
/// half-angle quaternion) the caller adds `!conv.passive` when the formula is the active one's.
bool is_heading_attitude_bank_sequence(const convention& conv);

/// Baker's heading-attitude-bank: x through the nose, y up, z along the right wing; heading
/// about y, then attitude about the new z, then bank about the newest x (intrinsic Y-Z'-X''),
/// so R = Ry(heading) * Rz(attitude) * Rx(bank). Canonical ranges: heading and bank in
/// (-180, 180], attitude in [-90, 90]; singular where cos(attitude) = 0, with bank = 0 there.
const convention& heading_attitude_bank();

/// The 24 active conventions: the 12 axis sequences (XYZ, XZY, YXZ, YZX, ZXY, ZYX, XYX, XZX,
/// YXY, YZY, ZXZ, ZYZ), each intrinsic then extrinsic. Angle names: heading/attitude/bank for
/// intrinsic YZX, yaw/pitch/roll for intrinsic ZYX (aerospace 3-2-1), roll/pitch/yaw for
/// extrinsic XYZ (robotics), alpha/beta/gamma otherwise.
const std::vector<convention>& all_conventions();

/// The convention a spelling names, passive when asked. Accepted, besides each convention's
/// aliases: "intrinsic-YZX" / "extrinsic-xyz" (any letter case); scipy's three letters
/// (uppercase intrinsic, lowercase extrinsic); transforms3d's "ryzx" (rotating = intrinsic) and
/// "syzx" (static = extrinsic); aerospace "3-2-1" digits (1 = x, 2 = y, 3 = z; intrinsic).
/// Throws std::invalid_argument naming the spelling when it names no convention.
convention find_convention(const std::string& spelling, bool passive = false);

}  // namespace rotproof
