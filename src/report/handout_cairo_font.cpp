/// @file
/// The handout's font as cairo selects it (see handout_cairo_font.hpp).
#include "report/handout_cairo_font.hpp"

namespace rotproof::handout {
namespace {

const char* const font_family = "DejaVu Sans";  // the same glyphs everywhere

}  // namespace

void select_handout_font(cairo_t* cr, double size, bool bold, bool italic) {
  cairo_select_font_face(cr, font_family, italic ? CAIRO_FONT_SLANT_ITALIC : CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
}

double text_advance(cairo_t* cr, const std::string& text) {
  cairo_text_extents_t extents;
  cairo_text_extents(cr, text.c_str(), &extents);
  return extents.x_advance;
}

}  // namespace rotproof::handout
