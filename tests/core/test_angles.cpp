// Tests of exact angle recognition (atan2, asin, acos on the 15-degree lattice).
#include <catch2/catch.hpp>

#include "rotproof/angles.hpp"

using namespace rotproof;

TEST_CASE("angles: atan2 recovers every multiple of 15 degrees, scaled", "[angles]") {
  for (int d = -165; d <= 180; d += 15) {
    INFO("angle " << d);
    CHECK(atan2_degrees(sin_degrees(d), cos_degrees(d)) == d);
    CHECK(atan2_degrees(sin_degrees(d) * rational(3, 7), cos_degrees(d) * rational(3, 7)) == d);
  }
  CHECK(atan2_degrees(exact(1), exact(-1)) == 135);
  CHECK_FALSE(atan2_degrees(exact(0), exact(0)).has_value());
  CHECK_FALSE(atan2_degrees(exact(1), exact(2)).has_value());  // 26.56 degrees is off the lattice
}

TEST_CASE("angles: asin and acos ranges", "[angles]") {
  CHECK(asin_degrees(exact(-1)) == -90);
  CHECK(asin_degrees(rational(1, 2)) == 30);
  CHECK(acos_degrees(rational(-1, 2)) == 120);
  CHECK(acos_degrees(exact(-1)) == 180);
  CHECK_FALSE(asin_degrees(rational(1, 3)).has_value());
  CHECK_FALSE(acos_degrees(exact(2)).has_value());
}

TEST_CASE("angles: wrap into -180 < d <= 180", "[angles]") {
  CHECK(wrap_degrees(270) == -90);
  CHECK(wrap_degrees(180) == 180);
  CHECK(wrap_degrees(-180) == 180);
  CHECK(wrap_degrees(-450) == -90);
  CHECK(wrap_degrees(0) == 0);
}
