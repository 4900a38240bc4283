/// @file
/// The interactive handout page: one self-contained HTML file, sliders over the grid, the
/// aeroplane redrawn in SVG by a small script from exact values rotproof embeds.
#pragma once

#include "rotproof/convention.hpp"
#include "rotproof/orientation_table.hpp"

#include <string>

namespace rotproof::handout {

/// Whether `--format page` draws this grid: the steps whose sliders a person can still move
/// through (90, 45, 30, 15 degrees).
bool page_step_supported(int step);

/// The page's data as compact JSON: the aeroplane model and the view, the distinct
/// orientations once (canonical angles, the table's exact strings as indices into one list of
/// distinct strings), and the orientation of every grid combination.
/// Precondition: table was built from conv, and page_step_supported(table.step).
std::string handout_page_data(const orientation_table& table, const convention& conv);

/// The whole page: the data, the style and the script inline (no network, no fonts).
std::string handout_to_page(const orientation_table& table, const convention& conv);

/// The page's script and style, kept in their own files.
const char* handout_page_script();
const char* handout_page_style();

}  // namespace rotproof::handout
