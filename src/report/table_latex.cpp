/// @file
/// LaTeX emitter for the orientation table and the exact-value-to-LaTeX conversion.
#include "report/table_latex.hpp"

#include <cln/integer.h>
#include <cln/integer_io.h>
#include <cln/rational.h>

#include <algorithm>
#include <locale>
#include <sstream>
#include <vector>

namespace rotproof {
namespace {

std::string integer_string(const cln::cl_I& value) {
  std::ostringstream out;
  out.imbue(std::locale::classic());
  cln::fprintdecimal(out, value);
  return out.str();
}

std::string math(const std::string& body) { return "$" + body + "$"; }


std::string matrix_latex(const exact_matrix& m) {
  std::string out = "\\begin{pmatrix}";
  for (std::size_t r = 0; r < 3; ++r) {
    if (r > 0) out += " \\\\";
    for (std::size_t c = 0; c < 3; ++c) out += (c == 0 ? " " : " & ") + to_latex(m[r][c]);
  }
  return out + " \\end{pmatrix}";
}

std::string integer_math(int value) { return math(std::to_string(value)); }

std::string combinations_latex(const std::vector<std::array<int, 3>>& triples) {
  // One math group per triple, so that the paragraph column may break between triples.
  std::string out;
  for (std::size_t i = 0; i < triples.size(); ++i) {
    if (i > 0) out += ", ";
    out += math("(" + std::to_string(triples[i][0]) + ", " + std::to_string(triples[i][1]) + ", " +
                std::to_string(triples[i][2]) + ")");
  }
  return out;
}

template <typename Count>
std::string counted(Count n, const std::string& noun) {
  return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
}

}  // namespace

std::string tuple_latex(const std::vector<const exact*>& values) {
  std::string out = "(";
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) out += ", ";
    out += to_latex(*values[i]);
  }
  return out + ")";
}

std::string axis_latex(const axis_angle& aa) {
  const auto& axis = aa.axis;
  std::string text = tuple_latex({&axis[0], &axis[1], &axis[2]});
  if (!(aa.root == exact(1))) text += "\\sqrt{" + to_latex(aa.root) + "}";
  return text;
}

std::string angle_latex(const axis_angle& aa) {
  return aa.angle_known ? std::to_string(aa.angle_degrees) + "^\\circ" : "\\arccos\\left(" + to_latex(aa.cos_angle) + "\\right)";
}

std::string to_latex(const exact& value) {
  const auto& terms = value.terms();
  if (terms.empty()) return "0";
  cln::cl_I denominator = 1;
  for (const auto& term : terms) denominator = cln::lcm(denominator, cln::denominator(term.second));

  // A single term keeps its sign outside the fraction (-\frac{\sqrt{3}}{3}); a sum keeps each
  // sign with its term, in the same order as the canonical string.
  const bool single = terms.size() == 1;
  std::string sign;
  std::string numerator;
  bool first = true;
  for (const auto& [radicand, coefficient] : terms) {
    const cln::cl_I scaled = cln::numerator(coefficient * cln::cl_RA(denominator));
    const bool negative = cln::minusp(scaled);
    const cln::cl_I magnitude = cln::abs(scaled);
    if (single) {
      if (negative) sign = "-";
    } else if (first) {
      if (negative) numerator += "-";
    } else {
      numerator += negative ? " - " : " + ";
    }
    first = false;
    std::string factors;
    if (radicand.radicand != 1UL) factors = "\\sqrt{" + std::to_string(radicand.radicand) + "}";
    if (radicand.nested) factors += "\\sqrt{2 + \\sqrt{2}}";
    if (factors.empty()) {
      numerator += integer_string(magnitude);
    } else {
      if (magnitude != 1) numerator += integer_string(magnitude);
      numerator += factors;
    }
  }
  if (denominator == 1) return sign + numerator;
  return sign + "\\frac{" + numerator + "}{" + integer_string(denominator) + "}";
}

std::string latex_escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '\\': out += "\\textbackslash{}"; break;
      case '^': out += "\\textasciicircum{}"; break;
      case '~': out += "\\textasciitilde{}"; break;
      case '{': case '}': case '$': case '&': case '#': case '%': case '_':
        out += '\\';
        out += c;
        break;
      default: out += c;
    }
  }
  return out;
}

std::string table_to_latex(const orientation_table& table) {
  const auto singular = std::count_if(table.orientations.begin(), table.orientations.end(),
                                      [](const orientation& o) { return o.singular; });
  const std::string name = latex_escape(table.convention_name);
  std::array<std::string, 3> angle{};
  for (std::size_t i = 0; i < 3; ++i) angle[i] = latex_escape(table.angle_names[i]);

  std::string out;
  out += "\\documentclass[10pt]{article}\n";
  out += "\\usepackage[a4paper,landscape,margin=1.5cm]{geometry}\n";
  out += "\\usepackage{amsmath}\n";
  out += "\\usepackage{array}\n";
  out += "\\usepackage{longtable}\n";
  out += "\\renewcommand{\\arraystretch}{1.2}\n";
  out += "\\begin{document}\n";
  out += "\\section*{Orientations: " + name + "}\n";
  out += "Convention " + name + ": sequence " + latex_escape(table.sequence) + ", " + latex_escape(table.frame) +
         " frame, angles " + angle[0] + ", " + angle[1] + ", " + angle[2] + " in degrees, grid step " +
         std::to_string(table.step) + " degrees. " + counted(table.combinations, "combination") + ", " +
         counted(table.orientations.size(), "distinct orientation") + ", " + std::to_string(singular) +
         " singular.\n\n";
  out += "Quaternions are $(w, x, y, z)$ with the first non-zero component positive; the axis-angle "
         "angle is in degrees. The last column lists every grid triple (" +
         angle[0] + ", " + angle[1] + ", " + angle[2] + ") in $[0, 360)$ that gives the orientation.\n\n";

  const std::string head = "\\# & " + angle[0] + " & " + angle[1] + " & " + angle[2] +
                           " & matrix & quaternion & axis & angle & singular & combinations \\\\\n";
  out += "\\begin{longtable}{rrrrcccrc>{\\raggedright\\arraybackslash}p{4.2cm}}\n";
  out += "\\hline\n" + head + "\\hline\n\\endfirsthead\n";
  out += "\\hline\n" + head + "\\hline\n\\endhead\n";
  out += "\\hline\n\\endfoot\n";
  for (const orientation& o : table.orientations) {
    const std::string axis_text = axis_latex(o.rotation);
    const std::string angle_text = angle_latex(o.rotation);
    out += std::to_string(o.index) + " & " + integer_math(o.angles[0]) + " & " + integer_math(o.angles[1]) + " & " +
           integer_math(o.angles[2]) + " & " + math(matrix_latex(o.matrix)) + " & " +
           math(tuple_latex({&o.q.w, &o.q.x, &o.q.y, &o.q.z})) + " & " + math(axis_text) + " & " + math(angle_text) + " & " +
           (o.singular ? "yes" : "no") + " & " + combinations_latex(o.combinations) + " \\\\[3pt]\n";
  }
  out += "\\end{longtable}\n";
  out += "\\end{document}\n";
  return out;
}

}  // namespace rotproof
