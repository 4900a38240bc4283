# rotproof_testing (alias rotproof::testing): the header-only test matchers (GoogleMock, Catch2)
# over rotproof::validate. The test framework is the user's: they link GTest::gmock or Catch2
# themselves, so the same target serves either.
add_library(rotproof_testing INTERFACE)
add_library(rotproof::testing ALIAS rotproof_testing)
# Included as "rotproof/testing/NAME.hpp"; where they are installed is cmake/rotproof_install.cmake's.
target_include_directories(rotproof_testing INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(rotproof_testing INTERFACE rotproof::validate)
