# report_tests: the emitters against the real heading-attitude-bank table and small hand-made
# tables and certificates.
rotproof_catch_test(report_tests
  SOURCES
    test_atomic_file.cpp
    test_certificate_json.cpp
    test_certificate_text.cpp
    test_table_csv.cpp
    test_table_json.cpp
    test_table_latex.cpp
    test_table_markdown.cpp
  LIBS rotproof::report rotproof::core nlohmann_json::nlohmann_json)
