/// @file
/// Symbolic expressions read once into polynomials in the angles' cosines and sines, then
/// evaluated at exact angles without GiNaC: the same substitution, thousands of times faster.
#pragma once

#include "rotproof/exact_matrix.hpp"
#include "rotproof/symbolic.hpp"

#include <array>
#include <functional>
#include <map>
#include <utility>
#include <vector>

namespace rotproof {

/// One polynomial in (cos, sin) of the three angles with exact coefficients.
class exact_polynomial {
 public:
  /// Reads a polynomial in sym's cosines and sines; throws std::invalid_argument otherwise.
  exact_polynomial(const GiNaC::ex& e, const angle_symbols& sym);
  /// The value at the given angles (multiples of 15 degrees).
  exact at(const std::array<int, 3>& degrees) const;
  /// Whether any term has a cosine or sine of this angle (0, 1 or 2): the value cannot change
  /// with an angle it does not contain.
  bool depends_on(std::size_t angle) const;

  struct monomial {
    exact coefficient;
    std::array<std::array<int, 2>, 3> powers;  ///< per angle: exponent of cos, of sin
  };
  const std::vector<monomial>& monomials() const { return monomials_; }
  /// cos(degrees)^power[0] * sin(degrees)^power[1].
  static exact factor(const std::array<int, 2>& power, int degrees);

 private:
  std::vector<monomial> monomials_;
};

/// Whether a polynomial vanishes at grid angles, deciding each once per distinct value of the
/// angles it contains (its value cannot change with the others): 24 evaluations at step 15 for
/// 8 cos^2(middle), not 13,824, while a polynomial in more angles is evaluated at more points.
/// Keeps its answers, so one thread at a time.
class vanishing_test {
 public:
  explicit vanishing_test(exact_polynomial p);
  bool operator()(const std::array<int, 3>& degrees);

 private:
  exact_polynomial p_;
  std::array<bool, 3> depends_{};  // on each angle, read once from the monomials
  std::map<std::array<int, 3>, bool> seen_;
  // The last answer: a table asks orientation after orientation, and neighbours mostly agree on
  // the angles a Jacobian depends on.
  std::array<int, 3> last_key_{};
  bool last_ = false;
  bool has_last_ = false;
};

/// A 3x3 matrix of such polynomials.
class polynomial_matrix {
 public:
  polynomial_matrix(const GiNaC::matrix& m, const angle_symbols& sym);

  /// The matrix at the given angles (multiples of 15 degrees).
  exact_matrix at(const std::array<int, 3>& degrees) const;

  /// The matrix at every grid triple, in grid_triples(step) order; the product of the first
  /// two angles' factors is shared by all triples that agree on them.
  std::vector<exact_matrix> on_grid(int step) const;
  /// The same, written where slot(i) says for the i-th triple (called from several threads,
  /// for distinct i): the grid is written once, in place, with no vector to move it out of.
  void on_grid(int step, const std::function<exact_matrix&(std::size_t)>& slot) const;

 private:
  std::vector<exact_polynomial> entries_;  ///< row-major
};

}  // namespace rotproof
