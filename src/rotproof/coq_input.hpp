/// @file
/// What the Coq proof script states and how each algebraic step is certified: plain data
/// (strings of polynomials, exact tables) that the proofs fill in (proofs/coq_input.hpp, with
/// GiNaC) and the report writes out (report/coq_script.hpp, without GiNaC).
#pragma once

#include "rotproof/convention.hpp"
#include "rotproof/orientation_table.hpp"

#include <array>
#include <string>
#include <vector>

namespace rotproof {

/// A certificate that p = d holds modulo s_i^2 + c_i^2 = 1 (i = 1, 2, 3): the cofactors q_i
/// with p - d = q1 (s1^2 + c1^2 - 1) + q2 (s2^2 + c2^2 - 1) + q3 (s3^2 + c3^2 - 1) as
/// polynomials, so that Coq's `ring` checks it and nothing has to be searched for. Each q_i
/// is a polynomial in c1, s1, c2, s2, c3, s3, printed in Coq syntax ("0" when not needed).
struct coq_cofactors {
  std::array<std::string, 3> q{"0", "0", "0"};
};

/// A certificate that p = d for real algebraic numbers in sqrt 2 and sqrt 3: the cofactors
/// with p - d = q2 (sqrt(2)^2 - 2) + q3 (sqrt(3)^2 - 3) as polynomials in sqrt(2) and sqrt(3)
/// (Coq's `field` checks it, the radicals taken as atoms). Coq syntax, "0" when not needed.
struct coq_radical_cofactors {
  std::string q2 = "0", q3 = "0";
};

/// One orientation's encodings as Coq states them: the quaternion (w, x, y, z) and the
/// axis-angle pair (unit axis, angle in degrees) in Coq syntax, and the certificates that
/// each gives the orientation's matrix, entry by entry.
struct coq_encoding {
  std::array<std::string, 4> quaternion;
  std::array<std::string, 3> axis;
  int angle_degrees = 0;
  std::array<std::array<coq_radical_cofactors, 3>, 3> quaternion_certificate;
  std::array<std::array<coq_radical_cofactors, 3>, 3> axis_angle_certificate;
};

/// The data of `rotproof prove --emit coq`.
struct coq_input {
  convention conv;
  int step = 90;  ///< the grid step (the emitter supports 90 and 45)
  /// The stated closed form, each entry a polynomial in c1, s1, c2, s2, c3, s3 (cosine and sine
  /// of the angles in application order), in Coq syntax, e.g. "-c1*s2*c3 + s1*s3".
  std::array<std::array<std::string, 3>, 3> closed_form;
  /// Certificates of (product of the elementary rotations)(i, j) = closed_form(i, j).
  std::array<std::array<coq_cofactors, 3>, 3> closed_form_certificate;
  /// Certificates of (C^T C)(i, j) = delta(i, j), C the closed form.
  std::array<std::array<coq_cofactors, 3>, 3> orthogonality_certificate;
  /// Certificate of det C = 1.
  coq_cofactors determinant_certificate;
  /// For each pole of the middle angle (Tait-Bryan 90 and -90, proper Euler 0 and 180): +1
  /// when R(t1, pole, t3) = R(t1 + t3, pole, 0), -1 when R(t1 - t3, pole, 0) (as derived by
  /// the gimbal-lock theorem).
  std::array<int, 2> poles{};
  std::array<int, 2> pole_signs{};
  orientation_table table;  ///< the step's table: orientations, their grid combinations, the group
  std::vector<coq_encoding> encodings;  ///< one per orientation of the table, in table order; step 90 only
  std::vector<std::string> theorems;  ///< state only these theorems' claims; empty: all
};

}  // namespace rotproof
