/// @file
/// Correct rounding to 17 significant digits, and exact values as CLN reals.
#include "validate/convert_decimal.hpp"

#include <cln/float.h>
#include <cln/integer.h>
#include <cln/integer_io.h>
#include <cln/rational.h>
#include <cln/rational_ring.h>
#include <cln/real.h>

#include <cmath>
#include <sstream>
#include <string>

namespace rotproof::validate {
namespace {

bool is_rational(const cln::cl_R& x) { return cln::instanceof(x, cln::cl_RA_ring); }

cln::cl_RA power_of_ten(long e) {
  if (e == 0) return 1;  // expt_pos needs a positive exponent (it does not return for 0)
  const cln::cl_I p = cln::expt_pos(cln::cl_I(10), static_cast<unsigned long>(e < 0 ? -e : e));
  return e < 0 ? cln::cl_RA(1) / p : cln::cl_RA(p);
}

std::string integer_digits(const cln::cl_I& n) {
  std::ostringstream out;
  out << n;
  return out.str();
}

}  // namespace

std::string decimal_layout(bool negative, const std::string& digits, long e) {
  // Built in place (the batch converter lays out millions of these): the significant digits
  // without trailing zeros, then the point or the exponent around them.
  std::size_t significant = digits.size();
  while (significant > 1 && digits[significant - 1] == '0') --significant;
  std::string out;
  out.reserve(28);
  if (negative) out += '-';
  if (e >= -5 && e < 17) {
    const std::size_t whole = static_cast<std::size_t>(e + 1);
    if (e < 0) {
      out += "0.";
      out.append(static_cast<std::size_t>(-e - 1), '0');
      out.append(digits, 0, significant);
    } else {
      out.append(digits, 0, whole);
      if (significant > whole) {
        out += '.';
        out.append(digits, whole, significant - whole);
      }
    }
    return out;
  }
  out += digits[0];
  if (significant > 1) {
    out += '.';
    out.append(digits, 1, significant - 1);
  }
  const long magnitude = e < 0 ? -e : e;
  out += e < 0 ? "e-" : "e+";
  if (magnitude < 10) out += '0';
  out += std::to_string(magnitude);
  return out;
}

std::optional<std::string> round_to_17_digits(const cln::cl_R& x, const cln::cl_R& bound) {
  if (cln::zerop(x) && is_rational(x)) return std::string("0");
  if (cln::abs(x) <= bound) return std::nullopt;
  const bool negative = cln::minusp(x);
  const cln::cl_R a = cln::abs(x);
  // The decimal exponent from a double guess, corrected below when the digits say otherwise.
  const double guess = cln::double_approx(a);
  if (!(guess > 0 && std::isfinite(guess))) return std::nullopt;  // beyond double's range: never a rotation's value
  long e = static_cast<long>(std::floor(std::log10(guess)));
  for (int attempt = 0; attempt < 4; ++attempt) {
    const cln::cl_RA scale = power_of_ten(16 - e);
    // round1 rounds half to even: the tie rule of a correctly rounded decimal.
    const cln::cl_I low = cln::round1((a - bound) * scale);
    const cln::cl_I high = cln::round1((a + bound) * scale);
    if (low != high) return std::nullopt;
    if (low >= cln::expt_pos(cln::cl_I(10), 17)) {
      ++e;
    } else if (low < cln::expt_pos(cln::cl_I(10), 16)) {
      --e;
    } else {
      return decimal_layout(negative, integer_digits(low), e);
    }
  }
  return std::nullopt;
}

cln::cl_R to_real(const exact& x, long digits) {
  if (x.is_rational()) return x.rational_value();
  const cln::float_format_t format = cln::float_format(digits);
  cln::cl_R sum = 0;
  for (const auto& [r, c] : x.terms()) {
    cln::cl_R basis = 1;
    if (r.radicand != 1) basis = cln::sqrt(cln::cl_float(cln::cl_I(r.radicand), format));
    if (r.nested) basis = basis * cln::sqrt(2 + cln::sqrt(cln::cl_float(cln::cl_I(2), format)));
    sum = sum + c * basis;
  }
  return sum;
}

}  // namespace rotproof::validate
