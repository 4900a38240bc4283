/// @file
/// The orientation table as a complete LaTeX document (pdflatex), matrices typeset exactly.
#pragma once

#include "rotproof/exact.hpp"
#include "rotproof/orientation_table.hpp"

#include <string>

namespace rotproof {

/// An exact value in LaTeX math: "0", "-1", "\frac{1}{2}", "\frac{\sqrt{2}}{2}",
/// "-\frac{\sqrt{3}}{3}", "\frac{\sqrt{2} + \sqrt{6}}{4}"; terms by increasing radicand over
/// one common denominator, as in exact::to_string().
std::string to_latex(const exact& value);

/// Text with LaTeX's special characters escaped, safe outside math mode.
std::string latex_escape(const std::string& text);

/// A standalone document (article, amsmath, longtable, landscape geometry) with one longtable
/// row per orientation.
std::string table_to_latex(const orientation_table& table);

}  // namespace rotproof
