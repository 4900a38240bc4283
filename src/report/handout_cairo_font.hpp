/// @file
/// The handout's font as cairo selects it: shared by the renderer and the label measurer.
#pragma once

#include <cairo.h>

#include <string>

namespace rotproof::handout {

/// DejaVu Sans (fonts-dejavu-core) at `size` points, bold and italic as asked.
void select_handout_font(cairo_t* cr, double size, bool bold, bool italic);

/// How far the current point moves when cr shows text in its current font.
double text_advance(cairo_t* cr, const std::string& text);

}  // namespace rotproof::handout
