/// @file
/// rotproof convert for one rotation: any representation in, every representation out (matrix,
/// quaternion, axis-angle, rotation vector, the Euler angles of all 24 conventions, active and
/// passive), exact where the value is exact and always a correctly rounded 17-digit decimal.
#pragma once

#include "rotproof/convention.hpp"
#include "rotproof/exact_parser.hpp"

#include <array>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace rotproof::validate {

enum class convert_from { euler, matrix, quaternion, axis_angle, rotvec };

struct convert_request {
  convert_from from = convert_from::euler;
  /// Euler 3 (application order); matrix 9 row-major; quaternion w, x, y, z; axis-angle x, y, z,
  /// angle; rotation vector 3.
  std::vector<parsed_number> values;
  convention conv = heading_attitude_bank();  ///< the Euler input's convention, passive included
  bool radians = false;                       ///< every angle in and out (Euler, axis-angle, rotvec)
  double tolerance = 1e-9;                    ///< validate's meaning: each entry within T of a rotation
  /// false: exact values only, every decimal left empty (the round-trip tests convert tens of
  /// thousands of lattice rotations; the CLN decimals are nearly all of a conversion's time).
  bool decimals = true;
  /// When set: the Euler angles of these conventions alone (each with its passive flag; an
  /// Euler input's own convention is always included), in the usual order; unset: all 48.
  /// Each convention costs a decode in exact arithmetic; --to euler:NAME and the batch mode's
  /// exact path need one or two.
  std::optional<std::vector<convention>> only_conventions;
  /// false: no search for the lattice rotation a rounded input is near (conversion::lattice
  /// stays empty); batch mode prints no notes.
  bool find_lattice = true;
};

/// Input that is no rotation (a matrix or quaternion not one within the tolerance, a zero
/// axis): what() is the reason, with the residual and the causes validate names.
struct convert_refusal : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

/// One number: its exact canonical string when known (empty otherwise), and always the
/// correctly rounded 17-significant-digit decimal.
struct converted_value {
  std::string exact;
  std::string decimal;
  const std::string& best() const { return exact.empty() ? decimal : exact; }
};

struct converted_euler {
  const convention* conv = nullptr;  ///< one of all_conventions() (active)
  bool passive = false;
  std::array<converted_value, 3> angles;
  bool singular = false;
  std::string family;  ///< at a singularity: "any (alpha, 90, gamma) with alpha + gamma = 30"
};

struct conversion {
  std::array<converted_value, 9> matrix;      ///< row-major
  std::array<converted_value, 4> quaternion;  ///< w, x, y, z; first non-zero component positive
  std::array<converted_value, 3> axis;        ///< unit; (1, 0, 0) at angle 0
  converted_value angle;                      ///< in [0, 180] degrees (or [0, pi])
  std::array<converted_value, 3> rotvec;      ///< angle times axis, in the angle unit
  bool radians = false;
  std::vector<converted_euler> conventions;   ///< 48 (or those asked for): each convention active, then passive
  std::optional<bool> input_singular;         ///< Euler input: singular in its own convention
  std::vector<std::string> notes;             ///< what was done to the input, and what it is near
  /// The exact rotation of the 15-degree lattice within 1e-12 of an input that is not exact,
  /// converted (exact values), with its description ("45 degrees about y").
  std::shared_ptr<const conversion> lattice;
  std::string lattice_description;
};

/// Converts one rotation. Throws convert_refusal for a matrix or quaternion that is not a
/// rotation within request.tolerance and for a zero axis, std::invalid_argument for a wrong
/// count of values (a caller's bug).
conversion convert_rotation(const convert_request& request);

/// The angle in degrees as --angles prints it: "30" or, in radians, "pi/6".
std::string exact_angle_text(long degrees, bool radians);

}  // namespace rotproof::validate
