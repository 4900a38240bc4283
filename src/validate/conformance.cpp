/// @file
/// The conformance drivers: rotproof's vectors through the user's function, its results as
/// arrays through validate_arrays.
#include "validate/conformance.hpp"

#include "validate/fast_rotation.hpp"

#include <fmt/format.h>

namespace rotproof::validate {
namespace {

// The rows the drivers feed: the vectors, their angles as the function takes them, their labels.
struct driven_rows {
  std::vector<test_vector> vectors;
  std::vector<double> angles;  // n x 3, degrees or radians as the options say
  std::vector<std::string> families;
};

driven_rows make_rows(const conformance_options& options) {
  vectors_request request;
  request.conv = options.check.conv;
  request.step = options.step;
  request.random = options.random;
  request.seed = options.seed;
  request.stress = options.stress;
  driven_rows rows;
  rows.vectors = vector_set(request);
  rows.angles.reserve(3 * rows.vectors.size());
  rows.families.reserve(rows.vectors.size());
  for (const test_vector& v : rows.vectors) {
    for (double a : v.angles) rows.angles.push_back(options.check.degrees ? a : a * degrees_to_radians);
    rows.families.push_back(v.family);
  }
  return rows;
}

std::array<double, 3> angles_of(const driven_rows& rows, std::size_t i) {
  return {rows.angles[3 * i], rows.angles[3 * i + 1], rows.angles[3 * i + 2]};
}

// The vector's matrix, row-major, in the layout asked for.
std::array<double, 9> laid_out(const std::array<double, 9>& m, matrix_layout layout) {
  if (layout == matrix_layout::row_major) return m;
  std::array<double, 9> t{};
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t c = 0; c < 3; ++c) t[3 * c + r] = m[3 * r + c];
  return t;
}

// fn(angles) for every row, its `width` values one row after another.
template <std::size_t width>
std::vector<double> results_of(const std::function<std::array<double, width>(const std::array<double, 3>&)>& fn,
                               const driven_rows& rows) {
  std::vector<double> out;
  out.reserve(width * rows.vectors.size());
  for (std::size_t i = 0; i < rows.vectors.size(); ++i)
    for (double x : fn(angles_of(rows, i))) out.push_back(x);
  return out;
}

// own_angles: the angles are the vectors' own (angles -> matrix or quaternion), not the function's.
conformance_report finish(driven_rows&& rows, rotation_arrays& arrays, const conformance_options& options, bool own_angles) {
  arrays.rows = static_cast<long>(rows.vectors.size());
  arrays.families = rows.families.data();
  conformance_report report;
  report.options = options.check;
  if (own_angles) report.options.angle_notes = false;
  report.result = validate_arrays(arrays, report.options, options.threads);
  report.vectors = std::move(rows.vectors);
  return report;
}

}  // namespace

std::string conformance_report::text(long show_rows) const {
  return verdict_text(result, options, show_rows, [this](long n) {
    const test_vector& v = vectors[static_cast<std::size_t>(n)];
    return fmt::format("{}: {:.17g}, {:.17g}, {:.17g} degrees", v.family, v.angles[0], v.angles[1], v.angles[2]);
  });
}

conformance_report check_angles_to_matrix(const angles_to_matrix_fn& fn, const conformance_options& options,
                                          matrix_layout layout) {
  driven_rows rows = make_rows(options);
  const std::vector<double> matrices = results_of<9>(fn, rows);
  rotation_arrays arrays;
  arrays.angles = rows.angles.data();
  arrays.matrices = matrices.data();
  arrays.layout = layout;
  return finish(std::move(rows), arrays, options, true);
}

conformance_report check_angles_to_quaternion(const angles_to_quaternion_fn& fn, const conformance_options& options,
                                              quaternion_layout order) {
  driven_rows rows = make_rows(options);
  const std::vector<double> quaternions = results_of<4>(fn, rows);
  rotation_arrays arrays;
  arrays.angles = rows.angles.data();
  arrays.quaternions = quaternions.data();
  arrays.quaternion_order = order;
  return finish(std::move(rows), arrays, options, true);
}

conformance_report check_matrix_to_angles(const matrix_to_angles_fn& fn, const conformance_options& options,
                                          matrix_layout layout) {
  driven_rows rows = make_rows(options);
  std::vector<double> matrices, decoded;
  matrices.reserve(9 * rows.vectors.size());
  decoded.reserve(3 * rows.vectors.size());
  for (const test_vector& v : rows.vectors) {
    const std::array<double, 9> m = laid_out(v.matrix, layout);
    matrices.insert(matrices.end(), m.begin(), m.end());
    for (double a : fn(m)) decoded.push_back(a);
  }
  rows.angles = std::move(decoded);  // the decoder's angles are the row's angles from here on
  rotation_arrays arrays;
  arrays.angles = rows.angles.data();
  arrays.matrices = matrices.data();
  arrays.layout = layout;
  return finish(std::move(rows), arrays, options, false);
}

}  // namespace rotproof::validate
