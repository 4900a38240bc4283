# Test suites: one Catch2 executable per module directory, plus CLI and golden-report tests.
find_package(Catch2 2 REQUIRED)
include(Catch)

# rotproof_catch_test(NAME SOURCES... [LIBS libs...]): a Catch2 executable registered with CTest.
option(ROTPROOF_EXHAUSTIVE_TESTS "Register the exhaustive tests: the [exhaustive] Catch2 cases (large grids) and coqc on all 48 conventions" ON)

function(rotproof_catch_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE Catch2::Catch2WithMain rotproof_warnings rotproof_allocator ${ARG_LIBS})
  # One translation unit per test program: Catch2's single header and GiNaC's are then parsed
  # once, not once per file (./run test builds the suite three times). File-local helpers
  # therefore need distinct names across the files of one program.
  set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
  # [exhaustive] test cases enumerate large grids through code the smaller cases of the same
  # program already run: ./run test runs them once, in the g++ build (the clang++ build turns
  # ROTPROOF_EXHAUSTIVE_TESTS off; the sanitizer build, several times slower, never runs them).
  if(ROTPROOF_SANITIZE OR NOT ROTPROOF_EXHAUSTIVE_TESTS)
    catch_discover_tests(${name} TEST_PREFIX "${name}:" TEST_SPEC "~[exhaustive]")
  else()
    catch_discover_tests(${name} TEST_PREFIX "${name}:")
  endif()
endfunction()

add_subdirectory(core)
add_subdirectory(report)
add_subdirectory(proofs)
add_subdirectory(cli)
add_subdirectory(golden)
add_subdirectory(handout)
add_subdirectory(maxima)
add_subdirectory(coq)
add_subdirectory(package)
add_subdirectory(validate)
add_subdirectory(fuzz)
add_subdirectory(conventions)
add_subdirectory(convert)
if(TARGET rotproof_python)
  add_subdirectory(python)
endif()
add_subdirectory(layers)  # last: it checks every target defined before it
