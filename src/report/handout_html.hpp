/// @file
/// The handout as one self-contained HTML page: inline SVG figures, no script, no network.
#pragma once

#include "report/handout_content.hpp"

#include <string>

namespace rotproof::handout {

/// A complete HTML5 document: page 1's explanation, then a grid of cells; styles inline in
/// the head, every figure an inline <svg>, nothing loaded from anywhere.
std::string handout_to_html(const handout_content& content);

/// One figure as an inline <svg> element of its box's size.
std::string figure_to_svg(const figure& fig);

/// Text made safe inside HTML elements and quoted attributes (& < > " escaped).
std::string html_escape(const std::string& plain);
/// A colour as CSS and SVG write it: "#rrggbb".
std::string html_colour(const rgb& c);

}  // namespace rotproof::handout
