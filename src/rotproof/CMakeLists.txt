# rotproof_core: exact numbers, conventions, symbolic matrices, grid, encodings, table.
add_library(rotproof_core
  angles.cpp
  certificate.cpp
  convention.cpp
  encodings.cpp
  euler.cpp
  exact_arithmetic.cpp
  exact_printing.cpp
  exact_representation.cpp
  exact_sign.cpp
  exact_trig.cpp
  exact_matrix.cpp
  exact_parser.cpp
  grid.cpp
  group.cpp
  jacobian.cpp
  parallel.cpp
  polynomial_matrix.cpp
  symbolic.cpp
  table_builder.cpp)
add_library(rotproof::core ALIAS rotproof_core)
rotproof_layer(rotproof_core PREFIX rotproof)
# version.hpp is configured into generated/rotproof/, a root of its own with nothing else in it.
target_include_directories(rotproof_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:include>)
# BUILD_INTERFACE: a static library exports even its PRIVATE links; the warnings stay ours.
target_link_libraries(rotproof_core PUBLIC PkgConfig::GINAC Threads::Threads PRIVATE $<BUILD_INTERFACE:rotproof_warnings>)
