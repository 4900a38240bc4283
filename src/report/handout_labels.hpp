/// @file
/// Label placement: each figure's texts kept off one another and off the arrow tips they name.
///
/// A label's preferred spot is the one its figure gave it (beyond its tip, along the axis).
/// When that spot is taken the label moves to the next free spot around its tip, so that no
/// two texts overlap and no text covers an arrow tip. The text sizes come from a measurer
/// passed in (the renderers' own font metrics, see handout_text_extents.hpp), which keeps this
/// file free of any drawing library.
#pragma once

#include "report/handout_geometry.hpp"

#include <functional>
#include <string>

namespace rotproof::handout {

/// The ink box of a text drawn with its label's `at` point at (0, 0), in points, y downwards.
using text_measurer = std::function<rect(const std::string& text, double size, bool italic)>;

/// A label's ink box on the page.
rect text_box(const label& l, const text_measurer& measure);

/// The room a placed text keeps from other texts and from every tip zone, in points. The
/// checks in the tests ask only for no overlap, so rounding never decides a test.
inline constexpr double label_clearance = 1.0;

/// Places the labels of fig one by one: the world tripod's first (the same in every picture),
/// then the body axes', then the rotation axes'. A spot is free when its box keeps
/// label_clearance from the texts placed before it and from every label's tip zone (its own
/// too). A label keeps its preferred spot when that is free and inside fig.box; else it takes
/// the first free spot among spots at growing distances around its tip, the directions nearest
/// the preferred one first, preferring spots inside fig.box, then spots off the drawing (aeroplane, arrow heads,
/// lines). When no spot is free at all it keeps the preferred one (the tests then report it).
void place_labels(figure& fig, const text_measurer& measure);

}  // namespace rotproof::handout
