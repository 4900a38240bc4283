// Tests of exact multi-quadratic numbers: arithmetic, the complete zero test, sign, printing.
#include <catch2/catch.hpp>

#include "rotproof/exact.hpp"

#include <cln/integer.h>
#include <cln/rational.h>

#include <array>
#include <cmath>
#include <map>

using rotproof::exact;
using rotproof::rational;

TEST_CASE("exact: the zero test GiNaC misses is decided", "[exact]") {
  const exact r2 = exact::sqrt_of(2), r3 = exact::sqrt_of(3), r6 = exact::sqrt_of(6);
  CHECK((r2 * r3 - r6).is_zero());
  CHECK_FALSE((r2 * r3 - r2).is_zero());
  CHECK(r2 * r2 == exact(2));
  CHECK(exact::sqrt_of(8) == exact(2) * r2);
  CHECK(exact::sqrt_of(cln::cl_RA(1) / 2) == r2 * rational(1, 2));
}

TEST_CASE("exact: canonical strings", "[exact]") {
  CHECK(exact().to_string() == "0");
  CHECK(exact(-1).to_string() == "-1");
  CHECK(rational(1, 2).to_string() == "1/2");
  CHECK((exact::sqrt_of(2) * rational(1, 2)).to_string() == "sqrt(2)/2");
  CHECK((-exact::sqrt_of(3) * rational(1, 3)).to_string() == "-sqrt(3)/3");
  CHECK((exact::sqrt_of(6) * rational(3, 4)).to_string() == "3*sqrt(6)/4");
  CHECK(rotproof::cos_degrees(15).to_string() == "(sqrt(2) + sqrt(6))/4");
  CHECK(rotproof::cos_degrees(105).to_string() == "(sqrt(2) - sqrt(6))/4");
  CHECK((exact(1) - exact::sqrt_of(2)).to_string() == "1 - sqrt(2)");
}

TEST_CASE("exact: inverse in the field, including several radicals", "[exact]") {
  const exact x = exact(1) + exact::sqrt_of(2) + exact::sqrt_of(3);
  CHECK(x * x.inverse() == exact(1));
  CHECK((exact::sqrt_of(3) * rational(2, 5)).inverse() == exact::sqrt_of(3) * rational(5, 6));
  CHECK_THROWS_AS(exact().inverse(), std::domain_error);
  CHECK_THROWS_AS(exact::sqrt_of(-1), std::domain_error);
}

TEST_CASE("exact: sign of sums of radicals", "[exact]") {
  CHECK((exact::sqrt_of(2) + exact::sqrt_of(3) - exact::sqrt_of(10)).sign() == -1);  // 3.146 < 3.162
  CHECK((exact::sqrt_of(2) + exact::sqrt_of(3) - exact(3)).sign() == 1);
  CHECK((exact(3) - exact::sqrt_of(2) - exact::sqrt_of(3)).sign() == -1);
  CHECK(exact().sign() == 0);
  CHECK(rational(-1, 7).sign() == -1);
}

TEST_CASE("exact: cos and sin of multiples of 15 degrees", "[exact]") {
  for (int d = -720; d <= 720; d += 15) {
    const exact c = rotproof::cos_degrees(d), s = rotproof::sin_degrees(d);
    INFO("angle " << d);
    CHECK(c * c + s * s == exact(1));
    CHECK(c.to_double() == Approx(std::cos(d * M_PI / 180)).margin(1e-15));
    CHECK(s.to_double() == Approx(std::sin(d * M_PI / 180)).margin(1e-15));
  }
  CHECK_THROWS_AS(rotproof::cos_degrees(10), std::domain_error);
  CHECK_THROWS_AS(rotproof::sin_degrees(10), std::domain_error);
}

TEST_CASE("exact: the nested root t = sqrt(2 + sqrt(2)) and multiples of 7.5 degrees", "[exact]") {
  const exact t = exact::nested_root();
  CHECK(t * t == exact(2) + exact::sqrt_of(2));
  CHECK(t.to_string() == "sqrt(2 + sqrt(2))");
  CHECK((exact::sqrt_of(3) * t * rational(1, 2)).to_string() == "sqrt(3)*sqrt(2 + sqrt(2))/2");
  CHECK((t + exact::sqrt_of(2)).inverse() * (t + exact::sqrt_of(2)) == exact(1));
  CHECK((exact(1) - t * exact::sqrt_of(6)).inverse() * (exact(1) - t * exact::sqrt_of(6)) == exact(1));
  CHECK(rotproof::cos_half_degrees(45).to_string() == "sqrt(2 + sqrt(2))/2");  // cos 22.5
  for (int half_of = -720; half_of <= 720; half_of += 15) {
    const exact c = rotproof::cos_half_degrees(half_of), s = rotproof::sin_half_degrees(half_of);
    INFO("half of " << half_of);
    CHECK(c * c + s * s == exact(1));
    CHECK(c.to_double() == Approx(std::cos(half_of * M_PI / 360)).margin(1e-15));
    CHECK(s.to_double() == Approx(std::sin(half_of * M_PI / 360)).margin(1e-15));
    CHECK(c.sign() == (std::cos(half_of * M_PI / 360) > 1e-12 ? 1 : std::cos(half_of * M_PI / 360) < -1e-12 ? -1 : 0));
  }
  CHECK_THROWS_AS(rotproof::cos_half_degrees(10), std::domain_error);
}

TEST_CASE("exact: one representation near the fast form's bound, however the value was built", "[exact]") {
  // Entries just below 2^56 stay in the fast form both from arithmetic and from CLN
  // rationals; equal values must compare equal either way.
  const long half = 1L << 54;
  const cln::cl_I two55 = cln::expt_pos(cln::cl_I(2), 55);
  CHECK(exact(half) + exact(half) == exact(cln::cl_RA(two55)));
  CHECK(exact(1L << 55) == exact(cln::cl_RA(two55)));
  CHECK(rational(1, 1L << 40) * rational(1, 1L << 15) == exact(cln::cl_RA(1) / cln::cl_RA(two55)));
  const exact root2 = exact::sqrt_of(2);
  CHECK(root2 * exact(1L << 55) == exact::sqrt_of(cln::cl_RA(cln::expt_pos(cln::cl_I(2), 111))));
  // Past the bound both roads lead to the general form, and still agree.
  const cln::cl_I two57 = cln::expt_pos(cln::cl_I(2), 57);
  CHECK(exact(1L << 56) * exact(2) == exact(cln::cl_RA(two57)));
  CHECK((exact(1L << 56) * exact(2)).to_string() == "144115188075855872");
  // Printing switches from machine words to CLN past 2^62, for either sign.
  const cln::cl_I two62 = cln::expt_pos(cln::cl_I(2), 62);
  CHECK(exact(cln::cl_RA(two62 - 1)).to_string() == "4611686018427387903");
  CHECK(exact(cln::cl_RA(two62)).to_string() == "4611686018427387904");
  CHECK(exact(cln::cl_RA(-two62 * two62)).to_string() == "-21267647932558653966460912964485513216");
  CHECK((exact::sqrt_of(5) * exact(cln::cl_RA(1) / cln::cl_RA(two62 * 3))).to_string() == "sqrt(5)/13835058055282163712");
}

TEST_CASE("exact: products with the nested root agree with doubles and with the field's laws", "[exact]") {
  // Random elements of Q(sqrt 2, sqrt 3, t) with small coefficients and denominators: the
  // written-out product must match the product of the doubles (a wrong weight in any basis
  // product shows up far above rounding), be associative, distribute, and invert.
  const exact t = exact::nested_root();
  const std::array<exact, 8> basis{1, exact::sqrt_of(2), exact::sqrt_of(3), exact::sqrt_of(6),
                                   t, exact::sqrt_of(2) * t, exact::sqrt_of(3) * t, exact::sqrt_of(6) * t};
  unsigned state = 12345;
  auto next = [&state](int range) {
    state = state * 1103515245U + 12345U;
    return static_cast<int>((state >> 16) % static_cast<unsigned>(range));
  };
  auto random_value = [&]() {
    exact v = 0;
    for (const exact& b : basis)
      if (next(3) != 0) v += b * rational(next(19) - 9, 1 + next(8));
    return v;
  };
  for (int trial = 0; trial < 300; ++trial) {
    const exact a = random_value(), b = random_value(), c = random_value();
    INFO("trial " << trial << ": a = " << a.to_string() << ", b = " << b.to_string());
    const double product = a.to_double() * b.to_double();
    CHECK((a * b).to_double() == Approx(product).margin(1e-9));
    CHECK((a * b) * c == a * (b * c));
    CHECK(a * (b + c) == a * b + a * c);
    if (!a.is_zero()) CHECK(a * a.inverse() == exact(1));
  }
  // And a product that is wrong by one basis weight is caught: t * t is not 2 + 2 sqrt(2).
  CHECK_FALSE(t * t == exact(2) + exact(2) * exact::sqrt_of(2));
}

TEST_CASE("exact: sums over different denominators agree with CLN, also near the word bounds", "[exact]") {
  // Numerators up to 2^54 over powers of two and odd denominators: the machine-word path (scaled
  // numerators below 2^61), the 128-bit path and the general form must all give CLN's sum.
  unsigned long long state = 987654321ULL;
  auto next = [&state]() {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return state >> 11;  // 53 bits
  };
  const exact root2 = exact::sqrt_of(2);
  for (int trial = 0; trial < 2000; ++trial) {
    const long p1 = static_cast<long>(next() >> (next() % 40)) * ((trial & 1) != 0 ? -1 : 1);
    const long p2 = static_cast<long>(next() >> (next() % 40));
    const long q1 = trial % 3 == 0 ? 1L << (next() % 30) : static_cast<long>(next() % 100000) | 1;
    const long q2 = trial % 5 == 0 ? 1L << (next() % 30) : static_cast<long>(next() % 1000) + 1;
    const cln::cl_RA a = cln::cl_RA(p1) / cln::cl_RA(q1);
    const cln::cl_RA b = cln::cl_RA(p2) / cln::cl_RA(q2);
    INFO("trial " << trial);
    CHECK(exact(a) + exact(b) == exact(a + b));
    CHECK(exact(a) * root2 + exact(b) * root2 == exact(a + b) * root2);
    CHECK(exact(a) - exact(b) == exact(a - b));
  }
}

TEST_CASE("exact: printing through the per-thread cache, past its growth and its bound", "[exact]") {
  // 70,000 distinct values: the cache grows from 1,024 slots and starts afresh at its bound
  // (65,536 values); every string must still be the value's, then and when asked again.
  auto expected = [](long k) { return k % 7 == 0 ? std::to_string(k / 7) : std::to_string(k) + "/7"; };
  for (int pass = 0; pass < 2; ++pass) {
    for (long k = 1; k <= 70000; ++k) {
      const std::string text = rational(k, 7).to_string();
      if (text != expected(k)) FAIL("pass " << pass << ": " << k << "/7 printed as " << text);
    }
  }
  std::string out;
  for (long k = 1; k <= 3; ++k) rational(-k, 7).append_to(out);
  CHECK(out == "-1/7-2/7-3/7");
}

TEST_CASE("exact: a sign doubles cannot tell is decided by the CLN loop", "[exact]") {
  // Pell numbers: p^2 - 2 q^2 = -1 or +1, so p - q sqrt(2) = (p^2 - 2 q^2) / (p + q sqrt(2)) is
  // about 1e-10 against terms of 1e9: the double sum is rounding noise (below the 1e-12 cut),
  // and only the evaluation at rising precision finds the sign, which alternates with the pair.
  const exact r2 = exact::sqrt_of(2);
  const exact below = exact(1855077841L) - exact(1311738121L) * r2;  // p^2 - 2 q^2 = -1
  const exact above = exact(4478554083L) - exact(3166815962L) * r2;  // p^2 - 2 q^2 = +1
  CHECK(below.sign() == -1);
  CHECK(above.sign() == 1);
  CHECK((-below).sign() == 1);
  CHECK((below * above).sign() == -1);
  // The same through the general form (a nested root forces it).
  const exact t = rotproof::cos_half_degrees(45) * exact(2);  // sqrt(2 + sqrt(2))
  CHECK((below * t).sign() == -1);
  CHECK((above * t).sign() == 1);
}

TEST_CASE("exact: representation_less is a strict weak order over fast and general forms alike", "[exact]") {
  const exact r2 = exact::sqrt_of(2), r3 = exact::sqrt_of(3);
  const exact t = rotproof::cos_half_degrees(45) * exact(2);  // nested: the general form
  const exact big = exact::sqrt_of(cln::cl_RA(cln::expt_pos(cln::cl_I(3), 80)));  // beyond the fast form's words
  const std::vector<exact> values{exact(0),  exact(1),     rational(-1, 7), r2,          -r2,          r2 + r3,
                                  r3 - r2,   t,            -t,              t + r2,       t * r3,       big,
                                  big + r2,  exact(1) + t, rational(1, 3),  r2 * rational(1, 2)};
  for (const exact& a : values) {
    CHECK_FALSE(representation_less(a, a));
    for (const exact& b : values) {
      const bool ab = representation_less(a, b), ba = representation_less(b, a);
      CHECK_FALSE((ab && ba));
      CHECK((!ab && !ba) == (a == b));  // one representation per value: equivalent means equal
      for (const exact& c : values)
        if (ab && representation_less(b, c)) CHECK(representation_less(a, c));
    }
  }
  // As map keys: each value found again, under a copy built another way.
  const auto less = [](const exact& a, const exact& b) { return representation_less(a, b); };
  std::map<exact, int, decltype(less)> index(less);
  for (std::size_t i = 0; i < values.size(); ++i) index.emplace(values[i], static_cast<int>(i));
  CHECK(index.size() == values.size());
  CHECK(index.at(r3 - r2 + exact(0)) == 6);
  CHECK(index.at(t * t - exact(2)) == 3);  // t^2 - 2 = sqrt(2), made through the general form
}
