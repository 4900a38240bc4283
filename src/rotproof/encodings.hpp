/// @file
/// Exact quaternions and axis-angle pairs: building them, their canonical signs, and the
/// matrices they stand for.
#pragma once

#include "rotproof/convention.hpp"
#include "rotproof/exact_matrix.hpp"

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace rotproof {

struct quaternion {
  exact w, x, y, z;
  friend bool operator==(const quaternion& a, const quaternion& b) {
    return a.w == b.w && a.x == b.x && a.y == b.y && a.z == b.z;
  }
};

/// Rotation by an angle in [0, 180] about a unit axis. When the angle is a multiple of 15
/// degrees (angle_known) the unit axis is exact in the field (root = 1), except for some half
/// turns. Otherwise the unit axis may need one more square root: it is then axis * sqrt(root),
/// and the angle is known by its exact cosine.
struct axis_angle {
  exact_vector axis;       ///< the unit axis when root = 1; else its coefficients of sqrt(root)
  int angle_degrees = 0;   ///< valid when angle_known
  exact root = 1;          ///< 1, or sin^2(angle) off the lattice, or the half turn's largest axis component squared
  exact cos_angle = 1;     ///< cos(angle), always exact
  bool angle_known = true; ///< the angle is a multiple of 15 degrees
};

/// The i-th axis component as a canonical string: "sqrt(2)/2", or "(c)*sqrt(root)".
std::string axis_component(const axis_angle& aa, int i);
/// Appends axis_component(aa, i) to out, in place.
void append_axis_component(std::string& out, const axis_angle& aa, int i);

/// q or -q, whichever has its first non-zero component of (w, x, y, z) positive.
quaternion canonical_sign(const quaternion& q);

/// The half-angle quaternion of an Euler triple: the product of the elementary quaternions
/// (cos(t/2), sin(t/2) * axis) in the order the convention composes matrices. For
/// heading-attitude-bank this expands to w = c1c2c3 - s1s2s3, x = s1s2c3 + c1c2s3,
/// y = s1c2c3 + c1s2s3, z = c1s2c3 - s1c2s3. Precondition: angles are multiples of 15 degrees.
quaternion from_euler(const convention& conv, const std::array<int, 3>& degrees);

/// from_euler of each triple, written where slot(i) says for the i-th (called from several
/// threads, for distinct i), computed over the cores: triples that share the two angles
/// composed first share their product (the step-15 table has about 6,400 triples and about 300
/// such pairs), so most cost one elementary product instead of two. Written in place because a
/// vector of them, copied out and freed, cost more in fresh pages than the products saved.
void from_euler_each(const convention& conv, const std::vector<std::array<int, 3>>& triples,
                     const std::function<quaternion&(std::size_t)>& slot);

/// The active rotation matrix of a unit quaternion.
exact_matrix to_matrix(const quaternion& q);

/// Whether |q|^2 = 1 and to_matrix(q) = m, decided on machine words when q's components and
/// m's entries lie in Q(sqrt 2, sqrt 3, t) over powers of two and every step fits a word (every
/// half-angle quaternion and matrix of the 7.5-degree lattice); nullopt otherwise, and then
/// exact arithmetic decides.
std::optional<bool> unit_and_rebuilds_on_words(const quaternion& q, const exact_matrix& m);

/// Whether r |a|^2 = 1 and to_matrix(aa) = m, decided on machine words for every pair of the
/// 15-degree lattice (on it, off it, half turns). With sigma the factor of K(a) in to_matrix
/// (sin(t) sqrt(r); 0 for a half turn), Rodrigues' entries are m_ij = sigma K(a)_ij +
/// (1 - c) r a_i a_j and m_ii = 1 - (1 - c) r (a_j^2 + a_k^2); multiplied by mu^2 r they hold
/// exactly when R m_ij - S K(b)_ij = (1 - c) b_i b_j and R (m_ii - 1) = -(1 - c)(b_j^2 + b_k^2),
/// with b = mu r a, R = mu^2 r, S = mu sigma, and the length is |b|^2 = R. mu (1, or sigma when
/// r = 1) makes b small and dyadic: it clears an off-lattice axis' large odd denominators and
/// brings an axis beyond the fast form (sqrt(21)/7) back into it. nullopt when a value does not
/// fit (then exact arithmetic decides).
std::optional<bool> unit_and_rebuilds_on_words(const axis_angle& aa, const exact_matrix& m);

/// Rodrigues: R = I + sin(t) K + (1 - cos(t)) K^2, K the cross-product matrix of the axis.
exact_matrix to_matrix(const axis_angle& aa);

/// The axis-angle pair of a rotation matrix, canonical: angle in [0, 180]; axis (1, 0, 0) at 0;
/// at 180 the first non-zero axis component positive. Precondition: m is a rotation.
axis_angle to_axis_angle(const exact_matrix& m);

}  // namespace rotproof
