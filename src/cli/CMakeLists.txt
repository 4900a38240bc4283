# The rotproof executable, built at build/rotproof: main dispatches, one file per subcommand.
# Forked workers for --convention all, and the error reporting they share with main: a library
# of their own, so that tests/cli can run them with jobs that fail on purpose.
add_library(rotproof_cli_workers STATIC failure.cpp ordered_children.cpp)
rotproof_layer(rotproof_cli_workers)
target_link_libraries(rotproof_cli_workers PRIVATE rotproof::core rotproof_warnings)

add_executable(rotproof main.cpp convention_option.cpp conventions_command.cpp every_convention.cpp handout_command.cpp
                        output.cpp prove_command.cpp table_command.cpp)
# validate, detect, vectors: checking other implementations (rotproof::validate).
target_sources(rotproof PRIVATE convert_batch.cpp convert_command.cpp convert_output.cpp detect_command.cpp validate_command.cpp vectors_command.cpp)
target_link_libraries(rotproof PRIVATE rotproof::validate rotproof_allocator rotproof_cli_workers)
target_link_libraries(rotproof PRIVATE rotproof::core rotproof::proofs rotproof::report CLI11::CLI11
                                       nlohmann_json::nlohmann_json ${ROTPROOF_FMT} rotproof_warnings)
set_target_properties(rotproof PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
