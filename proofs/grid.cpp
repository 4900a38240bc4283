/// @file
/// Theorem grid: each of the 64 quarter-turn combinations gives an exact integer matrix that is
/// orthogonal with determinant 1.
#include "proof_support.hpp"

#include "rotproof/grid.hpp"
#include "rotproof/parallel.hpp"

namespace rotproof {
namespace {

// Why the matrix at this point fails, or "" when it passes.
std::string grid_failure(const exact_matrix& m, bool integer) {
  for (int i = 0; i < 3 && integer; ++i) {
    for (int j = 0; j < 3; ++j) {
      const exact& e = m[i][j];
      if (!e.is_rational() || cln::denominator(e.rational_value()) != 1) {
        return "entry (" + std::to_string(i) + ", " + std::to_string(j) + ") = " + e.to_string() +
               " is not an integer";
      }
    }
  }
  // Every 15-degree grid matrix is decided on machine words; exact arithmetic decides any other
  // and spells out every failure.
  if (rotation_on_words(m) == true) return "";
  // R^T R is symmetric whatever R is, so its upper triangle decides R^T R = I; the full
  // product is formed only to report a failure.
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = i; j < 3; ++j) {
      const exact dot = m[0][i] * m[0][j] + m[1][i] * m[1][j] + m[2][i] * m[2][j];
      if (dot != exact(i == j ? 1 : 0)) return "R^T R = " + to_string(transpose(m) * m) + ", not I";
    }
  }
  const exact det = determinant(m);
  if (det != exact(1)) return "det R = " + det.to_string() + ", not 1";
  return "";
}

}  // namespace

certificate prove_grid(const proof_input& in) {
  const int step = in.step;
  const int n = 360 / step;
  const bool integer = step == 90;  // only quarter turns give integer entries
  certificate c;
  c.name = "grid";
  c.statement = "each of the " + std::to_string(n * n * n) + " combinations of " + in.conv.angle_names[0] + ", " +
                in.conv.angle_names[1] + ", " + in.conv.angle_names[2] + " in multiples of " + std::to_string(step) +
                " degrees gives an exact " + (integer ? "integer " : "") + "matrix R with R^T R = I and det R = 1";
  c.method = "substitute the exact cosines and sines into the symbolic matrix and check each "
             "distinct matrix in exact arithmetic (combinations whose matrices are equal, found by exact "
             "comparison, share one check)";
  c.outcome = verdict::proven;
  // About half the points of a fine grid repeat a matrix (each orientation off the singular set
  // is reached twice): each distinct matrix is checked and printed once.
  const std::shared_ptr<const grid_classes> grouped = shared_classes(in.rotation, in.sym, step);
  const std::vector<grid_point>& points = grouped->points();
  const std::vector<matrix_class>& classes = grouped->classes();
  std::vector<std::string> class_failures(classes.size());
  parallel_for(classes.size(), 128, [&](std::size_t k) { class_failures[k] = grid_failure(*classes[k].matrix, integer); });
  const std::vector<std::string>& printed = grouped->printed();
  check_each(
      c, points.size(), 256, [&](std::size_t i) { return class_failures[grouped->class_of(i)]; },
      [&](std::size_t i, const std::string& failure) {
        const std::string& matrix = printed[grouped->class_of(i)];
        std::string result;
        result.reserve(matrix.size() + 24);
        result += matrix;
        result += ": ";
        result += failure.empty() ? "orthogonal, det 1" : failure;
        return proof_step{describe_angles(in.conv, points[i].degrees), std::move(result)};
      },
      [&](std::size_t i, const std::string& failure) {
        return describe_angles(in.conv, points[i].degrees) + ": R = " + printed[grouped->class_of(i)] + ", " + failure;
      });
  return c;
}

}  // namespace rotproof
