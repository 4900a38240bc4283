/// @file
/// Extraction of the Maxima re-check data from a proof input.
#include "maxima_input.hpp"

#include "rotproof/grid.hpp"

namespace rotproof {

maxima_input make_maxima_input(const proof_input& in, const std::vector<std::string>& theorems) {
  maxima_input out;
  out.conv = in.conv;
  out.step = in.step;
  out.table = in.table;
  out.quarter_turns = in.quarter_turns;
  out.theorems = theorems;

  // Rename the angle symbols to rp_c1 ... rp_s3, so that the closed form reads the same in
  // Maxima whatever a convention's letters are, and no name clashes with Maxima's own.
  angle_symbols numbered;
  GiNaC::exmap rename;
  for (int i = 0; i < 3; ++i) {
    numbered.cos[i] = GiNaC::realsymbol("rp_c" + std::to_string(i + 1));
    numbered.sin[i] = GiNaC::realsymbol("rp_s" + std::to_string(i + 1));
    rename[in.sym.cos[i]] = numbered.cos[i];
    rename[in.sym.sin[i]] = numbered.sin[i];
  }
  for (unsigned i = 0; i < 3; ++i)
    for (unsigned j = 0; j < 3; ++j) out.closed_form[i][j] = canonical_string(in.closed_form(i, j).subs(rename), numbered);

  for (const grid_point& p : evaluate_grid(in.rotation, in.sym, in.step)) out.grid.push_back({p.degrees, p.matrix});
  return out;
}

}  // namespace rotproof
