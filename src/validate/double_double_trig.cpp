/// @file
/// Double-double sin, cos and atan2: reduction by pi/2, a table of sin and cos at multiples of
/// 1/64, and Taylor series for the rest (|t| <= 1/128, so seven terms reach 10^-32).
#include "validate/double_double_trig.hpp"

#include "validate/precise.hpp"

#include <cln/float.h>
#include <cln/real.h>

#include <array>
#include <cmath>
#include <mutex>

namespace rotproof::validate {
namespace {

constexpr int table_reach = 52;  // |r| <= pi/4 + a little, times 64, rounded: at most 51
constexpr int taylor_terms = 6;  // coefficients after the leading 1 (sin to t^13, cos to t^12)

struct trig_tables {
  dd_constants constants;
  std::array<double_double, 2 * table_reach + 1> sin_at, cos_at;  // of j / 64, j = -reach .. reach
  std::array<double_double, taylor_terms> sin_coefficient;        // (-1)^n / (2n + 1)!
  std::array<double_double, taylor_terms> cos_coefficient;        // (-1)^n / (2n)!
};

// The double-double nearest to x (x at far more than 106 bits): its double, then the rest's.
double_double nearest(const cln::cl_R& x, cln::float_format_t format) {
  const double hi = cln::double_approx(x);
  const double lo = cln::double_approx(x - cln::cl_float(cln::cl_R(cln::cl_DF(hi)), format));
  return {hi, lo};
}

trig_tables make_tables() {
  const std::lock_guard<std::mutex> lock(cln_mutex());
  const cln::float_format_t format = cln::float_format(60);
  trig_tables t;
  const cln::cl_F pi = cln::pi(format);
  t.constants.pi = nearest(pi, format);
  t.constants.half_pi = nearest(pi / 2, format);
  t.constants.radians_per_degree = nearest(pi / 180, format);
  t.constants.degrees_per_radian = nearest(180 / pi, format);
  for (int j = -table_reach; j <= table_reach; ++j) {
    const cln::cl_F x = cln::cl_float(j, format) / 64;
    t.sin_at[static_cast<std::size_t>(j + table_reach)] = nearest(cln::sin(x), format);
    t.cos_at[static_cast<std::size_t>(j + table_reach)] = nearest(cln::cos(x), format);
  }
  cln::cl_R factorial = cln::cl_float(1, format);
  for (int n = 1; n <= 2 * taylor_terms + 1; ++n) {
    factorial = factorial * n;
    const cln::cl_R term = (n % 4 == 2 || n % 4 == 3 ? -1 : 1) / factorial;
    if (n % 2 == 0) t.cos_coefficient[static_cast<std::size_t>(n / 2 - 1)] = nearest(term, format);
    else if (n > 1) t.sin_coefficient[static_cast<std::size_t>(n / 2 - 1)] = nearest(term, format);
  }
  return t;
}

const trig_tables& tables() {
  static const trig_tables t = make_tables();
  return t;
}

// Horner's rule in u = t^2 over the coefficients after the leading 1: 1 + u (c0 + u (c1 + ...)).
// With u <= 2^-14, the terms from u^3 on are below 4e-16 and their sum needs only double's 16
// digits to stay within 1e-31: they are summed in double, the first two in double-double.
double_double series(const std::array<double_double, taylor_terms>& c, const double_double& u) {
  double tail = c[taylor_terms - 1].hi;
  for (int n = taylor_terms - 2; n >= 2; --n) tail = tail * u.hi + c[static_cast<std::size_t>(n)].hi;
  double_double p = double_double(tail) * u + c[1];
  p = p * u + c[0];
  return double_double(1) + p * u;
}

}  // namespace

const dd_constants& dd_constant() { return tables().constants; }

dd_sin_cos sin_cos(const double_double& x) {
  const trig_tables& t = tables();
  // x = n pi/2 + r with |r| <= pi/4 (n pi/2 is formed in double-double, so r keeps its digits).
  const double n = std::nearbyint(x.hi / t.constants.half_pi.hi);
  const double_double r = x - t.constants.half_pi * double_double(n);
  // r = j/64 + s with |s| <= 1/128: j/64 is exact, so is the subtraction's high part.
  const double j = std::nearbyint(r.hi * 64);
  const double_double s = r - double_double(j / 64);
  const double_double u = s * s;
  const double_double sin_s = s * series(t.sin_coefficient, u);
  const double_double cos_s = series(t.cos_coefficient, u);
  const std::size_t at = static_cast<std::size_t>(static_cast<int>(j) + table_reach);
  const double_double sin_r = t.sin_at[at] * cos_s + t.cos_at[at] * sin_s;
  const double_double cos_r = t.cos_at[at] * cos_s - t.sin_at[at] * sin_s;
  switch (((static_cast<long long>(n) % 4) + 4) % 4) {
    case 0: return {sin_r, cos_r};
    case 1: return {cos_r, -sin_r};
    case 2: return {-sin_r, -cos_r};
    default: return {-cos_r, sin_r};
  }
}

double_double atan2(const double_double& y, const double_double& x) {
  // theta0 from double atan2 is within about 1e-16 of the angle; tan(theta - theta0) is then
  // (y cos theta0 - x sin theta0) / (x cos theta0 + y sin theta0), and atan of a number that
  // small is the number itself to 10^-48.
  const double theta0 = std::atan2(y.hi, x.hi);
  const dd_sin_cos sc = sin_cos(double_double(theta0));
  const double_double along = x * sc.cos + y * sc.sin;
  const double_double across = y * sc.cos - x * sc.sin;
  return double_double(theta0) + across / along;
}

}  // namespace rotproof::validate
