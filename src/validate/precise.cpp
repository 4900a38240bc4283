/// @file
/// The precise path: exact lattice references (rotproof's exact numbers) and CLN rechecks.
#include "validate/precise.hpp"

#include "rotproof/encodings.hpp"
#include "rotproof/exact_matrix.hpp"

#include <cln/dfloat.h>
#include <cln/float.h>
#include <cln/rational.h>
#include <cln/rational_ring.h>
#include <cln/real.h>

#include <cmath>
#include <map>
#include <unordered_map>

namespace rotproof::validate {

std::mutex& cln_mutex() {
  static std::mutex m;
  return m;
}

bool on_lattice(const std::array<double, 3>& degrees, std::array<int, 3>& out) {
  for (std::size_t i = 0; i < 3; ++i) {
    const double a = degrees[i];
    if (!(std::fabs(a) <= 1e7) || a != std::floor(a) || std::fmod(a, 15.0) != 0) return false;
    out[i] = static_cast<int>(a);
  }
  return true;
}

namespace {

int wrap360(int d) { return ((d % 360) + 360) % 360; }

exact_matrix elementary_exact(axis about, int degrees) {
  const exact c = cos_degrees(degrees), s = sin_degrees(degrees);
  switch (about) {
    case axis::x: return exact_matrix{{{1, 0, 0}, {0, c, -s}, {0, s, c}}};
    case axis::y: return exact_matrix{{{c, 0, s}, {0, 1, 0}, {-s, 0, c}}};
    default: return exact_matrix{{{c, -s, 0}, {s, c, 0}, {0, 0, 1}}};
  }
}

struct exact_entry {
  exact_matrix m;
  quaternion q;
};

}  // namespace

namespace {

bool is_rational(const cln::cl_R& x) { return cln::instanceof(x, cln::cl_RA_ring); }

// Number policy for the checks in CLN: inputs exact, transcendentals at `format`.
struct cln_math {
  static cln::float_format_t format;
  static cln::cl_R from_double(double x) { return x == 0 ? cln::cl_R(0) : cln::cl_R(cln::rational(cln::cl_DF(x))); }
  static cln::cl_R radians(double x, bool degrees) {
    const cln::cl_R v = from_double(x);
    return degrees ? v * cln::pi(format) / 180 : v;
  }
  static cln::cl_R sin(const cln::cl_R& x) {
    if (cln::zerop(x)) return 0;
    return cln::sin(cln::cl_float(x, format));
  }
  static cln::cl_R cos(const cln::cl_R& x) {
    if (cln::zerop(x)) return 1;
    return cln::cos(cln::cl_float(x, format));
  }
  static cln::cl_R sqrt(const cln::cl_R& x) {
    if (is_rational(x)) {
      cln::cl_RA root;
      if (cln::sqrtp(cln::rational(x), &root)) return root;  // rational(x) is x itself here
    }
    if (cln::zerop(x)) return 0;
    return cln::sqrt(cln::cl_float(x, format));
  }
  static cln::cl_R abs(const cln::cl_R& x) { return cln::abs(x); }
};
cln::float_format_t cln_math::format = cln::float_format(40);

cln::cl_R to_real(const exact& e) {
  cln::cl_R sum = 0;
  for (const auto& [r, c] : e.terms()) {
    cln::cl_R basis = 1;
    if (r.radicand != 1) basis = cln::sqrt(cln::cl_float(cln::cl_I(r.radicand), cln_math::format));
    if (r.nested) basis = basis * cln::sqrt(2 + cln::sqrt(cln::cl_float(cln::cl_I(2), cln_math::format)));
    sum = sum + c * basis;
  }
  return sum;
}

}  // namespace

struct lattice_cache::impl {
  convention conv;
  mutable std::map<std::array<int, 3>, lattice_entry> doubles;  // node-based: references stay valid
  mutable std::map<std::array<int, 3>, exact_entry> exacts;     // only under cln_mutex()
  // The nearest double of each exact value met, by its canonical string: the lattice's entries
  // take few distinct values (sums of products of cos and sin of multiples of 15 degrees), and
  // rounding one in CLN costs far more than the rest of an entry.
  mutable std::unordered_map<std::string, double> nearest;
  double nearest_double(const exact& x, const std::string& text) const {
    const auto found = nearest.find(text);
    if (found != nearest.end()) return found->second;
    const double value = cln::double_approx(to_real(x));
    nearest.emplace(text, value);
    return value;
  }
};

struct precise_access {
  static const exact_entry& exact_of(const lattice_cache& cache, const std::array<int, 3>& degrees) {
    return cache.impl_->exacts.at({wrap360(degrees[0]), wrap360(degrees[1]), wrap360(degrees[2])});
  }
};

lattice_cache::lattice_cache(const convention& conv) : impl_(std::make_unique<impl>()) { impl_->conv = conv; }
lattice_cache::~lattice_cache() {
  const std::lock_guard<std::mutex> lock(cln_mutex());
  impl_.reset();
}

const lattice_entry& lattice_cache::get(const std::array<int, 3>& degrees) const {
  const std::array<int, 3> key{wrap360(degrees[0]), wrap360(degrees[1]), wrap360(degrees[2])};
  const std::lock_guard<std::mutex> lock(cln_mutex());
  const auto found = impl_->doubles.find(key);
  if (found != impl_->doubles.end()) return found->second;
  const convention& conv = impl_->conv;
  cln_math::format = cln::float_format(40);
  std::array<exact_matrix, 3> e;
  for (std::size_t i = 0; i < 3; ++i) e[i] = elementary_exact(conv.sequence[i], key[i]);
  exact_matrix m = compose(conv.kind, e[0], e[1], e[2], [](const exact_matrix& a, const exact_matrix& b) { return a * b; });
  if (conv.passive) m = transpose(m);
  const quaternion q = from_euler(conv, key);
  lattice_entry entry;
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t c = 0; c < 3; ++c) {
      entry.m_exact[3 * r + c] = m[r][c].to_string();
      entry.m[3 * r + c] = impl_->nearest_double(m[r][c], entry.m_exact[3 * r + c]);
    }
  const std::array<const exact*, 4> qs{&q.w, &q.x, &q.y, &q.z};
  for (std::size_t i = 0; i < 4; ++i) {
    entry.q_exact[i] = qs[i]->to_string();
    entry.q[i] = impl_->nearest_double(*qs[i], entry.q_exact[i]);
    entry.q_negated[i] = (-*qs[i]).to_string();
  }
  impl_->exacts.emplace(key, exact_entry{m, q});
  return impl_->doubles.emplace(key, std::move(entry)).first->second;
}


void correctly_rounded_reference(const convention& conv, bool degrees, const std::array<double, 3>& angles, mat3& m,
                                 quat& q) {
  const std::lock_guard<std::mutex> lock(cln_mutex());
  cln_math::format = cln::float_format(40);
  const fast_convention fc = make_fast_convention(conv);
  std::array<cln::cl_R, 3> radians;
  for (std::size_t i = 0; i < 3; ++i) radians[i] = cln_math::radians(angles[i], degrees);
  const auto pm = generic_matrix_from_angles<cln::cl_R, cln_math>(fc.axes, fc.intrinsic, fc.passive, radians);
  const auto pq = generic_quaternion_from_angles<cln::cl_R, cln_math>(fc.axes, fc.intrinsic, fc.passive, radians);
  for (std::size_t i = 0; i < 9; ++i) m[i] = cln::double_approx(pm[i]);
  for (std::size_t i = 0; i < 4; ++i) q[i] = cln::double_approx(pq[i]);
}

void precise_checks(const row& r, const schema& s, const check_options& options, const lattice_cache& cache,
                    const std::array<int, 3>* lattice, detail::check_list<double>& values, std::array<bool, 56>& pass) {
  const std::lock_guard<std::mutex> lock(cln_mutex());
  const fast_convention fc = make_fast_convention(options.conv);
  const cln::cl_R tolerance = cln_math::from_double(options.tolerance);
  for (int digits = 40;; digits *= 2) {
    cln_math::format = cln::float_format(digits);
    const bool last = digits >= 640;
    detail::angle_reference<cln::cl_R> ref;
    if (s.has_angles) {
      if (lattice != nullptr) {
        const exact_entry& e = precise_access::exact_of(cache, *lattice);
        for (std::size_t i = 0; i < 9; ++i) ref.m[i] = to_real(e.m[i / 3][i % 3]);
        ref.q = {to_real(e.q.w), to_real(e.q.x), to_real(e.q.y), to_real(e.q.z)};
      } else {
        std::array<cln::cl_R, 3> radians;
        for (std::size_t i = 0; i < 3; ++i) radians[i] = cln_math::radians(r.v[i], options.degrees);
        ref.m = generic_matrix_from_angles<cln::cl_R, cln_math>(fc.axes, fc.intrinsic, fc.passive, radians);
        ref.q = generic_quaternion_from_angles<cln::cl_R, cln_math>(fc.axes, fc.intrinsic, fc.passive, radians);
      }
    }
    detail::check_list<cln::cl_R> precise;
    detail::set_allowed<cln::cl_R, cln_math>(precise, tolerance);
    detail::compute_checks<cln::cl_R, cln_math>(r, s, options.degrees, s.has_angles ? &ref : nullptr, precise);
    // Floats carry about `digits` digits; a margin of 10^(8 - digits) is far above their error.
    const cln::cl_R margin = cln::expt(cln::cl_RA(10), 8 - digits);
    bool decided = true;
    values.size = precise.size;
    for (int i = 0; i < precise.size; ++i) {
      const auto& p = precise.items[static_cast<std::size_t>(i)];
      const cln::cl_R gap = p.error - p.allowed;
      if (!is_rational(gap) && cln::abs(gap) <= margin && !last) decided = false;
      pass[static_cast<std::size_t>(i)] = !cln::plusp(gap);
      values.items[static_cast<std::size_t>(i)] =
          detail::check_value<double>{p.kind, p.item, cln::double_approx(p.expected), cln::double_approx(p.found),
                                      cln::double_approx(p.error), cln::double_approx(p.allowed), 0};
    }
    if (decided) return;
  }
}

}  // namespace rotproof::validate
