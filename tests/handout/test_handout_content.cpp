// The handout's texts, symbolic matrix, singular pictures and page layout.
#include "handout_fixtures.hpp"
#include "report/handout_content.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <set>

using namespace rotproof;
using namespace rotproof::handout;

namespace {

std::string matrix_text(const convention& conv) {
  const symbolic_matrix m = symbolic_rotation(conv);
  std::string out = "[";
  for (std::size_t i = 0; i < 3; ++i) {
    out += i > 0 ? "], [" : "[";
    for (std::size_t j = 0; j < 3; ++j) out += (j > 0 ? ", " : "") + to_text(m[i][j], conv);
  }
  return out + "]]";
}

bool overlaps(const rect& a, const rect& b) {
  return a.x < b.right() && b.x < a.right() && a.y < b.bottom() && b.y < a.bottom();
}

bool inside_page(const rect& r) {
  return r.x >= page_margin - 1e-9 && r.y >= page_margin - 1e-9 && r.right() <= page_width - page_margin + 1e-9 &&
         r.bottom() <= page_height - page_margin + 1e-9;
}

}  // namespace

TEST_CASE("the symbolic matrix is the stated closed form", "[handout][content]") {
  // proofs/theorem.hpp: heading_attitude_bank_closed_form, as stated there.
  CHECK(matrix_text(heading_attitude_bank()) ==
        "[[ch*ca, -ch*sa*cb + sh*sb, ch*sa*sb + sh*cb], [sa, ca*cb, -ca*sb], "
        "[-sh*ca, sh*sa*cb + ch*sb, -sh*sa*sb + ch*cb]]");
  CHECK(matrix_text(find_convention("heading-attitude-bank", true)) ==
        "[[ch*ca, sa, -sh*ca], [-ch*sa*cb + sh*sb, ca*cb, sh*sa*cb + ch*sb], "
        "[ch*sa*sb + sh*cb, -ca*sb, -sh*sa*sb + ch*cb]]");
  // Extrinsic roll-pitch-yaw: R = Rz(yaw) Ry(pitch) Rx(roll).
  CHECK(matrix_text(find_convention("roll-pitch-yaw")) ==
        "[[cp*cy, -cr*sy + sr*sp*cy, sr*sy + cr*sp*cy], [cp*sy, cr*cy + sr*sp*sy, -sr*cy + cr*sp*sy], "
        "[-sp, sr*cp, cr*cp]]");
  const symbolic_matrix m = symbolic_rotation(heading_attitude_bank());
  CHECK(to_latex(m[0][1], heading_attitude_bank()) == "-c_{h} s_{a} c_{b} + s_{h} s_{b}");
  CHECK(to_text(symbolic_entry{}, heading_attitude_bank()) == "0");
}

TEST_CASE("exact values print with the radical sign", "[handout][content]") {
  CHECK(display(exact(0)) == "0");
  CHECK(display(rational(-1, 2)) == "-1/2");
  CHECK(display(exact::sqrt_of(2) * rational(1, 2)) == "\xE2\x88\x9A" "2/2");
  CHECK(display(cos_degrees(15)) == "(\xE2\x88\x9A" "2 + \xE2\x88\x9A" "6)/4");
  // Nested radicals (steps of 7.5 degrees) keep their parentheses.
  CHECK(display(exact::nested_root()) == "\xE2\x88\x9A" "(2 + \xE2\x88\x9A" "2)");
}

TEST_CASE("first page: convention, rotation order, matrix and singular cases from the table", "[handout][content]") {
  const handout_content& content = test::hab_handout();
  const intro_page& intro = content.intro;
  CHECK(intro.title == "Euler angles: heading-attitude-bank");
  REQUIRE(intro.steps.size() == 3);
  CHECK(intro.steps[0].rfind("1. heading: about the aeroplane's y axis", 0) == 0);
  CHECK(intro.steps[1].rfind("2. attitude: about the new z axis", 0) == 0);
  CHECK(intro.steps[2].rfind("3. bank: about the newest x axis (through the nose)", 0) == 0);
  CHECK(intro.product == "R = Ry(heading) Rz(attitude) Rx(bank)");
  CHECK(intro.step_figures.size() == 4);
  CHECK(intro.singular_text.find("attitude = -90 or 90") != std::string::npos);
  CHECK(intro.singular_text.find("bank = 0") != std::string::npos);
  CHECK(intro.singular_text.find("8 of the 24") != std::string::npos);
  CHECK(intro.summary.rfind("64 grid combinations", 0) == 0);
  // One picture per singular value of attitude; in each the heading axis and the bank axis
  // are drawn on one line (that is the point of the picture).
  REQUIRE(intro.singular_figures.size() == 2);
  CHECK(intro.singular_figures[0].caption.find("only heading - bank") != std::string::npos);  // attitude -90
  CHECK(intro.singular_figures[1].caption.find("only heading + bank") != std::string::npos);  // attitude 90
  for (const captioned_figure& f : intro.singular_figures) {
    std::vector<const segment*> axes;
    for (const segment& s : f.picture.segments)
      if (s.part == role::rotation_axis) axes.push_back(&s);
    REQUIRE(axes.size() == 2);
    const double ax = axes[0]->to.x - axes[0]->from.x, ay = axes[0]->to.y - axes[0]->from.y;
    const double bx = axes[1]->to.x - axes[1]->from.x, by = axes[1]->to.y - axes[1]->from.y;
    CHECK(std::fabs(ax * by - ay * bx) < 1e-9 * std::hypot(ax, ay) * std::hypot(bx, by));
    CHECK(std::hypot(ax, ay) > 10);
  }
}

TEST_CASE("a non-singular table would have said so: the singular test is data-driven", "[handout][content]") {
  orientation_table table = test::hab_table();
  table.orientations.erase(std::remove_if(table.orientations.begin(), table.orientations.end(),
                                          [](const orientation& o) { return o.singular; }),
                           table.orientations.end());
  const handout_content content = build_handout(table, heading_attitude_bank(), test::label_measurer());
  CHECK(content.intro.singular_figures.empty());
  CHECK(content.intro.singular_text == "No orientation of this grid is singular.");
}

TEST_CASE("cells: canonical angles, exact matrix, quaternion, axis-angle, singular mark", "[handout][content]") {
  const handout_content& content = test::hab_handout();
  const auto& table = test::hab_table();
  std::size_t singular = 0;
  for (std::size_t n = 0; n < content.cells.size(); ++n) {
    const cell& c = content.cells[n];
    const orientation& o = table.orientations[n];
    CHECK(c.index == o.index);
    CHECK(c.singular == o.singular);
    singular += c.singular ? 1 : 0;
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t j = 0; j < 3; ++j) CHECK(c.matrix[i][j] == display(o.matrix[i][j]));
  }
  CHECK(singular == 8);
  const cell& six = content.cells[5];
  CHECK(six.title == "6  heading 90, attitude 90, bank 0");
  CHECK(six.quaternion == "q = (1/2, 1/2, 1/2, 1/2)");
  CHECK(six.axis_angle == "axis (\xE2\x88\x9A" "3/3, \xE2\x88\x9A" "3/3, \xE2\x88\x9A" "3/3), angle 120\xC2\xB0");
}

TEST_CASE("layout: 3 pages, 12 cells to a page, inside the margins, no overlaps", "[handout][layout]") {
  const page_layout layout = layout_pages(test::hab_handout());
  CHECK(layout.columns == 3);
  CHECK(layout.rows == 4);
  REQUIRE(layout.pages.size() == 3);
  CHECK(layout.pages[0].cells.empty());
  std::vector<int> seen;
  for (const page& p : layout.pages) {
    for (std::size_t i = 0; i < p.cells.size(); ++i) {
      CHECK(inside_page(p.cells[i]));
      for (std::size_t j = i + 1; j < p.cells.size(); ++j) CHECK_FALSE(overlaps(p.cells[i], p.cells[j]));
      // Each cell's picture lies inside its cell.
      const rect& box = p.figures[i].box;
      CHECK(box.x >= p.cells[i].x);
      CHECK(box.right() <= p.cells[i].right());
      CHECK(box.bottom() <= p.cells[i].bottom());
    }
    seen.insert(seen.end(), p.cell_indices.begin(), p.cell_indices.end());
    for (const paragraph& par : p.paragraphs) CHECK(inside_page(par.box));
  }
  std::vector<int> expected(24);
  for (int i = 0; i < 24; ++i) expected[static_cast<std::size_t>(i)] = i + 1;
  CHECK(seen == expected);
}

TEST_CASE("layout: more cells make more pages, longer values fewer columns", "[handout][layout]") {
  handout_content content = test::hab_handout();
  const cell model = content.cells[5];
  content.cells.clear();
  for (int i = 0; i < 50; ++i) {
    cell c = model;
    c.index = i + 1;
    content.cells.push_back(c);
  }
  page_layout layout = layout_pages(content);
  CHECK(layout.pages.size() == 1 + (50 + 11) / 12);
  // Sums of radicals in every entry (as a finer grid would give) do not fit three abreast.
  for (cell& c : content.cells) {
    for (auto& row : c.matrix)
      for (auto& entry : row) entry = "-(\xE2\x88\x9A" "2 + \xE2\x88\x9A" "6)/4";
    c.quaternion = "q = ((\xE2\x88\x9A" "2 + \xE2\x88\x9A" "6)/4, (\xE2\x88\x9A" "2 - \xE2\x88\x9A" "6)/4, -(\xE2\x88\x9A" "2 + \xE2\x88\x9A" "6)/4, 0)";
  }
  layout = layout_pages(content);
  CHECK(layout.columns < 3);
  const auto per_page = static_cast<std::size_t>(layout.columns * layout.rows);
  CHECK(layout.pages.size() == 1 + (50 + per_page - 1) / per_page);
  for (const page& p : layout.pages)
    for (std::size_t i = 0; i < p.cells.size(); ++i) {
      CHECK(inside_page(p.cells[i]));
      for (std::size_t j = i + 1; j < p.cells.size(); ++j) CHECK_FALSE(overlaps(p.cells[i], p.cells[j]));
    }
}

TEST_CASE("every convention gets a handout: proper Euler and extrinsic sequences", "[handout][content]") {
  for (const std::string name : {"ZXZ", "xyz"}) {
    const convention conv = find_convention(name);
    const orientation_table table = build_orientation_table(conv);
    const handout_content content = build_handout(table, conv, test::label_measurer());
    INFO(name);
    CHECK(content.cells.size() == 24);
    CHECK(content.intro.steps.size() == 3);
    CHECK_FALSE(content.intro.singular_figures.empty());
    for (const captioned_figure& f : content.intro.singular_figures) {
      std::vector<const segment*> axes;
      for (const segment& s : f.picture.segments)
        if (s.part == role::rotation_axis) axes.push_back(&s);
      REQUIRE(axes.size() == 2);
      const double cross = (axes[0]->to.x - axes[0]->from.x) * (axes[1]->to.y - axes[1]->from.y) -
                           (axes[0]->to.y - axes[0]->from.y) * (axes[1]->to.x - axes[1]->from.x);
      CHECK(std::fabs(cross) < 1e-6);
    }
  }
  CHECK(build_handout(build_orientation_table(find_convention("xyz")), find_convention("xyz"), test::label_measurer())
            .intro.steps[0]
            .find("the fixed world X axis") != std::string::npos);
}

namespace {

// Where a text run ends on the right, by the layout's own width estimate.
double right_edge(const text_run& t) {
  const double width = estimated_width(t.text, t.size);
  return t.anchor == align::left ? t.at.x + width : t.anchor == align::right ? t.at.x : t.at.x + width / 2;
}

}  // namespace

TEST_CASE("finer grids: the axis keeps its root, an off-lattice angle its arccos, every line fits its cell",
          "[handout][layout]") {
  const convention& conv = heading_attitude_bank();
  const orientation_table table = build_orientation_table(conv, 45);
  const handout_content content = build_handout(table, conv, test::label_measurer());
  bool saw_root = false;
  bool saw_arccos = false;
  for (std::size_t n = 0; n < content.cells.size(); ++n) {
    const axis_angle& aa = table.orientations[n].rotation;
    const std::string& text = content.cells[n].axis_angle;
    if (!(aa.root == exact(1))) {
      saw_root = true;
      // The unit axis is (a, b, c) sqrt(r): without the root the printed axis is not unit.
      CHECK(text.find(") \xE2\x88\x9A") != std::string::npos);
    }
    if (!aa.angle_known) {
      saw_arccos = true;
      CHECK(text.find("angle arccos(" + display(aa.cos_angle) + ")") != std::string::npos);
    } else {
      CHECK(text.find("angle " + std::to_string(aa.angle_degrees) + "\xC2\xB0") != std::string::npos);
    }
  }
  CHECK(saw_root);
  CHECK(saw_arccos);

  // Every text run that starts inside a cell ends inside it too (long quaternions wrap).
  const page_layout layout = layout_pages(content);
  std::size_t checked = 0;
  for (const page& p : layout.pages) {
    if (p.cells.empty()) continue;  // the first page explains the convention
    for (const text_run& t : p.texts) {
      for (const rect& cell_box : p.cells) {
        if (t.at.x < cell_box.x || t.at.x > cell_box.right() || t.at.y < cell_box.y || t.at.y > cell_box.bottom()) continue;
        CHECK(right_edge(t) <= cell_box.right());
        ++checked;
      }
    }
    for (const bracket& b : p.brackets) {
      bool inside = false;
      for (const rect& cell_box : p.cells) inside = inside || (b.box.x >= cell_box.x && b.box.right() <= cell_box.right());
      CHECK(inside);
    }
  }
  CHECK(checked > 6 * content.cells.size());
}
