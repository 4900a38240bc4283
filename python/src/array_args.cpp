/// @file
/// Shapes, row counts and layouts of the arrays handed to validate and detect.
#include "array_args.hpp"

#include <pybind11/stl.h>

#include <stdexcept>

namespace py = pybind11;

namespace rotproof::python {

std::string shape_text(const py::array& a) {
  std::string out = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) out += (i ? ", " : "") + std::to_string(a.shape(i));
  return out + (a.ndim() == 1 ? ",)" : ")");
}

double_array as_double_array(const py::handle& value, const char* name) {
  // ensure() converts what numpy can convert and returns a null handle (error cleared) otherwise.
  double_array a = double_array::ensure(value);
  if (!a)
    throw std::invalid_argument(std::string(name) + ": cannot be read as an array of numbers (got " +
                                std::string(py::str(py::type::handle_of(value).attr("__name__"))) + ")");
  return a;
}

namespace {

// One representation: rows in it, or the error its shape deserves. width: the row's width
// (3 angles, 4 quaternion components); a single row of that width counts as one row.
long rows_of_vectors(const py::array& a, py::ssize_t width, const char* name) {
  if (a.ndim() == 1 && a.shape(0) == width) return 1;
  if (a.ndim() == 2 && a.shape(1) == width) return static_cast<long>(a.shape(0));
  throw std::invalid_argument(std::string(name) + ": expected an n x " + std::to_string(width) + " array (or one row of " +
                              std::to_string(width) + "), got shape " + shape_text(a));
}

// Matrices: n x 3 x 3 or n x 4 x 4, or a single 3 x 3 / 4 x 4. Sets size to 3 or 4.
long rows_of_matrices(const py::array& a, int& size) {
  const py::ssize_t nd = a.ndim();
  if ((nd == 2 || nd == 3) && a.shape(nd - 1) == a.shape(nd - 2) && (a.shape(nd - 1) == 3 || a.shape(nd - 1) == 4)) {
    size = static_cast<int>(a.shape(nd - 1));
    return nd == 2 ? 1 : static_cast<long>(a.shape(0));
  }
  throw std::invalid_argument("matrix: expected an n x 3 x 3 or n x 4 x 4 array (or one 3 x 3 or 4 x 4 matrix), got shape " +
                              shape_text(a));
}

void agree(long& rows, const char*& first, long n, const char* name) {
  if (first == nullptr) {
    rows = n;
    first = name;
  } else if (n != rows) {
    throw std::invalid_argument(std::string(name) + " has " + std::to_string(n) + " rows, " + first + " has " +
                                std::to_string(rows) + ": every array needs one row per rotation");
  }
}

}  // namespace

input_arrays read_arrays(const array_arguments& args) {
  input_arrays in;
  long rows = 0;
  const char* first = nullptr;
  auto take = [&](const py::object& value, std::optional<double_array>& slot, const char* name, py::ssize_t width) {
    if (value.is_none()) return static_cast<const double*>(nullptr);
    slot = as_double_array(value, name);
    if (width == 0) {
      agree(rows, first, rows_of_matrices(*slot, in.view.matrix_size), name);
    } else {
      agree(rows, first, rows_of_vectors(*slot, width, name), name);
    }
    const double* data = slot->data();
    in.pointers[name] = reinterpret_cast<std::uintptr_t>(data);
    return data;
  };
  in.view.angles = take(args.angles, in.angles, "angles", 3);
  in.view.matrices = take(args.matrix, in.matrices, "matrix", 0);
  in.view.quaternions = take(args.quaternion, in.quaternions, "quaternion", 4);
  in.view.axis_angles = take(args.axis_angle, in.axis_angles, "axis_angle", 4);
  if (first == nullptr)
    throw std::invalid_argument("no representation given: pass angles, matrix, quaternion or axis_angle");
  in.view.rows = rows;
  in.view.layout = args.column_major ? validate::matrix_layout::column_major : validate::matrix_layout::row_major;
  in.view.quaternion_order =
      args.scalar_first ? validate::quaternion_layout::scalar_first : validate::quaternion_layout::scalar_last;
  if (!args.family.is_none()) {
    if (py::isinstance<py::str>(args.family))
      throw std::invalid_argument("family: expected a sequence of strings, one per row, got a single string");
    try {
      in.families = args.family.cast<std::vector<std::string>>();
    } catch (const py::cast_error&) {
      throw std::invalid_argument("family: expected a sequence of strings, one per row");
    } catch (const py::error_already_set&) {  // len() or iteration failed inside the cast (a 0-d array)
      throw std::invalid_argument("family: expected a sequence of strings, one per row");
    }
    if (static_cast<long>(in.families.size()) != rows)
      throw std::invalid_argument("family has " + std::to_string(in.families.size()) + " entries, " + first + " has " +
                                  std::to_string(rows) + " rows");
    in.view.families = in.families.data();
  }
  return in;
}

}  // namespace rotproof::python
