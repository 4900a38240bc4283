/// @file
/// HTML renderer of the handout: one page, figures as inline SVG, readable without scripts.
#include "report/handout_html.hpp"

#include <cstdio>

namespace rotproof::handout {
namespace {

std::string stroke_attributes(const paint& look) {
  if (look.width <= 0) return " stroke=\"none\"";
  std::string out = " stroke=\"" + html_colour(look.stroke) + "\" stroke-width=\"" + two_decimals(look.width) + "\" stroke-linejoin=\"round\"";
  if (look.style == dash::dashed) out += " stroke-dasharray=\"3 2\"";
  if (look.style == dash::dotted)
    out += " stroke-dasharray=\"0.01 " + two_decimals(2 * look.width) + "\" stroke-linecap=\"round\"";
  return out;
}

std::string captioned(const captioned_figure& f) {
  return "<figure>" + figure_to_svg(f.picture) + "<figcaption>" + html_escape(f.caption) + "</figcaption></figure>\n";
}

std::string matrix_table(const std::array<std::array<std::string, 3>, 3>& entries) {
  std::string out = "<table class=\"matrix\">";
  for (const auto& row : entries) {
    out += "<tr>";
    for (const std::string& entry : row) out += "<td>" + html_escape(entry) + "</td>";
    out += "</tr>";
  }
  return out + "</table>";
}

const char* const style = R"(body{font-family:"DejaVu Sans",sans-serif;max-width:60em;margin:1em auto;padding:0 1em;color:#000;background:#fff}
h1{font-size:1.5em;margin-bottom:.2em}h2{font-size:1.15em;margin-top:1.4em}
figure{display:inline-block;margin:.3em;vertical-align:top;text-align:center}
figcaption{font-size:.75em;max-width:18em}
.intro{display:flex;flex-wrap:wrap;gap:1em;align-items:flex-start}.intro ul{font-size:.9em}
.note{font-size:.85em}
table.matrix{border-collapse:collapse;border-left:1px solid #000;border-right:1px solid #000;display:inline-table;vertical-align:middle;margin:.2em 0}
table.matrix td{padding:0 .5em;text-align:right}
.cells{display:grid;grid-template-columns:repeat(auto-fill,minmax(15em,1fr));gap:.5em}
.cell{border:1px solid #999;padding:.3em;font-size:.8em;break-inside:avoid}
.cell.singular{border:3px dashed #000}
.cell svg{display:block;margin:0 auto}
.cell p{margin:.15em 0}
.tag{font-weight:bold}
@media print{body{max-width:none}.cell{page-break-inside:avoid}}
)";

}  // namespace

std::string html_escape(const std::string& plain) {
  std::string out;
  for (const char c : plain) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string html_colour(const rgb& c) {
  auto channel = [](double v) {
    char text[8];
    std::snprintf(text, sizeof text, "%02x", static_cast<unsigned>(v * 255.0 + 0.5));
    return std::string(text);
  };
  return "#" + channel(c.r) + channel(c.g) + channel(c.b);
}

std::string figure_to_svg(const figure& fig) {
  const rect& box = fig.box;
  auto at = [&box](const point& p) { return two_decimals(p.x - box.x) + "," + two_decimals(p.y - box.y); };
  std::string out = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + two_decimals(box.w) + "\" height=\"" +
                    two_decimals(box.h) + "\" viewBox=\"0 0 " + two_decimals(box.w) + " " + two_decimals(box.h) + "\">";
  for (const polygon& p : fig.polygons) {
    if (p.points.empty()) continue;
    out += "<polygon points=\"";
    for (std::size_t i = 0; i < p.points.size(); ++i) out += (i > 0 ? " " : "") + at(p.points[i]);
    out += "\" fill=\"" + (p.look.filled ? html_colour(p.look.fill) : std::string("none")) + "\"" + stroke_attributes(p.look) + "/>";
  }
  for (const segment& s : fig.segments) {
    out += "<line x1=\"" + two_decimals(s.from.x - box.x) + "\" y1=\"" + two_decimals(s.from.y - box.y) + "\" x2=\"" +
           two_decimals(s.to.x - box.x) + "\" y2=\"" + two_decimals(s.to.y - box.y) + "\"" + stroke_attributes(s.look) + "/>";
  }
  for (const label& l : fig.labels) {
    out += "<text x=\"" + two_decimals(l.at.x - box.x) + "\" y=\"" + two_decimals(l.at.y - box.y + label_baseline_drop * l.size) +
           "\" font-size=\"" + two_decimals(l.size) + "\" text-anchor=\"middle\"" + (l.italic ? " font-style=\"italic\"" : "") +
           ">" + html_escape(l.text) + "</text>";
  }
  return out + "</svg>";
}

std::string handout_to_html(const handout_content& content) {
  const intro_page& intro = content.intro;
  std::string out = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" +
                    html_escape(intro.title) + "</title>\n<style>\n" + style + "</style>\n</head>\n<body>\n";
  out += "<h1>" + html_escape(intro.title) + "</h1>\n<p>" + html_escape(intro.subtitle) + "</p>\n";
  out += "<div class=\"intro\">" + captioned(intro.body_axes) + "<div><h2>Body axes and parts</h2><ul>\n";
  for (const legend_entry& entry : intro.legend) out += "<li>" + html_escape(entry.text) + "</li>\n";
  out += "</ul><p class=\"note\">" + html_escape(intro.projection_note) + "</p></div></div>\n";

  out += "<h2>The three rotations, in this order</h2>\n<ol>\n";
  for (const std::string& step : intro.steps) out += "<li>" + html_escape(step.substr(step.find(' ') + 1)) + "</li>\n";
  out += "</ol>\n<div>";
  for (const captioned_figure& f : intro.step_figures) out += captioned(f);
  out += "</div>\n";

  out += "<h2>The matrix</h2>\n<p>" + html_escape(intro.product) + " = " + matrix_table(intro.matrix_text) + "</p>\n";
  out += "<p class=\"note\">" + html_escape(intro.matrix_note) + "</p>\n";

  out += "<h2>Singular cases (gimbal lock)</h2>\n<p>" + html_escape(intro.singular_text) + "</p>\n<div>";
  for (const captioned_figure& f : intro.singular_figures) out += captioned(f);
  out += "</div>\n<p class=\"note\">" + html_escape(intro.summary) + "</p>\n";

  out += "<h2>The " + std::to_string(content.cells.size()) + " orientations</h2>\n<div class=\"cells\">\n";
  for (const cell& c : content.cells) {
    out += std::string("<section class=\"cell") + (c.singular ? " singular" : "") + "\" id=\"orientation-" +
           std::to_string(c.index) + "\">" + figure_to_svg(c.picture) + "\n";
    out += "<p class=\"tag\">" + html_escape(c.title) + (c.singular ? " &#8212; SINGULAR" : "") + "</p>\n";
    out += "<p>R = " + matrix_table(c.matrix) + "</p>\n<p>" + html_escape(c.quaternion) + "</p>\n<p>" +
           html_escape(c.axis_angle) + "</p></section>\n";
  }
  out += "</div>\n</body>\n</html>\n";
  return out;
}

}  // namespace rotproof::handout
