/// @file
/// The orientation table as a complete LaTeX document (pdflatex), matrices typeset exactly.
#pragma once

#include "rotproof/exact.hpp"
#include "rotproof/orientation_table.hpp"

#include <string>
#include <vector>

namespace rotproof {

/// An exact value in LaTeX math: "0", "-1", "\frac{1}{2}", "\frac{\sqrt{2}}{2}",
/// "-\frac{\sqrt{3}}{3}", "\frac{\sqrt{2} + \sqrt{6}}{4}"; terms by increasing radicand over
/// one common denominator, as in exact::to_string().
std::string to_latex(const exact& value);

/// Exact values in LaTeX math as a tuple: "(\frac{1}{2}, 0, -1)".
std::string tuple_latex(const std::vector<const exact*>& values);

/// The axis of an axis-angle pair in LaTeX math; off the quarter-turn grid the unit axis may
/// carry one more root: "(a, b, c)\sqrt{r}".
std::string axis_latex(const axis_angle& aa);

/// Its angle in LaTeX math: "90^\circ", or "\arccos\left(c\right)" when the angle is not a
/// whole number of degrees.
std::string angle_latex(const axis_angle& aa);

/// Text with LaTeX's special characters escaped, safe outside math mode.
std::string latex_escape(const std::string& text);

/// A standalone document (article, amsmath, longtable, landscape geometry) with one longtable
/// row per orientation.
std::string table_to_latex(const orientation_table& table);

}  // namespace rotproof
