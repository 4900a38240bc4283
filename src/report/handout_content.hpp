/// @file
/// What the handout says and where it goes: texts, figures and page layout as plain data.
///
/// build_handout() turns an orientation table and its convention into renderer-neutral content
/// (first-page texts and figures, one cell per orientation); layout_pages() places that content
/// on A4 pages for the cairo renderers. The TikZ and HTML renderers reuse the figures and texts
/// and let LaTeX or the browser flow them.
#pragma once

#include "report/handout_geometry.hpp"
#include "report/handout_labels.hpp"
#include "rotproof/convention.hpp"
#include "rotproof/exact.hpp"
#include "rotproof/orientation_table.hpp"

#include <array>
#include <string>
#include <vector>

namespace rotproof::handout {

/// One term of a symbolic matrix entry: sign times a product of cos/sin of the angles.
struct symbolic_factor {
  bool is_sin = false;
  int angle = 0;  ///< index into the convention's angles (application order)
};
struct symbolic_term {
  int sign = 1;
  std::vector<symbolic_factor> factors;  ///< by angle index; empty = the constant 1
};
using symbolic_entry = std::vector<symbolic_term>;  ///< empty = 0
using symbolic_matrix = std::array<std::array<symbolic_entry, 3>, 3>;

/// The convention's matrix as a product of elementary rotations, expanded term by term in
/// the product's natural order (like terms merged, zeros dropped), transposed when passive.
/// For heading-attitude-bank:
/// [[ch*ca, -ch*sa*cb + sh*sb, ch*sa*sb + sh*cb], [sa, ca*cb, -ca*sb],
///  [-sh*ca, sh*sa*cb + ch*sb, -sh*sa*sb + ch*cb]].
symbolic_matrix symbolic_rotation(const convention& conv);
/// "ch*ca", "-ch*sa*cb + sh*sb", "0" (c = cos, s = sin, then the angle letter).
std::string to_text(const symbolic_entry& entry, const convention& conv);
/// LaTeX math: "c_h c_a", "-c_h s_a c_b + s_h s_b".
std::string to_latex(const symbolic_entry& entry, const convention& conv);

/// An exact value as the handout prints it: the canonical string with sqrt(n) written as
/// the radical sign, e.g. "-√3/3", "(√2 + √6)/4".
std::string display(const exact& value);
/// "(a, b, c)" of display() strings.
std::string display_tuple(const std::vector<const exact*>& values);

/// A picture with its caption.
struct captioned_figure {
  figure picture;  ///< in local coordinates: its box starts at (0, 0)
  std::string caption;
};

/// A legend line: a swatch painted like `part` (a line for the axes), then the text.
struct legend_entry {
  role part;
  std::string text;
};

/// The first page: the convention explained.
struct intro_page {
  std::string title;
  std::string subtitle;
  captioned_figure body_axes;                 ///< the aeroplane at the identity, axes named
  std::vector<legend_entry> legend;           ///< which part is which, for colour and grey prints
  std::string projection_note;                ///< the view every picture is drawn from
  std::vector<std::string> steps;             ///< the three rotations in order
  std::vector<captioned_figure> step_figures; ///< start, then after each rotation
  std::string product;                        ///< "R = Ry(heading) Rz(attitude) Rx(bank)"
  symbolic_matrix matrix;
  std::array<std::array<std::string, 3>, 3> matrix_text;   ///< to_text() of each entry
  std::array<std::array<std::string, 3>, 3> matrix_latex;  ///< to_latex() of each entry
  std::string matrix_note;                    ///< what c_h, s_a ... mean
  std::string singular_text;                  ///< when and why the convention is singular
  std::vector<captioned_figure> singular_figures;
  std::string summary;                        ///< counts, ranges, encodings
};

/// One orientation's cell.
struct cell {
  int index = 0;
  std::array<int, 3> angles{};
  bool singular = false;
  std::string title;                                  ///< "5  heading 0, attitude 90, bank 0"
  std::array<std::array<std::string, 3>, 3> matrix;   ///< display() strings
  std::string quaternion;                             ///< "q = (w, x, y, z)" with display()
  std::string axis_angle;                             ///< "axis (x, y, z), angle 90°"
  figure picture;                                     ///< local coordinates, box at (0, 0)
  orientation source;                                 ///< the exact values, for LaTeX
};

struct handout_content {
  std::string convention_name;
  bool passive = false;
  std::array<std::string, 3> angle_names;
  int step = 90;
  intro_page intro;
  std::vector<cell> cells;
};

/// The size of a cell's picture, in points.
inline constexpr double cell_picture_width = 150;
inline constexpr double cell_picture_height = 100;

/// The rotation that turns the aeroplane: the table's matrix, transposed for a passive table
/// (a passive matrix maps world to body coordinates; the body moves by its transpose).
mat3 active_rotation(const orientation& o, bool passive);

/// Where the figures' labels end up: moved by place_labels() to free spots, or left at their
/// preferred spots (the drawings as they were before placement, for tests that show its need).
enum class label_spots { placed, preferred };

/// The handout for a table of the given convention. Precondition: table was built from conv.
/// Pictures always show the active rotation, so the drawn nose is R x for an active table and
/// R^T x (the first row of R) for a passive one. Labels are placed with measure's text sizes
/// (cairo_text_measurer() for the renderers' font; unused with label_spots::preferred).
handout_content build_handout(const orientation_table& table, const convention& conv, const text_measurer& measure,
                              label_spots spots = label_spots::placed);

/// Text placed on a page: `at` is the baseline point at the text's left, centre or right.
enum class align { left, center, right };
struct text_run {
  point at;
  std::string text;
  double size = 7;
  bool bold = false;
  align anchor = align::left;
};
/// Text the renderer wraps into a box, line after line from the box's top.
struct paragraph {
  rect box;
  std::string text;
  double size = 8;
  bool bold = false;
};
/// A rectangle drawn around something (cell borders, the singular marking, legend swatches).
struct framed {
  rect box;
  paint look;
};
/// A large bracket of a matrix: a vertical line with short serifs towards the inside.
struct bracket {
  rect box;
  bool left = true;
};

struct page {
  std::vector<framed> frames;
  std::vector<figure> figures;
  std::vector<text_run> texts;
  std::vector<paragraph> paragraphs;
  std::vector<bracket> brackets;
  std::vector<rect> cells;  ///< the orientation cells on this page (for tests: no overlap)
  std::vector<int> cell_indices;  ///< the orientation index of each cell
};

inline constexpr double page_width = 595.276;   // A4 in points
inline constexpr double page_height = 841.890;
inline constexpr double page_margin = 36;

struct page_layout {
  int columns = 3;
  int rows = 4;
  rect cell_size;  ///< w and h of every cell
  std::vector<page> pages;
};

/// A4 portrait pages: the first page, then the cells, `columns` x `rows` to a page (columns
/// chosen so that the longest cell text fits, estimated at 0.55 em per character).
page_layout layout_pages(const handout_content& content);

/// A coordinate with two decimals, never "-0.00": the same bytes on every run and compiler
/// (the TikZ and SVG/HTML renderers).
std::string two_decimals(double value);

/// An estimate of a DejaVu Sans text width (0.55 em per character, UTF-8 aware), for layout.
double estimated_width(const std::string& text, double size);

}  // namespace rotproof::handout
