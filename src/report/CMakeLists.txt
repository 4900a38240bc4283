# rotproof_report: emitters (json, markdown, csv, latex, certificate text and json) and the
# atomic file writer. Reads plain data from rotproof::core; never includes GiNaC.
add_library(rotproof_report
  atomic_file.cpp
  certificate_json.cpp
  certificate_text.cpp
  coq_script.cpp
  coq_singularities.cpp
  coq_sqrt2.cpp
  handout_cairo.cpp
  handout_cairo_font.cpp
  handout_content.cpp
  handout_geometry.cpp
  handout_html.cpp
  handout_page.cpp
  handout_page_data.cpp
  handout_page_script.cpp
  handout_page_style.cpp
  handout_labels.cpp
  handout_text_extents.cpp
  handout_tikz.cpp
  maxima_script.cpp
  table_csv.cpp
  table_json.cpp
  table_latex.cpp
  table_markdown.cpp)
add_library(rotproof::report ALIAS rotproof_report)
rotproof_layer(rotproof_report PREFIX report)
target_link_libraries(rotproof_report
  PUBLIC rotproof::core
  PRIVATE nlohmann_json::nlohmann_json rotproof_warnings)
# table_latex.cpp prints CLN integers itself; CLN comes with GiNaC's pkg-config module.
target_link_libraries(rotproof_report PRIVATE PkgConfig::GINAC)
# The handout's PDF and SVG are drawn with cairo (libcairo2-dev).
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
rotproof_use_static_archives(CAIRO)
target_link_libraries(rotproof_report PRIVATE PkgConfig::CAIRO)
