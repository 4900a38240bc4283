/// @file
/// The interactive page's HTML: the skeleton the script fills, with data, style and script inline.
#include "report/handout_page.hpp"

#include "report/handout_html.hpp"

#include <string>

namespace rotproof::handout {
namespace {

// Inside <script>, only "</" could end the element early; "<\/" means the same in JSON.
std::string script_safe(const std::string& json_text) {
  std::string out;
  out.reserve(json_text.size());
  for (std::size_t i = 0; i < json_text.size(); ++i) {
    out += json_text[i];
    if (json_text[i] == '<' && i + 1 < json_text.size() && json_text[i + 1] == '/') out += '\\';
  }
  return out;
}

}  // namespace

std::string handout_to_page(const orientation_table& table, const convention& conv) {
  const std::string title = "Euler angles: " + table.convention_name +  // the name says ", passive" already
                            ", step " + std::to_string(table.step) + " degrees";
  std::string out = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
                    "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>" +
                    html_escape(title) + "</title>\n<style>\n" + handout_page_style() + "</style>\n</head>\n<body>\n";
  out += "<h1>" + html_escape(title) + "</h1>\n";
  out += "<p class=\"note\">This page holds one convention, " + html_escape(table.convention_id) +
         ": move the sliders through the grid. Every exact value below was computed by rotproof and is looked up, "
         "not computed, here.</p>\n";
  out += "<noscript><p><strong>This page needs JavaScript to draw; the printable handout "
         "(rotproof handout --format html or pdf) does not.</strong></p></noscript>\n";
  out += "<main class=\"page\">\n<div class=\"left\">\n<form id=\"sliders\"></form>\n"
         "<svg id=\"picture\" xmlns=\"http://www.w3.org/2000/svg\" width=\"420\" height=\"300\" viewBox=\"0 0 210 150\" "
         "role=\"img\" aria-label=\"the aeroplane in the current orientation\"></svg>\n"
         "<p class=\"note\" id=\"view-note\"></p>\n</div>\n"
         "<div class=\"right\" id=\"values\"></div>\n</main>\n";
  out += "<script type=\"application/json\" id=\"rotproof-data\">" + script_safe(handout_page_data(table, conv)) +
         "</script>\n<script>\n" + handout_page_script() + "</script>\n</body>\n</html>\n";
  return out;
}

}  // namespace rotproof::handout
