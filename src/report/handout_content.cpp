/// @file
/// The handout's texts, figures and page layout, built from an orientation table.
#include "report/handout_content.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

namespace rotproof::handout {
namespace {

const char* const degree_sign = "\xC2\xB0";
const char* const radical_sign = "\xE2\x88\x9A";

const rgb black{0, 0, 0};
const rgb grey{0.6, 0.6, 0.6};

int axis_index(axis a) { return static_cast<int>(a); }
char axis_letter(axis a) { return "xyz"[axis_index(a)]; }

const char* axis_meaning(axis a) {
  switch (a) {
    case axis::x: return "through the nose";
    case axis::y: return "up, through the top";
    default: return "along the right wing";
  }
}

vec3 unit(int k) {
  vec3 e{};
  (k == 0 ? e.x : k == 1 ? e.y : e.z) = 1;
  return e;
}

double dot(const vec3& a, const vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

// "0.866 x - 0.500 z": a linear form with three decimals, zero terms left out.
std::string linear_form(const std::array<double, 3>& coefficients) {
  static const char* const names[3] = {"x", "y", "z"};
  std::string out;
  for (std::size_t k = 0; k < 3; ++k) {
    if (std::fabs(coefficients[k]) < 5e-4) continue;
    char number[32];
    std::snprintf(number, sizeof number, "%.3f", std::fabs(coefficients[k]));
    if (out.empty()) out += coefficients[k] < 0 ? "-" : "";
    else out += coefficients[k] < 0 ? " - " : " + ";
    out += std::string(number) + " " + names[k];
  }
  return out;
}

// The symbolic elementary rotation about `a` by angle number `angle`.
symbolic_matrix elementary(axis a, int angle) {
  const symbolic_entry zero{};
  const symbolic_entry one{{1, {}}};
  const symbolic_entry c{{1, {{false, angle}}}};
  const symbolic_entry s{{1, {{true, angle}}}};
  const symbolic_entry minus_s{{-1, {{true, angle}}}};
  switch (a) {
    case axis::x: return {{{one, zero, zero}, {zero, c, minus_s}, {zero, s, c}}};
    case axis::y: return {{{c, zero, s}, {zero, one, zero}, {minus_s, zero, c}}};
    default: return {{{c, minus_s, zero}, {s, c, zero}, {zero, zero, one}}};
  }
}

bool same_factors(const std::vector<symbolic_factor>& a, const std::vector<symbolic_factor>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](const symbolic_factor& p, const symbolic_factor& q) {
    return p.is_sin == q.is_sin && p.angle == q.angle;
  });
}

// Appends term, merging it with an equal monomial already present (the first keeps its place).
void accumulate(symbolic_entry& entry, const symbolic_term& term) {
  for (auto it = entry.begin(); it != entry.end(); ++it) {
    if (!same_factors(it->factors, term.factors)) continue;
    it->sign += term.sign;
    if (it->sign == 0) entry.erase(it);
    return;
  }
  entry.push_back(term);
}

symbolic_matrix multiply(const symbolic_matrix& a, const symbolic_matrix& b) {
  symbolic_matrix out{};
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j)
      for (std::size_t k = 0; k < 3; ++k)
        for (const symbolic_term& p : a[i][k])
          for (const symbolic_term& q : b[k][j]) {
            symbolic_term t{p.sign * q.sign, p.factors};
            t.factors.insert(t.factors.end(), q.factors.begin(), q.factors.end());
            std::stable_sort(t.factors.begin(), t.factors.end(),
                             [](const symbolic_factor& x, const symbolic_factor& y) { return x.angle < y.angle; });
            accumulate(out[i][j], t);
          }
  return out;
}

template <typename Factor>
std::string join_terms(const symbolic_entry& entry, Factor factor_text, const std::string& times) {
  if (entry.empty()) return "0";
  std::string out;
  for (std::size_t t = 0; t < entry.size(); ++t) {
    const symbolic_term& term = entry[t];
    const bool negative = term.sign < 0;
    if (t == 0) out += negative ? "-" : "";
    else out += negative ? " - " : " + ";
    const int magnitude = std::abs(term.sign);
    std::string product = magnitude != 1 || term.factors.empty() ? std::to_string(magnitude) : "";
    for (std::size_t f = 0; f < term.factors.size(); ++f) {
      if (!product.empty()) product += times;
      product += factor_text(term.factors[f]);
    }
    out += product;
  }
  return out;
}

captioned_figure caption(figure picture, std::string text) { return {std::move(picture), std::move(text)}; }

// The rotation matrices of the example sequence on page 1: after none, one, two, three steps.
std::array<mat3, 4> partial_products(const convention& conv, const std::array<double, 3>& degrees) {
  std::array<mat3, 4> out{identity3(), identity3(), identity3(), identity3()};
  for (std::size_t k = 0; k < 3; ++k) {
    const mat3 step = elementary_rotation(axis_index(conv.sequence[k]), degrees[k]);
    // Intrinsic: about the turned body axis, R = R1 R2 R3; extrinsic: about the world, R3 R2 R1.
    out[k + 1] = conv.kind == frame::intrinsic ? out[k] * step : step * out[k];
  }
  return out;
}

std::string signed_degrees(int degrees) { return std::to_string(degrees) + degree_sign; }

}  // namespace

symbolic_matrix symbolic_rotation(const convention& conv) {
  std::array<symbolic_matrix, 3> factors{};
  for (std::size_t k = 0; k < 3; ++k) factors[k] = elementary(conv.sequence[k], static_cast<int>(k));
  const symbolic_matrix active =
      compose(conv.kind, factors[0], factors[1], factors[2], [](const symbolic_matrix& a, const symbolic_matrix& b) {
        return multiply(a, b);
      });
  if (!conv.passive) return active;
  symbolic_matrix transposed{};
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) transposed[i][j] = active[j][i];
  return transposed;
}

mat3 active_rotation(const orientation& o, bool passive) {
  mat3 out{};
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) out[i][j] = passive ? o.matrix[j][i].to_double() : o.matrix[i][j].to_double();
  return out;
}

std::string to_text(const symbolic_entry& entry, const convention& conv) {
  return join_terms(
      entry,
      [&conv](const symbolic_factor& f) {
        return std::string(f.is_sin ? "s" : "c") + conv.angle_letters[static_cast<std::size_t>(f.angle)];
      },
      "*");
}

std::string to_latex(const symbolic_entry& entry, const convention& conv) {
  return join_terms(
      entry,
      [&conv](const symbolic_factor& f) {
        return std::string(f.is_sin ? "s" : "c") + "_{" + conv.angle_letters[static_cast<std::size_t>(f.angle)] + "}";
      },
      " ");
}

namespace {

// sqrt(n) -> √n and sqrt(2 + sqrt(2)) -> √(2 + √2), at any depth.
std::string radicals(const std::string& text) {
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    if (text.compare(i, 5, "sqrt(") != 0) {
      out += text[i++];
      continue;
    }
    std::size_t close = i + 5;
    for (int depth = 1; close < text.size(); ++close) {
      depth += text[close] == '(' ? 1 : text[close] == ')' ? -1 : 0;
      if (depth == 0) break;
    }
    const std::string inner = radicals(text.substr(i + 5, close - i - 5));
    const bool simple = inner.find_first_not_of("0123456789") == std::string::npos;
    out += radical_sign + (simple ? inner : "(" + inner + ")");
    i = close + 1;
  }
  return out;
}

}  // namespace

std::string display(const exact& value) { return radicals(value.to_string()); }

std::string display_tuple(const std::vector<const exact*>& values) {
  std::string out = "(";
  for (std::size_t i = 0; i < values.size(); ++i) out += (i > 0 ? ", " : "") + display(*values[i]);
  return out + ")";
}

handout_content build_handout(const orientation_table& table, const convention& conv, const text_measurer& measure,
                              label_spots spots) {
  handout_content content;
  content.convention_name = table.convention_name;
  content.angle_names = table.angle_names;
  content.step = table.step;
  content.passive = table.passive;
  const auto& names = table.angle_names;
  const auto count = table.orientations.size();
  const auto singular_count = std::count_if(table.orientations.begin(), table.orientations.end(),
                                            [](const orientation& o) { return o.singular; });

  // ---- first page ------------------------------------------------------------------------
  intro_page& intro = content.intro;
  intro.title = "Euler angles: " + table.convention_name;
  intro.subtitle = "The " + std::to_string(count) + " orientations of the " + std::to_string(table.step) +
                   "-degree grid, drawn, with exact matrices, quaternions and axis-angle pairs";

  figure axes = aeroplane_figure(identity3(), {0, 0, 250, 180}, {true, true, 0.34});
  static const char* const axis_names[3] = {"x  nose", "y  up (top)", "z  right wing"};
  for (std::size_t k = 0; k < 3; ++k) {
    axes.labels[k].text = axis_names[k];
    axes.labels[k].size = 8;
  }
  axes.labels[0].at.x += 14;  // keep the longer names clear of the arrow heads
  axes.labels[2].at.x -= 16;
  intro.body_axes = caption(std::move(axes), "The aeroplane at rest (all angles 0): body axes = world axes");

  intro.legend = {
      {role::nose, "nose: black cone at the tip of body axis x"},
      {role::fin, "fin: middle grey (blue), on top: it stands along body axis y"},
      {role::right_wing, "right wing and tailplane: dark (red), solid outline, along body axis z"},
      {role::left_wing, "left wing and tailplane: light (green), dashed outline"},
      {role::body_axis, "dashed arrows x, y, z: the aeroplane's own (body) axes"},
      {role::world_axis, "small grey tripod X, Y, Z: the fixed world axes (X forward, Y up, Z right)"},
  };
  const double az = view_azimuth_degrees * 3.14159265358979323846 / 180.0;
  const double el = view_elevation_degrees * 3.14159265358979323846 / 180.0;
  intro.projection_note =
      "Every picture uses one fixed orthographic view from the front-right and above (azimuth " +
      std::to_string(static_cast<int>(view_azimuth_degrees)) + degree_sign + ", elevation " +
      std::to_string(static_cast<int>(view_elevation_degrees)) + degree_sign + "): the world point (x, y, z) is drawn " +
      linear_form({std::cos(az), 0, std::sin(az)}) + " to the right and " +
      linear_form({std::sin(el) * std::sin(az), std::cos(el), -std::sin(el) * std::cos(az)}) +
      " up. So the drawn nose, top and right wing are R x, R y and R z (R the active rotation), seen from there.";

  for (std::size_t k = 0; k < 3; ++k) {
    const axis a = conv.sequence[k];
    std::string line = std::to_string(k + 1) + ". " + names[k] + ": about ";
    if (conv.kind == frame::intrinsic) {
      line += std::string(k == 0 ? "the aeroplane's " : k == 1 ? "the new " : "the newest ") + axis_letter(a) +
              " axis (" + axis_meaning(a) + ")" +
              (k == 0 ? ", which at the start is the world " + std::string(1, static_cast<char>(axis_letter(a) - 32))
                      : ", as turned by the rotation" + std::string(k == 1 ? "" : "s") + " before");
    } else {
      line += std::string("the fixed world ") + static_cast<char>(axis_letter(a) - 32) + " axis";
    }
    intro.steps.push_back(line + ".");
  }
  const std::array<double, 3> example{60, 30, 45};
  const std::array<mat3, 4> stages = partial_products(conv, example);
  for (std::size_t k = 0; k < 4; ++k) {
    figure stage = aeroplane_figure(stages[k], {0, 0, 125, 105}, {true, true, 0.33});
    std::string text = "start: all angles 0";
    if (k > 0) {
      const int turned = axis_index(conv.sequence[k - 1]);
      // The axis of step k in world coordinates: the body axis as turned so far (intrinsic;
      // the step leaves its own axis fixed), or the world axis itself (extrinsic).
      const vec3 about = conv.kind == frame::intrinsic ? stages[k] * unit(turned) : unit(turned);
      add_rotation_axis(stage, static_cast<int>(k - 1), about, dash::dotted, names[k - 1], true);
      text = "then " + names[k - 1] + " " + signed_degrees(static_cast<int>(example[k - 1]));
    }
    intro.step_figures.push_back(caption(std::move(stage), text));
  }

  intro.product = "R = " + conv.product_string();
  intro.matrix = symbolic_rotation(conv);
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) {
      intro.matrix_text[i][j] = to_text(intro.matrix[i][j], conv);
      intro.matrix_latex[i][j] = to_latex(intro.matrix[i][j], conv);
    }
  intro.matrix_note = "c and s are cos and sin; " + conv.angle_letters[0] + " = " + names[0] + ", " +
                      conv.angle_letters[1] + " = " + names[1] + ", " + conv.angle_letters[2] + " = " + names[2] +
                      (table.passive
                           ? ". These matrices are passive (frame rotations, the transposes of the active ones): "
                             "the rows of R are where the nose (x), the top (y) and the right wing (z) point."
                           : ". Rotations are active and right-handed and R acts on column vectors, so the columns "
                             "of R are where the nose (x), the top (y) and the right wing (z) point.");

  // Singular cases: the table's singular orientations with first and last angle 0 show each
  // distinct value of the middle angle once.
  std::set<int> middle_values;
  bool last_free = true;
  for (const orientation& o : table.orientations) {
    if (!o.singular) continue;
    middle_values.insert(o.angles[1]);
    if (o.angles[2] != 0) last_free = false;
  }
  if (middle_values.empty()) {
    intro.singular_text = "No orientation of this grid is singular.";
  } else {
    std::string values;
    for (int v : middle_values) values += (values.empty() ? "" : " or ") + std::to_string(v);
    const std::string& zeroed = names[last_free ? 2 : 0];
    intro.singular_text =
        "The angles are singular (gimbal lock) where " + names[1] + " = " + values + ": there the axis of the first "
        "rotation (" + names[0] + ") and the axis of the third (" + names[2] + ") lie on one line, so " + names[0] +
        " and " + names[2] + " turn about the same axis and only their sum or difference is determined: many angle "
        "triples give one orientation. The table then puts " + zeroed + " = 0. " + std::to_string(singular_count) +
        " of the " + std::to_string(count) + " orientations are singular; their cells have a thick dashed frame and "
        "say SINGULAR.";
    for (int v : middle_values) {
      const auto found = std::find_if(table.orientations.begin(), table.orientations.end(), [v](const orientation& o) {
        return o.singular && o.angles[1] == v && o.angles[0] == 0 && o.angles[2] == 0;
      });
      if (found == table.orientations.end()) continue;
      const mat3 r = active_rotation(*found, table.passive);
      figure pic = aeroplane_figure(r, {0, 0, 125, 110}, {true, true, 0.30});
      const int first = axis_index(conv.sequence[0]);
      const int third = axis_index(conv.sequence[2]);
      // Intrinsic: the first axis is the world's, the third the body's (R e3). Extrinsic
      // Y-Z-X with angles (a, b, c) is intrinsic X-Z-Y with (c, b, a): the roles swap.
      const vec3 first_axis = conv.kind == frame::intrinsic ? unit(first) : r * unit(first);
      const vec3 third_axis = conv.kind == frame::intrinsic ? r * unit(third) : unit(third);
      const bool same_sense = dot(first_axis, third_axis) > 0;
      add_rotation_axis(pic, 0, first_axis, dash::dashed, names[0] + " axis", true);
      add_rotation_axis(pic, 2, third_axis, dash::dotted, names[2] + " axis", !same_sense);
      intro.singular_figures.push_back(caption(
          std::move(pic), names[1] + " " + std::to_string(v) + ": " + names[0] + " and " + names[2] +
                              " axes coincide; only " + names[0] + (same_sense ? " + " : " - ") + names[2] + " counts"));
    }
  }
  intro.summary = std::to_string(table.combinations) + " grid combinations (" + names[0] + ", " + names[1] + ", " +
                  names[2] + " in steps of " + std::to_string(table.step) + " degrees) give " + std::to_string(count) +
                  " distinct orientations, " + std::to_string(singular_count) +
                  " singular. Each cell shows the canonical angles, the exact matrix R, the quaternion q = (w, x, y, z) "
                  "with its first non-zero component positive, and the axis-angle pair (angle in [0, 180] degrees). "
                  "Exact values: " + radical_sign + "2/2 means the square root of 2, over 2.";

  // ---- cells -----------------------------------------------------------------------------
  for (const orientation& o : table.orientations) {
    cell c;
    c.index = o.index;
    c.angles = o.angles;
    c.singular = o.singular;
    c.title = std::to_string(o.index) + "  " + names[0] + " " + std::to_string(o.angles[0]) + ", " + names[1] + " " +
              std::to_string(o.angles[1]) + ", " + names[2] + " " + std::to_string(o.angles[2]);
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t j = 0; j < 3; ++j) c.matrix[i][j] = display(o.matrix[i][j]);
    c.quaternion = "q = " + display_tuple({&o.q.w, &o.q.x, &o.q.y, &o.q.z});
    // Off the quarter-turn grid the unit axis may carry one more root, (a, b, c) sqrt(r), and
    // the angle may not be a whole number of degrees: then its exact cosine names it.
    const axis_angle& aa = o.rotation;
    std::string axis = display_tuple({&aa.axis[0], &aa.axis[1], &aa.axis[2]});
    if (!(aa.root == exact(1))) axis += " " + radicals("sqrt(" + aa.root.to_string() + ")");
    c.axis_angle = "axis " + axis + ", angle " +
                   (aa.angle_known ? signed_degrees(aa.angle_degrees) : "arccos(" + display(aa.cos_angle) + ")");
    c.picture = aeroplane_figure(active_rotation(o, table.passive), {0, 0, cell_picture_width, cell_picture_height},
                                 {true, true, 0.32});
    c.source = o;
    content.cells.push_back(std::move(c));
  }

  if (spots == label_spots::placed) {
    place_labels(intro.body_axes.picture, measure);
    for (captioned_figure& f : intro.step_figures) place_labels(f.picture, measure);
    for (captioned_figure& f : intro.singular_figures) place_labels(f.picture, measure);
    for (cell& c : content.cells) place_labels(c.picture, measure);
  }
  return content;
}

std::string two_decimals(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", value);
  std::string out = text;
  if (out == "-0.00") out = "0.00";
  return out;
}

double estimated_width(const std::string& text, double size) {
  std::size_t characters = 0;
  for (const char ch : text)
    if ((static_cast<unsigned char>(ch) & 0xC0U) != 0x80U) ++characters;  // UTF-8 lead bytes only
  return 0.55 * size * static_cast<double>(characters);
}

namespace {

constexpr double cell_gap = 8;
constexpr double cell_title_size = 7.5;
constexpr double cell_text_size = 7;
constexpr double line_step = 9.4;
constexpr double cell_pad = 6;

// Greedy breaks after ", " so that each line fits `width` (estimated); a piece wider than
// that stays whole on a line of its own. Continuation lines are indented by the caller.
std::vector<std::string> wrap_after_commas(const std::string& text, double width, double size) {
  std::vector<std::string> lines{""};
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find(", ", start);
    end = end == std::string::npos ? text.size() : end + 2;
    const std::string piece = text.substr(start, end - start);
    const double room = lines.size() == 1 ? width : width - 8;  // continuation lines are indented 8 points
    if (!lines.back().empty() && estimated_width(lines.back() + piece, size) > room) lines.emplace_back();
    lines.back() += piece;
    start = end;
  }
  for (std::string& line : lines)
    while (!line.empty() && line.back() == ' ') line.pop_back();
  return lines;
}

double section_heading(page& p, double y, const std::string& text) {
  p.texts.push_back({{page_margin, y}, text, 11, true, align::left});
  return y + 8;
}

void place_figure(page& p, const captioned_figure& fig, double x, double y, double caption_size) {
  p.figures.push_back(translated(fig.picture, x, y));
  p.paragraphs.push_back({{x, y + fig.picture.box.h + 2, fig.picture.box.w, 30}, fig.caption, caption_size, false});
}

page first_page(const handout_content& content) {
  const intro_page& intro = content.intro;
  const double left = page_margin;
  const double width = page_width - 2 * page_margin;
  page p;
  p.texts.push_back({{left, 58}, intro.title, 17, true, align::left});
  p.paragraphs.push_back({{left, 66, width, 14}, intro.subtitle, 9.5, false});

  // The aeroplane at rest, and beside it the legend and the view.
  place_figure(p, intro.body_axes, left, 86, 7.5);
  const double column = left + 262;
  const double column_width = page_width - page_margin - column;
  double y = 96;
  p.texts.push_back({{column, y}, "Body axes and parts", 11, true, align::left});
  y += 8;
  for (const legend_entry& entry : intro.legend) {
    const bool line_swatch = entry.part == role::body_axis || entry.part == role::world_axis;
    paint look = part_paint(entry.part);
    if (line_swatch) look = {false, {}, {0.35, 0.35, 0.35}, 0.8, entry.part == role::body_axis ? dash::dashed : dash::solid};
    p.frames.push_back({{column, y + (line_swatch ? 5 : 1.5), 14, line_swatch ? 0.0 : 7.0}, look});
    const double lines = std::ceil(estimated_width(entry.text, 8) / (column_width - 20));
    p.paragraphs.push_back({{column + 20, y, column_width - 20, 10 * lines}, entry.text, 8, false});
    y += 10 * lines + 3;
  }
  const double note_lines = std::ceil(estimated_width(intro.projection_note, 7.5) / column_width);
  p.paragraphs.push_back({{column, y + 4, column_width, 9.4 * note_lines + 4}, intro.projection_note, 7.5, false});

  y = 318;
  y = section_heading(p, y, "The three rotations, in this order");
  for (const std::string& step : intro.steps) {
    p.paragraphs.push_back({{left, y, width, 12}, step, 8.5, false});
    y += 12;
  }
  y += 8;  // room for the label of an upright rotation axis
  for (std::size_t k = 0; k < intro.step_figures.size(); ++k)
    place_figure(p, intro.step_figures[k], left + static_cast<double>(k) * 132, y, 7.5);
  y += 105 + 24;

  y = section_heading(p, y + 8, "The matrix");
  // R = ... on the left, the symbolic entries in three right-aligned columns, in brackets.
  std::array<double, 3> widths{};
  const double entry_size = 8.5;
  const auto& entries = intro.matrix_text;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) widths[j] = std::max(widths[j], estimated_width(entries[i][j], entry_size) * 0.9);
  const double product_width = estimated_width(intro.product + " =", 9) * 0.95;
  double x = left + product_width + 14;
  const double top = y + 4;
  p.texts.push_back({{left, top + 1.5 * 13 + 3}, intro.product + " =", 9, false, align::left});
  p.brackets.push_back({{x - 4, top + 2, 6, 3 * 13 + 2}, true});
  for (std::size_t j = 0; j < 3; ++j) {
    x += widths[j] + (j == 0 ? 4 : 14);
    for (std::size_t i = 0; i < 3; ++i)
      p.texts.push_back({{x, top + 13 * static_cast<double>(i + 1)}, entries[i][j], entry_size, false, align::right});
  }
  p.brackets.push_back({{x + 2, top + 2, 6, 3 * 13 + 2}, false});
  y = top + 3 * 13 + 12;
  p.paragraphs.push_back({{left, y, width, 24}, intro.matrix_note, 8, false});
  y += 34;

  y = section_heading(p, y + 6, "Singular cases (gimbal lock)");
  const double figures_width = static_cast<double>(intro.singular_figures.size()) * 132;
  p.paragraphs.push_back({{left, y, width - figures_width - 8, 120}, intro.singular_text, 8, false});
  for (std::size_t k = 0; k < intro.singular_figures.size(); ++k)
    place_figure(p, intro.singular_figures[k], page_width - page_margin - figures_width + static_cast<double>(k) * 132,
                 y - 6, 7);
  y += 150;
  p.paragraphs.push_back({{left, y, width, 32}, intro.summary, 8, false});
  return p;
}

}  // namespace

page_layout layout_pages(const handout_content& content) {
  page_layout layout;
  layout.pages.push_back(first_page(content));

  // The widest cell text decides how many cells fit side by side.
  double matrix_column = 0;
  double text_width = 0;
  for (const cell& c : content.cells) {
    for (const auto& row : c.matrix)
      for (const std::string& entry : row) matrix_column = std::max(matrix_column, estimated_width(entry, cell_text_size));
    text_width = std::max({text_width, estimated_width(c.title, cell_title_size), estimated_width(c.quaternion, cell_text_size),
                           estimated_width(c.axis_angle, cell_text_size)});
  }
  const double matrix_width = 22 + 3 * (matrix_column + 8);
  const double needed = std::max({text_width, matrix_width, cell_picture_width}) + 2 * cell_pad;
  const double usable = page_width - 2 * page_margin;
  layout.columns = 3;
  while (layout.columns > 1 && (usable - (layout.columns - 1) * cell_gap) / layout.columns < needed) --layout.columns;
  const double cell_w = (usable - (layout.columns - 1) * cell_gap) / layout.columns;
  // One cell to a row (long values of finer grids): the picture goes left of the text when
  // the matrix fits beside it, and above it otherwise (step 15's longest entries).
  const bool side_by_side = layout.columns == 1 && matrix_width + 4 + cell_picture_width + 2 * cell_pad <= cell_w;
  // Quaternion and axis-angle lines still too long for one cell (finer grids) break after a
  // comma; every cell gets the height of the tallest.
  const double text_room = side_by_side ? cell_w - 4 - cell_picture_width - 2 * cell_pad : cell_w - 2 * cell_pad;
  std::vector<std::vector<std::string>> quaternion_lines;
  std::vector<std::vector<std::string>> axis_lines;
  std::size_t extra_lines = 0;
  for (const cell& c : content.cells) {
    quaternion_lines.push_back(wrap_after_commas(c.quaternion, text_room, cell_text_size));
    axis_lines.push_back(wrap_after_commas(c.axis_angle, text_room, cell_text_size));
    extra_lines = std::max(extra_lines, quaternion_lines.back().size() + axis_lines.back().size() - 2);
  }
  const double text_height = (6 + static_cast<double>(extra_lines)) * line_step + 2;
  const double cell_h = side_by_side ? std::max(cell_picture_height, text_height) + 12
                                     : 4 + cell_picture_height + 4 + text_height + 8;
  const double top = 62;
  const double bottom = page_height - page_margin - 14;
  layout.rows = std::max(1, static_cast<int>((bottom - top + cell_gap) / (cell_h + cell_gap)));
  layout.cell_size = {0, 0, cell_w, cell_h};
  const std::size_t per_page = static_cast<std::size_t>(layout.columns * layout.rows);

  const auto& names = content.angle_names;
  for (std::size_t first = 0; first < content.cells.size(); first += per_page) {
    const std::size_t last = std::min(content.cells.size(), first + per_page);
    page p;
    p.texts.push_back({{page_margin, 50},
                       content.convention_name + " (" + names[0] + ", " + names[1] + ", " + names[2] + "), step " +
                           std::to_string(content.step) + ": orientations " + std::to_string(first + 1) + " to " +
                           std::to_string(last) + " of " + std::to_string(content.cells.size()),
                       10, true, align::left});
    for (std::size_t n = first; n < last; ++n) {
      const cell& c = content.cells[n];
      const std::size_t slot = n - first;
      const double x = page_margin + static_cast<double>(slot % static_cast<std::size_t>(layout.columns)) * (cell_w + cell_gap);
      const double y = top + static_cast<double>(slot / static_cast<std::size_t>(layout.columns)) * (cell_h + cell_gap);
      const rect box{x, y, cell_w, cell_h};
      p.cells.push_back(box);
      p.cell_indices.push_back(c.index);
      paint border = {false, {}, grey, 0.5, dash::solid};
      if (c.singular) border = {false, {}, black, 1.6, dash::dashed};
      p.frames.push_back({box, border});
      p.figures.push_back(translated(c.picture, side_by_side ? x + 4 : x + (cell_w - cell_picture_width) / 2, y + 4));
      if (c.singular) p.texts.push_back({{x + cell_w - cell_pad, y + 12}, "SINGULAR", 7, true, align::right});

      const double left = side_by_side ? x + 4 + cell_picture_width + cell_pad : x + cell_pad;
      double line = side_by_side ? y + 6 + line_step : y + 4 + cell_picture_height + 4 + line_step;
      p.texts.push_back({{left, line}, c.title, cell_title_size, true, align::left});
      const double matrix_left = left + 18;
      p.texts.push_back({{left, line + 2 * line_step}, "R =", cell_text_size, false, align::left});
      p.brackets.push_back({{matrix_left - 3, line + line_step - 7, 4, 3 * line_step}, true});
      for (std::size_t i = 0; i < 3; ++i) {
        line += line_step;
        for (std::size_t j = 0; j < 3; ++j)
          p.texts.push_back({{matrix_left + static_cast<double>(j + 1) * (matrix_column + 8) - 3, line}, c.matrix[i][j],
                             cell_text_size, false, align::right});
      }
      p.brackets.push_back({{matrix_left + 3 * (matrix_column + 8) - 1, line - 3 * line_step + 2.4, 4, 3 * line_step}, false});
      line += 2;  // clear of the bracket
      for (const auto* lines : {&quaternion_lines[n], &axis_lines[n]}) {
        for (std::size_t k = 0; k < lines->size(); ++k) {
          line += line_step;
          p.texts.push_back({{left + (k > 0 ? 8.0 : 0.0), line}, (*lines)[k], cell_text_size, false, align::left});
        }
      }
    }
    layout.pages.push_back(std::move(p));
  }
  const std::size_t total = layout.pages.size();
  for (std::size_t n = 0; n < total; ++n)
    layout.pages[n].texts.push_back({{page_width / 2, page_height - page_margin + 12},
                                     "rotproof handout, page " + std::to_string(n + 1) + " of " + std::to_string(total), 7,
                                     false, align::center});
  return layout;
}

}  // namespace rotproof::handout
