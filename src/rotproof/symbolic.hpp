/// @file
/// The symbolic rotation matrix of a convention (GiNaC), trig reduction, and the bridges
/// between GiNaC expressions and exact values. Outside proofs/, GiNaC is used by the core only
/// (here, and in polynomial_matrix, grid, jacobian and table_builder, which include this header).
#pragma once

#include "rotproof/convention.hpp"
#include "rotproof/exact_matrix.hpp"

#include <ginac/ginac.h>

#include <array>
#include <string>
#include <vector>

namespace rotproof {

/// cos and sin of each of the three angles as independent symbols (ch, sh, ca, sa, cb, sb for
/// heading-attitude-bank); identities are proved modulo c^2 + s^2 = 1 for each angle.
/// Each entry holds a GiNaC::realsymbol (kept as ex: copying symbols by value slices them);
/// a name always gives the same symbol, so equal conventions build equal expressions.
struct angle_symbols {
  std::array<GiNaC::ex, 3> cos;
  std::array<GiNaC::ex, 3> sin;
};
angle_symbols make_angle_symbols(const convention& conv);

/// The symbols, then m's entries row by row: a key under which results derived from m (its
/// Jacobian, its grid) can be kept and found again for a structurally equal matrix.
std::vector<GiNaC::ex> expression_key(const GiNaC::matrix& m, const angle_symbols& sym);

/// Rotation by the angle with cosine c and sine s about one coordinate axis (active,
/// right-handed: Rz = [[c, -s, 0], [s, c, 0], [0, 0, 1]]).
GiNaC::matrix elementary_rotation(axis about, const GiNaC::ex& c, const GiNaC::ex& s);

/// The convention's matrix as the product of its elementary rotations (transposed if passive).
GiNaC::matrix rotation_matrix(const convention& conv, const angle_symbols& sym);

/// Normal form modulo s^2 = 1 - c^2 for each angle: every sin symbol appears at degree 0 or 1.
/// An expression vanishes for all real angles exactly when its normal form is 0.
GiNaC::ex reduce_trig(const GiNaC::ex& e, const angle_symbols& sym);
GiNaC::matrix reduce_trig(const GiNaC::matrix& m, const angle_symbols& sym);

/// d/d(angle i) using dc/dθ = -s and ds/dθ = c.
GiNaC::ex diff_angle(const GiNaC::ex& e, const angle_symbols& sym, int i);

/// Substitutions cos/sin of each angle -> exact values of the given angles (degrees, multiples
/// of 15).
GiNaC::exmap angle_values(const angle_symbols& sym, const std::array<int, 3>& degrees);

/// Evaluates a matrix at exact angles. Throws std::invalid_argument if an entry does not
/// become a number of the field exact works in.
exact_matrix evaluate(const GiNaC::matrix& m, const angle_symbols& sym,
                      const std::array<int, 3>& degrees);
exact to_exact(const GiNaC::ex& e);
GiNaC::ex to_ex(const exact& value);
GiNaC::matrix to_ex(const exact_matrix& m);

/// The terms of e.expand() (none for 0), in GiNaC's order: callers that print must sort them.
std::vector<GiNaC::ex> expanded_terms(const GiNaC::ex& e);

/// A polynomial in the angle symbols with rational coefficients, printed in one fixed order
/// (graded, then by exponents in symbol order ch, sh, ca, sa, cb, sb), independent of GiNaC's
/// address-based term order. Throws std::invalid_argument for non-polynomials.
std::string canonical_string(const GiNaC::ex& e, const angle_symbols& sym);
std::string canonical_string(const GiNaC::matrix& m, const angle_symbols& sym);

}  // namespace rotproof
