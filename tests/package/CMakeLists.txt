# Package test: install this build into a temporary prefix and build a consumer against it.
# Sanitized builds pass their flags on, since the installed static library needs the runtime.
string(JOIN " " consumer_flags ${ROTPROOF_SANITIZE_FLAGS})
add_test(NAME package:consumer
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_package.sh ${PROJECT_BINARY_DIR}
                 ${CMAKE_CURRENT_SOURCE_DIR}/consumer ${CMAKE_CXX_COMPILER} "${consumer_flags}" ${PROJECT_VERSION})
set_tests_properties(package:consumer PROPERTIES TIMEOUT 120)
