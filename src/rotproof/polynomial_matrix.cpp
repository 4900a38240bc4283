/// @file
/// Polynomials and polynomial matrices: reading from GiNaC once, evaluating exactly many times.
#include "rotproof/polynomial_matrix.hpp"

#include "rotproof/word_number.hpp"
#include "rotproof/grid.hpp"
#include "rotproof/parallel.hpp"

#include <algorithm>
#include <optional>
#include <stdexcept>

namespace rotproof {
namespace {

// sum_k p_k t_k over n terms on words (word_number.hpp), or nullopt when a word overflowed:
// on_grid sums products of cosines and sines this way, without exact's normalisation after
// each step, and makes one exact value per entry.
std::optional<exact> sum_on_words(const word_number<4>* p, const word_number<4>* t, std::size_t n) {
  // The first product starts the sum: a sum with 0/1 would scale it to a second denominator.
  if (n == 0) return exact();
  word_number<4> sum = p[0] * t[0];
  for (std::size_t k = 1; k < n; ++k) sum = sum + p[k] * t[k];
  if (!sum.fits()) return std::nullopt;
  return exact::from_words(sum);
}

}  // namespace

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

vanishing_test::vanishing_test(exact_polynomial p) : p_(std::move(p)) {
  for (std::size_t k = 0; k < 3; ++k) depends_[k] = p_.depends_on(k);
}

bool vanishing_test::operator()(const std::array<int, 3>& degrees) {
  std::array<int, 3> key = degrees;
  for (std::size_t k = 0; k < 3; ++k)
    if (!depends_[k]) key[k] = 0;
  if (has_last_ && key == last_key_) return last_;
  auto it = seen_.find(key);
  if (it == seen_.end()) it = seen_.emplace(key, p_.at(degrees).is_zero()).first;
  last_key_ = key;
  last_ = it->second;
  has_last_ = true;
  return last_;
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
  const auto columns = static_cast<std::size_t>(n);
  // An entry's factors, one per monomial, side by side in exact form and on words, and whether
  // all of them lie on words: the third angle's per grid value, and the product of the
  // coefficient with the first two angles' (shared by the n triples (a, b, *)).
  struct factors {
    std::vector<exact> values;
    std::vector<word_number<4>> words;
    bool on_words = true;
    void add(exact value) {
      words.push_back(value.words<4>());
      on_words = on_words && words.back().fits();
      values.push_back(std::move(value));
    }
  };
  std::array<std::vector<factors>, 9> third;  // [e][c]
  for (std::size_t e = 0; e < 9; ++e) {
    third[e].resize(columns);
    for (std::size_t c = 0; c < columns; ++c)
      for (const auto& mono : entries_[e].monomials())
        third[e][c].add(exact_polynomial::factor(mono.powers[2], static_cast<int>(c) * step));
  }
  const auto prefix_of = [&](std::size_t e, int a, int b) {
    factors p;
    for (const auto& mono : entries_[e].monomials())
      p.add(mono.coefficient * exact_polynomial::factor(mono.powers[0], a * step) *
            exact_polynomial::factor(mono.powers[1], b * step));
    return p;
  };
  const auto value_at = [&](std::size_t e, const factors& p, std::size_t c) {
    const factors& t = third[e][c];
    if (p.on_words && t.on_words) {
      if (std::optional<exact> on_words = sum_on_words(p.words.data(), t.words.data(), p.values.size()))
        return std::move(*on_words);
    }
    exact sum;
    for (std::size_t k = 0; k < p.values.size(); ++k) sum += p.values[k] * t.values[k];
    return sum;
  };
  // An Euler matrix has a column free of the third angle and a row free of the first (for
  // R_i(a) R_j(b) R_k(c): R e_k and e_i^T R), and a rotation polynomial shows it: such an entry
  // is evaluated once per (a, b), resp. once per (b, c), and copied, which leaves four of the
  // nine entries to evaluate at every triple.
  std::array<bool, 9> free_of_third{};
  std::array<bool, 9> free_of_first{};
  for (std::size_t e = 0; e < 9; ++e) {
    free_of_third[e] = !entries_[e].depends_on(2);
    free_of_first[e] = !free_of_third[e] && !entries_[e].depends_on(0);
  }
  // Every thread reads the coefficients and the third angle's factors. A value beyond the fast
  // form holds CLN numbers, whose reference counts are not thread-safe: then the work stays on
  // this thread (no rotation's polynomial has such a value; a test's odd matrix does).
  bool shared_reads_safe = true;
  for (std::size_t e = 0; e < 9; ++e) {
    for (const auto& mono : entries_[e].monomials()) shared_reads_safe = shared_reads_safe && mono.coefficient.in_fast_form();
    for (const factors& f : third[e])
      for (const exact& v : f.values) shared_reads_safe = shared_reads_safe && v.in_fast_form();
  }
  const std::size_t serial = static_cast<std::size_t>(n) * static_cast<std::size_t>(n) + 1;  // more than any loop's length
  std::array<std::vector<exact>, 9> by_second_and_third;  // [b * n + c], for entries free of the first angle
  for (std::size_t e = 0; e < 9; ++e)
    if (free_of_first[e]) by_second_and_third[e].resize(columns * columns);
  parallel_for(columns, shared_reads_safe ? 1 : serial, [&](std::size_t b) {
    for (std::size_t e = 0; e < 9; ++e) {
      if (!free_of_first[e]) continue;
      const factors p = prefix_of(e, 0, static_cast<int>(b));
      for (std::size_t c = 0; c < columns; ++c) by_second_and_third[e][b * columns + c] = value_at(e, p, c);
    }
  });
  // Those copies land in matrices that other threads fill: only values in the fast form (no
  // reference-counted CLN number) may be shared so; an entry with any other is evaluated at
  // every triple instead (no rotation's entry is such).
  for (std::size_t e = 0; e < 9; ++e) {
    if (!free_of_first[e]) continue;
    for (const exact& v : by_second_and_third[e]) {
      if (v.in_fast_form()) continue;
      free_of_first[e] = false;
      by_second_and_third[e].clear();
      break;
    }
  }
  // Each (a, b) fills its own n matrices: independent work, spread over the cores.
  parallel_for(static_cast<std::size_t>(n * n), shared_reads_safe ? 8 : serial, [&](std::size_t ab) {
    const int a = static_cast<int>(ab) / n;
    const int b = static_cast<int>(ab) % n;
    std::array<factors, 9> prefixes;
    std::array<exact, 9> fixed;  // the entries free of the third angle, at (a, b)
    for (std::size_t e = 0; e < 9; ++e) {
      if (free_of_first[e]) continue;
      prefixes[e] = prefix_of(e, a, b);
      if (free_of_third[e]) fixed[e] = value_at(e, prefixes[e], 0);
    }
    for (std::size_t c = 0; c < columns; ++c) {
      exact_matrix& m = slot(ab * columns + c);
      for (std::size_t e = 0; e < 9; ++e) {
        exact& entry = m[e / 3][e % 3];
        if (free_of_third[e]) {
          // Shared by this (a, b)'s matrices, which other threads read later: only in the fast
          // form (no reference-counted CLN number); anything else is made afresh for each.
          entry = fixed[e].in_fast_form() ? fixed[e] : value_at(e, prefixes[e], 0);
        } else if (free_of_first[e]) {
          entry = by_second_and_third[e][static_cast<std::size_t>(b) * columns + c];
        } else {
          entry = value_at(e, prefixes[e], c);
        }
      }
    }
  });
}

}  // namespace rotproof
