// The drawings: what each aeroplane shows is R x, R y, R z under the documented projection.
#include "handout_fixtures.hpp"
#include "report/handout_geometry.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <set>

using namespace rotproof;
using namespace rotproof::handout;
using rotproof::test::column;
using rotproof::test::documented_view;

namespace {

bool is_aeroplane_part(role r) {
  return r == role::fuselage || r == role::nose || r == role::right_wing || r == role::left_wing ||
         r == role::right_tailplane || r == role::left_tailplane || r == role::fin;
}

const segment& body_axis(const figure& fig, int k) {
  const auto found = std::find_if(fig.segments.begin(), fig.segments.end(),
                                  [k](const segment& s) { return s.part == role::body_axis && s.index == k; });
  REQUIRE(found != fig.segments.end());
  return *found;
}

// Page position of world vector w under the documented view (page y points down).
point expected_at(const figure& fig, double length, const std::array<double, 3>& w) {
  const auto uv = documented_view(w[0], w[1], w[2]);
  return {fig.center.x + length * uv[0], fig.center.y - length * uv[1]};
}

// Checks every drawn thing of one aeroplane against the exact matrix (active rotation r).
void check_figure(const figure& fig, const exact_matrix& m, bool transposed, const std::string& what) {
  INFO(what);
  for (std::size_t k = 0; k < 3; ++k) {
    const auto world = column(m, k, transposed);  // R e_k: nose, top, right wing
    const segment& s = body_axis(fig, static_cast<int>(k));
    const point tip = expected_at(fig, body_axis_length * fig.scale, world);
    CHECK(s.from.x == Approx(fig.center.x));
    CHECK(s.from.y == Approx(fig.center.y));
    CHECK(s.to.x == Approx(tip.x).margin(1e-9));
    CHECK(s.to.y == Approx(tip.y).margin(1e-9));
  }
  // The nose cone's tip is body (1, 0, 0): drawn at R x. The fin and wing vertices follow R too.
  const mat3 r = [&] {
    mat3 out{};
    for (std::size_t k = 0; k < 3; ++k) {
      const auto c = column(m, k, transposed);
      for (std::size_t i = 0; i < 3; ++i) out[i][k] = c[i];
    }
    return out;
  }();
  const auto& model = aeroplane_model();
  std::vector<bool> used(fig.polygons.size(), false);
  for (const body_polygon& part : model) {
    std::vector<point> want;
    for (const vec3& p : part.points) {
      const vec3 w = r * p;
      want.push_back(expected_at(fig, fig.scale, {w.x, w.y, w.z}));
    }
    bool matched = false;
    for (std::size_t i = 0; i < fig.polygons.size() && !matched; ++i) {
      const polygon& drawn = fig.polygons[i];
      if (used[i] || drawn.part != part.part || drawn.points.size() != want.size()) continue;
      bool same = true;
      for (std::size_t j = 0; j < want.size(); ++j)
        same = same && std::fabs(drawn.points[j].x - want[j].x) < 1e-9 && std::fabs(drawn.points[j].y - want[j].y) < 1e-9;
      if (same) used[i] = matched = true;
    }
    CHECK(matched);
  }
  // Painter's order: the aeroplane's parts are drawn from far to near.
  double last = -1e9;
  for (const polygon& p : fig.polygons) {
    if (!is_aeroplane_part(p.part)) continue;
    CHECK(p.depth >= last);
    last = p.depth;
  }
}

}  // namespace

TEST_CASE("the documented view: x right and down a little, y up, z down-left", "[handout][geometry]") {
  const projected x = project({1, 0, 0});
  const projected y = project({0, 1, 0});
  const projected z = project({0, 0, 1});
  CHECK(x.u == Approx(std::sqrt(3.0) / 2));
  CHECK(x.v == Approx(-0.5 * std::sin(20 * 3.14159265358979323846 / 180)));
  CHECK(y.u == Approx(0).margin(1e-12));
  CHECK(y.v == Approx(std::cos(20 * 3.14159265358979323846 / 180)));
  CHECK(z.u == Approx(-0.5));
  CHECK(z.v < 0);
  // Depth is the third axis of the same orthonormal view: the three rows are orthonormal.
  CHECK(x.u * x.u + y.u * y.u + z.u * z.u == Approx(1));
  CHECK(x.depth * x.depth + y.depth * y.depth + z.depth * z.depth == Approx(1));
  CHECK(x.u * x.depth + y.u * y.depth + z.u * z.depth == Approx(0).margin(1e-12));
  // No world axis is seen end-on, so no 90-degree orientation hides a body axis.
  for (const projected& p : {x, y, z}) CHECK(std::hypot(p.u, p.v) > 0.3);
}

TEST_CASE("the aeroplane model: nose at +x, fin up, right wing at +z", "[handout][geometry]") {
  std::set<role> parts;
  for (const body_polygon& part : aeroplane_model()) {
    parts.insert(part.part);
    for (const vec3& p : part.points) {
      CHECK(p.x <= 1.0);
      if (part.part == role::right_wing || part.part == role::right_tailplane) CHECK(p.z > 0);
      if (part.part == role::left_wing || part.part == role::left_tailplane) CHECK(p.z < 0);
      if (part.part == role::fin) {
        CHECK(p.y > 0);
        CHECK(p.x < -0.5);  // at the tail
      }
    }
    if (part.part == role::nose) CHECK(part.points[0].x == 1.0);
  }
  CHECK(parts.size() == 7);
  // Grey prints: the three parts that tell the sides apart differ in luminance by >= 0.1,
  // and the left wing's outline is dashed on top of that.
  auto luminance = [](role r) {
    const rgb c = part_paint(r).fill;
    return 0.299 * c.r + 0.587 * c.g + 0.114 * c.b;
  };
  CHECK(std::fabs(luminance(role::right_wing) - luminance(role::fin)) >= 0.1);
  CHECK(std::fabs(luminance(role::left_wing) - luminance(role::fin)) >= 0.1);
  CHECK(std::fabs(luminance(role::left_wing) - luminance(role::right_wing)) >= 0.4);
  CHECK(luminance(role::nose) < 0.15);
  CHECK(part_paint(role::left_wing).style == dash::dashed);
  CHECK(part_paint(role::right_wing).style == dash::solid);
}

TEST_CASE("each cell draws nose, top and right wing at R x, R y, R z of its exact matrix", "[handout][geometry]") {
  const auto& table = test::hab_table();
  const auto& content = test::hab_handout();
  REQUIRE(content.cells.size() == table.orientations.size());
  REQUIRE(content.cells.size() == 24);
  for (std::size_t n = 0; n < content.cells.size(); ++n)
    check_figure(content.cells[n].picture, table.orientations[n].matrix, false,
                 "orientation " + std::to_string(table.orientations[n].index));
}

TEST_CASE("a passive convention's aeroplane moves by the transpose", "[handout][geometry]") {
  const convention conv = find_convention("heading-attitude-bank", true);
  const orientation_table table = build_orientation_table(conv);
  const handout_content content = build_handout(table, conv, test::label_measurer());
  REQUIRE(content.passive);
  std::size_t non_symmetric = 0;
  for (std::size_t n = 0; n < content.cells.size(); ++n) {
    const exact_matrix& m = table.orientations[n].matrix;
    check_figure(content.cells[n].picture, m, true, "passive orientation " + std::to_string(n + 1));
    if (m != transpose(m)) ++non_symmetric;
  }
  CHECK(non_symmetric > 0);  // the check above would pass untransposed otherwise
}

TEST_CASE("an aeroplane is the same picture wherever it is placed", "[handout][geometry]") {
  const figure& fig = test::hab_handout().cells[13].picture;
  const figure moved = translated(fig, 100, 200);
  CHECK(moved.center.x == Approx(fig.center.x + 100));
  CHECK(moved.polygons[3].points[1].y == Approx(fig.polygons[3].points[1].y + 200));
  CHECK(moved.segments[2].to.x == Approx(fig.segments[2].to.x + 100));
  CHECK(moved.labels[0].at.y == Approx(fig.labels[0].at.y + 200));
}

TEST_CASE("a finer grid: step 45 gives more cells and pages, each drawn at its exact matrix", "[handout][geometry]") {
  const orientation_table table = build_orientation_table(heading_attitude_bank(), 45);
  const handout_content content = build_handout(table, heading_attitude_bank(), test::label_measurer());
  REQUIRE(content.cells.size() == table.orientations.size());
  REQUIRE(content.cells.size() > 24);
  for (std::size_t n = 0; n < content.cells.size(); ++n)
    check_figure(content.cells[n].picture, table.orientations[n].matrix, false,
                 "step 45, orientation " + std::to_string(n + 1));
  const page_layout layout = layout_pages(content);
  const std::size_t per_page = static_cast<std::size_t>(layout.columns * layout.rows);
  CHECK(layout.pages.size() == 1 + (content.cells.size() + per_page - 1) / per_page);
  for (const page& p : layout.pages)
    for (std::size_t i = 0; i < p.cells.size(); ++i) {
      CHECK(p.cells[i].bottom() <= page_height - page_margin);
      for (std::size_t j = i + 1; j < p.cells.size(); ++j)
        CHECK_FALSE((p.cells[i].y < p.cells[j].bottom() && p.cells[j].y < p.cells[i].bottom() &&
                     p.cells[i].x < p.cells[j].right() && p.cells[j].x < p.cells[i].right()));
    }
}
