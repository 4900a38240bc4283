/// @file
/// The handout's drawings as plain data: the fixed view, the aeroplane model and the figures.
///
/// Everything here is doubles and strings; the renderers (cairo, TikZ, inline SVG) only paint
/// what these functions return, so every output format shows the same picture.
///
/// The projection (documented on the handout's first page too) is a fixed orthographic view
/// from the front-right and above. A world vector (x, y, z) (x forward, y up, z right) lands at
///   u     =  cos(az) x + sin(az) z                                  (page right)
///   v     =  cos(el) y - sin(el) (-sin(az) x + cos(az) z)           (page up)
///   depth =  sin(el) y + cos(el) (-sin(az) x + cos(az) z)           (towards the viewer)
/// with az = -30 and el = 20 degrees: x points right and a little down, y straight up, z down
/// and to the left. Page coordinates are points with y downwards, so a figure draws u, v at
/// (center.x + scale u, center.y - scale v).
#pragma once

#include <array>
#include <string>
#include <vector>

namespace rotproof::handout {

inline constexpr double view_azimuth_degrees = -30.0;
inline constexpr double view_elevation_degrees = 20.0;

struct vec3 {
  double x = 0, y = 0, z = 0;
};
/// A rotation matrix in doubles, row-major: m[row][column], acting on column vectors.
using mat3 = std::array<std::array<double, 3>, 3>;

/// A point on the page, in points (1/72 inch), y downwards.
struct point {
  double x = 0, y = 0;
};

struct rect {
  double x = 0, y = 0, w = 0, h = 0;
  double right() const { return x + w; }
  double bottom() const { return y + h; }
};

/// The view of a world vector: u to the right, v up, depth towards the viewer.
struct projected {
  double u = 0, v = 0, depth = 0;
};
projected project(const vec3& world);

vec3 operator*(const mat3& m, const vec3& v);
mat3 operator*(const mat3& a, const mat3& b);
mat3 identity3();
/// The right-handed rotation by degrees about world axis 0 (x), 1 (y) or 2 (z).
mat3 elementary_rotation(int axis_index, double degrees);

struct rgb {
  double r = 0, g = 0, b = 0;
};
enum class dash { solid, dashed, dotted };

/// How a shape is painted. Parts differ in grey level and line style, never in hue alone, so
/// a grey print still tells them apart.
struct paint {
  bool filled = false;
  rgb fill{};
  rgb stroke{};
  double width = 0.5;  ///< stroke width in points; 0 = no stroke
  dash style = dash::solid;
};

/// The aeroplane's parts and the figure's other shapes (tests look shapes up by role).
enum class role {
  fuselage,
  nose,
  right_wing,
  left_wing,
  right_tailplane,
  left_tailplane,
  fin,
  body_axis,     ///< x (nose), y (top), z (right wing) of the aeroplane
  world_axis,    ///< X, Y, Z of the fixed world
  rotation_axis, ///< the axis one of the three rotations turns about
  arrow_head,
  frame,         ///< a cell's border
};

struct polygon {
  role part = role::fuselage;
  std::vector<point> points;
  paint look;
  double depth = 0;  ///< mean depth of the vertices; drawn far to near
};

struct segment {
  role part = role::body_axis;
  int index = 0;  ///< which axis (0 x, 1 y, 2 z) or which rotation (0, 1, 2)
  point from, to;
  paint look;
};

/// How far below a label's `at` point its baseline lies, in units of the font size: `at` is
/// the horizontal centre of the text's advance and about the middle height of a capital letter,
/// and every renderer draws the text so.
inline constexpr double label_baseline_drop = 0.35;

/// The text naming an axis. `at` is where it is drawn; it starts at the preferred spot (beyond
/// the tip, along the axis) and place_labels() (handout_labels.hpp) moves it if that is taken.
struct label {
  point at;
  std::string text;
  double size = 6;
  bool italic = false;
  role part = role::body_axis;  ///< what it names: a body, world or rotation axis
  point tip;                    ///< the end of the axis it names
  rect tip_zone;                ///< the tip and its arrow head: no label may cover it, its own neither
};

/// One drawing: polygons in painting order (far to near), then segments, then labels.
struct figure {
  rect box;           ///< the area the figure was fitted into
  point center;       ///< where the body origin is drawn
  double scale = 1;   ///< points per body length unit
  std::vector<polygon> polygons;
  std::vector<segment> segments;
  std::vector<label> labels;
};

/// A body-frame part of the aeroplane: x through the nose (tail at -1, nose tip at +1),
/// y up (fin top at 0.5), z along the right wing (wing tip at 1).
struct body_polygon {
  role part;
  std::vector<vec3> points;
};
/// The model: fuselage and nose cone (each as a horizontal and a vertical outline, so that one
/// of them is visible from any side), wings, tailplanes and the fin.
const std::vector<body_polygon>& aeroplane_model();
/// The paint of each aeroplane part.
paint part_paint(role part);

/// What to draw besides the aeroplane.
struct figure_options {
  bool body_axes = true;       ///< dashed x, y, z of the body, labelled x, y, z
  bool world_axes = true;      ///< a small X, Y, Z tripod in the lower-left corner
  double fill_fraction = 0.38; ///< body length unit as a fraction of min(box.w, box.h)
};

/// The length of the drawn body axes, in body units (beyond the nose and wing tip).
inline constexpr double body_axis_length = 1.3;

/// The aeroplane rotated by r, drawn into box: every body vertex p at center + scale * P(r p)
/// (P the projection above, v flipped to the page's downward y). Body axis k is a segment from
/// center to center + body_axis_length * scale * P(r e_k).
figure aeroplane_figure(const mat3& r, const rect& box, const figure_options& options = {});

/// Adds a rotation axis through the figure's centre along world direction axis (both ways),
/// dashed or dotted, with text at its end (the positive end when at_positive_end).
void add_rotation_axis(figure& fig, int index, const vec3& axis, dash style, const std::string& text,
                       bool at_positive_end);

/// The figure moved by (dx, dy).
figure translated(const figure& fig, double dx, double dy);

/// An arrow head: a filled triangle with its tip at `to`, pointing from `from`.
polygon arrow_head(point from, point to, double length, const rgb& colour);

}  // namespace rotproof::handout
