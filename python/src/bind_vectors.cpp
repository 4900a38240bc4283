/// @file
/// vectors(): the rows of `rotproof vectors` as numpy arrays, with the exact strings of grid rows.
#include "vector_arrays.hpp"

#include "bindings.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <stdexcept>

namespace py = pybind11;

namespace rotproof::python {

validate::vectors_request vectors_request_of(const convention& conv, int step, long random, unsigned long long seed,
                                             bool stress) {
  // The CLI's --step choices: the grids whose exact values rotproof supports.
  if (step < 15 || step > 360 || step % 15 != 0 || 360 % step != 0)
    throw std::invalid_argument("step: expected one of 15, 30, 45, 60, 90, 120, 180, 360, got " + std::to_string(step));
  if (random < 0) throw std::invalid_argument("random: expected a count >= 0, got " + std::to_string(random));
  validate::vectors_request request;
  request.conv = conv;
  request.step = step;
  request.random = random;
  request.seed = seed;
  request.stress = stress;
  return request;
}

py::dict vectors_dict(const std::vector<validate::test_vector>& vectors) {
  const auto n = static_cast<py::ssize_t>(vectors.size());
  py::array_t<double> angles({n, py::ssize_t{3}});
  py::array_t<double> matrix({n, py::ssize_t{3}, py::ssize_t{3}});
  py::array_t<double> quaternion({n, py::ssize_t{4}});
  py::array_t<double> axis_angle({n, py::ssize_t{4}});
  py::array_t<bool> exact(n);
  double* a = angles.mutable_data();
  double* m = matrix.mutable_data();
  double* q = quaternion.mutable_data();
  double* x = axis_angle.mutable_data();
  bool* e = exact.mutable_data();
  py::list family, matrix_exact, quaternion_exact;
  for (py::ssize_t i = 0; i < n; ++i) {
    const validate::test_vector& v = vectors[static_cast<std::size_t>(i)];
    for (std::size_t k = 0; k < 3; ++k) a[3 * i + static_cast<py::ssize_t>(k)] = v.angles[k];
    for (std::size_t k = 0; k < 9; ++k) m[9 * i + static_cast<py::ssize_t>(k)] = v.matrix[k];
    for (std::size_t k = 0; k < 4; ++k) {
      q[4 * i + static_cast<py::ssize_t>(k)] = v.quaternion[k];
      x[4 * i + static_cast<py::ssize_t>(k)] = v.axis_angle[k];
    }
    e[i] = v.exact;
    family.append(v.family);
    if (v.exact) {
      py::list rows;
      for (std::size_t r = 0; r < 3; ++r)
        rows.append(py::make_tuple(v.matrix_exact[3 * r], v.matrix_exact[3 * r + 1], v.matrix_exact[3 * r + 2]));
      matrix_exact.append(py::tuple(rows));
      quaternion_exact.append(
          py::make_tuple(v.quaternion_exact[0], v.quaternion_exact[1], v.quaternion_exact[2], v.quaternion_exact[3]));
    } else {
      matrix_exact.append(py::none());
      quaternion_exact.append(py::none());
    }
  }
  py::dict d;
  d["angles"] = angles;
  d["matrix"] = matrix;
  d["quaternion"] = quaternion;
  d["axis_angle"] = axis_angle;
  d["family"] = family;
  d["exact"] = exact;
  d["matrix_exact"] = matrix_exact;
  d["quaternion_exact"] = quaternion_exact;
  return d;
}

void bind_vectors(py::module_& m) {
  m.def(
      "vectors",
      [](const std::string& convention, bool passive, int step, long random, unsigned long long seed, bool stress) {
        // With the GIL held: the grid's exact values may use GiNaC, which is not thread-safe,
        // and the GIL keeps two Python threads from running it at once.
        return vectors_dict(validate::vector_set(vectors_request_of(find_convention(convention, passive), step, random, seed, stress)));
      },
      py::arg("convention"), py::arg("passive"), py::arg("step"), py::arg("random"), py::arg("seed"), py::arg("stress"),
      "vector_set: see rotproof.vectors");
}

}  // namespace rotproof::python
