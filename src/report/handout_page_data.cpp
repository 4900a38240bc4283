/// @file
/// The interactive page's data: model, view and the exact values of every grid combination.
#include "report/handout_page.hpp"

#include "report/handout_content.hpp"
#include "report/handout_geometry.hpp"
#include "report/handout_html.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <map>
#include <stdexcept>
#include <unordered_map>

namespace rotproof::handout {
namespace {

using json = nlohmann::ordered_json;

// Body length unit as a fraction of the picture's smaller side: the cells' value, which keeps
// the axis labels inside the picture in every orientation.
constexpr double page_fill_fraction = 0.32;

std::string page_part_name(role part) {
  switch (part) {
    case role::fuselage: return "fuselage";
    case role::nose: return "nose";
    case role::right_wing: return "right-wing";
    case role::left_wing: return "left-wing";
    case role::right_tailplane: return "right-tailplane";
    case role::left_tailplane: return "left-tailplane";
    case role::fin: return "fin";
    default: return "other";
  }
}

std::string page_dash_name(dash style) {
  return style == dash::dashed ? "dashed" : style == dash::dotted ? "dotted" : "solid";
}

json page_model() {
  json parts = json::array();
  for (const body_polygon& p : aeroplane_model()) {
    const paint look = part_paint(p.part);
    json points = json::array();
    for (const vec3& v : p.points) points.push_back(json::array({v.x, v.y, v.z}));
    parts.push_back(json{{"part", page_part_name(p.part)},
                         {"points", std::move(points)},
                         {"fill", look.filled ? html_colour(look.fill) : "none"},
                         {"stroke", html_colour(look.stroke)},
                         {"width", look.width},
                         {"dash", page_dash_name(look.style)}});
  }
  return parts;
}

// Distinct strings once: the step-15 table repeats a few hundred values tens of thousands of
// times, and an index is a few bytes.
class string_pool {
 public:
  int index_of(const std::string& text) {
    const auto found = positions_.find(text);
    if (found != positions_.end()) return found->second;
    const int at = static_cast<int>(strings_.size());
    positions_.emplace(text, at);
    strings_.push_back(text);
    return at;
  }
  const std::vector<std::string>& strings() const { return strings_; }

 private:
  std::unordered_map<std::string, int> positions_;
  std::vector<std::string> strings_;
};

// Which of the first and third rotation axes coincide at a singular value of the middle angle,
// and in which sense: "heading + bank" when they point the same way (only the sum counts), else
// "heading - bank". The same rule as the handout's first page.
std::map<int, std::string> page_singular_families(const orientation_table& table, const convention& conv) {
  std::map<int, std::string> families;
  const auto first = static_cast<std::size_t>(conv.sequence[0]);
  const auto third = static_cast<std::size_t>(conv.sequence[2]);
  for (const orientation& o : table.orientations) {
    if (!o.singular || families.count(o.angles[1]) > 0) continue;
    const mat3 r = active_rotation(o, table.passive);
    // Intrinsic: the first axis is the world's and the third the body's (the column r e3);
    // extrinsic swaps the roles.
    double same = 0;
    for (std::size_t i = 0; i < 3; ++i) {
      const double first_axis = conv.kind == frame::intrinsic ? (first == i ? 1.0 : 0.0) : r[i][first];
      const double third_axis = conv.kind == frame::intrinsic ? r[i][third] : (third == i ? 1.0 : 0.0);
      same += first_axis * third_axis;
    }
    families[o.angles[1]] = table.angle_names[0] + (same > 0 ? " + " : " - ") + table.angle_names[2];
  }
  return families;
}

}  // namespace

bool page_step_supported(int step) { return step == 90 || step == 45 || step == 30 || step == 15; }

std::string handout_page_data(const orientation_table& table, const convention& conv) {
  if (!page_step_supported(table.step))
    throw std::invalid_argument("handout_page_data(): step " + std::to_string(table.step) + " is not drawn as a page");
  json data = json::object();
  data["convention"] = table.convention_name;
  data["id"] = table.convention_id;
  data["frame"] = table.frame;
  data["passive"] = table.passive;
  data["names"] = json::array({table.angle_names[0], table.angle_names[1], table.angle_names[2]});
  json axes = json::array();
  for (const axis a : conv.sequence) axes.push_back(static_cast<int>(a));
  data["axes"] = std::move(axes);
  data["product"] = "R = " + conv.product_string();
  data["step"] = table.step;
  data["view"] = json{{"azimuth", view_azimuth_degrees}, {"elevation", view_elevation_degrees}};
  data["axis_length"] = body_axis_length;
  data["fill"] = page_fill_fraction;
  data["model"] = page_model();
  json families = json::object();
  for (const auto& [middle, text] : page_singular_families(table, conv)) families[std::to_string(middle)] = text;
  data["families"] = std::move(families);

  // Each orientation as one flat row: table index, the three canonical angles, singular (0/1),
  // the matrix row by row, the quaternion (w, x, y, z), the axis, the angle in degrees (-1 when
  // it is not a multiple of 15) and its exact cosine; strings as indices into "strings".
  string_pool pool;
  json rows = json::array();
  for (const orientation& o : table.orientations) {
    json row = json::array({o.index, o.angles[0], o.angles[1], o.angles[2], o.singular ? 1 : 0});
    for (const auto& matrix_row : o.matrix)
      for (const exact& entry : matrix_row) row.push_back(pool.index_of(entry.to_string()));
    for (const exact* part : {&o.q.w, &o.q.x, &o.q.y, &o.q.z}) row.push_back(pool.index_of(part->to_string()));
    for (int i = 0; i < 3; ++i) row.push_back(pool.index_of(axis_component(o.rotation, i)));
    row.push_back(o.rotation.angle_known ? o.rotation.angle_degrees : -1);
    row.push_back(pool.index_of(o.rotation.cos_angle.to_string()));
    rows.push_back(std::move(row));
  }

  // grid[(i * n + j) * n + k] is the row of the combination (i, j, k) * step, angles in [0, 360).
  const int n = 360 / table.step;
  std::vector<int> grid(static_cast<std::size_t>(n) * static_cast<std::size_t>(n) * static_cast<std::size_t>(n), -1);
  for (std::size_t r = 0; r < table.orientations.size(); ++r)
    for (const auto& c : table.orientations[r].combinations) {
      const auto at = static_cast<std::size_t>(((c[0] / table.step) * n + c[1] / table.step) * n + c[2] / table.step);
      grid.at(at) = static_cast<int>(r);
    }
  for (const int r : grid)
    if (r < 0) throw std::logic_error("handout_page_data(): a grid combination has no orientation");
  data["strings"] = pool.strings();
  data["orientations"] = std::move(rows);
  data["grid"] = std::move(grid);
  return data.dump();
}

}  // namespace rotproof::handout
