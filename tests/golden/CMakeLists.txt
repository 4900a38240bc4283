# Golden test: the committed reports/ are exactly what rotproof writes (twice in a row).
add_test(NAME golden_reports
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_reports.sh $<TARGET_FILE:rotproof> ${PROJECT_SOURCE_DIR})
