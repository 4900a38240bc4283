/// @file
/// The per-row checks of validate: each representation valid by itself, all of a row's
/// representations the same rotation, decoded angles canonical; verdicts certified.
#pragma once

#include "rotproof/convention.hpp"
#include "validate/causes.hpp"
#include "validate/columns.hpp"

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace rotproof::validate {

enum class check_kind : int {
  matrix_orthogonal,         ///< (M^T M)[i][j] = delta_ij
  matrix_determinant,        ///< det M = 1
  matrix_bottom_row,         ///< 4x4: m30 m31 m32 m33 = 0 0 0 1
  quaternion_norm,           ///< |q| = 1
  axis_norm,                 ///< |axis| = 1
  matrix_vs_angles,          ///< m[r][c] = R(angles)[r][c]
  quaternion_vs_angles,      ///< q = +-q(angles)
  axis_angle_vs_angles,      ///< (cos(t/2), sin(t/2) axis) = +-q(angles)
  quaternion_vs_matrix,      ///< R(q)[r][c] = m[r][c]
  axis_angle_vs_matrix,      ///< R(axis, angle)[r][c] = m[r][c]
  axis_angle_vs_quaternion,  ///< (cos(t/2), sin(t/2) axis) = +-q
  canonical_range,           ///< --canonical: angles in the convention's ranges
  free_angle,                ///< --canonical: the free angle 0 at a singularity
};
const char* check_name(check_kind kind);
/// The entry a check's item number names: "m01", "qx", "(M^T M)[0][1]", "det", "|q|".
std::string item_name(check_kind kind, int item, const std::array<std::string, 3>& angle_names);

/// How the caller spells what a cause's text may suggest: the CLI's flags by default; the C++
/// API and the Python module name their own (arrays.hpp, python/).
struct option_words {
  const char* tolerance = "--tolerance ";  ///< followed by the value
  const char* if_radians = "if the file's angles are radians, pass --angles rad";
  const char* if_degrees = "if the file's angles are degrees, leave out --angles rad";
};

struct check_options {
  convention conv;
  bool degrees = true;      ///< angle columns (and the axis-angle angle) in degrees
  double tolerance = 1e-9;  ///< absolute, per entry
  bool canonical = false;   ///< notes on ranges and free angles become failures
  /// The angles' ranges and free angle looked at (notes, or failures with canonical). Off when
  /// the angles are the tester's own (the drivers of angles -> matrix or quaternion): notes on
  /// them say nothing about the function under test.
  bool angle_notes = true;
  option_words words;
};

/// The one meaning of the tolerance T: every entry of each representation within T of a true
/// rotation. A check passes when its error is at most allowed_error(kind, T), the largest error
/// that entries within T of a rotation R can give (F = R^T E with |E_ij| <= T has
/// |F_ij| <= sqrt(3) T, since a column of R has 1-norm at most sqrt(3)):
///   (M^T M)_ij - delta_ij = F_ij + F_ji + (E^T E)_ij    -> 2 sqrt(3) T + 3 T^2
///   det M - 1 = tr F + (principal 2x2 minors of F) + det F -> 3 sqrt(3) T + 18 T^2 + 18 sqrt(3) T^3
///   |q| - 1 for a quaternion within T of a unit one       -> 2 T;  |axis| - 1 -> sqrt(3) T
///   R(q) - M, q and M each within T of the same rotation  -> (1 + 4 sqrt(2)) T + 4 T^2
///   an axis-angle within T (axis entries; the angle in radians, or T degrees) is, as the
///   quaternion (cos(t/2), sin(t/2) axis), within 1.5 T + T^2/2 of the true one, so against the
///   angles' quaternion -> 1.5 T + T^2, against the row's quaternion -> 2.5 T + T^2, R(it)
///   against the matrix -> (1 + 6 sqrt(2)) T + 12 T^2 (for T <= 0.1)
///   every other comparison of an entry with a reference   -> T
double allowed_error(check_kind kind, double tolerance);
/// The smallest tolerance at which an error passes: the inverse of allowed_error.
double tolerance_to_pass(check_kind kind, double error);

/// One failed check of one row.
struct failure {
  check_kind kind;
  std::string item;            ///< "m01", "qx", ...
  double expected = 0;
  std::string expected_exact;  ///< exact value when known ("sqrt(2)/2"), else empty
  double found = 0;
  double error = 0;
  double allowed = 0;          ///< allowed_error(kind, tolerance)
};

/// What one row gave: its failures (empty when it passed), notes, and the likely cause.
struct row_outcome {
  long line = 0;
  double max_error = 0;            ///< largest error over every check of the row
  std::vector<failure> failures;
  std::vector<std::string> notes;  ///< non-canonical angles (not failures unless --canonical)
  std::vector<cause> causes;       ///< each cause that explains every failure of the row (diagnosis.hpp)
  std::string family;              ///< the row's "family" field, when the file has one
  bool precise = false;            ///< a verdict was close: decided in CLN at high precision
  bool translation = false;        ///< 4x4 with a non-zero translation column (reported, not judged)
  bool failed() const { return !failures.empty(); }
};

/// Checks rows of one schema. check() may be called from several threads at once.
class row_checker {
 public:
  row_checker(const schema& s, const check_options& options);
  ~row_checker();
  row_checker(const row_checker&) = delete;
  row_checker& operator=(const row_checker&) = delete;
  row_outcome check(const row& r) const;

 private:
  struct impl;
  std::unique_ptr<impl> impl_;
};

}  // namespace rotproof::validate
