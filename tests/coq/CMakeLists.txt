# The Coq proofs: `rotproof prove --emit coq` for every convention, active and passive, checked
# by coqc (one CTest test per file, so ctest -j spreads them over the cores), refutations (a
# corrupted claim must make coqc fail, in the corrupted lemma), and the assumption check.
find_program(ROTPROOF_COQC coqc)
if(NOT ROTPROOF_COQC)
  message(STATUS "coqc not found: the coq: tests are not registered (apt-get install coq; ./run installs it)")
  return()
endif()
set(dir ${CMAKE_CURRENT_SOURCE_DIR})
# The shared library of the step-90 files (RotproofCube.vo), compiled once before the runs.
set(library ${CMAKE_CURRENT_BINARY_DIR}/library)
add_test(NAME coq:library COMMAND bash ${dir}/build_library.sh $<TARGET_FILE:rotproof> ${ROTPROOF_COQC} ${library})
set_tests_properties(coq:library PROPERTIES FIXTURES_SETUP coq_library)
# A self-test of the assumption check: an axiom of our own must be caught.
add_test(NAME coq:assumptions-self-test COMMAND bash ${dir}/assumptions_self_test.sh ${ROTPROOF_COQC})
add_test(NAME coq:cli-refusals COMMAND bash ${dir}/cli_refusals.sh $<TARGET_FILE:rotproof>)
set(sequences XYZ XZY YXZ YZX ZXY ZYX XYX XZX YXY YZY ZXZ ZYZ)
# The emitted text is the same from every build (./run compares the reports of g++ and clang++
# byte for byte, proofs.v and RotproofCube.v among them): the coqc runs are made once, in the
# g++ build (ROTPROOF_EXHAUSTIVE_TESTS); the clang++ and sanitizer builds check the library and
# heading-attitude-bank's standalone file (active, step 90) only, which runs their emitters.
# The 48 step-90 runs require the compiled library; coq:standalone checks the file as a user
# gets it (the library included, as reports/proofs.v), with Print Assumptions.
add_test(NAME coq:standalone
         COMMAND bash ${dir}/check_coq.sh $<TARGET_FILE:rotproof> ${ROTPROOF_COQC} - intrinsic-YZX active 90 assumptions)
set(light_build OFF)
if(ROTPROOF_SANITIZE OR NOT ROTPROOF_EXHAUSTIVE_TESTS)
  set(light_build ON)
  set(checked)
else()
  set(checked)
  foreach(s ${sequences})
    list(APPEND checked intrinsic-${s} extrinsic-${s})
  endforeach()
endif()
foreach(c ${checked})
  foreach(mode active passive)
    # The assumption check is made on coq:standalone (the statements of every other convention
    # use the same definitions and lemmas of the standard library).
    add_test(NAME coq:${c}:${mode}
             COMMAND bash ${dir}/check_coq.sh $<TARGET_FILE:rotproof> ${ROTPROOF_COQC} ${library} ${c} ${mode} 90)
    set_tests_properties(coq:${c}:${mode} PROPERTIES FIXTURES_REQUIRED coq_library)
  endforeach()
endforeach()
if(light_build)
  return()
endif()
# Step 45 (values in Q(sqrt 2), 512 combinations, 208 orientations, their quaternions in
# sqrt 2 and sqrt(2 + sqrt 2)): heading-attitude-bank, the longest single run (about 18 s).
add_test(NAME coq:intrinsic-YZX:active:step45
         COMMAND bash ${dir}/check_coq.sh $<TARGET_FILE:rotproof> ${ROTPROOF_COQC} ${library} intrinsic-YZX active 45
                 assumptions)
set_tests_properties(coq:intrinsic-YZX:active:step45 PROPERTIES FIXTURES_REQUIRED coq_library)
foreach(kind closed-form-sign grid-entry cofactor gimbal-lock quaternion composition singularities-derivative
             singularities-determinant library-quaternion extra-orientation step45-grid step45-distinct
             step45-quaternion)
  add_test(NAME coq:refute:${kind}
           COMMAND bash ${dir}/refute.sh $<TARGET_FILE:rotproof> ${ROTPROOF_COQC} ${library} ${kind})
  set_tests_properties(coq:refute:${kind} PROPERTIES FIXTURES_REQUIRED coq_library)
endforeach()
