/// @file
/// Theorem singularities: the angle map loses rank exactly where cos(middle) = 0 (Tait-Bryan)
/// or sin(middle) = 0 (proper Euler); on the grid of n = 360/step values per angle that is
/// 2 n^2 combinations reaching 2 n orientations.
#include "proof_support.hpp"

#include "rotproof/grid.hpp"
#include "rotproof/jacobian.hpp"
#include "rotproof/polynomial_matrix.hpp"

namespace rotproof {

certificate prove_singularities(const symbolic_input& in) {
  const convention& conv = in.conv;
  const std::string& middle = conv.angle_names[1];
  const bool proper = conv.is_proper_euler();
  const std::string trig = proper ? "sin" : "cos";
  const std::string poles = proper ? "0 or 180" : "+-90";
  const int n = 360 / in.step;
  // Singular middle angles that lie on the grid: each gives n^2 combinations and n orientations
  // (only the surviving combination of the outer angles matters there).
  int grid_poles = 0;
  for (const int pole : proper ? std::array<int, 2>{0, 180} : std::array<int, 2>{90, 270})
    if (pole % in.step == 0) ++grid_poles;
  const std::size_t expected_points = static_cast<std::size_t>(grid_poles * n * n);
  const std::size_t expected_classes = static_cast<std::size_t>(grid_poles * n);

  certificate c;
  c.name = "singularities";
  c.statement = "the Jacobian J of (" + conv.angle_names[0] + ", " + middle + ", " + conv.angle_names[2] +
                ") -> R (R as a vector of 9 entries) has det(J^T J) = 8 " + trig + "^2(" + middle +
                "), so the map loses rank exactly where " + trig + "(" + middle + ") = 0, i.e. " + middle + " = " +
                poles + "; of the " + std::to_string(n * n * n) + " grid combinations (step " +
                std::to_string(in.step) + ") " + std::to_string(expected_points) + " are singular and they reach " +
                std::to_string(expected_classes) + " distinct orientations";
  c.method = "differentiate R symbolically (dc/dt = -s, ds/dt = c), form the 3x3 Gram matrix J^T J "
             "(rank J < 3 exactly when det(J^T J) = 0), reduce its determinant modulo c^2 + s^2 = 1, "
             "then evaluate it exactly at every grid point and count";

  c.steps.push_back({"J^T J, normal form", canonical_string(jacobian_gram(in.rotation, in.sym), in.sym)});
  const GiNaC::ex gram_det = jacobian_gram_determinant(in.rotation, in.sym);
  c.steps.push_back({"det(J^T J), normal form", canonical_string(gram_det, in.sym)});
  const GiNaC::ex& t = proper ? in.sym.sin[1] : in.sym.cos[1];
  const GiNaC::matrix residual{{gram_det - reduce_trig(8 * GiNaC::pow(t, 2), in.sym)}};
  if (!vanishes_identically(residual, in.sym)) {
    refute_identity(c, residual, in, "det(J^T J) - 8 " + trig + "^2(" + middle + ")");
    return c;
  }

  // On the grid, singular exactly where the determinant is 0 at the exact angles; the
  // matrices are the grid's (the same substitution, made once for every theorem of the run).
  vanishing_test det_vanishes(exact_polynomial(gram_det, in.sym));
  const std::shared_ptr<const std::vector<grid_point>> grid = shared_grid(in.rotation, in.sym, in.step);
  std::vector<grid_point> singular_points;
  for (const grid_point& p : *grid)
    if (det_vanishes(p.degrees)) singular_points.push_back(p);
  const std::vector<matrix_class> classes = distinct_matrices(singular_points);
  c.steps.push_back({"grid combinations with " + trig + "(" + middle + ") = 0", std::to_string(singular_points.size())});
  std::string where;
  if (classes.size() <= 8)
    for (const auto& cls : classes) where += (where.empty() ? ": " : "; ") + to_string(*cls.matrix);
  c.steps.push_back({"distinct orientations they reach", std::to_string(classes.size()) + where});
  if (singular_points.size() == expected_points && classes.size() == expected_classes) {
    c.outcome = verdict::proven;
  } else {
    c.outcome = verdict::refuted;
    c.counterexample = std::to_string(singular_points.size()) + " singular combinations reaching " +
                       std::to_string(classes.size()) + " orientations, not " + std::to_string(expected_points) +
                       " reaching " + std::to_string(expected_classes);
  }
  return c;
}

}  // namespace rotproof
