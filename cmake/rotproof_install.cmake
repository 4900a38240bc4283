# Install rules: the rotproof binary, rotproof_core, rotproof_validate and the header-only
# rotproof_testing with their public headers, and the CMake package (rotproofConfig.cmake, version
# file, exported targets) so that find_package(rotproof) works.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(ROTPROOF_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/rotproof)

set_target_properties(rotproof_core PROPERTIES EXPORT_NAME core)
install(TARGETS rotproof_core EXPORT rotproofTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS rotproof RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The public headers only: what a user of rotproof::core includes (the orientation table of a
# convention, as tests/package/consumer builds it) and every header those include in turn. The
# rest of src/rotproof serves the other layers and is not promised to anyone. A header added here
# must bring its own includes along: tests/package compiles each installed header on its own.
set(ROTPROOF_PUBLIC_HEADERS
  table_builder.hpp       # build_orientation_table: the consumer's entry point
  convention.hpp          # included by table_builder.hpp, encodings.hpp
  orientation_table.hpp   # included by table_builder.hpp
  encodings.hpp           # included by orientation_table.hpp
  exact_matrix.hpp        # included by orientation_table.hpp, encodings.hpp
  exact.hpp               # included by exact_matrix.hpp
  word_number.hpp         # included by exact.hpp
  basis_product.hpp)      # included by word_number.hpp
list(TRANSFORM ROTPROOF_PUBLIC_HEADERS PREPEND ${PROJECT_SOURCE_DIR}/src/rotproof/)
install(FILES ${ROTPROOF_PUBLIC_HEADERS} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/rotproof)
install(FILES ${PROJECT_BINARY_DIR}/generated/rotproof/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/rotproof)

# rotproof::validate: the in-memory API (validate_arrays, verdict_text, the conformance drivers)
# and the headers it includes. They include each other as "validate/NAME.hpp", so they keep that
# directory under a root of their own, include/rotproof_validate/validate/, as in the build tree
# (cmake/rotproof_layers.cmake): include/ itself gets no directory with so common a name.
set_target_properties(rotproof_validate PROPERTIES EXPORT_NAME validate)
target_include_directories(rotproof_validate PUBLIC $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/rotproof_validate>)
install(TARGETS rotproof_validate EXPORT rotproofTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
set(ROTPROOF_VALIDATE_PUBLIC_HEADERS
  arrays.hpp              # validate_arrays, verdict_text, detect_arrays: the entry points
  conformance.hpp         # the conformance drivers
  vectors.hpp             # included by conformance.hpp
  cause_summary.hpp       # included by arrays.hpp
  checks.hpp              # included by arrays.hpp, cause_summary.hpp
  causes.hpp              # included by checks.hpp
  columns.hpp             # included by checks.hpp
  detect.hpp              # included by arrays.hpp
  validation.hpp)         # included by arrays.hpp
list(TRANSFORM ROTPROOF_VALIDATE_PUBLIC_HEADERS PREPEND ${PROJECT_SOURCE_DIR}/src/validate/)
install(FILES ${ROTPROOF_VALIDATE_PUBLIC_HEADERS} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/rotproof_validate/validate)

# rotproof::testing: the matcher headers, included as <rotproof/testing/NAME.hpp>.
set_target_properties(rotproof_testing PROPERTIES EXPORT_NAME testing)
target_include_directories(rotproof_testing INTERFACE $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
install(TARGETS rotproof_testing EXPORT rotproofTargets)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/src/testing/rotproof/testing/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/rotproof/testing
        FILES_MATCHING PATTERN "*.hpp")

install(EXPORT rotproofTargets NAMESPACE rotproof:: DESTINATION ${ROTPROOF_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/rotproofConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/rotproofConfig.cmake
                              INSTALL_DESTINATION ${ROTPROOF_CMAKE_DIR})
# 0.x: a new minor version may break the API, so only the same minor version is compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/rotproofConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/rotproofConfig.cmake ${PROJECT_BINARY_DIR}/rotproofConfigVersion.cmake
        DESTINATION ${ROTPROOF_CMAKE_DIR})
