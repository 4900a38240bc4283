/// @file
/// Test vectors for other implementations: angles with the expected matrix and quaternion,
/// in the columns validate reads.
#pragma once

#include "rotproof/convention.hpp"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace rotproof::validate {

struct vectors_request {
  convention conv;
  int step = 90;            ///< every grid triple of multiples of step in [0, 360)
  long random = 0;          ///< then this many random triples in the canonical ranges
  std::uint64_t seed = 1;   ///< the random triples depend on the seed only (splitmix64)
  bool jsonl = false;       ///< JSON Lines (with the exact strings of grid rows) instead of CSV
  bool stress = false;      ///< then the stress families, and a "family" column on every row
};

/// One test vector: angles with the expected values. Numbers as make_vectors writes them
/// (correctly rounded); exact strings for rows on the quarter-turn or finer lattice.
struct test_vector {
  std::string family;                  ///< "grid", "random", or a stress family
  std::array<double, 3> angles{};      ///< degrees, the convention's order
  std::array<double, 9> matrix{};      ///< row-major
  std::array<double, 4> quaternion{};  ///< w x y z, canonical sign (first non-zero positive)
  std::array<double, 4> axis_angle{};  ///< axis x y z, angle in degrees in [0, 180] (canonical)
  bool exact = false;                  ///< the strings below are set (the angles are then whole degrees)
  std::array<std::string, 9> matrix_exact;
  std::array<std::string, 4> quaternion_exact;  ///< of the canonical sign, as the doubles
};

/// The rows of make_vectors as values, in the same order: the grid, the random triples, then
/// (with stress) the stress families. request.jsonl is ignored.
std::vector<test_vector> vector_set(const vectors_request& request);

/// The vectors as text: CSV with a header (angles by the convention's names, m00 ... m22,
/// qw qx qy qz) or JSON Lines with the same keys and, for grid rows, an "exact" object of the
/// exact values as strings. Numbers have 17 significant digits: grid values are the exact
/// values rounded to nearest, random ones are computed in CLN at 40 digits and rounded.
/// The quaternion has its canonical sign (first non-zero of w, x, y, z positive). With stress,
/// the first column (key) "family" says grid, random or the stress family (stress_vectors.hpp),
/// and the canonical axis-angle follows the quaternion (axis_x axis_y axis_z angle, degrees in
/// [0, 180]; at 180 the first non-zero axis component positive).
std::string make_vectors(const vectors_request& request);

/// The seed's i-th random angle triple in degrees (first and third in [-180, 180), middle in
/// [-90, 90] for Tait-Bryan or [0, 180] for proper Euler). Exposed for the tests.
std::array<double, 3> random_angles(std::uint64_t seed, long index, bool proper_euler);

}  // namespace rotproof::validate
