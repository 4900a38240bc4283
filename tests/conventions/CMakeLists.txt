# Alias checks: every alias `rotproof conventions` lists, against scipy, transforms3d and three.js.
# check_aliases.py needs Debian's interpreter with python3-scipy, python3-numpy and
# python3-transforms3d (./run installs them); without them the tests fail and say which import.
# The three.js check is registered when node and npm are found; it installs the npm package
# three once into the build folder (a fixture) and fails loudly when npm cannot fetch it.
set(ROTPROOF_CONVENTIONS_PYTHON /usr/bin/python3 CACHE FILEPATH
    "Python interpreter with scipy and transforms3d for the alias checks (Debian's)")
set(ROTPROOF_THREEJS_VERSION 0.187.0 CACHE STRING "Version of the npm package three the three.js check installs")

# Step 30 gives 744 orientations per convention (484 or 605 with three non-zero angles); a
# sanitized Debug binary is about 20x slower, so it is checked on the step-60 grid.
if(ROTPROOF_SANITIZE)
  set(conventions_step 60)
else()
  set(conventions_step 30)
endif()

set(dir ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME conventions:aliases
         COMMAND ${ROTPROOF_CONVENTIONS_PYTHON} ${dir}/check_aliases.py $<TARGET_FILE:rotproof> --step ${conventions_step})
add_test(NAME conventions:aliases-self-test
         COMMAND ${ROTPROOF_CONVENTIONS_PYTHON} ${dir}/check_aliases.py $<TARGET_FILE:rotproof> --step ${conventions_step}
                 --self-test)
set_tests_properties(conventions:aliases conventions:aliases-self-test PROPERTIES TIMEOUT 120 LABELS conventions)

find_program(ROTPROOF_NODE node)
find_program(ROTPROOF_NPM npm)
if(ROTPROOF_NODE AND ROTPROOF_NPM)
  set(threejs_cache ${CMAKE_CURRENT_BINARY_DIR}/threejs)
  add_test(NAME conventions:threejs-install
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/npm/install_npm_package.sh ${threejs_cache} three ${ROTPROOF_THREEJS_VERSION})
  set_tests_properties(conventions:threejs-install PROPERTIES FIXTURES_SETUP threejs TIMEOUT 300 LABELS conventions)
  add_test(NAME conventions:threejs
           COMMAND ${ROTPROOF_NODE} ${dir}/check_threejs.mjs $<TARGET_FILE:rotproof> ${threejs_cache} ${conventions_step})
  set_tests_properties(conventions:threejs PROPERTIES FIXTURES_REQUIRED threejs TIMEOUT 120 LABELS conventions)
else()
  message(STATUS "node or npm not found: the three.js alias check is not registered")
endif()
