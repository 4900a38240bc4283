/// @file
/// The rotation a convert request names: its exact matrix and quaternion when the input fixes
/// them exactly, and always its matrix at any CLN precision. Refuses non-rotations.
#pragma once

#include "rotproof/encodings.hpp"
#include "rotproof/exact_matrix.hpp"
#include "validate/convert.hpp"

#include <cln/real.h>

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace rotproof::validate {

using real_matrix = std::array<cln::cl_R, 9>;  ///< row-major

struct rotation_source {
  std::optional<exact_matrix> matrix;  ///< exact, when the input is an exact rotation
  std::optional<quaternion> q;         ///< exact, canonical sign, when known
  /// The rotation's matrix to `digits` decimal digits (absolute error below 10^(5 - digits)).
  std::function<real_matrix(long digits)> numeric;
  std::vector<std::string> notes;
};

/// Builds the source, or throws convert_refusal / std::invalid_argument (convert_rotation's).
rotation_source make_rotation_source(const convert_request& request);

/// The exact number of degrees of an angle when it is a multiple of 15 (|angle| <= 10^7).
std::optional<int> lattice_degrees(const parsed_number& angle, bool radians);

/// The angle in radians at `digits` digits.
cln::cl_R radians_of(const parsed_number& angle, bool radians, long digits);

/// The same angle less its whole turns, in [0, 2 pi), with an absolute error of 10^-digits
/// however large the angle: what sin and cos of a rotation's angle need.
cln::cl_R turn_radians_of(const parsed_number& angle, bool radians, long digits);

/// The exact matrix of lattice angles in a convention (passive: transposed).
exact_matrix lattice_matrix(const convention& conv, const std::array<int, 3>& degrees);

/// CLN float functions at a precision set per call (exact 0 stays exact).
struct high_precision {
  static cln::float_format_t format;
  static cln::cl_R sin(const cln::cl_R& x);
  static cln::cl_R cos(const cln::cl_R& x);
  static cln::cl_R sqrt(const cln::cl_R& x);
  static cln::cl_R pi();
  static cln::cl_R atan2(const cln::cl_R& y, const cln::cl_R& x);
};

}  // namespace rotproof::validate
