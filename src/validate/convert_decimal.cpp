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

// 17 digits d1...d17 of a value d1.d2...d17 x 10^e, laid out as %.17g does.
std::string layout(bool negative, std::string digits, long e) {
  std::string out = negative ? "-" : "";
  if (e >= -5 && e < 17) {
    std::string whole, fraction;
    if (e >= 0) {
      whole = digits.substr(0, static_cast<std::size_t>(e + 1));
      fraction = digits.substr(static_cast<std::size_t>(e + 1));
    } else {
      whole = "0";
      fraction = std::string(static_cast<std::size_t>(-e - 1), '0') + digits;
    }
    while (!fraction.empty() && fraction.back() == '0') fraction.pop_back();
    return out + whole + (fraction.empty() ? "" : "." + fraction);
  }
  std::string fraction = digits.substr(1);
  while (!fraction.empty() && fraction.back() == '0') fraction.pop_back();
  const std::string exponent = std::to_string(e < 0 ? -e : e);
  return out + digits.substr(0, 1) + (fraction.empty() ? "" : "." + fraction) + (e < 0 ? "e-" : "e+") +
         (exponent.size() < 2 ? "0" : "") + exponent;
}

}  // namespace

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
      return layout(negative, integer_digits(low), e);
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
