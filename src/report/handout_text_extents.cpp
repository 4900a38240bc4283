/// @file
/// The cairo-backed text measurer for label placement (see handout_text_extents.hpp).
#include "report/handout_text_extents.hpp"

#include "report/handout_cairo_font.hpp"

#include <cairo-pdf.h>

#include <map>
#include <memory>
#include <stdexcept>
#include <tuple>

namespace rotproof::handout {
namespace {

cairo_status_t discard(void*, const unsigned char*, unsigned int) { return CAIRO_STATUS_SUCCESS; }

// A PDF surface nobody reads, its context, and what was measured on it so far.
struct measuring_state {
  cairo_surface_t* surface = nullptr;
  cairo_t* cr = nullptr;
  std::map<std::tuple<std::string, double, bool>, rect> cache;

  measuring_state() {
    surface = cairo_pdf_surface_create_for_stream(discard, nullptr, 100, 100);
    cr = cairo_create(surface);
    if (cairo_status(cr) != CAIRO_STATUS_SUCCESS)
      throw std::runtime_error(std::string("cairo_text_measurer(): cairo: ") + cairo_status_to_string(cairo_status(cr)));
  }
  ~measuring_state() {
    cairo_destroy(cr);
    cairo_surface_destroy(surface);
  }
  measuring_state(const measuring_state&) = delete;
  measuring_state& operator=(const measuring_state&) = delete;

  rect measure(const std::string& text, double size, bool italic) {
    const auto key = std::make_tuple(text, size, italic);
    const auto found = cache.find(key);
    if (found != cache.end()) return found->second;
    select_handout_font(cr, size, false, italic);
    cairo_text_extents_t e;
    cairo_text_extents(cr, text.c_str(), &e);
    // handout_cairo starts the text half its advance left of `at`, on the baseline
    // label_baseline_drop * size below it; the bearings lead from there to the ink.
    const rect box{-e.x_advance / 2 + e.x_bearing, label_baseline_drop * size + e.y_bearing, e.width, e.height};
    cache.emplace(key, box);
    return box;
  }
};

}  // namespace

text_measurer cairo_text_measurer() {
  auto state = std::make_shared<measuring_state>();
  return [state](const std::string& text, double size, bool italic) { return state->measure(text, size, italic); };
}

}  // namespace rotproof::handout
