/// @file
/// rotproof convert's batch mode for one row: Euler angles in one convention, a quaternion or a
/// matrix to the requested representations, as correctly rounded 17-digit decimals. Double-double arithmetic with error
/// bounds decides nearly every value; a row it cannot certify (a singularity, an exact zero,
/// a value on a rounding boundary) is converted exactly by convert_rotation instead.
#pragma once

#include "rotproof/convention.hpp"
#include "validate/columns.hpp"
#include "validate/convert.hpp"

#include <atomic>
#include <mutex>
#include <string>
#include <vector>

namespace rotproof::validate {

/// One requested output: a representation, or the Euler angles of one convention.
struct batch_target {
  enum class kind { matrix, quaternion, quaternion_xyzw, axis_angle, rotvec, euler };
  kind part = kind::quaternion;
  convention conv;  ///< euler: the convention, passive included
  std::string spelling;  ///< euler: as the user wrote it ("zyx", "ZYX:passive"), for column names
};

struct batch_request {
  convert_from from = convert_from::euler;    ///< euler, quaternion or matrix (3x3)
  convention conv = heading_attitude_bank();  ///< of the input angles, passive included
  bool radians = false;                       ///< every angle, in and out
  double tolerance = 1e-9;                    ///< a quaternion or matrix further from a rotation is refused
  std::vector<batch_target> targets;
};

/// The output columns in order: "qw", "qx", ..., the convention's angle names ("yaw", ...),
/// "m00" ... "m22", "axis_x", "axis_y", "axis_z", "angle", "rotvec_x" ... When two Euler
/// targets share angle names, every Euler column is prefixed by its target's spelling
/// ("XYZ.alpha", "XYZ:passive.alpha"). Throws std::invalid_argument when a name still repeats
/// (a part asked for twice).
std::vector<std::string> batch_columns(const batch_request& request);

class batch_converter {
 public:
  explicit batch_converter(batch_request request);
  /// Appends the row's values in batch_columns' order. The input is in r's slots (angles in
  /// 0..2 in the input convention's order, or the quaternion, or the 3x3 matrix), read as the
  /// exact values of their doubles. Throws convert_refusal for a quaternion or matrix that is
  /// not a rotation within the tolerance (the reason as convert gives it). Thread-safe.
  void convert(const row& r, std::vector<std::string>& out) const;
  /// Rows that took the exact path so far.
  long exact_rows() const { return exact_rows_.load(); }

 private:
  bool convert_fast(const row& r, std::vector<std::string>& out) const;
  void convert_exact(const row& r, std::vector<std::string>& out) const;
  batch_request request_;
  mutable std::atomic<long> exact_rows_{0};
  mutable std::mutex exact_turn_;  // one exact conversion at a time (CLN)
};

}  // namespace rotproof::validate
