# Package tests: install this build into a temporary prefix and build consumers against it.
# Sanitized builds pass their flags on, since the installed static libraries need the runtime.
string(JOIN " " consumer_flags ${ROTPROOF_SANITIZE_FLAGS})
# Compiling each installed header on its own (about 45 compiler runs) is the slow part; it
# depends on the headers, not the build, so the sanitizer build and ./run's clang++ build skip it.
option(ROTPROOF_HEADER_CHECK "package:consumer compiles every installed header on its own" ON)
if(ROTPROOF_HEADER_CHECK AND NOT ROTPROOF_SANITIZE)
  set(header_check headers)
else()
  set(header_check no-headers)
endif()
add_test(NAME package:consumer
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_package.sh ${PROJECT_BINARY_DIR}
                 ${CMAKE_CURRENT_SOURCE_DIR}/consumer ${CMAKE_CXX_COMPILER} "${consumer_flags}" ${PROJECT_VERSION}
                 ${header_check})
set_tests_properties(package:consumer PROPERTIES TIMEOUT 120)

# The test matchers (rotproof::testing) in projects that test Eigen and glm with GoogleMock and
# with Catch2. Each builds one translation unit (gmock about 16 s of CPU, Catch2 about 7 s) and runs
# in about 3 s.
foreach(framework gmock catch2)
  add_test(NAME package:matchers-${framework}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_matchers.sh ${PROJECT_BINARY_DIR}
                   ${CMAKE_CURRENT_SOURCE_DIR}/matchers_${framework} ${framework}_matchers ${CMAKE_CXX_COMPILER}
                   "${consumer_flags}")
  set_tests_properties(package:matchers-${framework} PROPERTIES TIMEOUT 120)
endforeach()
