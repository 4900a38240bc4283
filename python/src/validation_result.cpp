/// @file
/// validation_result as the Python class rotproof._rotproof.Validation: summary, reported rows,
/// causes at a glance and validate's text, each as plain Python values (dicts, lists, tuples).
#include "validation_result.hpp"

#include "bindings.hpp"

#include <pybind11/stl.h>

#include <cmath>
#include <limits>

namespace py = pybind11;

namespace rotproof::python {

std::string validation_result::text(long show_rows) const {
  return report.vectors.empty() ? validate::verdict_text(report.result, report.options, show_rows)
                                : report.text(show_rows);
}

namespace {

py::dict summary_dict(const validate::array_validation& v) {
  const validate::validation_summary& s = v.summary;
  py::list families;
  for (const auto& f : s.families) families.append(py::make_tuple(f.family, f.rows, f.failed));
  py::dict d;
  d["rows"] = s.rows;
  d["passed"] = s.passed;
  d["failed"] = s.failed;
  d["max_error"] = s.max_error;
  d["max_error_index"] = s.max_error_line;
  d["notes"] = s.notes;
  d["precise_rows"] = s.precise_rows;
  d["translation_rows"] = s.translation_rows;
  d["matrix_size"] = s.matrix_size;
  d["families"] = families;
  return d;
}

// A measure that is NaN (the cause has none) becomes None.
py::object measure(double x) { return std::isnan(x) ? py::none() : py::object(py::float_(x)); }

py::dict row_dict(const validate::row_outcome& o) {
  py::list failures;
  for (const validate::failure& f : o.failures)
    failures.append(py::make_tuple(validate::check_name(f.kind), f.item, f.expected,
                                   f.expected_exact.empty() ? py::none() : py::object(py::str(f.expected_exact)), f.found,
                                   f.error, f.allowed));
  py::list causes;
  for (const validate::cause& c : o.causes) causes.append(py::make_tuple(validate::cause_id(c.kind), c.text, measure(c.measure)));
  py::dict d;
  d["index"] = o.line;
  d["max_error"] = o.max_error;
  d["failures"] = failures;
  d["notes"] = o.notes;
  d["causes"] = causes;
  d["family"] = o.family.empty() ? py::none() : py::object(py::str(o.family));
  d["precise"] = o.precise;
  d["translation"] = o.translation;
  return d;
}

py::dict tally_dict(const validate::cause_tally& t) {
  py::dict d;
  d["rows"] = t.rows;
  d["first_indices"] = t.first_lines;
  d["low"] = t.measured ? py::object(py::float_(t.low)) : py::none();
  d["high"] = t.measured ? py::object(py::float_(t.high)) : py::none();
  return d;
}

// Per cause that some failing row has, in the fixed order of the cause list: its id, title,
// measure's name, tally and the summary's sentence for it.
py::list causes_list(const validate::cause_summary& causes) {
  py::list out;
  for (int k = 0; k < validate::cause_kind_count; ++k) {
    const auto kind = static_cast<validate::cause_kind>(k);
    const validate::cause_tally& t = causes.of(kind);
    if (t.rows == 0) continue;
    py::dict d = tally_dict(t);
    d["id"] = validate::cause_id(kind);
    d["title"] = validate::cause_title(kind);
    d["measure_name"] = validate::cause_measure_name(kind);
    d["text"] = validate::cause_summary::describe(kind, t);
    out.append(d);
  }
  return out;
}

}  // namespace

void bind_results(py::module_& m) {
  py::class_<validation_result>(m, "Validation", "validate's verdicts on arrays (see rotproof.ValidationResult)")
      .def_property_readonly("ok", [](const validation_result& r) { return r.report.result.ok(); })
      .def("summary", [](const validation_result& r) { return summary_dict(r.report.result); })
      .def(
          "rows",
          [](const validation_result& r, long limit) {
            py::list out;
            for (const validate::row_outcome& o : r.report.result.reported) {
              if (limit >= 0 && static_cast<long>(out.size()) >= limit) break;
              out.append(row_dict(o));
            }
            return out;
          },
          py::arg("limit") = -1, "the reported rows (failing or with notes) as dicts, at most limit (-1: all)")
      .def("causes", [](const validation_result& r) { return causes_list(r.report.result.causes); })
      .def("unexplained", [](const validation_result& r) { return tally_dict(r.report.result.causes.unexplained()); })
      .def("text", &validation_result::text, py::arg("show_rows") = 5, "validate's text, the first show_rows failing rows in detail")
      .def_readonly("pointers", &validation_result::pointers);
}

}  // namespace rotproof::python
