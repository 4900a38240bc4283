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

/// A certificate that p = d for real algebraic numbers in sqrt 2, sqrt 3 and r = sqrt(2 + sqrt 2):
/// the cofactors with p - d = qr (r^2 - (2 + sqrt 2)) + q2 (sqrt(2)^2 - 2) + q3 (sqrt(3)^2 - 3) as
/// polynomials in the radicals (Coq's `lra` checks it, the radicals taken as atoms). r occurs
/// in the step-45 quaternions only. Coq syntax, "0" when not needed.
struct coq_radical_cofactors {
  std::string qr = "0", q2 = "0", q3 = "0";
};

/// One orientation's encodings as Coq states them: the quaternion (w, x, y, z) and the
/// axis-angle pair (unit axis, angle in degrees) in Coq syntax, and the certificates that
/// each gives the orientation's matrix, entry by entry. At step 45 the quaternion only
/// (axis_angle false): the axes and angles need radicals these certificates do not cover.
struct coq_encoding {
  bool axis_angle = true;
  std::array<std::string, 4> quaternion;
  std::array<std::string, 3> axis;
  int angle_degrees = 0;
  std::array<std::array<coq_radical_cofactors, 3>, 3> quaternion_certificate;
  std::array<std::array<coq_radical_cofactors, 3>, 3> axis_angle_certificate;
};

/// The singularities theorem as Coq states it (polynomials in c1, s1, ..., s3, Coq syntax).
/// Each entry of the closed form is A cos t_k + B sin t_k + E in each angle t_k (the entries are
/// linear in each elementary rotation), with A, B, E free of t_k, so that its derivative in t_k
/// is B c_k - A s_k: Coq proves that from the derivatives of cos and sin, and the Gram matrix
/// J^T J of these columns reduces (certificates) to a normal form whose determinant is
/// 8 c2^2 (Tait-Bryan) or 8 s2^2 (proper Euler), t2 the middle angle.
struct coq_singularities {
  /// [k][i][j]: A, B and E of entry (i, j) in angle k.
  std::array<std::array<std::array<std::array<std::string, 3>, 3>, 3>, 3> linear;
  /// [k][i][j]: the derivative of entry (i, j) in angle k (column k of the Jacobian).
  std::array<std::array<std::array<std::string, 3>, 3>, 3> derivative;
  std::array<std::array<std::string, 3>, 3> gram;  ///< J^T J in normal form
  std::array<std::array<coq_cofactors, 3>, 3> gram_certificate;  ///< (J^T J)(k, l) = gram(k, l)
  coq_cofactors determinant_certificate;                          ///< det(gram) = 8 t^2
  bool sine = false;  ///< t = s2 (proper Euler), else c2
};

/// The data of `rotproof prove --emit coq`.
struct coq_input {
  convention conv;
  int step = 90;  ///< the grid step (the emitter supports 90, 45 and 30)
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
  coq_singularities singularities;
  std::vector<coq_encoding> encodings;  ///< one per orientation of the table, in table order; steps 90 and 45
  std::vector<std::string> theorems;  ///< state only these theorems' claims; empty: all
};

}  // namespace rotproof
