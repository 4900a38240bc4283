# Every theorem proves the genuine input and refutes corrupted ones.
rotproof_catch_test(proofs_tests
  SOURCES test_theorems_prove.cpp test_theorems_refute.cpp test_theorems_steps.cpp
  LIBS rotproof::proofs)
