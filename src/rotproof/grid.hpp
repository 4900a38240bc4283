/// @file
/// The grid of exact angle triples and the exact matrices a symbolic rotation takes there.
#pragma once

#include "rotproof/exact_matrix.hpp"
#include "rotproof/symbolic.hpp"

#include <array>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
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

/// A shared grid's distinct matrices, with what the theorems of one run read of them more than
/// once. The table and the grid and encodings theorems of a step-15 prove all work per distinct
/// matrix (6,384 of 13,824 points), so the grouping is made once and each matrix is printed
/// once, when first asked for.
class grid_classes {
 public:
  explicit grid_classes(std::shared_ptr<const std::vector<grid_point>> grid);
  const std::vector<grid_point>& points() const { return *grid_; }
  const std::vector<matrix_class>& classes() const { return classes_; }  ///< distinct_matrices(points())
  std::size_t class_of(std::size_t point) const { return class_of_[point]; }
  /// The index in points() of these angles (any degrees, taken modulo 360), or nullopt when
  /// they are off the grid.
  std::optional<std::size_t> index_of(const std::array<int, 3>& degrees) const;
  /// Each class' matrix as append_to prints it (computed over the cores on the first call).
  const std::vector<std::string>& printed() const;

 private:
  std::shared_ptr<const std::vector<grid_point>> grid_;  // keeps the points the classes point into
  std::vector<matrix_class> classes_;
  std::vector<std::uint32_t> class_of_;
  int step_ = 360;  // of the grid, degrees
  mutable std::once_flag printed_once_;
  mutable std::vector<std::string> printed_;
};

/// grid_classes of shared_grid(m, sym, step), kept as long as that grid is: made once per
/// grid and run. Main thread only, like shared_grid.
std::shared_ptr<const grid_classes> shared_classes(const GiNaC::matrix& m, const angle_symbols& sym, int step);

}  // namespace rotproof
