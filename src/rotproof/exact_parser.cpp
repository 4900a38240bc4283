/// @file
/// The recursive-descent parser of exact numbers (exact_parser.hpp has the grammar).
#include "rotproof/exact_parser.hpp"

#include <cln/integer.h>
#include <cln/rational.h>

#include <cctype>

namespace rotproof {
namespace {

class parser {
 public:
  parser(const std::string& text, bool allow_pi) : text_(text), allow_pi_(allow_pi) {}

  parsed_number whole() {
    skip_spaces();
    if (at_end()) fail("empty value");
    parsed_number v = sum();
    skip_spaces();
    if (!at_end()) fail(std::string("unexpected '") + text_[pos_] + "'");
    if (v.pi_power != 0 && v.pi_power != 1 && !v.coefficient.is_zero())
      fail_at("pi must appear to the first power (an angle is a multiple of pi)", 0);
    if (v.coefficient.is_zero()) v.pi_power = 0;
    return v;
  }

 private:
  [[noreturn]] void fail(const std::string& why) const { fail_at(why, pos_); }
  [[noreturn]] void fail_at(const std::string& why, std::size_t at) const { throw expression_error(why, at + 1); }
  bool at_end() const { return pos_ >= text_.size(); }
  void skip_spaces() {
    while (!at_end() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
  }
  bool accept(char c) {
    skip_spaces();
    if (!at_end() && text_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }

  parsed_number sum() {
    parsed_number v = product();
    for (;;) {
      const std::size_t at = (skip_spaces(), pos_);
      const bool plus = accept('+');
      if (!plus && !accept('-')) return v;
      parsed_number w = product();
      if (!plus) w.coefficient = -w.coefficient;
      // A sum keeps pi symbolic only when both terms have the same power of pi (or one is 0):
      // 1 + pi has no exact value in the field.
      if (v.coefficient.is_zero()) {
        v = w;
      } else if (!w.coefficient.is_zero()) {
        if (v.pi_power != w.pi_power) fail_at("cannot add a multiple of pi to a number without pi", at);
        v.coefficient += w.coefficient;
      }
    }
  }

  parsed_number product() {
    parsed_number v = unary();
    for (;;) {
      const std::size_t at = (skip_spaces(), pos_);
      const bool times = accept('*');
      if (!times && !accept('/')) return v;
      const parsed_number w = unary();
      if (times) {
        v.coefficient *= w.coefficient;
        v.pi_power += w.pi_power;
      } else {
        if (w.coefficient.is_zero()) fail_at("division by zero", at);
        v.coefficient /= w.coefficient;
        v.pi_power -= w.pi_power;
      }
    }
  }

  parsed_number unary() {
    if (accept('-')) {
      parsed_number v = unary();
      v.coefficient = -v.coefficient;
      return v;
    }
    if (accept('+')) return unary();
    return power();
  }

  parsed_number power() {
    parsed_number v = primary();
    const std::size_t at = (skip_spaces(), pos_);
    if (!accept('^')) return v;
    skip_spaces();
    bool negative = accept('-');
    skip_spaces();
    const std::size_t start = pos_;
    while (!at_end() && std::isdigit(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    if (pos_ == start || pos_ - start > 2) fail("expected a whole exponent from -99 to 99 after '^'");
    const int n = std::stoi(text_.substr(start, pos_ - start));
    if (negative && v.coefficient.is_zero()) fail_at("zero to a negative power", at);
    parsed_number out{exact(1), 0};
    for (int k = 0; k < n; ++k) {
      out.coefficient *= v.coefficient;
      out.pi_power += v.pi_power;
    }
    if (negative) {
      out.coefficient = out.coefficient.inverse();
      out.pi_power = -out.pi_power;
    }
    return out;
  }

  parsed_number primary() {
    skip_spaces();
    if (at_end()) fail("expected a number, pi, sqrt(...) or '(' here, found the end");
    const char c = text_[pos_];
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') return number();
    if (accept('(')) {
      const parsed_number v = sum();
      if (!accept(')')) fail("expected ')'");
      return v;
    }
    if (std::isalpha(static_cast<unsigned char>(c))) {
      const std::size_t start = pos_;
      while (!at_end() && std::isalpha(static_cast<unsigned char>(text_[pos_]))) ++pos_;
      const std::string word = text_.substr(start, pos_ - start);
      if (word == "pi") {
        if (!allow_pi_) fail_at("pi is allowed in radians only (--angles rad), and not in a matrix or quaternion", start);
        return {exact(1), 1};
      }
      if (word == "sqrt") return root(start);
      fail_at("unknown name '" + word + "' (known: pi, sqrt)", start);
    }
    fail(std::string("unexpected '") + c + "'");
  }

  parsed_number root(std::size_t start) {
    if (!accept('(')) fail("expected '(' after sqrt");
    const std::size_t inner = (skip_spaces(), pos_);
    const parsed_number v = sum();
    if (!accept(')')) fail("expected ')'");
    if (v.pi_power != 0) fail_at("sqrt of a multiple of pi has no exact value here", inner);
    if (!v.coefficient.is_zero() && v.coefficient.sign() < 0) fail_at("sqrt of a negative number", start);
    // sqrt of a rational is in the field (sqrt(8) = 2 sqrt(2)); so are r (2 + sqrt(2)) and
    // r (2 - sqrt(2)) for rational r >= 0, whose roots are sqrt(r) t and sqrt(2 r) / t with
    // t = sqrt(2 + sqrt(2)) (as (2 - sqrt 2)(2 + sqrt 2) = 2): the roots the half-angle
    // quaternions of the 15-degree lattice print.
    if (v.coefficient.is_rational()) return {exact::sqrt_of(v.coefficient.rational_value()), 0};
    const exact two_plus = exact(2) + exact::sqrt_of(2);
    const exact over_plus = v.coefficient / two_plus;
    if (over_plus.is_rational() && over_plus.sign() > 0)
      return {exact::sqrt_of(over_plus.rational_value()) * exact::nested_root(), 0};
    const exact over_minus = v.coefficient * two_plus * rational(1, 2);  // v / (2 - sqrt(2))
    if (over_minus.is_rational() && over_minus.sign() > 0)
      return {exact::sqrt_of(over_minus.rational_value() * 2) / exact::nested_root(), 0};
    fail_at("sqrt takes a rational r, r*(2 + sqrt(2)) or r*(2 - sqrt(2)) (other nested roots are not in rotproof's field)",
            inner);
  }

  // digits ['.' digits] [('e'|'E') ['+'|'-'] digits], read as the exact rational it writes.
  parsed_number number() {
    const std::size_t start = pos_;
    std::string digits;
    long fraction_digits = 0;
    while (!at_end() && std::isdigit(static_cast<unsigned char>(text_[pos_]))) digits += text_[pos_++];
    if (!at_end() && text_[pos_] == '.') {
      ++pos_;
      while (!at_end() && std::isdigit(static_cast<unsigned char>(text_[pos_]))) {
        digits += text_[pos_++];
        ++fraction_digits;
      }
    }
    if (digits.empty()) fail_at("expected digits", start);
    long exponent = 0;
    if (!at_end() && (text_[pos_] == 'e' || text_[pos_] == 'E')) {
      ++pos_;
      bool negative = false;
      if (!at_end() && (text_[pos_] == '+' || text_[pos_] == '-')) negative = text_[pos_++] == '-';
      const std::size_t e_start = pos_;
      while (!at_end() && std::isdigit(static_cast<unsigned char>(text_[pos_]))) ++pos_;
      if (pos_ == e_start || pos_ - e_start > 4) fail_at("expected an exponent of at most 4 digits", e_start);
      exponent = std::stol(text_.substr(e_start, pos_ - e_start));
      if (negative) exponent = -exponent;
    }
    cln::cl_I mantissa = 0;
    for (const char d : digits) mantissa = mantissa * 10 + (d - '0');
    const long shift = exponent - fraction_digits;
    // expt_pos needs a positive exponent (it does not return for 0).
    const cln::cl_I ten_power = shift == 0 ? cln::cl_I(1) : cln::expt_pos(cln::cl_I(10), static_cast<unsigned long>(shift < 0 ? -shift : shift));
    const cln::cl_RA value = shift < 0 ? cln::cl_RA(mantissa) / ten_power : cln::cl_RA(mantissa * ten_power);
    return {exact(value), 0};
  }

  const std::string& text_;
  bool allow_pi_;
  std::size_t pos_ = 0;
};

}  // namespace

parsed_number parse_exact_number(const std::string& text, bool allow_pi) { return parser(text, allow_pi).whole(); }

}  // namespace rotproof
