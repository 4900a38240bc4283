// Label placement: in every picture of every handout no two texts overlap and no text covers an arrow tip.
#include "handout_fixtures.hpp"
#include "report/handout_html.hpp"
#include "report/handout_labels.hpp"
#include "report/handout_tikz.hpp"

#include <cairo-pdf.h>
#include <cairo.h>
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <tuple>

using namespace rotproof;
using namespace rotproof::handout;

namespace {

cairo_status_t ignore_pdf_bytes(void*, const unsigned char*, unsigned int) { return CAIRO_STATUS_SUCCESS; }

// Ink boxes measured here with cairo itself, from how handout_cairo draws a label (DejaVu Sans
// on a PDF surface, the advance centred on `at`, the baseline 0.35 em below it), so that a
// slip in the library's measurer cannot hide a collision.
class ink_meter {
 public:
  ink_meter()
      : surface_(cairo_pdf_surface_create_for_stream(ignore_pdf_bytes, nullptr, 100, 100), cairo_surface_destroy),
        cr_(cairo_create(surface_.get()), cairo_destroy) {
    REQUIRE(cairo_status(cr_.get()) == CAIRO_STATUS_SUCCESS);
  }
  // The box relative to `at`.
  rect relative(const std::string& text, double size, bool italic) {
    const auto key = std::make_tuple(text, size, italic);
    auto found = cache_.find(key);
    if (found == cache_.end()) {
      cairo_select_font_face(cr_.get(), "DejaVu Sans", italic ? CAIRO_FONT_SLANT_ITALIC : CAIRO_FONT_SLANT_NORMAL,
                             CAIRO_FONT_WEIGHT_NORMAL);
      cairo_set_font_size(cr_.get(), size);
      cairo_text_extents_t e;
      cairo_text_extents(cr_.get(), text.c_str(), &e);
      found = cache_.emplace(key, rect{-e.x_advance / 2 + e.x_bearing, 0.35 * size + e.y_bearing, e.width, e.height}).first;
    }
    return found->second;
  }
  rect box(const label& l) {
    const rect r = relative(l.text, l.size, l.italic);
    return {l.at.x + r.x, l.at.y + r.y, r.w, r.h};
  }

 private:
  std::unique_ptr<cairo_surface_t, void (*)(cairo_surface_t*)> surface_;
  std::unique_ptr<cairo_t, void (*)(cairo_t*)> cr_;
  std::map<std::tuple<std::string, double, bool>, rect> cache_;
};

ink_meter& meter() {
  static ink_meter m;
  return m;
}

std::size_t count_of(const std::string& text, const std::string& needle) {
  std::size_t n = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + needle.size())) ++n;
  return n;
}

bool boxes_overlap(const rect& a, const rect& b) {
  return a.x < b.right() && b.x < a.right() && a.y < b.bottom() && b.y < a.bottom();
}

std::string label_name(const label& l) {
  const char* what = l.part == role::body_axis ? "body axis" : l.part == role::world_axis ? "world axis" : "rotation axis";
  return "\"" + l.text + "\" (" + what + ")";
}

// The arrow tips of a figure: every arrow head's bounding box, and the labelled end of each
// rotation axis (a line without a head: half its dotted width around the end), each with the
// label naming it.
std::vector<std::pair<rect, std::string>> arrow_tips(const figure& fig) {
  auto owner = [&fig](const point& tip) {
    for (const label& l : fig.labels)
      if (std::hypot(l.tip.x - tip.x, l.tip.y - tip.y) < 1e-9) return label_name(l);
    return std::string("an unlabelled axis");
  };
  std::vector<std::pair<rect, std::string>> tips;
  for (const polygon& p : fig.polygons) {
    if (p.part != role::arrow_head || p.points.empty()) continue;
    double left = p.points[0].x, top = p.points[0].y, right = left, bottom = top;
    for (const point& q : p.points) {
      left = std::min(left, q.x);
      top = std::min(top, q.y);
      right = std::max(right, q.x);
      bottom = std::max(bottom, q.y);
    }
    tips.push_back({{left, top, right - left, bottom - top}, owner(p.points[0])});
  }
  for (const label& l : fig.labels)
    if (l.part == role::rotation_axis) tips.push_back({{l.tip.x - 0.8, l.tip.y - 0.8, 1.6, 1.6}, label_name(l)});
  return tips;
}

// What is wrong with one picture's labels: texts that overlap, texts on an arrow tip.
std::vector<std::string> label_faults(const figure& fig) {
  std::vector<rect> boxes;
  for (const label& l : fig.labels) boxes.push_back(meter().box(l));
  std::vector<std::string> faults;
  for (std::size_t i = 0; i < boxes.size(); ++i)
    for (std::size_t j = i + 1; j < boxes.size(); ++j)
      if (boxes_overlap(boxes[i], boxes[j]))
        faults.push_back(label_name(fig.labels[i]) + " and " + label_name(fig.labels[j]) + " overlap");
  for (const auto& [zone, owner] : arrow_tips(fig))
    for (std::size_t i = 0; i < boxes.size(); ++i)
      if (boxes_overlap(boxes[i], zone)) faults.push_back(label_name(fig.labels[i]) + " covers the arrow tip of " + owner);
  // A text outside its picture runs into the caption or the next cell.
  for (std::size_t i = 0; i < boxes.size(); ++i)
    if (boxes[i].x < fig.box.x || boxes[i].y < fig.box.y || boxes[i].right() > fig.box.right() ||
        boxes[i].bottom() > fig.box.bottom())
      faults.push_back(label_name(fig.labels[i]) + " lies outside its picture");
  return faults;
}

struct label_sweep {
  std::size_t pictures = 0;
  std::size_t labels = 0;
  std::vector<std::string> faults;
};

// Checks every picture of a handout: page 1 (the body axes, the rotation steps, the singular
// cases) and every cell.
void sweep_handout(const handout_content& content, const std::string& name, label_sweep& out) {
  auto one = [&](const figure& f, const std::string& where) {
    ++out.pictures;
    out.labels += f.labels.size();
    for (const std::string& fault : label_faults(f)) out.faults.push_back(name + ", " + where + ": " + fault);
  };
  const intro_page& intro = content.intro;
  one(intro.body_axes.picture, "page 1, body axes");
  for (const captioned_figure& f : intro.step_figures) one(f.picture, "page 1, " + f.caption);
  for (const captioned_figure& f : intro.singular_figures)
    one(f.picture, "page 1, " + f.caption.substr(0, f.caption.find(':')));
  for (const cell& c : content.cells) one(c.picture, "cell " + c.title);
}

// All 48 conventions (24 active, 24 passive) at one grid step.
label_sweep sweep_every_convention(int step) {
  label_sweep out;
  for (const bool passive : {false, true})
    for (const convention& c : all_conventions()) {
      const convention conv = find_convention(c.id, passive);
      const orientation_table table = build_orientation_table(conv, step);
      sweep_handout(build_handout(table, conv, test::label_measurer()), conv.full_id() + ", step " + std::to_string(step),
                    out);
    }
  return out;
}

void require_clean(const label_sweep& sweep, std::size_t minimum_pictures) {
  std::string first;
  for (std::size_t k = 0; k < sweep.faults.size() && k < 12; ++k) first += "\n  " + sweep.faults[k];
  INFO(sweep.faults.size() << " faults in " << sweep.pictures << " pictures" << first);
  CHECK(sweep.faults.empty());
  // Every picture was looked at, and each has its six axis labels at least.
  CHECK(sweep.pictures >= minimum_pictures);
  CHECK(sweep.labels >= 6 * sweep.pictures);
}

bool has_fault(const label_sweep& sweep, const std::string& fault) {
  return std::find(sweep.faults.begin(), sweep.faults.end(), fault) != sweep.faults.end();
}

// A bare figure with the given labels, none of them with an arrow.
figure labels_only(std::vector<label> labels) {
  figure fig;
  fig.box = {0, 0, 100, 100};
  fig.labels = std::move(labels);
  return fig;
}

label loose_label(const std::string& text, point at, point tip, role part = role::body_axis) {
  return {at, text, 6.5, false, part, tip, {tip.x - 1, tip.y - 1, 2, 2}};
}

}  // namespace

TEST_CASE("the label check finds overlapping texts, texts on arrow tips and texts outside the picture", "[handout][labels]") {
  const figure apart = labels_only({loose_label("heading axis", {50, 20}, {50, 30}), loose_label("x", {50, 80}, {50, 70})});
  CHECK(label_faults(apart).empty());
  const figure on_top =
      labels_only({loose_label("heading axis", {50, 20}, {50, 30}), loose_label("x", {52, 21}, {50, 70})});
  CHECK(label_faults(on_top) == std::vector<std::string>{"\"heading axis\" (body axis) and \"x\" (body axis) overlap"});

  // A text on an arrow head: the head of the axis x names.
  figure arrow = labels_only({loose_label("x", {50, 80}, {50, 70}), loose_label("bank axis", {50, 69}, {50, 40})});
  arrow.polygons.push_back(arrow_head({50, 10}, {50, 70}, 3.5, {0, 0, 0}));
  const auto faults = label_faults(arrow);
  CHECK(std::find(faults.begin(), faults.end(), "\"bank axis\" (body axis) covers the arrow tip of \"x\" (body axis)") !=
        faults.end());

  // A text past the picture's right edge.
  const figure outside = labels_only({loose_label("heading axis", {99, 50}, {90, 50})});
  CHECK(label_faults(outside) == std::vector<std::string>{"\"heading axis\" (body axis) lies outside its picture"});
}

TEST_CASE("a label whose spot is taken moves to the next free one near its tip", "[handout][labels]") {
  // Two labels want the same spot beyond the same tip; the first keeps it, the second moves.
  figure fig = labels_only({loose_label("x", {50, 44}, {50, 50}), loose_label("heading axis", {50, 44}, {50, 50}, role::rotation_axis)});
  place_labels(fig, test::label_measurer());
  CHECK(fig.labels[0].at.x == 50);
  CHECK(fig.labels[0].at.y == 44);
  CHECK(label_faults(fig).empty());
  const rect moved = meter().box(fig.labels[1]);
  // Still near its tip, and beyond the text already there (stacked, not beside it on one line).
  const double dx = std::max({moved.x - 50, 0.0, 50 - moved.right()});
  const double dy = std::max({moved.y - 50, 0.0, 50 - moved.bottom()});
  CHECK(std::hypot(dx, dy) < 16);
  CHECK(moved.bottom() <= meter().box(fig.labels[0]).y);
  CHECK(moved.x >= 0);
  CHECK(moved.right() <= 100);

  // A free preferred spot is kept.
  figure free = labels_only({loose_label("x", {50, 44}, {50, 50}), loose_label("y", {20, 44}, {20, 50})});
  const figure before = free;
  place_labels(free, test::label_measurer());
  CHECK(free.labels[1].at.x == before.labels[1].at.x);
  CHECK(free.labels[1].at.y == before.labels[1].at.y);
}

TEST_CASE("labels left at their preferred spots collide on page 1 (the drawing before placement)", "[handout][labels]") {
  const handout_content old =
      build_handout(test::hab_table(), heading_attitude_bank(), test::label_measurer(), label_spots::preferred);
  label_sweep sweep;
  sweep_handout(old, "heading-attitude-bank", sweep);
  INFO(sweep.faults.size() << " faults");
  for (const std::string& fault : sweep.faults) UNSCOPED_INFO(fault);
  // The gimbal-lock pictures of issue 20: the rotation axis' name on the body x label.
  CHECK(has_fault(sweep, "heading-attitude-bank, page 1, attitude 90: \"x\" (body axis) and \"heading axis\" (rotation axis) overlap"));
  CHECK(has_fault(sweep, "heading-attitude-bank, page 1, attitude -90: \"x\" (body axis) and \"bank axis\" (rotation axis) overlap"));

  // Placed, the same handout is clean.
  label_sweep placed;
  sweep_handout(test::hab_handout(), "heading-attitude-bank", placed);
  require_clean(placed, 1 + 4 + 2 + 24);
}

TEST_CASE("no label collides in any picture of the 48 conventions at steps 90 and 45", "[handout][labels]") {
  // Per step: 48 page 1s of at least 5 pictures, and the cells (24 at step 90).
  require_clean(sweep_every_convention(90), 48 * (5 + 24));
  require_clean(sweep_every_convention(45), 48 * (5 + 24));
}

TEST_CASE("no label collides in any picture of the 48 conventions at step 15", "[handout][labels][exhaustive]") {
  require_clean(sweep_every_convention(15), 48 * (5 + 24));
}

TEST_CASE("the library's text measurer is cairo's ink box as the renderer draws it", "[handout][labels]") {
  std::size_t measured = 0;
  for (const cell& c : test::hab_handout().cells)
    for (const label& l : c.picture.labels) {
      const rect mine = meter().relative(l.text, l.size, l.italic);
      const rect theirs = test::label_measurer()(l.text, l.size, l.italic);
      INFO(l.text);
      CHECK(theirs.x == Approx(mine.x).margin(1e-9));
      CHECK(theirs.y == Approx(mine.y).margin(1e-9));
      CHECK(theirs.w == Approx(mine.w).margin(1e-9));
      CHECK(theirs.h == Approx(mine.h).margin(1e-9));
      CHECK(mine.w > 2);  // a real box, not an empty one
      ++measured;
    }
  CHECK(measured == 24 * 6);
}

TEST_CASE("the TikZ and HTML renderers draw a label where it was placed", "[handout][labels]") {
  const handout_content& placed = test::hab_handout();
  const handout_content old =
      build_handout(test::hab_table(), heading_attitude_bank(), test::label_measurer(), label_spots::preferred);
  // The attitude 90 picture: "heading axis" had to move.
  const figure& now = placed.intro.singular_figures[1].picture;
  const figure& before = old.intro.singular_figures[1].picture;
  auto heading_label = [](const figure& f) {
    const auto found = std::find_if(f.labels.begin(), f.labels.end(), [](const label& l) { return l.text == "heading axis"; });
    REQUIRE(found != f.labels.end());
    return *found;
  };
  const label moved = heading_label(now);
  const label preferred = heading_label(before);
  auto svg_text = [](const label& l, const rect& box) {
    return "<text x=\"" + two_decimals(l.at.x - box.x) + "\" y=\"" + two_decimals(l.at.y - box.y + 0.35 * l.size) + "\"";
  };
  auto tikz_node = [](const label& l, const rect& box) {
    return "] at (" + two_decimals(l.at.x - box.x) + "," + two_decimals(box.y - (l.at.y + 0.35 * l.size)) + ") {heading axis}";
  };
  REQUIRE(svg_text(moved, now.box) != svg_text(preferred, before.box));
  // The preferred spot is also that of the attitude -90 picture's "heading axis", which stays.
  const std::string at_preferred = svg_text(preferred, before.box) + " font-size=\"6.50\" text-anchor=\"middle\">heading axis";
  const std::string at_placed = svg_text(moved, now.box) + " font-size=\"6.50\" text-anchor=\"middle\">heading axis";
  const std::string html = handout_to_html(placed);
  const std::string old_html = handout_to_html(old);
  CHECK(count_of(html, at_placed) == 1);
  CHECK(count_of(html, at_preferred) == 1);
  CHECK(count_of(old_html, at_placed) == 0);
  CHECK(count_of(old_html, at_preferred) == 2);
  const std::string tex = handout_to_latex(placed);
  const std::string old_tex = handout_to_latex(old);
  CHECK(count_of(tex, tikz_node(moved, now.box)) == 1);
  CHECK(count_of(tex, tikz_node(preferred, before.box)) == 1);
  CHECK(count_of(old_tex, tikz_node(moved, now.box)) == 0);
  CHECK(count_of(old_tex, tikz_node(preferred, before.box)) == 2);
}
