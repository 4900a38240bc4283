/// @file
/// Polynomials and polynomial matrices: reading from GiNaC once, evaluating exactly many times.
#include "rotproof/polynomial_matrix.hpp"

#include "rotproof/grid.hpp"
#include "rotproof/parallel.hpp"

#include <stdexcept>

namespace rotproof {

exact_polynomial::exact_polynomial(const GiNaC::ex& e, const angle_symbols& sym) {
  GiNaC::exmap ones;
  for (int k = 0; k < 3; ++k) {
    ones[sym.cos[k]] = 1;
    ones[sym.sin[k]] = 1;
  }
  for (const GiNaC::ex& t : expanded_terms(e)) {
    monomial mono;
    for (int k = 0; k < 3; ++k) mono.powers[static_cast<std::size_t>(k)] = {t.degree(sym.cos[k]), t.degree(sym.sin[k])};
    mono.coefficient = to_exact(t.subs(ones));  // throws for non-polynomials
    monomials_.push_back(mono);
  }
}

exact exact_polynomial::factor(const std::array<int, 2>& power, int degrees) {
  if (power[0] == 0 && power[1] == 0) return 1;
  // Rotation entries have degree one in each angle: start from the first factor, not from 1.
  const exact c = power[0] > 0 ? cos_degrees(degrees) : exact();
  const exact s = power[1] > 0 ? sin_degrees(degrees) : exact();
  exact f = power[0] > 0 ? c : s;
  for (int e = 1; e < power[0]; ++e) f *= c;
  for (int e = power[0] > 0 ? 0 : 1; e < power[1]; ++e) f *= s;
  return f;
}

exact exact_polynomial::at(const std::array<int, 3>& degrees) const {
  exact sum;
  for (const monomial& mono : monomials_) {
    exact term = mono.coefficient;
    for (std::size_t k = 0; k < 3; ++k) term *= factor(mono.powers[k], degrees[k]);
    sum += term;
  }
  return sum;
}

bool exact_polynomial::depends_on(std::size_t angle) const {
  for (const monomial& mono : monomials_)
    if (mono.powers[angle][0] > 0 || mono.powers[angle][1] > 0) return true;
  return false;
}

bool vanishing_test::operator()(const std::array<int, 3>& degrees) {
  std::array<int, 3> key = degrees;
  for (std::size_t k = 0; k < 3; ++k)
    if (!p_.depends_on(k)) key[k] = 0;
  auto it = seen_.find(key);
  if (it == seen_.end()) it = seen_.emplace(key, p_.at(degrees).is_zero()).first;
  return it->second;
}

polynomial_matrix::polynomial_matrix(const GiNaC::matrix& m, const angle_symbols& sym) {
  if (m.rows() != 3 || m.cols() != 3) throw std::invalid_argument("polynomial_matrix(): not 3x3");
  for (unsigned i = 0; i < 3; ++i)
    for (unsigned j = 0; j < 3; ++j) entries_.emplace_back(m(i, j), sym);
}

exact_matrix polynomial_matrix::at(const std::array<int, 3>& degrees) const {
  exact_matrix out;
  for (std::size_t e = 0; e < 9; ++e) out[e / 3][e % 3] = entries_[e].at(degrees);
  return out;
}

std::vector<exact_matrix> polynomial_matrix::on_grid(int step) const {
  std::vector<exact_matrix> out(grid_triples(step).size());  // validates step
  on_grid(step, [&out](std::size_t i) -> exact_matrix& { return out[i]; });
  return out;
}

void polynomial_matrix::on_grid(int step, const std::function<exact_matrix&(std::size_t)>& slot) const {
  require_grid_step(step);
  const int n = 360 / step;
  // Factors of the third angle, per entry, monomial and grid value.
  std::vector<std::vector<std::vector<exact>>> third(9);
  for (std::size_t e = 0; e < 9; ++e) {
    for (const auto& mono : entries_[e].monomials()) {
      std::vector<exact> values;
      for (int v = 0; v < n; ++v) values.push_back(exact_polynomial::factor(mono.powers[2], v * step));
      third[e].push_back(std::move(values));
    }
  }
  // Each (a, b) fills its own n matrices: independent work, spread over the cores.
  parallel_for(static_cast<std::size_t>(n * n), 8, [&](std::size_t ab) {
    const int a = static_cast<int>(ab) / n;
    const int b = static_cast<int>(ab) % n;
    // coefficient * f0(a) * f1(b), shared by the n triples (a, b, *).
    std::array<std::vector<exact>, 9> prefix;
    for (std::size_t e = 0; e < 9; ++e) {
      for (const auto& mono : entries_[e].monomials()) {
        prefix[e].push_back(mono.coefficient * exact_polynomial::factor(mono.powers[0], a * step) *
                            exact_polynomial::factor(mono.powers[1], b * step));
      }
    }
    for (int c = 0; c < n; ++c) {
      exact_matrix& m = slot(ab * static_cast<std::size_t>(n) + static_cast<std::size_t>(c));
      for (std::size_t e = 0; e < 9; ++e) {
        exact& entry = m[e / 3][e % 3];
        for (std::size_t k = 0; k < prefix[e].size(); ++k) entry += prefix[e][k] * third[e][k][static_cast<std::size_t>(c)];
      }
    }
  });
}

}  // namespace rotproof
