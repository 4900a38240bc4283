# The rotproof executable, built at build/rotproof: main dispatches, one file per subcommand.
add_executable(rotproof main.cpp convention_option.cpp conventions_command.cpp handout_command.cpp output.cpp prove_command.cpp
                        table_command.cpp)
# validate, detect, vectors: checking other implementations (rotproof::validate).
target_sources(rotproof PRIVATE detect_command.cpp validate_command.cpp vectors_command.cpp)
target_link_libraries(rotproof PRIVATE rotproof::validate rotproof_allocator)
target_link_libraries(rotproof PRIVATE rotproof::core rotproof::proofs rotproof::report CLI11::CLI11
                                       rotproof_warnings)
set_target_properties(rotproof PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
