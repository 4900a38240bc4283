# Unit tests of rotproof_core, one file per module.
rotproof_catch_test(core_tests
  SOURCES test_convention.cpp test_exact.cpp test_angles.cpp test_encodings.cpp test_euler.cpp test_grid.cpp
          test_parallel.cpp test_symbolic.cpp test_table_builder.cpp test_word_number.cpp
  LIBS rotproof::core PkgConfig::GINAC)
