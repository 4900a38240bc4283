# Fuzzing the validate readers. Always: each harness replayed over its seed corpus and its
# regressions (every crash found becomes a file there). With ROTPROOF_FUZZ (clang++): the
# libFuzzer targets fuzz_csv_reader and fuzz_jsonl_reader, which `./run test` runs for a bounded time.
foreach(reader csv jsonl)
  add_executable(fuzz_${reader}_replay fuzz_${reader}_reader.cpp fuzz_replay_main.cpp)
  target_link_libraries(fuzz_${reader}_replay PRIVATE rotproof::validate rotproof_warnings)
  add_test(NAME fuzz-replay:${reader}
           COMMAND fuzz_${reader}_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus_${reader}
                   ${CMAKE_CURRENT_SOURCE_DIR}/regressions_${reader})
endforeach()

if(ROTPROOF_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "ROTPROOF_FUZZ needs clang++ (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  find_package(FastFloat REQUIRED)
  set(fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  # The readers include validate's headers and no other layer's.
  get_target_property(validate_root rotproof_validate ROTPROOF_LAYER_ROOT)
  foreach(reader csv jsonl)
    # The reader sources compiled into the target itself, so that they are instrumented too:
    # it takes validate's include root without linking validate.
    add_executable(fuzz_${reader}_reader fuzz_${reader}_reader.cpp ${ROTPROOF_VALIDATE_READER_SOURCES})
    target_include_directories(fuzz_${reader}_reader PRIVATE ${validate_root})
    target_compile_options(fuzz_${reader}_reader PRIVATE ${fuzz_flags})
    target_link_options(fuzz_${reader}_reader PRIVATE ${fuzz_flags})
    target_link_libraries(fuzz_${reader}_reader PRIVATE FastFloat::fast_float rotproof_warnings)
  endforeach()
endif()
