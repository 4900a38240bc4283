# rotproof_proofs: one file per theorem, plus the registry and shared proof helpers.
add_library(rotproof_proofs
  closed_form.cpp
  coq_input.cpp
  encodings.cpp
  gimbal_lock.cpp
  grid.cpp
  group.cpp
  maxima_input.cpp
  orthogonality.cpp
  proof_support.cpp
  registry.cpp
  singularities.cpp
  twenty_four.cpp
  unit_determinant.cpp)
add_library(rotproof::proofs ALIAS rotproof_proofs)
rotproof_layer(rotproof_proofs)
target_link_libraries(rotproof_proofs PUBLIC rotproof::core PRIVATE rotproof_warnings)
