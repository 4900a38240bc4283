# rotproof_validate (alias rotproof::validate): readers, reference values, checks, diagnosis,
# detection and test vectors for other implementations' output.
find_package(FastFloat REQUIRED)

# The readers alone (no GiNaC or CLN), so that the fuzz targets can compile them on their own.
set(ROTPROOF_VALIDATE_READER_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/columns.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/csv_reader.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/input_error.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/jsonl_reader.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/number_field.cpp
  CACHE INTERNAL "validate's reader sources")

add_library(rotproof_validate
  ${ROTPROOF_VALIDATE_READER_SOURCES}
  array_rows.cpp
  arrays.cpp
  batch_convert.cpp
  block_reader.cpp
  cause_summary.cpp
  causes.cpp
  checker.cpp
  conformance.cpp
  convert.cpp
  convert_closed_form.cpp
  convert_decimal.cpp
  convert_source.cpp
  detect.cpp
  diagnosis.cpp
  diagnosis_pole.cpp
  diagnosis_rounding.cpp
  double_double_decimal.cpp
  double_double_trig.cpp
  euler_decode.cpp
  fast_rotation.cpp
  precise.cpp
  row_tally.cpp
  validation.cpp
  stress_vectors.cpp
  vectors.cpp
  verdict_report.cpp)
add_library(rotproof::validate ALIAS rotproof_validate)
rotproof_layer(rotproof_validate PREFIX validate)
find_package(Threads REQUIRED)
# The installed archive's private links become its users' link dependencies. fast_float and
# nlohmann_json are headers only, compiled in already: BUILD_INTERFACE keeps them out of the export,
# so a user needs neither installed; fmt is a real library, found again by rotproofConfig.cmake.
target_link_libraries(rotproof_validate
  PUBLIC rotproof::core
  PRIVATE $<BUILD_INTERFACE:FastFloat::fast_float> ${ROTPROOF_FMT} $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>
          Threads::Threads $<BUILD_INTERFACE:rotproof_warnings>)
# precise.cpp re-checks in CLN floats itself; CLN comes with GiNaC's pkg-config module.
target_link_libraries(rotproof_validate PRIVATE PkgConfig::GINAC)
