// Tests of word_number: results agree with exact arithmetic, and every bound is checked at its edge.
#include <catch2/catch.hpp>

#include "rotproof/exact.hpp"
#include "rotproof/word_number.hpp"

#include <cln/integer.h>
#include <cln/rational.h>

#include <cstdint>

using rotproof::exact;
using rotproof::int128;
using rotproof::word_number;

namespace {

exact from_plain(std::int64_t a, std::int64_t b, std::int64_t c, std::int64_t d, std::int64_t den) {
  return exact::from_parts({a, b, c, d, 0, 0, 0, 0}, den);
}

word_number<4> plain(std::int64_t a, std::int64_t b, std::int64_t c, std::int64_t d, std::int64_t den) {
  return word_number<4>({a, b, c, d}, den);
}

}  // namespace

TEST_CASE("word_number: sums and products agree with exact arithmetic", "[exact]") {
  const word_number<4> x = plain(3, -1, 2, 5, 8);
  const word_number<4> y = plain(-7, 4, 0, 1, 6);
  const exact ex = from_plain(3, -1, 2, 5, 8);
  const exact ey = from_plain(-7, 4, 0, 1, 6);
  CHECK(exact::from_words(x + y) == ex + ey);
  CHECK(exact::from_words(x - y) == ex - ey);
  CHECK(exact::from_words(x * y) == ex * ey);
  CHECK(exact::from_words(x.twice()) == ex * exact(2));
  CHECK(exact::from_words(plain(3, 0, 0, 0, 1).twice()) == exact(6));
  CHECK((x - x).is_zero());
  CHECK_FALSE((x - y).is_zero());
  // The nested basis: t^2 = 2 + sqrt 2.
  const word_number<8> t({0, 0, 0, 0, 1, 0, 0, 0}, 1);
  CHECK(exact::from_words(t * t) == exact(2) + exact::sqrt_of(2));
  CHECK(exact::from_words(t * t) == exact::nested_root() * exact::nested_root());
  // Reduced to lowest terms, over a power of two (a shift) and over another denominator.
  std::array<std::int64_t, 4> num{};
  std::int64_t den = 0;
  REQUIRE(plain(6, 0, -4, 2, 8).reduce_into(num, den, 62));
  CHECK(num == std::array<std::int64_t, 4>{3, 0, -2, 1});
  CHECK(den == 4);
  REQUIRE(plain(-9, 3, 0, 6, 12).reduce_into(num, den, 62));
  CHECK(num == std::array<std::int64_t, 4>{-3, 1, 0, 2});
  CHECK(den == 4);
  REQUIRE(plain(0, 0, 0, 0, 7).reduce_into(num, den, 62));
  CHECK(den == 1);
  // The bound asked for is the reduced value's: 2^20/2 fits 20 bits, 2^20 does not.
  CHECK(plain(std::int64_t{1} << 20, 0, 0, 0, 2).reduce_into(num, den, 20));
  CHECK_FALSE(plain(std::int64_t{1} << 20, 0, 0, 0, 1).reduce_into(num, den, 20));
}

TEST_CASE("word_number: an operation whose bound passes 62 bits overflows, and stays overflowed", "[exact]") {
  // Bounds are bit lengths: a product of plain values adds 4 bits for the weights (12 < 16).
  const std::int64_t b29 = (std::int64_t{1} << 29) - 1;  // 29 bits
  const std::int64_t b30 = (std::int64_t{1} << 29);      // 30 bits
  CHECK(word_number<4>::capacity == 62);
  CHECK((plain(b29, 0, 0, 0, 1) * plain(b29, 0, 0, 0, 1)).fits());  // 29 + 29 + 4 = 62
  CHECK_FALSE((plain(b30, 0, 0, 0, 1) * plain(b29, 0, 0, 0, 1)).fits());
  // The worst case inside the bound is computed exactly.
  const word_number<4> big = plain(-b29, -b29, -b29, -b29, 1);
  CHECK(exact::from_words(big * big) == from_plain(-b29, -b29, -b29, -b29, 1) * from_plain(-b29, -b29, -b29, -b29, 1));
  // Sums: one bit more than the larger operand.
  const std::int64_t b61 = (std::int64_t{1} << 61) - 1;
  CHECK((plain(b61, 0, 0, 0, 1) + plain(b61, 0, 0, 0, 1)).fits());
  CHECK_FALSE((plain(b61 + 1, 0, 0, 0, 1) + plain(1, 0, 0, 0, 1)).fits());
  // Over other denominators the scale factors count: 1/2^40 + n/3 = (3 + 2^40 n) / (3 2^40),
  // 41 bits more for n (2^19 has 20 bits, so 20 + 41 + 1 = 62).
  CHECK((plain(1, 0, 0, 0, std::int64_t{1} << 40) + plain(std::int64_t{1} << 19, 0, 0, 0, 3)).fits());
  CHECK_FALSE((plain(1, 0, 0, 0, std::int64_t{1} << 40) + plain(std::int64_t{1} << 20, 0, 0, 0, 3)).fits());
  CHECK(exact::from_words(plain(1, 0, 0, 0, std::int64_t{1} << 40) + plain(std::int64_t{1} << 19, 0, 0, 0, 3)) ==
        rotproof::rational(1, std::int64_t{1} << 40) + rotproof::rational(std::int64_t{1} << 19, 3));
  // A denominator past the capacity, or not positive, does not fit.
  CHECK_FALSE(plain(1, 0, 0, 0, 0).fits());
  CHECK_FALSE(plain(1, 0, 0, 0, -3).fits());
  CHECK_FALSE((plain(1, 0, 0, 0, std::int64_t{1} << 32) * plain(1, 0, 0, 0, std::int64_t{1} << 31)).fits());
  // Overflowed stays overflowed, whatever follows.
  const word_number<4> gone = plain(b30, 0, 0, 0, 1) * plain(b30, 0, 0, 0, 1);
  CHECK_FALSE((gone - gone).fits());
  CHECK_FALSE((gone * plain(0, 0, 0, 0, 1)).fits());
  CHECK_FALSE(gone.twice().fits());
  CHECK_THROWS_AS(exact::from_words(gone), std::logic_error);
  // The wide word takes what 64 bits cannot, and comes back to 64 bits only when it fits.
  const word_number<4, int128> wide = plain(b30, 0, 0, 0, 1).widened() * plain(b30, 0, 0, 0, 1).widened();
  REQUIRE(wide.fits());
  CHECK(exact::from_words(wide) == exact(b30) * exact(b30));
  std::array<std::int64_t, 4> num{};
  std::int64_t den = 0;
  CHECK(wide.reduce_into(num, den, 62));  // 2^58
  CHECK(num[0] == b30 * b30);
  CHECK_FALSE(wide.reduce_into(num, den, 56));
  const word_number<4, int128> wider = wide * plain(b30, 0, 0, 0, 1).widened();  // 2^87: past 64 bits
  REQUIRE(wider.fits());
  CHECK_FALSE(wider.reduce_into(num, den, 62));
}

TEST_CASE("word_number: the fast form holds exactly the values within 56 bits, however they are made", "[exact]") {
  const std::int64_t edge = (std::int64_t{1} << 56) - 1;
  const cln::cl_I edge_cln = cln::ash(cln::cl_I(1), 56) - 1;
  // On words, from CLN, and from a product that passes through the wide word: one form.
  const exact from_words = exact::from_words(word_number<4>({edge, 0, 0, 0}, 1));
  const exact from_cln = exact(cln::cl_RA(edge_cln));
  CHECK(from_words.in_fast_form());
  CHECK(from_cln.in_fast_form());
  CHECK(from_words == from_cln);
  const exact over = exact::from_words(word_number<4>({edge + 1, 0, 0, 0}, 1));
  const exact over_cln = exact(cln::cl_RA(edge_cln + 1));
  CHECK_FALSE(over.in_fast_form());
  CHECK_FALSE(over_cln.in_fast_form());
  CHECK(over == over_cln);
  CHECK(over == from_words + exact(1));
  CHECK((over - exact(1)).in_fast_form());  // back inside: back in the fast form
  CHECK(over - exact(1) == from_words);
  // Denominators alike: 1/(2^56 - 1) is fast, 1/2^56 is not.
  CHECK(exact::from_parts({1, 0, 0, 0, 0, 0, 0, 0}, edge).in_fast_form());
  CHECK_FALSE((exact::from_parts({1, 0, 0, 0, 0, 0, 0, 0}, std::int64_t{1} << 28) *
               exact::from_parts({1, 0, 0, 0, 0, 0, 0, 0}, std::int64_t{1} << 28))
                  .in_fast_form());
  // A product of two fast forms at the edge is computed on the wide word, exactly.
  const exact square = from_words * from_words;
  CHECK(square == exact(cln::cl_RA(edge_cln * edge_cln)));
  CHECK(square / from_words == from_words);
}
