/// @file
/// Label placement: the first free spot around each label's tip (see handout_labels.hpp).
#include "report/handout_labels.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <vector>

namespace rotproof::handout {
namespace {

bool overlaps(const rect& a, const rect& b, double room) {
  return a.x < b.right() + room && b.x < a.right() + room && a.y < b.bottom() + room && b.y < a.bottom() + room;
}

bool inside(const rect& inner, const rect& outer) {
  return inner.x >= outer.x && inner.y >= outer.y && inner.right() <= outer.right() && inner.bottom() <= outer.bottom();
}

// Whether the segment from a to b passes through r (Liang-Barsky: clip the parameter range).
bool segment_meets(const point& a, const point& b, const rect& r) {
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  const std::array<double, 4> p{-dx, dx, -dy, dy};
  const std::array<double, 4> q{a.x - r.x, r.right() - a.x, a.y - r.y, r.bottom() - a.y};
  double t0 = 0;
  double t1 = 1;
  for (std::size_t i = 0; i < 4; ++i) {
    if (p[i] == 0) {
      if (q[i] < 0) return false;  // parallel to this side and outside it
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
    if (t0 > t1) return false;
  }
  return true;
}

// Whether a closed polygon meets r: an edge crosses r, or r lies wholly inside (its centre
// inside the polygon, by the even-odd rule).
bool polygon_meets(const std::vector<point>& points, const rect& r) {
  const point c{r.x + r.w / 2, r.y + r.h / 2};
  bool centre_inside = false;
  for (std::size_t i = 0, j = points.size() - 1; i < points.size(); j = i++) {
    const point& a = points[j];
    const point& b = points[i];
    if (segment_meets(a, b, r)) return true;
    if ((a.y > c.y) != (b.y > c.y) && c.x < a.x + (c.y - a.y) * (b.x - a.x) / (b.y - a.y)) centre_inside = !centre_inside;
  }
  return centre_inside;
}

// Whether a text at box would cover part of the drawing: the aeroplane, an arrow head, a line.
bool covers_drawing(const figure& fig, const rect& box) {
  for (const polygon& p : fig.polygons)
    if (!p.points.empty() && polygon_meets(p.points, box)) return true;
  for (const segment& s : fig.segments)
    if (segment_meets(s.from, s.to, box)) return true;
  return false;
}

// cos and sin of k * 15 degrees for k = 0..23, from square roots only: sqrt is correctly
// rounded, so every compiler and library gets the same bits (cos of a constant might be folded
// at compile time by one compiler and computed by libm for another).
std::array<std::array<double, 2>, 24> directions() {
  const double r2 = std::sqrt(2.0);
  const double r6 = std::sqrt(6.0);
  const std::array<double, 7> quarter{1.0, (r6 + r2) / 4, std::sqrt(3.0) / 2, r2 / 2, 0.5, (r6 - r2) / 4, 0.0};
  std::array<std::array<double, 2>, 24> out{};
  for (std::size_t k = 0; k < 24; ++k) {
    const std::size_t q = k / 6;  // which quarter turn
    const std::size_t m = k % 6;
    const double c = quarter[m];
    const double s = quarter[6 - m];
    // Turning by q quarter turns maps (c, s) to (-s, c) each time.
    const std::array<std::array<double, 2>, 4> turned{{{c, s}, {-s, c}, {-c, -s}, {s, -c}}};
    out[k] = turned[q];
  }
  return out;
}

// Offsets of the preferred direction tried in order: 0, +15, -15, +30, -30, ..., 180 degrees.
std::array<std::size_t, 24> direction_order() {
  std::array<std::size_t, 24> out{};
  out[0] = 0;
  for (std::size_t i = 1; i < 24; ++i) out[i] = i % 2 == 1 ? (i + 1) / 2 : 24 - i / 2;
  return out;
}

// Gaps between the tip and the near side of the text, in points, nearest first.
constexpr std::array<double, 8> ring_gaps{1.0, 2.5, 4.5, 7.0, 10.0, 14.0, 19.0, 25.0};

int priority(role part) {
  switch (part) {
    case role::world_axis: return 0;
    case role::body_axis: return 1;
    default: return 2;
  }
}

// How far from the tip, along unit direction (ex, ey), to put the centre of a box with half
// sides hw and hh so that the whole box lies `gap` or more beyond the tip in that direction.
// Measured along the direction, not as the nearest distance: a label moved off the axis's
// end then stacks above or below the text already there instead of sitting beside it on one
// line, where the two would read as one phrase ("x heading axis").
double reach(double ex, double ey, double hw, double hh, double gap) {
  return gap + hw * std::fabs(ex) + hh * std::fabs(ey);
}

// The `at` points to try for l after its preferred spot: for each gap, the text's box
// (measured as m around `at`) that far beyond the tip, in directions around the tip starting
// with the preferred one.
std::vector<point> ring_spots(const label& l, const rect& m) {
  static const auto unit = directions();
  static const auto order = direction_order();
  std::vector<point> out;
  out.reserve(ring_gaps.size() * order.size());
  const double hw = m.w / 2;
  const double hh = m.h / 2;
  const point centre_from_at{m.x + hw, m.y + hh};
  // The preferred direction: from the tip to the preferred spot, or up for a spot on the tip.
  double px = l.at.x + centre_from_at.x - l.tip.x;
  double py = l.at.y + centre_from_at.y - l.tip.y;
  const double n = std::hypot(px, py);
  if (n < 1e-6) {
    px = 0;
    py = -1;
  } else {
    px /= n;
    py /= n;
  }
  for (const double gap : ring_gaps)
    for (const std::size_t k : order) {
      const double ex = px * unit[k][0] - py * unit[k][1];
      const double ey = px * unit[k][1] + py * unit[k][0];
      const double t = reach(ex, ey, hw, hh, gap);
      out.push_back({l.tip.x + t * ex - centre_from_at.x, l.tip.y + t * ey - centre_from_at.y});
    }
  return out;
}

}  // namespace

rect text_box(const label& l, const text_measurer& measure) {
  const rect m = measure(l.text, l.size, l.italic);
  return {l.at.x + m.x, l.at.y + m.y, m.w, m.h};
}

void place_labels(figure& fig, const text_measurer& measure) {
  std::vector<std::size_t> order;
  for (int rank = 0; rank <= 2; ++rank)
    for (std::size_t i = 0; i < fig.labels.size(); ++i)
      if (priority(fig.labels[i].part) == rank) order.push_back(i);

  std::vector<rect> placed;
  for (const std::size_t i : order) {
    label& l = fig.labels[i];
    const rect m = measure(l.text, l.size, l.italic);
    auto is_free = [&](const rect& box) {
      for (const rect& other : placed)
        if (overlaps(box, other, label_clearance)) return false;
      for (const label& any : fig.labels)
        if (overlaps(box, any.tip_zone, label_clearance)) return false;
      return true;
    };
    // The preferred spot is kept whenever it is free and inside the picture: the figure chose
    // it. (In the small cells of fine grids a spot beyond the tip can fall outside the cell.)
    const rect preferred = text_box(l, measure);
    const bool preferred_free = is_free(preferred);
    if (!preferred_free || !inside(preferred, fig.box)) {
      // Else the first free spot of the best kind: 0 inside the box and off the drawing,
      // 1 inside the box, 2 outside it but off the drawing, 3 outside it and on the drawing.
      std::optional<point> best;
      int best_kind = 4;
      for (const point& at : ring_spots(l, m)) {
        const rect box{at.x + m.x, at.y + m.y, m.w, m.h};
        if (!is_free(box)) continue;
        const int kind = (inside(box, fig.box) ? 0 : 2) + (covers_drawing(fig, box) ? 1 : 0);
        if (kind < best_kind) {
          best = at;
          best_kind = kind;
        }
        if (kind == 0) break;
      }
      // A spot outside the picture is no better than the preferred one when that is free.
      if (best && !(preferred_free && best_kind >= 2)) l.at = *best;
    }
    placed.push_back(text_box(l, measure));
  }
}

}  // namespace rotproof::handout
