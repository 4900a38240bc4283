/// @file
/// exact's sign, decided exactly, and its value in double precision.
#include "rotproof/exact.hpp"

#include "rotproof/exact_terms.hpp"

#include <cln/float.h>
#include <cln/integer.h>
#include <cln/rational.h>
#include <cln/real.h>

#include <cmath>

namespace rotproof {

using exact_terms::basis_value;

double exact::to_double() const {
  double value = 0.0;
  if (const fast_form* f = fast()) {
    for (std::size_t k = 0; k < 8; ++k)
      if (f->num[k] != 0) value += static_cast<double>(f->num[k]) * basis_value(exact_terms::radical_of(k));
    return value / static_cast<double>(f->den);
  }
  for (const auto& [r, c] : general()) value += cln::double_approx(c) * basis_value(r);
  return value;
}

int exact::sign() const {
  if (is_zero()) return 0;
  if (const fast_form* f = fast()) {
    int non_zero = 0;
    double sum = 0.0;
    double magnitude = 0.0;
    for (std::size_t k = 0; k < 8; ++k) {
      if (f->num[k] == 0) continue;
      ++non_zero;
      const double term = static_cast<double>(f->num[k]) * basis_value(exact_terms::radical_of(k));
      sum += term;
      magnitude += std::fabs(term);
    }
    if (non_zero == 1) return sum < 0 ? -1 : 1;
    if (std::fabs(sum) > 1e-12 * magnitude) return sum < 0 ? -1 : 1;  // as for the general form below
  }
  const exact_terms::term_map terms = this->terms();
  if (terms.size() == 1) return cln::minusp(terms.begin()->second) ? -1 : 1;
  // Doubles first: each term is off by a few units in the last place, so a sum larger than
  // 1e-12 of the terms' total size has its true sign. Only a near-cancellation needs more.
  double sum = 0.0;
  double magnitude = 0.0;
  for (const auto& [r, c] : terms) {
    const double term = cln::double_approx(c) * basis_value(r);
    sum += term;
    magnitude += std::fabs(term);
  }
  if (std::fabs(sum) > 1e-12 * magnitude) return sum < 0 ? -1 : 1;
  // The value is non-zero, so evaluating at growing precision must eventually separate it
  // from zero by more than the evaluation error.
  for (unsigned long digits = 40;; digits *= 2) {
    const cln::float_format_t format = cln::float_format(digits);
    cln::cl_F total = cln::cl_float(cln::cl_I(0), format);
    cln::cl_F size = total;
    const cln::cl_F t = cln::sqrt(cln::cl_float(cln::cl_I(2), format) + cln::sqrt(cln::cl_float(cln::cl_I(2), format)));
    for (const auto& [r, c] : terms) {
      cln::cl_F root = cln::sqrt(cln::cl_float(cln::cl_I(static_cast<long>(r.radicand)), format));
      if (r.nested) root = root * t;
      const cln::cl_F term = cln::cl_float(c, format) * root;
      total = total + term;
      size = size + cln::abs(term);
    }
    const cln::cl_F bound = size * cln::cl_float(cln::expt(cln::cl_RA(10), -static_cast<long>(digits) + 5), format);
    if (cln::abs(total) > bound) return cln::minusp(total) ? -1 : 1;
  }
}

}  // namespace rotproof
