/// @file
/// Symbolic Jacobian Gram matrix of an Euler parametrisation.
#include "rotproof/jacobian.hpp"

#include <algorithm>
#include <array>
#include <map>
#include <mutex>
#include <vector>

namespace rotproof {
namespace {

GiNaC::matrix derive_gram(const GiNaC::matrix& r, const angle_symbols& sym) {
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

struct derived_jacobian {
  GiNaC::matrix gram;
  GiNaC::ex determinant;
};

// The derivation is the costliest GiNaC work of a run, and both the
// table (to mark singular cells) and the singularities theorem need it for the same matrix:
// keep it per matrix and symbols. Any other matrix (a refutation test's wrong one) has another
// key and is derived afresh. Keys compare structurally (symbols are unique per name). At most
// `kept` entries, so a long-lived user of the library does not grow it without bound. GiNaC's
// reference counts are not thread-safe, so this is for the main thread only, like all GiNaC
// work here (the mutex guards the map, not the expressions).
struct expression_list_less {
  bool operator()(const std::vector<GiNaC::ex>& a, const std::vector<GiNaC::ex>& b) const {
    return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end(), GiNaC::ex_is_less());
  }
};

derived_jacobian derived(const GiNaC::matrix& r, const angle_symbols& sym) {
  constexpr std::size_t kept = 64;
  static std::mutex guard;
  static std::map<std::vector<GiNaC::ex>, derived_jacobian, expression_list_less> seen;
  std::vector<GiNaC::ex> key = expression_key(r, sym);
  const std::lock_guard<std::mutex> lock(guard);
  auto it = seen.find(key);
  if (it == seen.end()) {
    GiNaC::matrix gram = derive_gram(r, sym);
    GiNaC::ex det = reduce_trig(gram.determinant(), sym);
    if (seen.size() >= kept) seen.clear();
    it = seen.emplace(std::move(key), derived_jacobian{std::move(gram), std::move(det)}).first;
  }
  return it->second;
}

}  // namespace

GiNaC::matrix jacobian_gram(const GiNaC::matrix& r, const angle_symbols& sym) { return derived(r, sym).gram; }

GiNaC::ex jacobian_gram_determinant(const GiNaC::matrix& r, const angle_symbols& sym) {
  return derived(r, sym).determinant;
}

}  // namespace rotproof
