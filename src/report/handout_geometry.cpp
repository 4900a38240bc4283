/// @file
/// The fixed view, the aeroplane model and the figures of the handout (plain data).
#include "report/handout_geometry.hpp"

#include <algorithm>
#include <cmath>

namespace rotproof::handout {
namespace {

constexpr double pi = 3.14159265358979323846;
double radians(double degrees) { return degrees * pi / 180.0; }

const rgb black{0, 0, 0};
const rgb dark_grey{0.35, 0.35, 0.35};
const rgb mid_grey{0.55, 0.55, 0.55};

// Page position of a world vector drawn at `scale` around `center`.
point place(const point& center, double scale, const vec3& world) {
  const projected p = project(world);
  return {center.x + scale * p.u, center.y - scale * p.v};
}

// The square of half-side r around p.
rect around(const point& p, double r) { return {p.x - r, p.y - r, 2 * r, 2 * r}; }

// What a label must keep clear of at the tip it names: the arrow head's bounding box, grown by
// `margin`, or a square around the bare tip when there is no head (an axis seen end-on).
rect tip_zone(const point& tip, const polygon& head, double margin) {
  if (head.points.empty()) return around(tip, margin);
  double left = tip.x, top = tip.y, right = tip.x, bottom = tip.y;
  for (const point& q : head.points) {
    left = std::min(left, q.x);
    top = std::min(top, q.y);
    right = std::max(right, q.x);
    bottom = std::max(bottom, q.y);
  }
  return {left - margin, top - margin, right - left + 2 * margin, bottom - top + 2 * margin};
}

}  // namespace

projected project(const vec3& w) {
  const double ca = std::cos(radians(view_azimuth_degrees));
  const double sa = std::sin(radians(view_azimuth_degrees));
  const double ce = std::cos(radians(view_elevation_degrees));
  const double se = std::sin(radians(view_elevation_degrees));
  const double toward = -sa * w.x + ca * w.z;  // depth after turning about y by the azimuth
  return {ca * w.x + sa * w.z, ce * w.y - se * toward, se * w.y + ce * toward};
}

vec3 operator*(const mat3& m, const vec3& v) {
  return {m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z, m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
          m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z};
}

mat3 operator*(const mat3& a, const mat3& b) {
  mat3 out{};
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j)
      for (std::size_t k = 0; k < 3; ++k) out[i][j] += a[i][k] * b[k][j];
  return out;
}

mat3 identity3() { return {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}; }

mat3 elementary_rotation(int axis_index, double degrees) {
  const double c = std::cos(radians(degrees));
  const double s = std::sin(radians(degrees));
  switch (axis_index) {
    case 0: return {{{1, 0, 0}, {0, c, -s}, {0, s, c}}};
    case 1: return {{{c, 0, s}, {0, 1, 0}, {-s, 0, c}}};
    default: return {{{c, -s, 0}, {s, c, 0}, {0, 0, 1}}};
  }
}

const std::vector<body_polygon>& aeroplane_model() {
  // Mirror images in z give the left-hand parts; the fin stands in the x-y plane.
  static const std::vector<body_polygon> model = [] {
    std::vector<body_polygon> parts;
    const std::vector<vec3> right_wing{{0.35, 0, 0.1}, {0.0, 0, 1.0}, {-0.22, 0, 1.0}, {-0.18, 0, 0.1}};
    const std::vector<vec3> right_tail{{-0.7, 0, 0.06}, {-0.86, 0, 0.4}, {-0.98, 0, 0.4}, {-0.96, 0, 0.06}};
    auto mirrored = [](std::vector<vec3> points) {
      for (vec3& p : points) p.z = -p.z;
      return points;
    };
    parts.push_back({role::fuselage, {{0.6, 0, 0.1}, {-0.9, 0, 0.06}, {-1.0, 0, 0}, {-0.9, 0, -0.06}, {0.6, 0, -0.1}}});
    parts.push_back({role::fuselage, {{0.6, 0.1, 0}, {-0.9, 0.06, 0}, {-1.0, 0, 0}, {-0.9, -0.06, 0}, {0.6, -0.1, 0}}});
    parts.push_back({role::nose, {{1.0, 0, 0}, {0.6, 0, 0.1}, {0.6, 0, -0.1}}});
    parts.push_back({role::nose, {{1.0, 0, 0}, {0.6, 0.1, 0}, {0.6, -0.1, 0}}});
    parts.push_back({role::right_wing, right_wing});
    parts.push_back({role::left_wing, mirrored(right_wing)});
    parts.push_back({role::right_tailplane, right_tail});
    parts.push_back({role::left_tailplane, mirrored(right_tail)});
    parts.push_back({role::fin, {{-0.62, 0.06, 0}, {-0.9, 0.5, 0}, {-1.0, 0.5, 0}, {-0.97, 0.05, 0}}});
    return parts;
  }();
  return model;
}

paint part_paint(role part) {
  // Grey levels (luminance): right wing dark 0.3, fin middle 0.45, left wing light 0.9, nose
  // black, fuselage white; the left wing's outline is dashed as a second cue.
  switch (part) {
    case role::right_wing:
    case role::right_tailplane: return {true, {0.75, 0.12, 0.12}, black, 0.5, dash::solid};
    case role::left_wing:
    case role::left_tailplane: return {true, {0.82, 0.93, 0.82}, black, 0.5, dash::dashed};
    case role::fin: return {true, {0.25, 0.45, 0.85}, black, 0.5, dash::solid};
    case role::nose: return {true, {0.08, 0.08, 0.08}, black, 0.4, dash::solid};
    default: return {true, {1, 1, 1}, black, 0.6, dash::solid};
  }
}

polygon arrow_head(point from, point to, double length, const rgb& colour) {
  const double dx = to.x - from.x;
  const double dy = to.y - from.y;
  const double n = std::hypot(dx, dy);
  polygon head;
  head.part = role::arrow_head;
  head.look = {true, colour, colour, 0, dash::solid};
  if (n < 1e-9) return head;  // an axis seen end-on has no direction on the page
  const double ux = dx / n;
  const double uy = dy / n;
  const double half = length * 0.35;
  head.points = {to, {to.x - length * ux - half * uy, to.y - length * uy + half * ux},
                 {to.x - length * ux + half * uy, to.y - length * uy - half * ux}};
  return head;
}

figure aeroplane_figure(const mat3& r, const rect& box, const figure_options& options) {
  figure fig;
  fig.box = box;
  fig.scale = options.fill_fraction * std::min(box.w, box.h);
  fig.center = {box.x + box.w / 2, box.y + box.h / 2};

  for (const body_polygon& part : aeroplane_model()) {
    polygon drawn;
    drawn.part = part.part;
    drawn.look = part_paint(part.part);
    for (const vec3& p : part.points) {
      const vec3 world = r * p;
      drawn.points.push_back(place(fig.center, fig.scale, world));
      drawn.depth += project(world).depth;
    }
    drawn.depth /= static_cast<double>(part.points.size());
    fig.polygons.push_back(std::move(drawn));
  }
  // Painter's order: far parts first. stable_sort keeps ties (coplanar parts) in model order.
  std::stable_sort(fig.polygons.begin(), fig.polygons.end(),
                   [](const polygon& a, const polygon& b) { return a.depth < b.depth; });

  if (options.body_axes) {
    static const char* const names[3] = {"x", "y", "z"};
    for (int k = 0; k < 3; ++k) {
      vec3 e{};
      (k == 0 ? e.x : k == 1 ? e.y : e.z) = 1;
      const vec3 world = r * e;
      segment axis;
      axis.part = role::body_axis;
      axis.index = k;
      axis.from = fig.center;
      axis.to = place(fig.center, body_axis_length * fig.scale, world);
      axis.look = {false, {}, dark_grey, 0.5, dash::dashed};
      fig.segments.push_back(axis);
      fig.polygons.push_back(arrow_head(axis.from, axis.to, 3.5, dark_grey));
      const point beyond = place(fig.center, (body_axis_length + 0.16) * fig.scale, world);
      fig.labels.push_back({beyond, names[k], 6.5, true, role::body_axis, axis.to, tip_zone(axis.to, fig.polygons.back(), 0.5)});
    }
  }
  if (options.world_axes) {
    static const char* const names[3] = {"X", "Y", "Z"};
    const double length = std::min(14.0, 0.12 * std::min(box.w, box.h));
    const point origin{box.x + length * 0.9, box.y + box.h - length * 0.6};
    for (int k = 0; k < 3; ++k) {
      vec3 e{};
      (k == 0 ? e.x : k == 1 ? e.y : e.z) = 1;
      segment axis;
      axis.part = role::world_axis;
      axis.index = k;
      axis.from = origin;
      axis.to = place(origin, length, e);
      axis.look = {false, {}, mid_grey, 0.6, dash::solid};
      fig.segments.push_back(axis);
      fig.polygons.push_back(arrow_head(axis.from, axis.to, 2.5, mid_grey));
      fig.labels.push_back({place(origin, length + 4.5, e), names[k], 5.5, false, role::world_axis, axis.to,
                            tip_zone(axis.to, fig.polygons.back(), 0.4)});
    }
  }
  return fig;
}

void add_rotation_axis(figure& fig, int index, const vec3& axis, dash style, const std::string& text,
                       bool at_positive_end) {
  const double reach = 1.3 * fig.scale;
  segment line;
  line.part = role::rotation_axis;
  line.index = index;
  line.from = place(fig.center, -reach, axis);
  line.to = place(fig.center, reach, axis);
  line.look = {false, {}, black, style == dash::dotted ? 1.6 : 0.9, style};
  fig.segments.push_back(line);
  const double end = at_positive_end ? reach + 0.22 * fig.scale : -(reach + 0.22 * fig.scale);
  const point tip = at_positive_end ? line.to : line.from;
  // No arrow head: the zone is the line's round end and a little room.
  fig.labels.push_back({place(fig.center, end, axis), text, 6.5, false, role::rotation_axis, tip,
                        around(tip, line.look.width / 2 + 0.75)});
}

figure translated(const figure& fig, double dx, double dy) {
  figure out = fig;
  auto move = [dx, dy](point& p) {
    p.x += dx;
    p.y += dy;
  };
  out.box.x += dx;
  out.box.y += dy;
  move(out.center);
  for (polygon& p : out.polygons)
    for (point& q : p.points) move(q);
  for (segment& s : out.segments) {
    move(s.from);
    move(s.to);
  }
  for (label& l : out.labels) {
    move(l.at);
    move(l.tip);
    l.tip_zone.x += dx;
    l.tip_zone.y += dy;
  }
  return out;
}

}  // namespace rotproof::handout
