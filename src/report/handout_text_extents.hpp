/// @file
/// Label texts measured by cairo in the handout's font: the measurer place_labels() needs.
#pragma once

#include "report/handout_labels.hpp"

namespace rotproof::handout {

/// A measurer backed by cairo's own text extents, taken on a PDF surface as the renderer's
/// (so with the same unhinted metrics): the ink box of a text relative to its label's `at`
/// point, where handout_cairo draws it. Results are cached per text, size and slant; one
/// measurer must not be used by two threads at once. Throws std::runtime_error if cairo fails.
text_measurer cairo_text_measurer();

}  // namespace rotproof::handout
