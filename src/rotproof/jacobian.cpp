/// @file
/// Symbolic Jacobian Gram matrix of an Euler parametrisation.
#include "rotproof/jacobian.hpp"

#include <array>

namespace rotproof {

GiNaC::matrix jacobian_gram(const GiNaC::matrix& r, const angle_symbols& sym) {
  std::array<GiNaC::matrix, 3> partial;
  for (int k = 0; k < 3; ++k) {
    partial[k] = GiNaC::matrix(3, 3);
    for (unsigned i = 0; i < 3; ++i)
      for (unsigned j = 0; j < 3; ++j) partial[k](i, j) = diff_angle(r(i, j), sym, k);
  }
  // (J^T J)_pq is the dot product of the partial derivatives p and q as 9-vectors.
  GiNaC::matrix gram(3, 3);
  for (unsigned p = 0; p < 3; ++p) {
    for (unsigned q = 0; q < 3; ++q) {
      GiNaC::ex sum = 0;
      for (unsigned i = 0; i < 3; ++i)
        for (unsigned j = 0; j < 3; ++j) sum += partial[p](i, j) * partial[q](i, j);
      gram(p, q) = reduce_trig(sum, sym);
    }
  }
  return gram;
}

GiNaC::ex jacobian_gram_determinant(const GiNaC::matrix& r, const angle_symbols& sym) {
  return reduce_trig(jacobian_gram(r, sym).determinant(), sym);
}

}  // namespace rotproof
