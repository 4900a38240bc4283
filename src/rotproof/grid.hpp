/// @file
/// The grid of exact angle triples and the exact matrices a symbolic rotation takes there.
#pragma once

#include "rotproof/exact_matrix.hpp"
#include "rotproof/symbolic.hpp"

#include <array>
#include <memory>
#include <vector>

namespace rotproof {

struct grid_point {
  std::array<int, 3> degrees;  ///< each in [0, 360)
  exact_matrix matrix;
};

/// Throws std::invalid_argument unless step is a positive multiple of 15 dividing 360.
void require_grid_step(int step);

/// Every triple of multiples of step in [0, 360), in lexicographic order.
/// Precondition: step is a positive multiple of 15 dividing 360 (else std::invalid_argument).
std::vector<std::array<int, 3>> grid_triples(int step);

/// The matrix m evaluated exactly at every grid triple.
std::vector<grid_point> evaluate_grid(const GiNaC::matrix& m, const angle_symbols& sym, int step);

/// evaluate_grid, keeping the last two grids asked for: the table and the grid theorem of one
/// run ask for the same one (13,824 matrices at step 15), with the quarter-turn grid asked for
/// in between. Any other matrix, step or symbols (a refutation test's wrong matrix) is
/// evaluated afresh. Main thread only, like all GiNaC work
/// here: GiNaC's reference counts are not thread-safe (the lock guards the slot, nothing more).
std::shared_ptr<const std::vector<grid_point>> shared_grid(const GiNaC::matrix& m, const angle_symbols& sym, int step);

/// Distinct matrices among the points, each with the triples that reach it (sorted), in order
/// of first appearance. A class points at its first point's matrix rather than copying it
/// (6,384 matrices at step 15, copied on one thread): the points must outlive the classes, so
/// a temporary vector of points is refused.
struct matrix_class {
  const exact_matrix* matrix;
  std::vector<std::array<int, 3>> triples;
};
std::vector<matrix_class> distinct_matrices(const std::vector<grid_point>& points);
std::vector<matrix_class> distinct_matrices(const std::vector<grid_point>&& points) = delete;

}  // namespace rotproof
