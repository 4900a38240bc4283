/// @file
/// exact's canonical printed form, and the per-thread cache of the fast forms' strings.
#include "rotproof/exact.hpp"

#include "rotproof/exact_terms.hpp"

#include <cln/integer.h>
#include <cln/integer_io.h>
#include <cln/rational.h>

#include <algorithm>
#include <charconv>
#include <sstream>
#include <vector>

namespace rotproof {
namespace {

std::string integer_string(const cln::cl_I& value) {
  // Word-sized integers (all of them in practice) without a stream: a stream per integer was
  // most of printing a value outside the fast form, as the axes sqrt(21)/7 of a step-15 table.
  if (cln::integer_length(value) <= 62) return std::to_string(cln::cl_I_to_long(value));
  std::ostringstream out;
  cln::fprintdecimal(out, value);
  return out.str();
}

void append_integer(std::string& out, std::uint64_t n) {
  std::array<char, 24> digits{};
  const auto end = std::to_chars(digits.data(), digits.data() + digits.size(), n).ptr;
  out.append(digits.data(), end);
}

// One term of the canonical string: a signed magnitude (already printed) times a basis element.
void append_term(std::string& out, bool first, bool negative, const std::string& magnitude, const radical& basis) {
  if (first) {
    if (negative) out += '-';
  } else {
    out += negative ? " - " : " + ";
  }
  if (basis.radicand == 1 && !basis.nested) {
    out += magnitude;
    return;
  }
  if (magnitude != "1") {
    out += magnitude;
    out += '*';
  }
  if (basis.radicand != 1) {
    out += "sqrt(";
    append_integer(out, basis.radicand);
    out += ')';
  }
  if (basis.nested) out += basis.radicand != 1 ? "*sqrt(2 + sqrt(2))" : "sqrt(2 + sqrt(2))";
}

// The canonical string from terms in basis order: (signed magnitude, basis) over one
// denominator, parenthesised when there are several terms and a denominator.
template <typename Terms>
std::string canonical_string(const Terms& terms, const std::string& denominator) {
  if (terms.empty()) return "0";
  std::string out;  // most values ("0", "1", "sqrt(2)/2") fit the string's own buffer
  const bool grouped = terms.size() > 1 && denominator != "1";
  if (grouped) out += '(';
  bool first = true;
  for (const auto& [negative, magnitude, basis] : terms) {
    append_term(out, first, negative, magnitude, basis);
    first = false;
  }
  if (grouped) out += ')';
  if (denominator != "1") {
    out += '/';
    out += denominator;
  }
  return out;
}

struct printed_term {
  bool negative;
  std::string magnitude;
  radical basis;
};

std::string fast_form_string(const std::array<std::int64_t, 8>& num, std::int64_t den) {
  std::vector<printed_term> terms;
  for (std::size_t k = 0; k < 8; ++k) {
    if (num[k] == 0) continue;
    std::string magnitude;
    append_integer(magnitude, words::magnitude(num[k]));
    terms.push_back({num[k] < 0, std::move(magnitude), exact_terms::radical_of(k)});
  }
  std::string denominator;
  append_integer(denominator, static_cast<std::uint64_t>(den));
  return canonical_string(terms, denominator);
}

}  // namespace

void exact::append_fast(const fast_form& f, std::string& out) {
  // One cache per thread (reports print on every core), so no locking; bounded, because a
  // long validate run may meet values without end. Open addressing over a power of two of
  // slots, kept at most half full: a report prints few distinct values very many times.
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
  std::size_t i = exact_terms::hash_words(f.num, f.den) & mask;
  for (; c.slots[i].used; i = (i + 1) & mask)
    if (c.slots[i].key == f) {
      out += c.slots[i].text;
      return;
    }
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
        std::size_t j = exact_terms::hash_words(e.key.num, e.key.den) & mask;
        while (c.slots[j].used) j = (j + 1) & mask;
        c.slots[j] = std::move(e);
        ++c.used;
      }
    }
    i = exact_terms::hash_words(f.num, f.den) & mask;
    while (c.slots[i].used) i = (i + 1) & mask;
  }
  entry& e = c.slots[i];
  e.used = true;
  e.key = f;
  e.text = fast_form_string(f.num, f.den);
  ++c.used;
  out += e.text;
}

void exact::append_to(std::string& out) const {
  if (const fast_form* f = fast()) {
    append_fast(*f, out);
  } else {
    out += to_string();
  }
}

std::string exact::to_string() const {
  if (const fast_form* f = fast()) {
    std::string out;
    append_fast(*f, out);
    return out;
  }
  const exact_terms::term_map& terms = general();
  cln::cl_I denominator = 1;
  for (const auto& term : terms) denominator = cln::lcm(denominator, cln::denominator(term.second));
  std::vector<printed_term> printed;
  for (const auto& [r, c] : terms) {
    const cln::cl_I numerator = cln::numerator(c * cln::cl_RA(denominator));
    printed.push_back({cln::minusp(numerator), integer_string(cln::abs(numerator)), r});
  }
  return canonical_string(printed, integer_string(denominator));
}

}  // namespace rotproof
