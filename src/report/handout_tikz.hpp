/// @file
/// The handout as LaTeX source: TikZ draws the same figures as the cairo output (pdflatex).
#pragma once

#include "report/handout_content.hpp"

#include <string>

namespace rotproof::handout {

/// A complete article (A4, amsmath, tikz, fix-cm): page 1 the convention, then the cells three
/// to a row, matrices typeset exactly with to_latex(). Compiles with plain pdflatex.
std::string handout_to_latex(const handout_content& content);

/// One figure as a tikzpicture of its box's size (1 unit = 1 pt, y flipped to point up).
std::string figure_to_tikz(const figure& fig, bool dashed_frame = false);

}  // namespace rotproof::handout
