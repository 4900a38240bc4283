/// @file
/// The handout drawn with cairo: a multi-page A4 PDF, or one SVG with the pages stacked.
#pragma once

#include "report/handout_content.hpp"

#include <string>

namespace rotproof::handout {

/// The fixed creation date written into every PDF, so that two runs give the same bytes.
inline constexpr const char* pdf_creation_date = "2000-01-01T00:00:00Z";

/// The PDF file's bytes: page 1 the convention, then the cells, pages as layout_pages() says.
/// Text is DejaVu Sans (selected by name), so pdftotext finds every angle and matrix entry.
/// Throws std::runtime_error("handout_to_pdf(): <cairo status>") if cairo fails.
std::string handout_to_pdf(const handout_content& content);

/// The SVG file's text: the same pages one below the other on one tall canvas (SVG 1.1 has no
/// pages), separated by a thin rule. Throws std::runtime_error if cairo fails.
std::string handout_to_svg(const handout_content& content);

}  // namespace rotproof::handout
