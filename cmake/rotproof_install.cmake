# Install rules: the rotproof binary, rotproof_core with its headers, and the CMake package
# (rotproofConfig.cmake, version file, exported targets) so that find_package(rotproof) works.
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
install(DIRECTORY ${PROJECT_SOURCE_DIR}/src/rotproof/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/rotproof
        FILES_MATCHING PATTERN "*.hpp")
install(FILES ${PROJECT_BINARY_DIR}/generated/rotproof/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/rotproof)

install(EXPORT rotproofTargets NAMESPACE rotproof:: DESTINATION ${ROTPROOF_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/rotproofConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/rotproofConfig.cmake
                              INSTALL_DESTINATION ${ROTPROOF_CMAKE_DIR})
# 0.x: a new minor version may break the API, so only the same minor version is compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/rotproofConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/rotproofConfig.cmake ${PROJECT_BINARY_DIR}/rotproofConfigVersion.cmake
        DESTINATION ${ROTPROOF_CMAKE_DIR})
