# handout_tests: geometry (drawn axes = R x, R y, R z), content and layout, and the rendered
# PDF (pdftotext, pdftoppm), SVG, TikZ and HTML; handout_test.sh: the CLI and pdflatex.
# test_handout_labels.cpp measures label texts with cairo itself, apart from the library's measurer.
pkg_check_modules(CAIRO_FOR_TESTS REQUIRED IMPORTED_TARGET cairo)
rotproof_use_static_archives(CAIRO_FOR_TESTS)
rotproof_catch_test(handout_tests
  SOURCES
    test_handout_content.cpp
    test_handout_geometry.cpp
    test_handout_labels.cpp
    test_handout_render.cpp
    test_handout_symbolic.cpp
  LIBS rotproof::report rotproof::core PkgConfig::CAIRO_FOR_TESTS)
foreach(case cli reproducible convention pdflatex html)
  add_test(NAME handout:${case}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/handout_test.sh $<TARGET_FILE:rotproof> ${case})
endforeach()
