/// @file
/// Sine, cosine and atan2 in double-double, with pi and the degree factors to the same
/// precision: absolute errors below 1e-30 for the arguments a rotation's conversion meets.
#pragma once

#include "validate/double_double.hpp"

namespace rotproof::validate {

struct dd_sin_cos {
  double_double sin, cos;
};

/// sin and cos of x radians, with an absolute error below 1e-31 for |x| <= 8 (the callers pass
/// half angles and atan2's first guesses, within pi). The reduction by pi/2 loses about
/// 2^-105 |x| beyond that, so callers reduce larger angles by whole turns first.
dd_sin_cos sin_cos(const double_double& x);

/// The angle of (x, y) in [-pi, pi], as atan2. Its absolute error is below 1e-31 plus the
/// error the inputs carry divided by hypot(x, y). Precondition: (x, y) != (0, 0).
double_double atan2(const double_double& y, const double_double& x);

/// The constants, each the double-double nearest to it (from CLN at 60 digits, computed once).
struct dd_constants {
  double_double pi;
  double_double half_pi;
  double_double radians_per_degree;  ///< pi / 180
  double_double degrees_per_radian;  ///< 180 / pi
};
const dd_constants& dd_constant();

}  // namespace rotproof::validate
