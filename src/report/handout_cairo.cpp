/// @file
/// cairo renderer of the handout pages (PDF and SVG), painting layout_pages() as it is.
#include "report/handout_cairo.hpp"

#include "report/handout_cairo_font.hpp"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>

#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace rotproof::handout {
namespace {

cairo_status_t append_to_string(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

void check(cairo_status_t status, const char* where) {
  if (status != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(std::string(where) + "(): cairo: " + cairo_status_to_string(status));
}

void set_stroke(cairo_t* cr, const paint& look) {
  cairo_set_source_rgb(cr, look.stroke.r, look.stroke.g, look.stroke.b);
  cairo_set_line_width(cr, look.width);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  switch (look.style) {
    case dash::solid:
      cairo_set_dash(cr, nullptr, 0, 0);
      cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
      break;
    case dash::dashed: {
      const double pattern[2] = {3.0, 2.0};
      cairo_set_dash(cr, pattern, 2, 0);
      cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
      break;
    }
    case dash::dotted: {
      // Round caps on near-zero dashes draw dots one line width wide.
      const double pattern[2] = {0.01, 2.0 * look.width};
      cairo_set_dash(cr, pattern, 2, 0);
      cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
      break;
    }
  }
}

void paint_path(cairo_t* cr, const paint& look) {
  if (look.filled) {
    cairo_set_source_rgb(cr, look.fill.r, look.fill.g, look.fill.b);
    if (look.width > 0) cairo_fill_preserve(cr);
    else cairo_fill(cr);
  }
  if (look.width > 0) {
    set_stroke(cr, look);
    cairo_stroke(cr);
  }
  cairo_new_path(cr);
}

void draw_figure(cairo_t* cr, const figure& fig) {
  for (const polygon& p : fig.polygons) {
    if (p.points.empty()) continue;
    cairo_move_to(cr, p.points[0].x, p.points[0].y);
    for (std::size_t i = 1; i < p.points.size(); ++i) cairo_line_to(cr, p.points[i].x, p.points[i].y);
    cairo_close_path(cr);
    paint_path(cr, p.look);
  }
  for (const segment& s : fig.segments) {
    cairo_move_to(cr, s.from.x, s.from.y);
    cairo_line_to(cr, s.to.x, s.to.y);
    set_stroke(cr, s.look);
    cairo_stroke(cr);
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  for (const label& l : fig.labels) {
    select_handout_font(cr, l.size, false, l.italic);
    const double w = text_advance(cr, l.text);
    cairo_move_to(cr, l.at.x - w / 2, l.at.y + label_baseline_drop * l.size);
    cairo_show_text(cr, l.text.c_str());
  }
}

// Greedy word wrap with the font's real advances.
void draw_paragraph(cairo_t* cr, const paragraph& par) {
  select_handout_font(cr, par.size, par.bold, false);
  cairo_set_source_rgb(cr, 0, 0, 0);
  std::istringstream words(par.text);
  std::string word;
  std::string line;
  double baseline = par.box.y + par.size;
  auto flush = [&] {
    if (line.empty()) return;
    cairo_move_to(cr, par.box.x, baseline);
    cairo_show_text(cr, line.c_str());
    baseline += 1.25 * par.size;
    line.clear();
  };
  while (words >> word) {
    const std::string longer = line.empty() ? word : line + " " + word;
    if (!line.empty() && text_advance(cr, longer) > par.box.w) {
      flush();
      line = word;
    } else {
      line = longer;
    }
  }
  flush();
}

void draw_page(cairo_t* cr, const page& p) {
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  for (const framed& f : p.frames) {
    if (f.box.h == 0) {
      cairo_move_to(cr, f.box.x, f.box.y);
      cairo_line_to(cr, f.box.right(), f.box.y);
    } else {
      cairo_rectangle(cr, f.box.x, f.box.y, f.box.w, f.box.h);
    }
    paint_path(cr, f.look);
  }
  for (const figure& fig : p.figures) draw_figure(cr, fig);
  for (const bracket& b : p.brackets) {
    const double inner = b.left ? b.box.right() : b.box.x;
    const double outer = b.left ? b.box.x : b.box.right();
    cairo_move_to(cr, inner, b.box.y);
    cairo_line_to(cr, outer, b.box.y);
    cairo_line_to(cr, outer, b.box.bottom());
    cairo_line_to(cr, inner, b.box.bottom());
    set_stroke(cr, {false, {}, {0, 0, 0}, 0.6, dash::solid});
    cairo_stroke(cr);
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  for (const text_run& t : p.texts) {
    select_handout_font(cr, t.size, t.bold, false);
    double x = t.at.x;
    if (t.anchor != align::left) {
      const double w = text_advance(cr, t.text);
      x -= t.anchor == align::center ? w / 2 : w;
    }
    cairo_move_to(cr, x, t.at.y);
    cairo_show_text(cr, t.text.c_str());
  }
  for (const paragraph& par : p.paragraphs) draw_paragraph(cr, par);
}

// cairo names SVG groups after a process-wide surface counter ("surface1", then "surface6"
// on the next call): renumber them by first appearance so the text depends on the content
// only, not on what the process drew before.
std::string renumber_surface_ids(const std::string& svg) {
  std::map<std::string, std::string> names;
  std::string out;
  out.reserve(svg.size());
  const std::string prefix = "surface";
  std::size_t at = 0;
  for (std::size_t hit = svg.find(prefix); hit != std::string::npos; hit = svg.find(prefix, at)) {
    std::size_t end = hit + prefix.size();
    while (end < svg.size() && svg[end] >= '0' && svg[end] <= '9') ++end;
    out.append(svg, at, end - at);
    if (end > hit + prefix.size()) {
      const std::string old = svg.substr(hit, end - hit);
      auto found = names.find(old);
      if (found == names.end()) found = names.emplace(old, prefix + std::to_string(names.size() + 1)).first;
      out.resize(out.size() - old.size());
      out += found->second;
    }
    at = end;
  }
  out.append(svg, at, std::string::npos);
  return out;
}

struct surface_deleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct context_deleter {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};
using surface_ptr = std::unique_ptr<cairo_surface_t, surface_deleter>;
using context_ptr = std::unique_ptr<cairo_t, context_deleter>;

}  // namespace

std::string handout_to_pdf(const handout_content& content) {
  const page_layout layout = layout_pages(content);
  std::string bytes;
  {
    surface_ptr surface(cairo_pdf_surface_create_for_stream(append_to_string, &bytes, page_width, page_height));
    check(cairo_surface_status(surface.get()), "handout_to_pdf");
    // Without fixed dates cairo stamps the current time and no two runs would be equal.
    cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATE_DATE, pdf_creation_date);
    cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_MOD_DATE, pdf_creation_date);
    cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_TITLE, content.intro.title.c_str());
    cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATOR, "rotproof handout");
    context_ptr cr(cairo_create(surface.get()));
    for (const page& p : layout.pages) {
      draw_page(cr.get(), p);
      cairo_show_page(cr.get());
    }
    check(cairo_status(cr.get()), "handout_to_pdf");
    cr.reset();
    cairo_surface_finish(surface.get());
    check(cairo_surface_status(surface.get()), "handout_to_pdf");
  }
  return bytes;
}

std::string handout_to_svg(const handout_content& content) {
  const page_layout layout = layout_pages(content);
  constexpr double gap = 12;
  const double height = static_cast<double>(layout.pages.size()) * (page_height + gap) - gap;
  std::string text;
  {
    surface_ptr surface(cairo_svg_surface_create_for_stream(append_to_string, &text, page_width, height));
    check(cairo_surface_status(surface.get()), "handout_to_svg");
    cairo_svg_surface_restrict_to_version(surface.get(), CAIRO_SVG_VERSION_1_1);
    context_ptr cr(cairo_create(surface.get()));
    for (std::size_t n = 0; n < layout.pages.size(); ++n) {
      const double top = static_cast<double>(n) * (page_height + gap);
      cairo_save(cr.get());
      cairo_translate(cr.get(), 0, top);
      cairo_rectangle(cr.get(), 0, 0, page_width, page_height);
      cairo_clip(cr.get());
      draw_page(cr.get(), layout.pages[n]);
      cairo_restore(cr.get());
      if (n + 1 < layout.pages.size()) {  // the rule between two pages
        cairo_set_source_rgb(cr.get(), 0.6, 0.6, 0.6);
        cairo_rectangle(cr.get(), 0, top + page_height, page_width, gap);
        cairo_fill(cr.get());
      }
    }
    check(cairo_status(cr.get()), "handout_to_svg");
    cr.reset();
    cairo_surface_finish(surface.get());
    check(cairo_surface_status(surface.get()), "handout_to_svg");
  }
  return renumber_surface_ids(text);
}

}  // namespace rotproof::handout
