/// @file
/// exact's two forms: construction, conversion between the fast form and the term map (one
/// representation per value), and the queries that read the representation.
#include "rotproof/exact.hpp"

#include "rotproof/exact_terms.hpp"

#include <cln/integer.h>
#include <cln/rational.h>

#include <algorithm>
#include <functional>
#include <limits>
#include <stdexcept>

namespace rotproof {

using exact_terms::term_map;

namespace {

// n = f^2 * m with m square-free; radicands here are small, so trial division is enough.
void split_square(cln::cl_I n, cln::cl_I& f, cln::cl_I& m) {
  f = 1;
  m = 1;
  for (cln::cl_I p = 2; p * p <= n; p = p + 1) {
    while (cln::zerop(cln::mod(n, p * p))) {
      n = cln::exquo(n, p * p);
      f = f * p;
    }
    if (cln::zerop(cln::mod(n, p))) {
      n = cln::exquo(n, p);
      m = m * p;
    }
  }
  m = m * n;
}

unsigned long to_radicand(const cln::cl_I& m) {
  if (cln::integer_length(m) > 62) throw std::overflow_error("exact: radicand too large");
  return cln::cl_I_to_ulong(m);
}

cln::cl_I to_cln(std::int64_t n) { return cln::cl_I(static_cast<long>(n)); }

cln::cl_I to_cln(int128 n) {
  // Two 64-bit halves: CLN has no 128-bit constructor.
  const uint128 size = words::magnitude(n);
  const cln::cl_I high = cln::cl_I(static_cast<unsigned long>(static_cast<std::uint64_t>(size >> 64)));
  const cln::cl_I low = cln::cl_I(static_cast<unsigned long>(static_cast<std::uint64_t>(size)));
  const cln::cl_I value = cln::ash(high, 64) + low;
  return n < 0 ? -value : value;
}

// The term map of words that fit.
template <typename Word>
term_map terms_of(const word_number<8, Word>& w) {
  term_map terms;
  const cln::cl_I den = to_cln(w.den());
  for (std::size_t k = 0; k < 8; ++k)
    if (w.num()[k] != 0) exact_terms::add_into(terms, exact_terms::radical_of(k), cln::cl_RA(to_cln(w.num()[k])) / den);
  return terms;
}

}  // namespace

// ---- the two forms --------------------------------------------------------------------

void detail::shared_terms::drop() noexcept {
  if (block_->references.fetch_sub(1, std::memory_order_acq_rel) == 1) delete block_;
  block_ = nullptr;
}

bool exact::to_fast(const term_map& terms, fast_form& out) {
  out = fast_form{};
  cln::cl_I denominator = 1;
  for (const auto& [r, c] : terms) {
    if (exact_terms::index_of(r) < 0) return false;
    denominator = cln::lcm(denominator, cln::denominator(c));
  }
  int num_bits = 0;
  std::array<cln::cl_I, 8> num;
  for (const auto& [r, c] : terms) {
    const cln::cl_I n = cln::numerator(c * cln::cl_RA(denominator));
    num_bits = std::max(num_bits, static_cast<int>(cln::integer_length(cln::abs(n))));
    num[static_cast<std::size_t>(exact_terms::index_of(r))] = n;
  }
  if (!fits_fast_form(num_bits, static_cast<int>(cln::integer_length(denominator)))) return false;
  out.den = cln::cl_I_to_long(denominator);
  for (std::size_t k = 0; k < 8; ++k) out.num[k] = cln::cl_I_to_long(num[k]);
  return true;
}

void exact::set_general(term_map terms) {
  fast_ = fast_form{};
  general_ = general_form(std::move(terms));
}

void exact::set_terms(term_map terms) {
  fast_form f;
  if (to_fast(terms, f)) {
    set_fast(f);
  } else {
    set_general(std::move(terms));
  }
}

exact exact::from_wide_words(const word_number<8, std::int64_t>& w) {
  exact result;
  if (w.reduce_into(result.fast_.num, result.fast_.den, fast_bits)) return result;
  result.set_terms(terms_of(w));
  return result;
}

exact exact::from_wide_words(const word_number<8, int128>& w) {
  exact result;
  if (w.reduce_into(result.fast_.num, result.fast_.den, fast_bits)) return result;
  result.set_terms(terms_of(w));
  return result;
}

exact exact::from_parts(const std::array<std::int64_t, 8>& num, std::int64_t den) {
  if (den <= 0) throw std::domain_error("exact::from_parts(): the denominator must be positive");
  const word_number<8> w(num, den);
  if (w.fits()) return from_words(w);
  return from_words(word_number<8, int128>(word_number<8, int128>::numerators{num[0], num[1], num[2], num[3], num[4],
                                                                             num[5], num[6], num[7]},
                                           den));
}

term_map exact::terms() const {
  const fast_form* f = fast();
  if (f == nullptr) return general();
  term_map out;
  for (std::size_t k = 0; k < 8; ++k) {
    if (f->num[k] == 0) continue;
    out.emplace(exact_terms::radical_of(k), cln::cl_RA(to_cln(f->num[k])) / to_cln(f->den));
  }
  return out;
}

// ---- construction ---------------------------------------------------------------------

void exact::set_large_integer(long value) { set_terms(term_map{{radical{}, cln::cl_RA(value)}}); }

exact::exact(const cln::cl_RA& value) {
  term_map terms;
  if (!cln::zerop(value)) terms.emplace(radical{}, value);
  set_terms(std::move(terms));
}

exact exact::nested_root() {
  fast_form t;
  t.num[4] = 1;
  exact result;
  result.set_fast(t);
  return result;
}

exact rational(long p, long q) {
  // Small fractions (the 1/2 of every half-angle formula) on words; CLN for q = 0 (its
  // division error) and for the most negative long, which has no negation.
  constexpr long least = std::numeric_limits<long>::min();
  if (q != 0 && p != least && q != least) {
    const word_number<1> w(word_number<1>::numerators{q < 0 ? -p : p}, q < 0 ? -q : q);
    if (w.fits()) return exact::from_words(w);
  }
  return exact(cln::cl_RA(p) / cln::cl_RA(q));
}

exact exact::sqrt_of(const cln::cl_RA& r) {
  if (cln::minusp(r)) throw std::domain_error("exact::sqrt_of(): negative argument");
  exact result;
  if (cln::zerop(r)) return result;
  // sqrt(p/q) = sqrt(p*q)/q, and p*q = f^2 * m.
  const cln::cl_I p = cln::numerator(r);
  const cln::cl_I q = cln::denominator(r);
  cln::cl_I f;
  cln::cl_I m;
  split_square(p * q, f, m);
  result.set_terms(term_map{{radical{to_radicand(m), false}, cln::cl_RA(f) / cln::cl_RA(q)}});
  return result;
}

// ---- queries --------------------------------------------------------------------------

bool exact::general_equal(const exact& a, const exact& b) {
  // Each value has one representation: a fast form never equals a general one.
  if (a.general_.empty_handle() || b.general_.empty_handle()) return false;
  return a.general_.same_block(b.general_) || a.general() == b.general();
}

bool representation_less(const exact& a, const exact& b) {
  const exact::fast_form* x = a.fast();
  const exact::fast_form* y = b.fast();
  if ((x != nullptr) != (y != nullptr)) return x != nullptr;
  if (x == nullptr) {
    const term_map& x_terms = a.general();
    const term_map& y_terms = b.general();
    return std::lexicographical_compare(x_terms.begin(), x_terms.end(), y_terms.begin(), y_terms.end(),
                                        [](const auto& s, const auto& t) {
                                          if (s.first < t.first) return true;
                                          if (t.first < s.first) return false;
                                          return cln::compare(s.second, t.second) < 0;
                                        });
  }
  if (x->den != y->den) return x->den < y->den;
  return x->num < y->num;
}

std::size_t exact::representation_hash() const {
  if (const fast_form* f = fast()) return exact_terms::hash_words(f->num, f->den);
  return std::hash<std::string>()(to_string());  // rare: off the 7.5-degree lattice
}

bool exact::is_rational() const {
  if (const fast_form* f = fast()) return std::all_of(f->num.begin() + 1, f->num.end(), [](std::int64_t n) { return n == 0; });
  return general().empty() || (general().size() == 1 && general().begin()->first == radical{});
}

cln::cl_RA exact::rational_value() const {
  if (!is_rational()) throw std::domain_error("exact::rational_value(): value has a radical");
  if (const fast_form* f = fast()) return cln::cl_RA(to_cln(f->num[0])) / to_cln(f->den);
  return general().empty() ? cln::cl_RA(0) : general().begin()->second;
}

}  // namespace rotproof
