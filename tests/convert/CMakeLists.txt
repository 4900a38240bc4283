# rotproof convert: unit tests (parser, decimals, round trips, refusals), CLI cases, and scipy.
rotproof_catch_test(convert_tests
  SOURCES test_convert_batch.cpp test_convert_parser.cpp test_convert_roundtrip.cpp test_convert_refusal.cpp
  LIBS rotproof::validate rotproof::core)

# CLI cases: one CTest test per case of convert_cli_test.sh.
foreach(case help exact-euler singular json to radians refuse-det refuse-scale refuse-quaternion parse-error
             one-input rounded-threejs flight-log output-file closed-form batch-csv batch-jsonl batch-errors batch-quaternion)
  add_test(NAME convert-cli:${case} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/convert_cli_test.sh $<TARGET_FILE:rotproof> ${case})
endforeach()

# Against scipy (Debian's python3-scipy, under /usr/bin/python3: ./run installs it).
add_test(NAME convert-scipy COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/against_scipy.py $<TARGET_FILE:rotproof>)
if(ROTPROOF_SANITIZE)
  # The same comparison on 1,000 rotations: the sanitizer build is here for memory errors, which
  # the rows share; the g++ and clang++ builds compare all 10,000.
  set_tests_properties(convert-scipy PROPERTIES ENVIRONMENT "ROTPROOF_SCIPY_ROTATIONS=1000")
endif()
