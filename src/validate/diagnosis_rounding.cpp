/// @file
/// Rounded output: every value of the failing row's matrix and quaternion is short (a decimal
/// of few digits, or a float32) and within its last digit of the true value.
#include "validate/diagnosis_context.hpp"

#include <fmt/format.h>

#include <cmath>
#include <string>
#include <vector>

namespace rotproof::validate::detail {
namespace {

// Significant digits and decimal places of the shortest decimal that reads back as x.
struct decimal_shape {
  int significant = 0;
  int decimals = 0;
};
decimal_shape shape_of(double x) {
  const std::string text = fmt::format("{}", x);
  decimal_shape out;
  int digits_after_point = 0, exponent = 0, first = -1, last = -1, position = 0;
  bool after_point = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char ch = text[i];
    if (ch == 'e') {
      exponent = std::stoi(text.substr(i + 1));
      break;
    }
    if (ch == '.') {
      after_point = true;
      continue;
    }
    if (ch < '0' || ch > '9') continue;
    if (after_point) ++digits_after_point;
    if (ch != '0') {
      if (first < 0) first = position;
      last = position;
    }
    ++position;
  }
  if (first < 0) return out;  // zero
  out.significant = last - first + 1;
  // Decimal places of the last non-zero digit: digits after the point, less trailing zeros, less the exponent.
  out.decimals = std::max(0, digits_after_point - (position - 1 - last) - exponent);
  return out;
}

}  // namespace

std::string passing_tolerance(double needed, const option_words& words) {
  if (!(needed > 0)) return std::string("passes with ") + words.tolerance + "0";
  const double unit = std::pow(10.0, std::floor(std::log10(needed)) - 1);
  double up = std::ceil(needed / unit * (1 - 1e-12)) * unit;
  if (up < needed) up += unit;  // the product rounded below
  return fmt::format("passes with {}{:.2g}", words.tolerance, up);
}

void rounding_causes(const diagnosis_context& c) {
  const schema& s = c.s;
  if (s.has_axis_angle || (s.matrix_size == 0 && !s.has_quaternion)) return;
  // The true values: from the angles when the row has them, else the nearest rotation (matrix)
  // and the normalised quaternion.
  std::vector<double> found, truth;
  const mat3 m = matrix_of(c.r);
  const quat q = quaternion_of(c.r);
  mat3 m_true{};
  quat q_true{};
  if (s.has_angles) {
    const std::array<double, 3> a = radians_of(c.r, c.options.degrees);
    m_true = matrix_from_angles(c.fc, a);
    q_true = quaternion_from_angles(c.fc, a);
  } else {
    if (s.matrix_size != 0) m_true = matrix_from_quaternion(quaternion_from_matrix(m));
    const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (s.has_quaternion && norm > 0) q_true = {q[0] / norm, q[1] / norm, q[2] / norm, q[3] / norm};
  }
  if (s.matrix_size != 0)
    for (std::size_t i = 0; i < 9; ++i) {
      found.push_back(m[i]);
      truth.push_back(m_true[i]);
    }
  if (s.has_quaternion) {
    double plus = 0, minus = 0;
    for (std::size_t i = 0; i < 4; ++i) {
      plus = std::fmax(plus, std::fabs(q[i] - q_true[i]));
      minus = std::fmax(minus, std::fabs(q[i] + q_true[i]));
    }
    for (std::size_t i = 0; i < 4; ++i) {
      found.push_back(q[i]);
      truth.push_back(minus < plus ? -q_true[i] : q_true[i]);
    }
  }

  double largest = 0;
  for (std::size_t i = 0; i < found.size(); ++i) largest = std::fmax(largest, std::fabs(found[i] - truth[i]));
  if (!(largest <= 1e-3)) return;  // not rounding-sized (or NaN)
  int significant = 0, decimals = 0;
  bool float32 = true;
  int long_values = 0;  // of 6 digits or more: 0, 1 and 0.5 are floats of every program
  for (std::size_t i = 0; i < found.size(); ++i) {
    const decimal_shape d = shape_of(found[i]);
    significant = std::max(significant, d.significant);
    decimals = std::max(decimals, d.decimals);
    // A float32 as written: the float itself, or its 9-digit print (which reads back as that float
    // and lies within 5e-9 of it relatively; an arbitrary double is that close to a float about
    // once in 12 values; the cause asks for two long values, beside values that are exact floats).
    const double as_float = static_cast<double>(static_cast<float>(found[i]));
    float32 = float32 && std::fabs(found[i] - as_float) <= 5e-9 * std::fabs(found[i]);
    if (d.significant >= 6) ++long_values;
  }
  const double needed = required_tolerance(c.r, s, c.fc, c.options.degrees);
  // The truth is itself a double computation: a few units of 1e-16 of slack.
  const auto within = [&](double half_unit_of_value) {
    for (std::size_t i = 0; i < found.size(); ++i)
      if (!(std::fabs(found[i] - truth[i]) <= half_unit_of_value * 1.0001 + 1e-15)) return false;
    return true;
  };
  bool significant_fits = significant <= 12;
  for (std::size_t i = 0; i < found.size() && significant_fits; ++i) {
    const double x = found[i];
    if (x == 0) {
      significant_fits = std::fabs(truth[i]) <= 1e-12;  // %g prints a non-zero value as non-zero
      continue;
    }
    const double half_unit = 0.5 * std::pow(10.0, std::floor(std::log10(std::fabs(x))) - significant + 1);
    significant_fits = std::fabs(x - truth[i]) <= half_unit * 1.0001 + 1e-15;
  }
  const std::string pass = passing_tolerance(needed, c.options.words);
  // Rounding to N digits leaves errors of the size of the N-th digit somewhere in a row; far
  // smaller errors (a row of 0s and 1s next to wrong angles) are not rounding's.
  double scale = 0;
  for (double x : found) scale = std::fmax(scale, std::fabs(x));
  const auto rounding_sized = [&](double half_unit) { return largest >= 0.01 * half_unit; };
  significant_fits = significant_fits && scale > 0 &&
                     rounding_sized(0.5 * std::pow(10.0, std::floor(std::log10(scale)) - significant + 1));
  if (significant_fits) {
    c.add(cause_kind::rounded_output,
          fmt::format("rounded output: every value is the true one rounded to {} significant digits (largest error "
                      "{:.2g}); {}",
                      significant, largest, pass),
          significant);
  } else if (decimals <= 12 && within(0.5 * std::pow(10.0, -decimals)) && rounding_sized(0.5 * std::pow(10.0, -decimals))) {
    c.add(cause_kind::rounded_output,
          fmt::format("rounded output: every value is the true one rounded to {} decimal places (largest error {:.2g}); "
                      "{}",
                      decimals, largest, pass),
          decimals);
  } else if (float32 && long_values >= 2 && largest <= 1e-5) {
    c.add(cause_kind::float32_output,
          fmt::format("float32 output: every value is a float32 (as stored or printed with 9 digits; about 7 significant "
                      "digits), the largest error {:.2g}; {}",
                      largest, pass),
          largest);
  }
}

}  // namespace rotproof::validate::detail
