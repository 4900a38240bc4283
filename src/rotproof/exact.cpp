/// @file
/// Arithmetic, canonical printing and exact sign of exact numbers: a fast fixed-basis form for
/// Q(sqrt 2, sqrt 3, t) with small integers, and a general term map for everything else.
#include "rotproof/exact.hpp"

#include "rotproof/basis_product.hpp"

#include <cln/float.h>
#include <cln/integer.h>
#include <cln/integer_io.h>
#include <cln/rational.h>
#include <cln/real.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace rotproof {
namespace {

using term_map = std::map<radical, cln::cl_RA>;
__extension__ typedef __int128 wide;  // products of two 56-bit numbers, summed

// The fast form's basis: index r + 4 n stands for sqrt(radicands[r]) * t^n.
constexpr std::array<unsigned long, 4> radicands{1, 2, 3, 6};
constexpr std::int64_t fast_limit = std::int64_t{1} << 56;  // keeps every product sum inside 128 bits

// Branch-free: the arithmetic asks this of both operands of every product and sum.
inline bool all_zero(const std::array<std::int64_t, 8>& num) {
  return (num[0] | num[1] | num[2] | num[3] | num[4] | num[5] | num[6] | num[7]) == 0;
}

void negate(std::array<std::int64_t, 8>& num) {
  for (std::int64_t& n : num) n = -n;
}

int radicand_index(unsigned long n) {
  for (int i = 0; i < 4; ++i)
    if (radicands[static_cast<std::size_t>(i)] == n) return i;
  return -1;
}

unsigned long gcd_ul(unsigned long a, unsigned long b) {
  while (b != 0) {
    const unsigned long t = a % b;
    a = b;
    b = t;
  }
  return a;
}

wide gcd_wide(wide a, wide b) {
  if (a < 0) a = -a;
  if (b < 0) b = -b;
  while (b != 0) {
    const wide t = a % b;
    a = b;
    b = t;
  }
  return a;
}

std::string integer_string(const cln::cl_I& value) {
  // Word-sized integers (all of them in practice) without a stream: a stream per integer was
  // most of printing a value outside the fast form, as the axes sqrt(21)/7 of a step-15 table.
  if (cln::integer_length(value) <= 62) return std::to_string(cln::cl_I_to_long(value));
  std::ostringstream out;
  cln::fprintdecimal(out, value);
  return out.str();
}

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

unsigned long largest_prime_factor(unsigned long n) {
  unsigned long largest = 1;
  for (unsigned long p = 2; p * p <= n; ++p) {
    while (n % p == 0) {
      largest = p;
      n /= p;
    }
  }
  return n > 1 ? n : largest;
}

void add_into(term_map& terms, const radical& r, const cln::cl_RA& coefficient) {
  if (cln::zerop(coefficient)) return;
  auto [it, inserted] = terms.emplace(r, coefficient);
  if (inserted) return;
  it->second = it->second + coefficient;
  if (cln::zerop(it->second)) terms.erase(it);
}

term_map multiply_maps(const term_map& x, const term_map& y) {
  term_map product;
  for (const auto& [a, ca] : x) {
    for (const auto& [b, cb] : y) {
      // For square-free a, b with g = gcd(a, b): sqrt(a) * sqrt(b) = g * sqrt((a/g) * (b/g)).
      const unsigned long g = gcd_ul(a.radicand, b.radicand);
      const unsigned long n = (a.radicand / g) * (b.radicand / g);
      const cln::cl_RA c = ca * cb * cln::cl_RA(static_cast<long>(g));
      if (a.nested && b.nested) {
        // t^2 = 2 + sqrt(2): sqrt(n) t^2 = 2 sqrt(n) + sqrt(2 n).
        add_into(product, radical{n, false}, 2 * c);
        const unsigned long h = gcd_ul(n, 2);
        add_into(product, radical{(n / h) * (2 / h), false}, c * cln::cl_RA(static_cast<long>(h)));
      } else {
        add_into(product, radical{n, a.nested || b.nested}, c);
      }
    }
  }
  return product;
}

double basis_value(const radical& r) {
  static const double t = std::sqrt(2.0 + std::sqrt(2.0));
  return std::sqrt(static_cast<double>(r.radicand)) * (r.nested ? t : 1.0);
}

}  // namespace

// ---- representation -------------------------------------------------------------------

bool exact::to_fast(const term_map& terms, fast_form& out) {
  out = fast_form{};
  cln::cl_I denominator = 1;
  for (const auto& [r, c] : terms) {
    if (radicand_index(r.radicand) < 0) return false;
    denominator = cln::lcm(denominator, cln::denominator(c));
  }
  // The same bound as the arithmetic's (every entry below fast_limit = 2^56 in magnitude):
  // a value the fast form can hold must be held in it, however it was built, or == would
  // see two representations of one value.
  if (cln::integer_length(denominator) > 56) return false;
  out.den = cln::cl_I_to_long(denominator);
  for (const auto& [r, c] : terms) {
    const cln::cl_I n = cln::numerator(c * cln::cl_RA(denominator));
    if (cln::integer_length(cln::abs(n)) > 56) return false;
    out.num[static_cast<std::size_t>(radicand_index(r.radicand) + (r.nested ? 4 : 0))] = cln::cl_I_to_long(n);
  }
  return true;
}

void exact::set_terms(term_map terms) {
  fast_form f;
  if (to_fast(terms, f)) {
    release();
    fast_value_ = f;
  } else {
    set_general(std::move(terms));
  }
}

void exact::set_general(term_map terms) {
  general_block* b = new general_block{{1}, std::move(terms)};
  release();
  fast_value_ = fast_form{};
  std::memcpy(fast_value_.num.data(), &b, sizeof b);
  fast_value_.den = 0;
}

term_map exact::terms() const {
  if (!fast()) return general();
  term_map out;
  for (std::size_t k = 0; k < 8; ++k) {
    if (fast_value_.num[k] == 0) continue;
    out.emplace(radical{radicands[k % 4], k >= 4},
                cln::cl_RA(static_cast<long>(fast_value_.num[k])) / cln::cl_RA(static_cast<long>(fast_value_.den)));
  }
  return out;
}

namespace {

// Binary gcd: no division, which is what makes the common case cheap.
std::uint64_t gcd_u64(std::uint64_t a, std::uint64_t b) {
  if (a == 0) return b;
  if (b == 0) return a;
  const int shift = __builtin_ctzll(a | b);
  a >>= __builtin_ctzll(a);
  do {
    b >>= __builtin_ctzll(b);
    if (a > b) std::swap(a, b);
    b -= a;
  } while (b != 0);
  return a << shift;
}

std::uint64_t magnitude(std::int64_t n) { return n < 0 ? 0 - static_cast<std::uint64_t>(n) : static_cast<std::uint64_t>(n); }

// The OR of all magnitudes: zero exactly when all are, below 2^k exactly when all are.
std::uint64_t magnitude_bits(const std::array<std::int64_t, 8>& num) {
  std::uint64_t bits = 0;
  for (const std::int64_t n : num) bits |= magnitude(n);
  return bits;
}


// Reduces (num / den), den != 0, to lowest terms with den > 0 in 64 bits; false when it does
// not fit the fast form.
bool reduce_narrow(std::array<std::int64_t, 8>& num, std::int64_t den, std::int64_t& out_den) {
  std::uint64_t bits = magnitude_bits(num);
  if (bits == 0) {
    out_den = 1;
    return true;
  }
  const std::uint64_t den_magnitude = magnitude(den);
  if ((den_magnitude & (den_magnitude - 1)) == 0) {
    // Every cosine on the grid has a power-of-two denominator: then the gcd is the lowest set
    // bit of all entries together, and a shift divides (exactly, so an arithmetic shift, as
    // C++20 and GCC and Clang before it define it, keeps the sign). Exact shifts shift the
    // OR of the magnitudes alike, so it needs no second pass.
    const int shift = __builtin_ctzll(bits | den_magnitude);
    if (shift != 0) {
      den >>= shift;
      for (std::int64_t& n : num) n >>= shift;
      bits >>= shift;
    }
  } else {
    std::uint64_t g = den_magnitude;
    for (const std::int64_t n : num)
      if (n != 0 && g != 1) g = gcd_u64(g, magnitude(n));
    if (g != 1) {
      const auto d = static_cast<std::int64_t>(g);
      den /= d;
      for (std::int64_t& n : num) n /= d;
      bits = magnitude_bits(num);
    }
  }
  if (den < 0) {
    den = -den;
    negate(num);
  }
  if (den >= fast_limit || bits >= static_cast<std::uint64_t>(fast_limit)) return false;
  out_den = den;
  return true;
}

// As reduce_narrow, from 128-bit intermediates (products of two 56-bit numbers, summed).
bool reduce_fast(const std::array<wide, 8>& num, wide den, std::array<std::int64_t, 8>& out_num, std::int64_t& out_den) {
  constexpr wide limit64 = static_cast<wide>(INT64_MAX);
  bool narrow = den <= limit64 && den >= -limit64;
  for (const wide n : num) narrow = narrow && n <= limit64 && n >= -limit64;
  if (narrow) {
    for (std::size_t k = 0; k < 8; ++k) out_num[k] = static_cast<std::int64_t>(num[k]);
    return reduce_narrow(out_num, static_cast<std::int64_t>(den), out_den);
  }
  wide g = den;
  for (const wide n : num) g = gcd_wide(g, n);
  if (den < 0) g = -g;
  den /= g;
  if (den >= fast_limit) return false;
  for (std::size_t k = 0; k < 8; ++k) {
    const wide n = num[k] / g;
    if (n >= fast_limit || n <= -fast_limit) return false;
    out_num[k] = static_cast<std::int64_t>(n);
  }
  out_den = static_cast<std::int64_t>(den);
  return true;
}


}  // namespace

// ---- construction ---------------------------------------------------------------------

exact::exact(long value) {
  if (std::labs(value) < fast_limit) {
    fast_value_.num[0] = value;
  } else {
    set_terms(term_map{{radical{}, cln::cl_RA(value)}});
  }
}

exact::exact(const cln::cl_RA& value) {
  term_map terms;
  if (!cln::zerop(value)) terms.emplace(radical{}, value);
  set_terms(std::move(terms));
}

exact exact::nested_root() {
  exact t;
  t.fast_value_.num[4] = 1;
  return t;
}

exact rational(long p, long q) {
  // Small fractions (the 1/2 of every half-angle formula) straight into the fast form; CLN
  // for the rest, and for q = 0 (its division error).
  if (q != 0 && p > -fast_limit && p < fast_limit && q > -fast_limit && q < fast_limit) {
    const auto g = static_cast<long>(gcd_ul(static_cast<unsigned long>(std::labs(p)), static_cast<unsigned long>(std::labs(q))));
    exact result;
    result.fast_value_.num[0] = (q < 0 ? -p : p) / g;
    result.fast_value_.den = std::labs(q) / g;
    return result;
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

bool exact::is_zero() const {
  if (!fast()) return general().empty();
  return all_zero(fast_value_.num);
}

bool exact::general_equal(const exact& a, const exact& b) {
  // Each value has one representation: a fast form never equals a general one.
  return !a.fast() && !b.fast() && a.general() == b.general();
}

bool representation_less(const exact& a, const exact& b) {
  if (a.fast() != b.fast()) return a.fast();
  if (!a.fast()) {
    const term_map& x_terms = a.general();
    const term_map& y_terms = b.general();
    return std::lexicographical_compare(x_terms.begin(), x_terms.end(), y_terms.begin(), y_terms.end(),
                                        [](const auto& x, const auto& y) {
                                          if (x.first < y.first) return true;
                                          if (y.first < x.first) return false;
                                          return cln::compare(x.second, y.second) < 0;
                                        });
  }
  if (a.fast_value_.den != b.fast_value_.den) return a.fast_value_.den < b.fast_value_.den;
  return a.fast_value_.num < b.fast_value_.num;
}

namespace {

// Each word times its own odd constant, summed (independent products rather than one long
// chain of them), then the high bits folded down: cheap, and grid values differ in many words.
// Inline, for the print cache's look-ups.
inline std::size_t hash_words(const std::array<std::int64_t, 8>& num, std::int64_t den) {
  constexpr std::array<std::uint64_t, 9> k{0x9E3779B97F4A7C15ULL, 0xC2B2AE3D27D4EB4FULL, 0x165667B19E3779F9ULL,
                                           0xD6E8FEB86659FD93ULL, 0xFF51AFD7ED558CCDULL, 0xC4CEB9FE1A85EC53ULL,
                                           0x94D049BB133111EBULL, 0xBF58476D1CE4E5B9ULL, 0x2545F4914F6CDD1DULL};
  std::uint64_t h = static_cast<std::uint64_t>(den) * k[8];
  for (std::size_t i = 0; i < 8; ++i) h += static_cast<std::uint64_t>(num[i]) * k[i];
  h ^= h >> 31;
  h *= 0x9E3779B97F4A7C15ULL;
  h ^= h >> 29;
  return static_cast<std::size_t>(h);
}

}  // namespace

std::size_t exact::fast_form_hash::operator()(const fast_form& f) const { return hash_words(f.num, f.den); }

std::size_t exact::representation_hash() const {
  if (!fast()) return std::hash<std::string>()(to_string());  // rare: off the 7.5-degree lattice
  return fast_form_hash()(fast_value_);
}

bool exact::is_rational() const {
  if (fast()) return std::all_of(fast_value_.num.begin() + 1, fast_value_.num.end(), [](std::int64_t n) { return n == 0; });
  return general().empty() || (general().size() == 1 && general().begin()->first == radical{});
}

cln::cl_RA exact::rational_value() const {
  if (!is_rational()) throw std::domain_error("exact::rational_value(): value has a radical");
  if (fast()) return cln::cl_RA(static_cast<long>(fast_value_.num[0])) / cln::cl_RA(static_cast<long>(fast_value_.den));
  return general().empty() ? cln::cl_RA(0) : general().begin()->second;
}

double exact::to_double() const {
  double value = 0.0;
  if (fast()) {
    for (std::size_t k = 0; k < 8; ++k)
      if (fast_value_.num[k] != 0)
        value += static_cast<double>(fast_value_.num[k]) * basis_value(radical{radicands[k % 4], k >= 4});
    return value / static_cast<double>(fast_value_.den);
  }
  for (const auto& [r, c] : general()) value += cln::double_approx(c) * basis_value(r);
  return value;
}

int exact::sign() const {
  if (is_zero()) return 0;
  if (fast()) {
    int non_zero = 0;
    double sum = 0.0;
    double magnitude = 0.0;
    for (std::size_t k = 0; k < 8; ++k) {
      if (fast_value_.num[k] == 0) continue;
      ++non_zero;
      const double term = static_cast<double>(fast_value_.num[k]) * basis_value(radical{radicands[k % 4], k >= 4});
      sum += term;
      magnitude += std::fabs(term);
    }
    if (non_zero == 1) return sum < 0 ? -1 : 1;
    if (std::fabs(sum) > 1e-12 * magnitude) return sum < 0 ? -1 : 1;  // as for the general form below
  }
  const term_map terms = this->terms();
  if (terms.size() == 1) return cln::minusp(terms.begin()->second) ? -1 : 1;
  // Doubles first: each term is off by a few units in the last place, so a sum larger than
  // 1e-12 of the terms' total size has its true sign. Only a near-cancellation needs more.
  double sum = 0.0;
  double magnitude = 0.0;
  for (const auto& [r, c] : terms) {
    const double term = cln::double_approx(c) * basis_value(r);
    sum += term;
    magnitude += std::fabs(term);
  }
  if (std::fabs(sum) > 1e-12 * magnitude) return sum < 0 ? -1 : 1;
  // The value is non-zero, so evaluating at growing precision must eventually separate it
  // from zero by more than the evaluation error.
  for (unsigned long digits = 40;; digits *= 2) {
    const cln::float_format_t format = cln::float_format(digits);
    cln::cl_F total = cln::cl_float(cln::cl_I(0), format);
    cln::cl_F size = total;
    const cln::cl_F t = cln::sqrt(cln::cl_float(cln::cl_I(2), format) + cln::sqrt(cln::cl_float(cln::cl_I(2), format)));
    for (const auto& [r, c] : terms) {
      cln::cl_F root = cln::sqrt(cln::cl_float(cln::cl_I(static_cast<long>(r.radicand)), format));
      if (r.nested) root = root * t;
      const cln::cl_F term = cln::cl_float(c, format) * root;
      total = total + term;
      size = size + cln::abs(term);
    }
    const cln::cl_F bound = size * cln::cl_float(cln::expt(cln::cl_RA(10), -static_cast<long>(digits) + 5), format);
    if (cln::abs(total) > bound) return cln::minusp(total) ? -1 : 1;
  }
}

namespace {

// The canonical string from signed numerators over one denominator, terms in basis order.
template <typename Term>
std::string canonical_string(const std::vector<Term>& terms, const std::string& denominator, bool unit_denominator) {
  if (terms.empty()) return "0";
  std::string body;
  bool first = true;
  for (const Term& term : terms) {
    if (first) {
      if (term.negative) body += "-";
    } else {
      body += term.negative ? " - " : " + ";
    }
    first = false;
    std::string factors;
    if (term.basis.radicand != 1UL) factors = "sqrt(" + std::to_string(term.basis.radicand) + ")";
    if (term.basis.nested) factors += (factors.empty() ? "" : "*") + std::string("sqrt(2 + sqrt(2))");
    if (factors.empty()) {
      body += term.magnitude;
    } else {
      if (term.magnitude != "1") body += term.magnitude + "*";
      body += factors;
    }
  }
  if (unit_denominator) return body;
  return terms.size() == 1 ? body + "/" + denominator : "(" + body + ")/" + denominator;
}

struct printed_term {
  radical basis;
  bool negative;
  std::string magnitude;
};

}  // namespace

namespace {

void append_integer(std::string& out, std::uint64_t n) {
  std::array<char, 24> digits{};
  const auto end = std::to_chars(digits.data(), digits.data() + digits.size(), n).ptr;
  out.append(digits.data(), end);
}

// The fast form's canonical string, the same text canonical_string() gives, written straight
// into one string: reports print millions of these at step 15.
std::string fast_form_string(const std::array<std::int64_t, 8>& num, std::int64_t den) {
  const auto terms = std::count_if(num.begin(), num.end(), [](std::int64_t n) { return n != 0; });
  if (terms == 0) return "0";
  std::string out;  // most values ("0", "1", "sqrt(2)/2") fit the string's own buffer
  const bool grouped = terms > 1 && den != 1;
  if (grouped) out += '(';
  bool first = true;
  for (std::size_t k = 0; k < 8; ++k) {
    const std::int64_t n = num[k];
    if (n == 0) continue;
    if (first) {
      if (n < 0) out += '-';
    } else {
      out += n < 0 ? " - " : " + ";
    }
    first = false;
    const std::uint64_t size = magnitude(n);
    const unsigned long radicand = radicands[k % 4];
    const bool nested = k >= 4;
    if (radicand == 1 && !nested) {
      append_integer(out, size);
      continue;
    }
    if (size != 1) {
      append_integer(out, size);
      out += '*';
    }
    if (radicand != 1) {
      out += "sqrt(";
      append_integer(out, radicand);
      out += ')';
    }
    if (nested) out += radicand != 1 ? "*sqrt(2 + sqrt(2))" : "sqrt(2 + sqrt(2))";
  }
  if (grouped) out += ')';
  if (den != 1) {
    out += '/';
    append_integer(out, static_cast<std::uint64_t>(den));
  }
  return out;
}

}  // namespace

const std::string& exact::printed(const fast_form& f) {
  // One cache per thread (reports print on every core), so no locking; bounded, because a
  // long validate run may meet values without end. The reference lives until the next call.
  // Open addressing over a power of two of slots: a step-15 prove and table look up about
  // 400,000 values among a few thousand, and a node-based map's modulo and pointer chase
  // were most of each look-up.
  struct entry {
    bool used = false;
    fast_form key;
    std::string text;
  };
  struct cache {
    std::vector<entry> slots = std::vector<entry>(1024);
    std::size_t used = 0;
  };
  thread_local cache c;
  constexpr std::size_t most_slots = std::size_t{1} << 17;
  std::size_t mask = c.slots.size() - 1;
  std::size_t i = hash_words(f.num, f.den) & mask;
  for (; c.slots[i].used; i = (i + 1) & mask)
    if (c.slots[i].key == f) return c.slots[i].text;
  // Not there: keep the table at most half full, growing it (or starting afresh at the bound).
  if (2 * (c.used + 1) > c.slots.size()) {
    std::vector<entry> old;
    old.swap(c.slots);
    const bool full = old.size() >= most_slots;
    c.slots = std::vector<entry>(full ? old.size() : 2 * old.size());
    c.used = 0;
    mask = c.slots.size() - 1;
    if (!full) {
      for (entry& e : old) {
        if (!e.used) continue;
        std::size_t j = hash_words(e.key.num, e.key.den) & mask;
        while (c.slots[j].used) j = (j + 1) & mask;
        c.slots[j] = std::move(e);
        ++c.used;
      }
    }
    i = hash_words(f.num, f.den) & mask;
    while (c.slots[i].used) i = (i + 1) & mask;
  }
  entry& e = c.slots[i];
  e.used = true;
  e.key = f;
  e.text = fast_form_string(f.num, f.den);
  ++c.used;
  return e.text;
}

void exact::append_to(std::string& out) const {
  if (fast()) {
    out += printed(fast_value_);
  } else {
    out += to_string();
  }
}

std::string exact::to_string() const {
  // Reduced: gcd(all numerators, den) = 1, so den is the common denominator of the terms.
  if (fast()) return printed(fast_value_);
  const term_map terms = this->terms();
  cln::cl_I denominator = 1;
  for (const auto& term : terms) denominator = cln::lcm(denominator, cln::denominator(term.second));
  std::vector<printed_term> printed;
  for (const auto& [r, c] : terms) {
    const cln::cl_I numerator = cln::numerator(c * cln::cl_RA(denominator));
    printed.push_back({r, cln::minusp(numerator), integer_string(cln::abs(numerator))});
  }
  return canonical_string(printed, integer_string(denominator), denominator == 1);
}

// ---- arithmetic -----------------------------------------------------------------------

exact exact::operator-() const {
  exact result = *this;
  if (fast()) {
    negate(result.fast_value_.num);
  } else {
    term_map negated = general();
    for (auto& term : negated) term.second = -term.second;
    result.set_general(std::move(negated));
  }
  return result;
}

namespace {

// An integer below 2^27 in magnitude: the product of two stays below the fast form's 2^56.
bool small_integer_form(const std::array<std::int64_t, 8>& num, std::int64_t den) {
  if (den != 1 || magnitude(num[0]) >= (std::uint64_t{1} << 27)) return false;
  for (std::size_t k = 1; k < 8; ++k)
    if (num[k] != 0) return false;
  return true;
}

bool unit_integer_form(const std::array<std::int64_t, 8>& num, std::int64_t den) {
  return small_integer_form(num, den) && (num[0] == 1 || num[0] == -1);
}

}  // namespace

bool exact::dyadic_parts(std::array<std::int64_t, 8>& num, int& exponent) const {
  if (!fast()) return false;
  const std::int64_t den = fast_value_.den;  // > 0 in the fast form
  if ((den & (den - 1)) != 0) return false;
  num = fast_value_.num;
  exponent = __builtin_ctzll(static_cast<unsigned long long>(den));
  return true;
}

exact exact::from_parts(std::array<std::int64_t, 8> num, std::int64_t den) {
  if (den <= 0) throw std::domain_error("exact::from_parts(): the denominator must be positive");
  exact result;
  std::int64_t reduced_den = 1;
  const std::array<std::int64_t, 8> original = num;
  if (reduce_narrow(num, den, reduced_den)) {
    result.fast_value_.num = num;
    result.fast_value_.den = reduced_den;
    return result;
  }
  term_map terms;
  for (std::size_t k = 0; k < 8; ++k)
    if (original[k] != 0)
      add_into(terms, radical{radicands[k % 4], k >= 4},
               cln::cl_RA(static_cast<long>(original[k])) / cln::cl_RA(static_cast<long>(den)));
  result.set_terms(std::move(terms));
  return result;
}

bool exact::small_integer(long& value) const {
  if (!fast() || !small_integer_form(fast_value_.num, fast_value_.den)) return false;
  value = static_cast<long>(fast_value_.num[0]);
  return true;
}

exact& exact::operator+=(const exact& other) {
  if (fast() && other.fast()) {
    if (all_zero(other.fast_value_.num)) return *this;
    if (all_zero(fast_value_.num)) {
      fast_value_ = other.fast_value_;
      return *this;
    }
    if (small_integer_form(fast_value_.num, fast_value_.den) && small_integer_form(other.fast_value_.num, other.fast_value_.den)) {
      fast_value_.num[0] += other.fast_value_.num[0];  // below 2^28: still reduced and fast
      return *this;
    }
    const std::int64_t d1 = fast_value_.den;
    const std::int64_t d2 = other.fast_value_.den;
    fast_form result;
    if (d1 == d2) {
      // One denominator (the common case): entries below 2^56 cannot overflow when added.
      for (std::size_t k = 0; k < 8; ++k) result.num[k] = fast_value_.num[k] + other.fast_value_.num[k];
      if (reduce_narrow(result.num, d1, result.den)) {
        fast_value_ = result;
        return *this;
      }
    } else {
      // a/d1 + b/d2 = (a (d2/g) + b (d1/g)) / (d1 d2 / g)
      const auto g = static_cast<std::int64_t>(gcd_u64(static_cast<std::uint64_t>(d1), static_cast<std::uint64_t>(d2)));
      // On machine words when every scaled numerator stays below 2^61 (then their sums below
      // 2^62) and the common denominator below 2^62: grid values, over powers of two, always do.
      const auto bit_length = [](std::uint64_t bits) { return bits == 0 ? 0 : 64 - __builtin_clzll(bits); };
      const std::int64_t g1 = d2 / g;
      const std::int64_t g2 = d1 / g;
      const int f1_bits = bit_length(static_cast<std::uint64_t>(g1));
      const int f2_bits = bit_length(static_cast<std::uint64_t>(g2));
      if (bit_length(magnitude_bits(fast_value_.num)) + f1_bits <= 61 &&
          bit_length(magnitude_bits(other.fast_value_.num)) + f2_bits <= 61 && bit_length(static_cast<std::uint64_t>(d1)) + f1_bits <= 62) {
        for (std::size_t k = 0; k < 8; ++k) result.num[k] = fast_value_.num[k] * g1 + other.fast_value_.num[k] * g2;
        if (reduce_narrow(result.num, d1 * g1, result.den)) {
          fast_value_ = result;
          return *this;
        }
      }
      const wide f1 = g1;
      const wide f2 = g2;
      std::array<wide, 8> num{};
      for (std::size_t k = 0; k < 8; ++k) num[k] = fast_value_.num[k] * f1 + other.fast_value_.num[k] * f2;
      if (reduce_fast(num, static_cast<wide>(d1) * f1, result.num, result.den)) {
        fast_value_ = result;
        return *this;
      }
    }
  }
  term_map sum = terms();
  for (const auto& [r, c] : other.terms()) add_into(sum, r, c);
  set_terms(std::move(sum));
  return *this;
}

exact& exact::operator-=(const exact& other) { return *this += -other; }

exact& exact::operator*=(const exact& other) {
  if (fast() && other.fast()) {
    // Zeros fill most matrices (every quarter-turn one, the skew matrices of Rodrigues).
    if (all_zero(fast_value_.num)) return *this;
    if (all_zero(other.fast_value_.num)) {
      fast_value_ = fast_form{};
      return *this;
    }
    // Times +-1 (the coefficients of every rotation polynomial): a copy or a sign change.
    if (unit_integer_form(other.fast_value_.num, other.fast_value_.den)) {
      if (other.fast_value_.num[0] < 0) negate(fast_value_.num);
      return *this;
    }
    if (unit_integer_form(fast_value_.num, fast_value_.den)) {
      const bool negative = fast_value_.num[0] < 0;
      fast_value_ = other.fast_value_;
      if (negative) negate(fast_value_.num);
      return *this;
    }
    const bool small_other = small_integer_form(other.fast_value_.num, other.fast_value_.den);
    // Integers (every quarter-turn matrix entry): one product, nothing to reduce.
    if (small_other && small_integer_form(fast_value_.num, fast_value_.den)) {
      fast_value_.num[0] *= other.fast_value_.num[0];
      return *this;
    }
    // Times a small integer (the 2 of every doubled product): scale, then reduce.
    if (small_other && magnitude_bits(fast_value_.num) < (std::uint64_t{1} << 28)) {
      const std::int64_t k = other.fast_value_.num[0];
      std::array<std::int64_t, 8> scaled = fast_value_.num;
      for (std::int64_t& n : scaled) n *= k;  // below 2^28 * 2^27 = 2^55
      std::int64_t den = 1;
      if (reduce_narrow(scaled, fast_value_.den, den)) {
        fast_value_.num = scaled;
        fast_value_.den = den;
        return *this;
      }
    }
    fast_form result;
    // Below 2^26 each product is below 2^52; times a basis coefficient (at most 12) and summed
    // over at most 64 products it stays below 2^62, so 64 bits hold it (and den below 2^62).
    constexpr std::uint64_t small = std::uint64_t{1} << 26;
    constexpr std::int64_t small_den = std::int64_t{1} << 31;
    if ((magnitude_bits(fast_value_.num) | magnitude_bits(other.fast_value_.num)) < small &&
        fast_value_.den < small_den && other.fast_value_.den < small_den) {
      result.num = basis::multiply_nested<std::int64_t>(fast_value_.num, other.fast_value_.num);
      if (reduce_narrow(result.num, fast_value_.den * other.fast_value_.den, result.den)) {
        fast_value_ = result;
        return *this;
      }
    } else if (reduce_fast(basis::multiply_nested<wide>(fast_value_.num, other.fast_value_.num),
                           static_cast<wide>(fast_value_.den) * other.fast_value_.den, result.num, result.den)) {
      fast_value_ = result;
      return *this;
    }
  }
  set_terms(multiply_maps(terms(), other.terms()));
  return *this;
}

namespace {

// The field automorphism that negates one generator: t (basis 4..7), sqrt(3) (radicands 3, 6)
// or sqrt(2) (radicands 2, 6), applied to the fast form's numerators.
std::array<std::int64_t, 8> conjugate_numerators(std::array<std::int64_t, 8> num, int generator) {
  for (std::size_t k = 0; k < 8; ++k) {
    const std::size_t r = k % 4;
    const bool flips = generator == 0 ? k >= 4 : generator == 1 ? (r == 2 || r == 3) : (r == 1 || r == 3);
    if (flips) num[k] = -num[k];
  }
  return num;
}

}  // namespace

exact exact::inverse() const {
  if (is_zero()) throw std::domain_error("exact::inverse(): division by zero");
  if (fast()) {
    // x * conj_t(x) has no t; times its sqrt(3)-conjugate, no sqrt(3); times its
    // sqrt(2)-conjugate, a rational r. So 1/x = (product of the three conjugates) / r.
    exact norm = *this;
    exact cofactor = 1;
    bool stayed_fast = true;
    for (int generator = 0; generator < 3 && stayed_fast; ++generator) {
      exact conjugate;
      conjugate.fast_value_.den = norm.fast_value_.den;
      conjugate.fast_value_.num = conjugate_numerators(norm.fast_value_.num, generator);
      if (conjugate.fast_value_.num == norm.fast_value_.num) continue;  // no such generator in it
      cofactor *= conjugate;
      norm *= conjugate;
      stayed_fast = norm.fast() && cofactor.fast();
    }
    if (stayed_fast && norm.is_rational()) {
      // 1 / (p/q) = q/p, still in lowest terms; the sign moves to the numerator.
      const std::int64_t p = norm.fast_value_.num[0];
      exact reciprocal;
      reciprocal.fast_value_.num[0] = p < 0 ? -norm.fast_value_.den : norm.fast_value_.den;
      reciprocal.fast_value_.den = p < 0 ? -p : p;
      return cofactor * reciprocal;
    }
  }
  const term_map terms = this->terms();
  if (terms.size() == 1 && !terms.begin()->first.nested) {
    // 1 / (c * sqrt(n)) = sqrt(n) / (c * n)
    const auto& [r, c] = *terms.begin();
    exact result;
    result.set_terms(term_map{{r, cln::cl_RA(1) / (c * cln::cl_RA(static_cast<long>(r.radicand)))}});
    return result;
  }
  // Split x = a + b*g for the top generator g (t if any term has it, else sqrt(p) for the
  // largest prime p in any radicand), a and b free of g. Then x * (a - b*g) = a^2 - g^2 b^2
  // has one generator fewer; recurse on it.
  const bool nested = std::any_of(terms.begin(), terms.end(), [](const auto& t) { return t.first.nested; });
  unsigned long p = 1;
  if (!nested) {
    for (const auto& term : terms) p = std::max(p, largest_prime_factor(term.first.radicand));
  }
  term_map a_terms;
  term_map b_terms;
  for (const auto& [r, c] : terms) {
    if (nested ? r.nested : r.radicand % p == 0) {
      b_terms.emplace(radical{nested ? r.radicand : r.radicand / p, false}, c);
    } else {
      a_terms.emplace(r, c);
    }
  }
  exact a;
  a.set_terms(std::move(a_terms));
  exact b;
  b.set_terms(std::move(b_terms));
  exact g;
  g.set_terms(term_map{{nested ? radical{1, true} : radical{p, false}, cln::cl_RA(1)}});
  const exact conjugate = a - b * g;
  const exact norm = a * a - g * g * b * b;
  return conjugate * norm.inverse();
}

exact& exact::operator/=(const exact& other) { return *this *= other.inverse(); }

}  // namespace rotproof
