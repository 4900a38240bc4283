# The Maxima re-check: claim list, CLI output, and two Maxima runs (genuine and corrupted).
# Maxima is looked up here; when it is missing the Maxima runs fail and say so (./run installs it).
find_program(ROTPROOF_MAXIMA maxima)
if(NOT ROTPROOF_MAXIMA)
  message(WARNING "maxima not found: the Maxima re-check tests will fail (apt-get install maxima maxima-share)")
  set(ROTPROOF_MAXIMA maxima)
endif()
add_executable(maxima_tests test_maxima.cpp)
target_link_libraries(maxima_tests PRIVATE Catch2::Catch2WithMain rotproof_warnings rotproof::core rotproof::proofs rotproof::report)
target_compile_definitions(maxima_tests PRIVATE ROTPROOF_MAXIMA="${ROTPROOF_MAXIMA}"
                                                ROTPROOF_CLI="$<TARGET_FILE:rotproof>")
add_dependencies(maxima_tests rotproof)
catch_discover_tests(maxima_tests TEST_PREFIX "maxima_tests:" PROPERTIES TIMEOUT 120)
