/// @file
/// Scaling by an exact power of ten to 17 integer digits, and deciding the rounding from the
/// fraction unless the error bound reaches the half.
#include "validate/double_double_decimal.hpp"

#include "validate/convert_decimal.hpp"

#include <array>
#include <cmath>
#include <string>

namespace rotproof::validate {
namespace {

constexpr int largest_power = 40;  // 10^40 = 2^40 5^40 and 5^40 < 2^106: exact in double-double

const std::array<double_double, largest_power + 1>& powers_of_ten() {
  static const std::array<double_double, largest_power + 1> p = [] {
    std::array<double_double, largest_power + 1> out;
    out[0] = 1;
    for (std::size_t k = 1; k < out.size(); ++k) out[k] = out[k - 1] * double_double(10);
    return out;
  }();
  return p;
}

}  // namespace

std::optional<std::string> certified_17_digits(const double_double& v, double bound) {
  const double magnitude = std::fabs(v.hi);
  if (!(magnitude > bound) || magnitude < 1e-24 || magnitude >= 1e16) return std::nullopt;
  const double_double a = abs(v);
  // The decimal exponent from the binary one (log10(2) = 0.30103): at most one off, which the
  // loop corrects.
  int binary_exponent = 0;
  (void)std::frexp(magnitude, &binary_exponent);
  long e = static_cast<long>(std::floor((binary_exponent - 1) * 0.30102999566398120));
  for (int attempt = 0; attempt < 4; ++attempt) {
    const long k = 16 - e;
    if (k < 0 || k > largest_power) return std::nullopt;
    const double_double scale = powers_of_ten()[static_cast<std::size_t>(k)];
    // t has 17 integer digits; its high part is then an integer (above 2^53), and the low part
    // holds the fraction. The bound covers v's error and the product's rounding (2^-104 of t).
    const double_double t = a * scale;
    if (t.hi < 1e16) {  // the logarithm's guess was one too high (or low, below)
      --e;
      continue;
    }
    if (t.hi >= 1e17) {
      ++e;
      continue;
    }
    const double t_bound = bound * scale.hi * (1 + 1e-15) + t.hi * 0x1p-100;
    const double whole_low = std::floor(t.lo);
    // Exact for t.lo >= 0; for a negative t.lo it may round, by at most 2^-53, far inside
    // t_bound (at least 2^-47 of a unit).
    const double fraction = t.lo - whole_low;
    if (std::fabs(fraction - 0.5) <= t_bound) return std::nullopt;
    const long long digits = static_cast<long long>(t.hi) + static_cast<long long>(whole_low) + (fraction > 0.5 ? 1 : 0);
    if (digits >= 100000000000000000LL) {  // rounded up to 10^17: one digit more
      ++e;
      continue;
    }
    if (digits < 10000000000000000LL) {  // just below 10^16: the decade below
      --e;
      continue;
    }
    return decimal_layout(v.hi < 0, std::to_string(digits), e);
  }
  return std::nullopt;
}

}  // namespace rotproof::validate
