/// @file
/// to_latex, latex_escape and table_to_latex: exact values typeset from their terms, a
/// complete document with one longtable row per orientation.
#include "report/table_latex.hpp"
#include "sample_tables.hpp"

#include <catch2/catch.hpp>

#include <string>

using rotproof::exact;
using rotproof::latex_escape;
using rotproof::rational;
using rotproof::table_to_latex;
using rotproof::to_latex;
using rotproof::test::real_table;
using rotproof::test::tricky_table;

namespace {

std::size_t occurrences(const std::string& text, const std::string& needle) {
  std::size_t n = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + needle.size())) ++n;
  return n;
}

}  // namespace

TEST_CASE("to_latex: integers, fractions and single radicals", "[report][latex]") {
  const exact r2 = exact::sqrt_of(2);
  const exact r3 = exact::sqrt_of(3);
  CHECK(to_latex(exact(0)) == "0");
  CHECK(to_latex(exact(1)) == "1");
  CHECK(to_latex(exact(-1)) == "-1");
  CHECK(to_latex(exact(12)) == "12");
  CHECK(to_latex(rational(1, 2)) == "\\frac{1}{2}");
  CHECK(to_latex(rational(-7, 3)) == "-\\frac{7}{3}");
  CHECK(to_latex(r2 * rational(1, 2)) == "\\frac{\\sqrt{2}}{2}");
  CHECK(to_latex(-r3 * rational(1, 3)) == "-\\frac{\\sqrt{3}}{3}");
  CHECK(to_latex(r3) == "\\sqrt{3}");
  CHECK(to_latex(-r3) == "-\\sqrt{3}");
  CHECK(to_latex(exact(2) * r3) == "2\\sqrt{3}");
  CHECK(to_latex(r2 * rational(3, 2)) == "\\frac{3\\sqrt{2}}{2}");
  CHECK(to_latex(exact::sqrt_of(rational(1, 2).rational_value())) == "\\frac{\\sqrt{2}}{2}");
}

TEST_CASE("to_latex: sums share one denominator, in increasing radicand order", "[report][latex]") {
  const exact r2 = exact::sqrt_of(2);
  const exact r6 = exact::sqrt_of(6);
  CHECK(to_latex(rotproof::cos_degrees(15)) == "\\frac{\\sqrt{2} + \\sqrt{6}}{4}");
  CHECK(to_latex(rotproof::sin_degrees(15)) == "\\frac{-\\sqrt{2} + \\sqrt{6}}{4}");
  CHECK(to_latex(-rotproof::cos_degrees(15)) == "\\frac{-\\sqrt{2} - \\sqrt{6}}{4}");
  CHECK(to_latex(exact(1) + r2) == "1 + \\sqrt{2}");
  CHECK(to_latex(rational(1, 2) - r6 * rational(1, 3)) == "\\frac{3 - 2\\sqrt{6}}{6}");
  CHECK(to_latex(exact(-2) + exact(3) * r2) == "-2 + 3\\sqrt{2}");
}

TEST_CASE("latex_escape: special characters become commands", "[report][latex]") {
  CHECK(latex_escape("heading-attitude-bank") == "heading-attitude-bank");
  CHECK(latex_escape("a_b & c% #1 $x$ {y}") == "a\\_b \\& c\\% \\#1 \\$x\\$ \\{y\\}");
  CHECK(latex_escape("\\^~") == "\\textbackslash{}\\textasciicircum{}\\textasciitilde{}");
}

TEST_CASE("table_to_latex: a complete document with 24 matrix rows", "[report][latex]") {
  const std::string text = table_to_latex(real_table());
  CHECK(text.rfind("\\documentclass", 0) == 0);
  CHECK(text.find("\\usepackage{amsmath}") != std::string::npos);
  CHECK(text.find("\\usepackage{longtable}") != std::string::npos);
  CHECK(text.find("\\begin{document}") != std::string::npos);
  const std::string tail = "\\end{longtable}\n\\end{document}\n";
  REQUIRE(text.size() > tail.size());
  CHECK(text.compare(text.size() - tail.size(), tail.size(), tail) == 0);
  CHECK(text.find("64 combinations, 24 distinct orientations, 8 singular.") != std::string::npos);
  CHECK(occurrences(text, "\\begin{pmatrix}") == 24);
  CHECK(occurrences(text, "\\end{pmatrix}") == 24);
  CHECK(occurrences(text, " \\\\[3pt]\n") == 24);
  CHECK(occurrences(text, "{") == occurrences(text, "}"));  // the real table has no escaped braces
  CHECK(occurrences(text, "$") % 2 == 0);
  CHECK(text.find("\n6 & $90$ & $90$ & $0$ & $\\begin{pmatrix} 0 & 0 & 1 \\\\ 1 & 0 & 0 \\\\ 0 & 1 & 0 "
                  "\\end{pmatrix}$ & $(\\frac{1}{2}, \\frac{1}{2}, \\frac{1}{2}, \\frac{1}{2})$ & "
                  "$(\\frac{\\sqrt{3}}{3}, \\frac{\\sqrt{3}}{3}, \\frac{\\sqrt{3}}{3})$ & $120^\\circ$ & yes & ") !=
        std::string::npos);
  CHECK(text.find("\n4 & $-90$ & $0$ & $0$ & ") != std::string::npos);
  CHECK(text.find("-\\frac{\\sqrt{2}}{2}") != std::string::npos);
}

TEST_CASE("table_to_latex: names are escaped, sums of radicals typeset", "[report][latex]") {
  rotproof::orientation_table table = tricky_table({"roll_x", "pitch", "yaw"});
  table.convention_name = "odd & name";
  const std::string text = table_to_latex(table);
  CHECK(text.find("\\section*{Orientations: odd \\& name}") != std::string::npos);
  CHECK(text.find("roll\\_x") != std::string::npos);
  CHECK(text.find("roll_x") == std::string::npos);
  CHECK(text.find("\\frac{\\sqrt{2} + \\sqrt{6}}{4} & \\frac{\\sqrt{2} - \\sqrt{6}}{4}") != std::string::npos);
  CHECK(text.find("13824 combinations, 1 distinct orientation, 0 singular.") != std::string::npos);
}
