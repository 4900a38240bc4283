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
foreach(case cli reproducible convention pdflatex html page)
  add_test(NAME handout:${case}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/handout_test.sh $<TARGET_FILE:rotproof> ${case})
endforeach()

# The interactive page (--format page) in Debian's headless chromium, driven by playwright-core,
# which a fixture installs once into the build folder (npm, pinned version). Registered when node
# and npm are found, like the three.js check; without chromium the tests fail and say so. The
# page's bytes are the same from every build, so it runs in the g++ build only (the clang++ build
# turns ROTPROOF_EXHAUSTIVE_TESTS off, the sanitizer build sets ROTPROOF_SANITIZE).
set(ROTPROOF_PLAYWRIGHT_VERSION 1.66.1 CACHE STRING "Version of the npm package playwright-core the browser test installs")
set(ROTPROOF_CHROMIUM /usr/bin/chromium CACHE FILEPATH "The chromium the browser test drives (Debian's package chromium)")
find_program(ROTPROOF_NODE node)
find_program(ROTPROOF_NPM npm)
if(ROTPROOF_NODE AND ROTPROOF_NPM AND NOT ROTPROOF_SANITIZE AND ROTPROOF_EXHAUSTIVE_TESTS)
  set(playwright_cache ${CMAKE_CURRENT_BINARY_DIR}/playwright)
  add_test(NAME handout:page-browser-install
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/npm/install_npm_package.sh ${playwright_cache} playwright-core
                   ${ROTPROOF_PLAYWRIGHT_VERSION})
  set_tests_properties(handout:page-browser-install PROPERTIES FIXTURES_SETUP playwright TIMEOUT 300)
  foreach(mode check self-test)
    set(flag "")
    if(mode STREQUAL "self-test")
      set(flag --self-test)
    endif()
    add_test(NAME handout:page-browser-${mode}
             COMMAND ${ROTPROOF_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/check_page.mjs $<TARGET_FILE:rotproof> ${playwright_cache}
                     ${CMAKE_CURRENT_BINARY_DIR} ${flag})
    set_tests_properties(handout:page-browser-${mode} PROPERTIES FIXTURES_REQUIRED playwright TIMEOUT 180
                         ENVIRONMENT ROTPROOF_CHROMIUM=${ROTPROOF_CHROMIUM})
  endforeach()
elseif(NOT ROTPROOF_NODE OR NOT ROTPROOF_NPM)
  message(STATUS "node or npm not found: the browser test of handout --format page is not registered")
endif()
