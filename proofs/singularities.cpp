/// @file
/// Theorem singularities: the angle map loses rank exactly where cos(attitude) = 0; on the
/// 64-point grid that is 32 combinations reaching 8 orientations.
#include "proof_support.hpp"

#include "rotproof/grid.hpp"

#include <set>

namespace rotproof {

certificate prove_singularities(const proof_input& in) {
  const convention& conv = in.conv;
  const GiNaC::ex& c_mid = in.sym.cos[1];
  certificate c;
  c.name = "singularities";
  c.statement = "the Jacobian J of (" + conv.angle_names[0] + ", " + conv.angle_names[1] + ", " +
                conv.angle_names[2] + ") -> R (R as a vector of 9 entries) has det(J^T J) = 8 cos^2(" +
                conv.angle_names[1] + "), so the map loses rank exactly where cos(" + conv.angle_names[1] +
                ") = 0, i.e. " + conv.angle_names[1] +
                " = +-90; of the 64 grid combinations 32 are singular and they reach 8 distinct orientations";
  c.method = "differentiate R symbolically (dc/dt = -s, ds/dt = c), form the 3x3 Gram matrix J^T J "
             "(rank J < 3 exactly when det(J^T J) = 0), reduce its determinant modulo c^2 + s^2 = 1, "
             "then count on the exact grid";

  // Gram matrix of the three partial derivatives, each taken as a 9-vector.
  std::array<GiNaC::matrix, 3> partial;
  for (int k = 0; k < 3; ++k) {
    partial[k] = GiNaC::matrix(3, 3);
    for (unsigned i = 0; i < 3; ++i)
      for (unsigned j = 0; j < 3; ++j) partial[k](i, j) = diff_angle(in.rotation(i, j), in.sym, k);
  }
  GiNaC::matrix gram(3, 3);
  for (unsigned p = 0; p < 3; ++p) {
    for (unsigned q = 0; q < 3; ++q) {
      GiNaC::ex sum = 0;
      for (unsigned i = 0; i < 3; ++i)
        for (unsigned j = 0; j < 3; ++j) sum += partial[p](i, j) * partial[q](i, j);
      gram(p, q) = reduce_trig(sum, in.sym);
    }
  }
  c.steps.push_back({"J^T J, normal form", canonical_string(gram, in.sym)});
  const GiNaC::ex gram_det = reduce_trig(gram.determinant(), in.sym);
  c.steps.push_back({"det(J^T J), normal form", canonical_string(gram_det, in.sym)});
  const GiNaC::ex expected = reduce_trig(8 * GiNaC::pow(c_mid, 2), in.sym);
  const GiNaC::matrix residual{{gram_det - expected}};
  if (!vanishes_identically(residual, in.sym)) {
    refute_identity(c, residual, in, "det(J^T J) - 8 cos^2(" + conv.angle_names[1] + ")");
    return c;
  }

  // On the grid: singular where cos(attitude) = 0; count combinations and orientations.
  std::vector<grid_point> singular_points;
  for (const grid_point& p : evaluate_grid(in.rotation, in.sym, 90))
    if (cos_degrees(p.degrees[1]).is_zero()) singular_points.push_back(p);
  const std::vector<matrix_class> classes = distinct_matrices(singular_points);
  std::string where;
  for (const auto& cls : classes) where += (where.empty() ? "" : "; ") + to_string(cls.matrix);
  c.steps.push_back({"grid combinations with cos(" + conv.angle_names[1] + ") = 0",
                     std::to_string(singular_points.size())});
  c.steps.push_back({"distinct orientations they reach", std::to_string(classes.size()) + ": " + where});
  if (singular_points.size() == 32 && classes.size() == 8) {
    c.outcome = verdict::proven;
  } else {
    c.outcome = verdict::refuted;
    c.counterexample = std::to_string(singular_points.size()) + " singular combinations reaching " +
                       std::to_string(classes.size()) + " orientations, not 32 reaching 8";
  }
  return c;
}

}  // namespace rotproof
