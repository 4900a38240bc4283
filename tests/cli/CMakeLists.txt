# CLI tests: one CTest test per case of cli_test.sh.
foreach(case help version usage-errors prove-all prove-one prove-json table-json output-file full-stdout conventions convention-options steps threads convention-all)
  add_test(NAME cli:${case} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:rotproof> ${case})
endforeach()
# Under the sanitizers --convention all is checked on the coarser grids only (the byte-for-byte
# comparison at step 45 and the one-worker run at step 30 take minutes there; the g++ and clang++
# builds run them).
if(ROTPROOF_SANITIZE)
  set_tests_properties(cli:convention-all PROPERTIES ENVIRONMENT "ROTPROOF_COARSE_CHECKS=1")
endif()

# The forked workers behind --convention all, fed jobs that fail on purpose.
rotproof_catch_test(cli_worker_tests SOURCES test_ordered_children.cpp test_failure.cpp LIBS rotproof_cli_workers rotproof::core)
