// Wrong inputs for the refutation tests: each is a plausible bug in someone's rotation code.
#pragma once

#include "theorem.hpp"

namespace rotproof::test {

inline GiNaC::matrix flip_sign(GiNaC::matrix m, unsigned i, unsigned j) {
  m(i, j) = -m(i, j);
  return m;
}

inline GiNaC::matrix swap_entries(GiNaC::matrix m, unsigned i, unsigned j, unsigned k, unsigned l) {
  const GiNaC::ex t = m(i, j);
  m(i, j) = m(k, l);
  m(k, l) = t;
  return m;
}

inline proof_input with_rotation(const proof_input& good, const GiNaC::matrix& wrong) {
  proof_input in = good;
  in.rotation = wrong;
  return in;
}

}  // namespace rotproof::test
