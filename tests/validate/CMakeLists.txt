# validate, detect and vectors: unit tests, CLI cases, and real implementations (Eigen, glm).
rotproof_catch_test(validate_tests
  SOURCES test_arrays.cpp test_fast_rotation.cpp test_readers.cpp test_checks.cpp test_diagnosis.cpp test_vectors.cpp
  LIBS rotproof::validate rotproof::core)

# CLI cases: one CTest test per case of validate_cli_test.sh.
foreach(case help vectors-roundtrip failures bad-input accepted-input tolerance canonical canonical-strict homogeneous
             radians detect angle-columns stress progress)
  add_test(NAME validate-cli:${case}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/validate_cli_test.sh $<TARGET_FILE:rotproof> ${case})
endforeach()

# Real implementations from Debian: Eigen (libeigen3-dev) and glm (libglm-dev). ./run installs
# both, so a missing one is a failing test, not a skipped one.
find_package(Eigen3 3.3 QUIET NO_MODULE)
find_package(glm QUIET)
if(TARGET Eigen3::Eigen)
  add_executable(eigen_writer eigen_writer.cpp)
  target_link_libraries(eigen_writer PRIVATE Eigen3::Eigen)
  add_test(NAME validate-real:eigen
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/real_impl_test.sh $<TARGET_FILE:rotproof> $<TARGET_FILE:eigen_writer> deg)
else()
  add_test(NAME validate-real:eigen COMMAND sh -c "echo 'Eigen 3 not found: apt-get install libeigen3-dev'; exit 1")
endif()
if(TARGET glm::glm)
  add_executable(glm_writer glm_writer.cpp)
  target_link_libraries(glm_writer PRIVATE glm::glm)
  add_test(NAME validate-real:glm
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/real_impl_test.sh $<TARGET_FILE:rotproof> $<TARGET_FILE:glm_writer> rad)
else()
  add_test(NAME validate-real:glm COMMAND sh -c "echo 'glm not found: apt-get install libglm-dev'; exit 1")
endif()

# Real libraries' decoders (three.js, scipy, Eigen, glm) on the stress vectors: tests/validate/real_output.
add_subdirectory(real_output)
