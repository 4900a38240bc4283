/// @file
/// The exact-number parser and the correctly rounded decimals of rotproof convert.
#include "rotproof/exact_parser.hpp"
#include "validate/convert_decimal.hpp"

#include <catch2/catch.hpp>

#include <cln/rational.h>

#include <string>

using rotproof::exact;
using rotproof::parse_exact_number;

namespace {

std::string parsed(const std::string& text, bool allow_pi = false) {
  const rotproof::parsed_number v = parse_exact_number(text, allow_pi);
  return v.coefficient.to_string() + (v.pi_power == 1 ? "*pi" : "");
}

std::size_t error_column(const std::string& text, bool allow_pi = false) {
  try {
    parse_exact_number(text, allow_pi);
  } catch (const rotproof::expression_error& e) {
    return e.column;
  }
  return 0;  // no error: every caller expects one
}

}  // namespace

TEST_CASE("parser: decimals, fractions and roots are exact", "[convert][parser]") {
  CHECK(parsed("22.5") == "45/2");
  CHECK(parsed("0.7071067811865476") == "1767766952966369/2500000000000000");
  CHECK(parsed("1e-3") == "1/1000");
  CHECK(parsed("2.5E2") == "250");
  CHECK(parsed(".5") == "1/2");
  CHECK(parsed("-3/4") == "-3/4");
  CHECK(parsed("sqrt(2)/2") == "sqrt(2)/2");
  CHECK(parsed("sqrt(8)/4") == "sqrt(2)/2");
  CHECK(parsed("sqrt(1/2)") == "sqrt(2)/2");
  CHECK(parsed("(sqrt(6) + sqrt(2))/4") == "(sqrt(2) + sqrt(6))/4");
  CHECK(parsed("sqrt(3)^2") == "3");
  CHECK(parsed("2^-2") == "1/4");
  CHECK(parsed(" 1 + 2 * 3 ") == "7");
  CHECK(parsed("-(1 - 3)") == "2");
  // The nested roots of the half-angle quaternions: printed forms read back.
  CHECK(parsed("sqrt(2 + sqrt(2))/2") == "sqrt(2 + sqrt(2))/2");
  CHECK(parsed("sqrt(2 - sqrt(2))") == "-sqrt(2 + sqrt(2)) + sqrt(2)*sqrt(2 + sqrt(2))");
  CHECK(parsed("sqrt(6)*sqrt(2 + sqrt(2))/4") == "sqrt(6)*sqrt(2 + sqrt(2))/4");
}

TEST_CASE("parser: pi only where allowed, to the first power", "[convert][parser]") {
  CHECK(parsed("pi/6", true) == "1/6*pi");
  CHECK(parsed("-5*pi/12", true) == "-5/12*pi");
  CHECK(parsed("pi/4 + pi/4", true) == "1/2*pi");
  CHECK(parsed("0.5", true) == "1/2");
  CHECK(parsed("pi - pi", true) == "0");
  CHECK(error_column("pi/6") == 1);
  CHECK(error_column("1 + pi", true) == 3);
  CHECK(error_column("pi*pi", true) == 1);
}

TEST_CASE("parser: errors name the column", "[convert][parser]") {
  CHECK(error_column("") == 1);
  CHECK(error_column("2x") == 2);
  CHECK(error_column("1 +") == 4);
  CHECK(error_column("sqrt(-2)") == 1);
  CHECK(error_column("sqrt(sqrt(2))") == 6);
  CHECK(error_column("sqrt(1 + sqrt(2))") == 6);
  CHECK(error_column("1/0") == 2);
  CHECK(error_column("(1 + 2") == 7);
  CHECK(error_column("cos(1)") == 1);
  CHECK(error_column("1.2.3") == 4);
  CHECK(error_column("1e") == 3);
  CHECK_THROWS_WITH(parse_exact_number("foo", false), Catch::Contains("unknown name 'foo'"));
}

TEST_CASE("decimals: 17 significant digits, correctly rounded", "[convert][decimal]") {
  using rotproof::validate::round_to_17_digits;
  using rotproof::validate::to_real;
  const cln::cl_R none = 0;
  CHECK(*round_to_17_digits(cln::cl_RA(1) / 3, none) == "0.33333333333333333");
  CHECK(*round_to_17_digits(cln::cl_RA(2) / 3, none) == "0.66666666666666667");
  CHECK(*round_to_17_digits(cln::cl_RA(-1) / 2, none) == "-0.5");
  CHECK(*round_to_17_digits(cln::cl_RA(45), none) == "45");
  CHECK(*round_to_17_digits(cln::cl_RA(1) / 1000000, none) == "1e-06");
  CHECK(*round_to_17_digits(cln::cl_RA(123456789) * 1000000000 * 1000, none) == "1.23456789e+20");
  // A tie at the 17th digit rounds to even: 0.100000000000000005 -> ...00, ...15 -> ...02.
  CHECK(*round_to_17_digits(cln::cl_RA(100000000000000005) / cln::cl_RA(1000000000000000000), none) == "0.1");
  CHECK(*round_to_17_digits(cln::cl_RA(100000000000000015) / cln::cl_RA(1000000000000000000), none) ==
        "0.10000000000000002");
  const cln::cl_R bound = cln::expt(cln::cl_RA(10), -30);
  CHECK(*round_to_17_digits(to_real(exact::sqrt_of(2) * rotproof::rational(1, 2), 40), bound) == "0.70710678118654752");
  // Undecidable at this bound: the rounding boundary lies within it.
  CHECK_FALSE(round_to_17_digits(cln::cl_RA(100000000000000005) / cln::cl_RA(1000000000000000000), bound));
  CHECK_FALSE(round_to_17_digits(cln::cl_RA(1) / cln::expt(cln::cl_RA(10), 40), bound));
}
