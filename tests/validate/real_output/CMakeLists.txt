# validate on real libraries' decodes: the committed fixtures against the oracle (and its self-test), Eigen and glm decoded live.
# Added by tests/validate/CMakeLists.txt. check_fixtures.py needs Debian's /usr/bin/python3 with
# python3-numpy; the live tests build eigen_decode.cpp and glm_decode.cpp against Debian's
# libeigen3-dev and libglm-dev (./run installs them), so a missing one is a failing test.
set(ROTPROOF_REAL_OUTPUT_PYTHON /usr/bin/python3 CACHE FILEPATH
    "Python interpreter with numpy for the real-output fixture checks (Debian's)")
set(dir ${CMAKE_CURRENT_SOURCE_DIR})
# The sequences decoded live: two Tait-Bryan orders common in practice, one more, one proper Euler.
set(live_sequences YZX ZYX XYZ ZXZ)

add_test(NAME validate-real-output:fixtures
         COMMAND ${ROTPROOF_REAL_OUTPUT_PYTHON} ${dir}/check_fixtures.py $<TARGET_FILE:rotproof> ${dir}/fixtures)
add_test(NAME validate-real-output:self-test
         COMMAND ${ROTPROOF_REAL_OUTPUT_PYTHON} ${dir}/check_fixtures.py $<TARGET_FILE:rotproof> ${dir}/fixtures --self-test)
set_tests_properties(validate-real-output:fixtures validate-real-output:self-test PROPERTIES TIMEOUT 120)

# The decoders do exactly the operations the libraries write: no FP contraction (as generate.sh).
find_package(Eigen3 3.3 QUIET NO_MODULE)
if(TARGET Eigen3::Eigen)
  add_executable(real_output_eigen_decode eigen_decode.cpp)
  target_link_libraries(real_output_eigen_decode PRIVATE Eigen3::Eigen rotproof_warnings)
  target_compile_options(real_output_eigen_decode PRIVATE -ffp-contract=off)
  add_test(NAME validate-real-output:eigen-live
           COMMAND bash ${dir}/live_test.sh $<TARGET_FILE:rotproof> $<TARGET_FILE:real_output_eigen_decode> ${live_sequences})
else()
  add_test(NAME validate-real-output:eigen-live
           COMMAND sh -c "echo 'Eigen 3 not found: apt-get install libeigen3-dev'; exit 1")
endif()

find_package(glm QUIET)
if(TARGET glm::glm)
  add_executable(real_output_glm_decode glm_decode.cpp)
  target_link_libraries(real_output_glm_decode PRIVATE glm::glm rotproof_warnings)
  target_compile_options(real_output_glm_decode PRIVATE -ffp-contract=off)
  add_test(NAME validate-real-output:glm-live
           COMMAND bash ${dir}/live_test.sh $<TARGET_FILE:rotproof> $<TARGET_FILE:real_output_glm_decode> ${live_sequences})
  # glm in single precision (glm::mat4), as engines build matrices: float32 output, diagnosed as such.
  add_executable(real_output_glm_float_encode glm_float_encode.cpp)
  target_link_libraries(real_output_glm_float_encode PRIVATE glm::glm rotproof_warnings)
  add_test(NAME validate-real-output:glm-float32
           COMMAND bash ${dir}/float32_test.sh $<TARGET_FILE:rotproof> $<TARGET_FILE:real_output_glm_float_encode>)
  set_tests_properties(validate-real-output:glm-float32 PROPERTIES TIMEOUT 120)
else()
  add_test(NAME validate-real-output:glm-live COMMAND sh -c "echo 'glm not found: apt-get install libglm-dev'; exit 1")
  add_test(NAME validate-real-output:glm-float32 COMMAND sh -c "echo 'glm not found: apt-get install libglm-dev'; exit 1")
endif()
set_tests_properties(validate-real-output:eigen-live validate-real-output:glm-live PROPERTIES TIMEOUT 120)
