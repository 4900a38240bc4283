/// @file
/// One row's checks: the fast path in double with an error bound per check, the precise path
/// when a verdict is within that bound of the tolerance, notes, and the diagnosis of failures.
#include "validate/checks.hpp"

#include "validate/checks_impl.hpp"
#include "validate/diagnosis.hpp"
#include "validate/precise.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace rotproof::validate {

const char* check_name(check_kind kind) {
  switch (kind) {
    case check_kind::matrix_orthogonal: return "matrix-orthogonal";
    case check_kind::matrix_determinant: return "matrix-determinant";
    case check_kind::matrix_bottom_row: return "matrix-bottom-row";
    case check_kind::quaternion_norm: return "quaternion-norm";
    case check_kind::axis_norm: return "axis-norm";
    case check_kind::matrix_vs_angles: return "matrix-vs-angles";
    case check_kind::quaternion_vs_angles: return "quaternion-vs-angles";
    case check_kind::axis_angle_vs_angles: return "axis-angle-vs-angles";
    case check_kind::quaternion_vs_matrix: return "quaternion-vs-matrix";
    case check_kind::axis_angle_vs_matrix: return "axis-angle-vs-matrix";
    case check_kind::axis_angle_vs_quaternion: return "axis-angle-vs-quaternion";
    case check_kind::canonical_range: return "canonical-range";
    case check_kind::free_angle: return "free-angle";
  }
  return "?";
}

std::string item_name(check_kind kind, int item, const std::array<std::string, 3>& angle_names) {
  static const char* const q_names[4] = {"qw", "qx", "qy", "qz"};
  // Named from tables: every failing row names its entries, and a file may fail on every row.
  static const char* const m_names[9] = {"m00", "m01", "m02", "m10", "m11", "m12", "m20", "m21", "m22"};
  static const char* const bottom_names[4] = {"m30", "m31", "m32", "m33"};
  switch (kind) {
    case check_kind::matrix_orthogonal: return fmt::format("(M^T M)[{}][{}]", item / 3, item % 3);
    case check_kind::matrix_determinant: return "det";
    case check_kind::matrix_bottom_row: return bottom_names[item];
    case check_kind::quaternion_norm: return "|q|";
    case check_kind::axis_norm: return "|axis|";
    case check_kind::matrix_vs_angles:
    case check_kind::quaternion_vs_matrix:
    case check_kind::axis_angle_vs_matrix: return m_names[item];
    case check_kind::quaternion_vs_angles:
    case check_kind::axis_angle_vs_angles:
    case check_kind::axis_angle_vs_quaternion: return q_names[item];
    case check_kind::canonical_range:
    case check_kind::free_angle: return angle_names[static_cast<std::size_t>(item)];
  }
  return "?";
}

double allowed_error(check_kind kind, double tolerance) {
  return detail::allowed_error_in<double, detail::double_math>(kind, tolerance);
}

double tolerance_to_pass(check_kind kind, double error) {
  if (!(error > 0)) return error == 0 ? 0.0 : error;  // 0, or NaN as it is
  const double r3 = std::sqrt(3.0);
  switch (kind) {
    // Roots of the quadratics, written without the cancellation of sqrt(1 + x) - 1.
    case check_kind::matrix_orthogonal: return error / (r3 * (std::sqrt(1 + error) + 1));  // 3 t^2 + 2 sqrt(3) t = error
    case check_kind::quaternion_norm: return error / 2;
    case check_kind::axis_norm: return error / r3;
    case check_kind::quaternion_vs_matrix: {
      const double b = 1 + 4 * std::sqrt(2.0);
      return 2 * error / (std::sqrt(b * b + 16 * error) + b);  // 4 t^2 + b t = error
    }
    case check_kind::axis_angle_vs_angles: return 2 * error / (std::sqrt(2.25 + 4 * error) + 1.5);  // t^2 + 1.5 t
    case check_kind::axis_angle_vs_quaternion: return 2 * error / (std::sqrt(6.25 + 4 * error) + 2.5);  // t^2 + 2.5 t
    case check_kind::axis_angle_vs_matrix: {
      const double b = 1 + 6 * std::sqrt(2.0);
      return 2 * error / (std::sqrt(b * b + 48 * error) + b);  // 12 t^2 + b t = error
    }
    case check_kind::matrix_determinant: {
      // Newton on the convex, increasing cubic from t = error / (3 sqrt 3), which lies above
      // the root: the iterates fall monotonically onto it.
      double t = error / (3 * r3);
      for (int i = 0; i < 60; ++i) {
        const double f = 3 * r3 * t + 18 * t * t + 18 * r3 * t * t * t - error;
        const double next = t - f / (3 * r3 + 36 * t + 54 * r3 * t * t);
        if (!(next < t)) break;
        t = next;
      }
      return t;
    }
    default: return error;
  }
}

namespace detail {

namespace {
// The fast path's checks of a row read with fc, references from the angles in double.
void double_checks(const row& r, const schema& s, const fast_convention& fc, bool degrees, check_list<double>& checks) {
  angle_reference<double> ref;
  if (s.has_angles) {
    std::array<double, 3> a{r.v[0], r.v[1], r.v[2]};
    if (degrees)
      for (double& x : a) x *= degrees_to_radians;
    if (s.matrix_size != 0) ref.m = matrix_from_angles(fc, a);
    if (s.has_quaternion || s.has_axis_angle) ref.q = quaternion_from_angles(fc, a);
  }
  compute_checks<double, double_math>(r, s, degrees, s.has_angles ? &ref : nullptr, checks);
}
}  // namespace

bool all_pass(const row& r, const schema& s, const fast_convention& fc, bool degrees, const std::array<double, 13>& allowed) {
  check_list<double> checks;
  checks.allowed = allowed;
  double_checks(r, s, fc, degrees, checks);
  for (int i = 0; i < checks.size; ++i) {
    const auto& c = checks.items[static_cast<std::size_t>(i)];
    if (!(c.error <= c.allowed)) return false;
  }
  return true;
}

double required_tolerance(const row& r, const schema& s, const fast_convention& fc, bool degrees) {
  check_list<double> checks;
  double_checks(r, s, fc, degrees, checks);
  double needed = 0;
  for (int i = 0; i < checks.size; ++i) {
    const auto& c = checks.items[static_cast<std::size_t>(i)];
    const double t = tolerance_to_pass(c.kind, c.error);
    if (!(t <= needed)) needed = t;  // NaN sticks
  }
  return needed;
}

}  // namespace detail

namespace {

// Interval ends of the canonical ranges. In radians the comparisons use the doubles nearest
// pi and pi/2, which lie just below them with no other double in between, so a <= pi is
// exactly a <= M_PI for every double a.
struct range_ends {
  double half, full;
};

}  // namespace

struct row_checker::impl {
  schema s;
  check_options options;
  fast_convention fc;
  lattice_cache cache;
  std::array<double, 13> allowed{};  // per check_kind at the tolerance
  impl(const schema& sc, const check_options& o) : s(sc), options(o), fc(make_fast_convention(o.conv)), cache(o.conv) {
    for (std::size_t k = 0; k < allowed.size(); ++k) allowed[k] = allowed_error(static_cast<check_kind>(k), o.tolerance);
  }

  void canonical_notes(const row& r, row_outcome& out) const;
};

row_checker::row_checker(const schema& s, const check_options& options) : impl_(std::make_unique<impl>(s, options)) {}
row_checker::~row_checker() = default;

void row_checker::impl::canonical_notes(const row& r, row_outcome& out) const {
  const range_ends ends = options.degrees ? range_ends{90.0, 180.0} : range_ends{M_PI / 2, M_PI};
  const auto& names = s.angle_names;
  const bool proper = options.conv.is_proper_euler();
  const auto note = [&](check_kind kind, int i, const std::string& text, double expected, double error) {
    if (options.canonical) {
      out.failures.push_back(
          failure{kind, item_name(kind, i, names), expected, "", r.v[static_cast<std::size_t>(i)], error, options.tolerance});
    } else {
      out.notes.push_back(text);
    }
  };
  const std::string unit = options.degrees ? "" : " rad";
  for (int i : {0, 2}) {
    const double a = r.v[static_cast<std::size_t>(i)];
    if (a <= -ends.full || a > ends.full)
      note(check_kind::canonical_range, i,
           fmt::format("{} {:.17g}{} is outside the canonical range (-{}, {}]", names[static_cast<std::size_t>(i)], a, unit,
                       options.degrees ? "180" : "pi", options.degrees ? "180" : "pi"),
           a > 0 ? ends.full : -ends.full, a > 0 ? a - ends.full : -ends.full - a);
  }
  const double b = r.v[1];
  const double low = proper ? 0.0 : -ends.half, high = proper ? ends.full : ends.half;
  if (b < low || b > high)
    note(check_kind::canonical_range, 1,
         fmt::format("{} {:.17g}{} is outside the canonical range [{}]", names[1], b, unit,
                     proper ? (options.degrees ? "0, 180" : "0, pi") : (options.degrees ? "-90, 90" : "-pi/2, pi/2")),
         b > high ? high : low, b > high ? b - high : low - b);
  // At a singularity the first and third angles are one degree of freedom; canonical: third = 0.
  const double rad = options.degrees ? b * degrees_to_radians : b;
  const double third = r.v[2];
  // |cos b| >= (2 / pi) |b - pole| near a pole (and likewise |sin b|): far rows skip the trig.
  const double folded = std::fmod(std::fabs(rad), M_PI);  // the poles repeat every pi
  const double pole_distance = proper ? std::fmin(folded, M_PI - folded) : std::fabs(folded - M_PI / 2);
  if (third == 0 || pole_distance * (2 / M_PI) > options.tolerance + 1e-12) return;
  const double singular_measure = proper ? std::fabs(std::sin(rad)) : std::fabs(std::cos(rad));
  if (singular_measure <= options.tolerance)
    note(check_kind::free_angle, 2,
         fmt::format("{} {:.17g}{} at a singularity ({} {:.17g}{}): another choice of the free angle (canonical: {} 0)",
                     names[2], third, unit, names[1], b, unit, names[2]),
         0.0, std::fabs(third));
}

row_outcome row_checker::check(const row& r) const {
  const schema& s = impl_->s;
  const check_options& o = impl_->options;
  row_outcome out;
  out.line = r.line;

  detail::angle_reference<double> ref;
  std::array<int, 3> lattice{};
  const lattice_entry* exact_ref = nullptr;
  if (s.has_angles) {
    const std::array<double, 3> a{r.v[0], r.v[1], r.v[2]};
    if (o.degrees && on_lattice(a, lattice)) {
      exact_ref = &impl_->cache.get(lattice);
      ref.m = exact_ref->m;
      ref.q = exact_ref->q;
      ref.bound = 8 * detail::unit_roundoff;  // exact values rounded term by term
    } else {
      const std::array<double, 3> radians = o.degrees
          ? std::array<double, 3>{a[0] * degrees_to_radians, a[1] * degrees_to_radians, a[2] * degrees_to_radians}
          : a;
      if (s.matrix_size != 0) ref.m = matrix_from_angles(impl_->fc, radians);
      if (s.has_quaternion || s.has_axis_angle) ref.q = quaternion_from_angles(impl_->fc, radians);
      // sin and cos within an ulp; the radians within 2 ulps of x pi / 180, which moves an
      // entry by at most 2u |angle| per angle; the products add a few ulps more.
      ref.bound = detail::unit_roundoff * (32 + 4 * (std::fabs(radians[0]) + std::fabs(radians[1]) + std::fabs(radians[2])));
    }
  }

  detail::check_list<double> checks;
  checks.allowed = impl_->allowed;
  detail::compute_checks<double, detail::double_math>(r, s, o.degrees, s.has_angles ? &ref : nullptr, checks);
  std::array<bool, 56> pass{};
  bool close = false;
  for (int i = 0; i < checks.size; ++i) {
    const auto& c = checks.items[static_cast<std::size_t>(i)];
    pass[static_cast<std::size_t>(i)] = c.error <= c.allowed;
    // The allowed error is itself rounded (a few operations, sqrt 3): 8 ulps of it.
    const double slack = c.bound + 8 * detail::unit_roundoff * c.allowed;
    close = close || !(std::fabs(c.error - c.allowed) > slack);  // NaN-safe
  }
  if (close) {
    // The double verdict could be rotproof's rounding: decide in CLN instead.
    precise_checks(r, s, o, impl_->cache, exact_ref != nullptr ? &lattice : nullptr, checks, pass);
    out.precise = true;
  }

  const auto failing = std::count(pass.begin(), pass.begin() + checks.size, false);
  if (failing > 0) out.failures.reserve(static_cast<std::size_t>(failing));
  for (int i = 0; i < checks.size; ++i) {
    const auto& c = checks.items[static_cast<std::size_t>(i)];
    if (c.error > out.max_error) out.max_error = c.error;
    if (pass[static_cast<std::size_t>(i)]) continue;
    failure f{c.kind, item_name(c.kind, c.item, s.angle_names), c.expected, "", c.found, c.error, c.allowed};
    switch (c.kind) {
      case check_kind::matrix_orthogonal:
        f.expected_exact = c.item / 3 == c.item % 3 ? "1" : "0";
        break;
      case check_kind::matrix_determinant:
      case check_kind::quaternion_norm:
      case check_kind::axis_norm: f.expected_exact = "1"; break;
      case check_kind::matrix_bottom_row: f.expected_exact = c.item == 3 ? "1" : "0"; break;
      case check_kind::matrix_vs_angles:
        if (exact_ref != nullptr) f.expected_exact = exact_ref->m_exact[static_cast<std::size_t>(c.item)];
        break;
      case check_kind::quaternion_vs_angles:
      case check_kind::axis_angle_vs_angles:
        if (exact_ref != nullptr) {
          const std::size_t k = static_cast<std::size_t>(c.item);
          // The sign chosen for the whole quaternion: compare the expected value with +q.
          bool flipped = false;
          for (int j = 0; j < checks.size; ++j) {
            const auto& d = checks.items[static_cast<std::size_t>(j)];
            if (d.kind == c.kind && d.expected != exact_ref->q[static_cast<std::size_t>(d.item)]) flipped = true;
          }
          f.expected_exact = flipped ? exact_ref->q_negated[k] : exact_ref->q_exact[k];
        }
        break;
      default: break;
    }
    out.failures.push_back(std::move(f));
  }

  if (s.has_angles && o.angle_notes) impl_->canonical_notes(r, out);
  if (s.matrix_size == 4)
    out.translation = r.v[matrix_slot(0, 3)] != 0 || r.v[matrix_slot(1, 3)] != 0 || r.v[matrix_slot(2, 3)] != 0;
  if (out.failed()) out.causes = diagnose(r, s, o, out.failures, impl_->allowed);
  // Only rows that are reported keep their family (a copy per row would allocate for long labels).
  if ((out.failed() || !out.notes.empty()) && !r.family.empty()) out.family = r.family;
  return out;
}

}  // namespace rotproof::validate
