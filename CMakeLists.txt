# rotproof: exact verifier for 3D rotations (GiNaC + CLN, Catch2 tests).
cmake_minimum_required(VERSION 3.20)
project(rotproof VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ROTPROOF_WERROR "Treat warnings as errors" OFF)
option(ROTPROOF_FUZZ "Build the libFuzzer targets of the validate readers (clang++ only)" OFF)
option(ROTPROOF_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ROTPROOF_PYTHON "Build the Python module rotproof (pybind11) when pybind11 and Python are found; skipped with sanitizers or fuzzing" ON)
if(ROTPROOF_SANITIZE)
  # Any undefined behaviour aborts (no recovery), so a sanitizer finding fails the test.
  set(ROTPROOF_SANITIZE_FLAGS -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    # CLN's own headers shift negative values left: not ours to fix, so UBSan skips them.
    list(APPEND ROTPROOF_SANITIZE_FLAGS -fsanitize-ignorelist=${PROJECT_SOURCE_DIR}/tests/sanitizers/ubsan_ignorelist.txt)
  endif()
  add_compile_options(${ROTPROOF_SANITIZE_FLAGS})
  add_link_options(${ROTPROOF_SANITIZE_FLAGS})
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(GINAC REQUIRED IMPORTED_TARGET ginac>=1.8)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)
include(cmake/rotproof_link.cmake)
rotproof_use_static_archives(GINAC)

# Warnings live on an interface target that our own targets link PRIVATE, so consumers of
# rotproof::core never inherit them.
add_library(rotproof_warnings INTERFACE)
target_compile_options(rotproof_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast -Wcast-align
  -Wunused -Woverloaded-virtual -Wnull-dereference -Wdouble-promotion -Wformat=2
  $<$<BOOL:${ROTPROOF_WERROR}>:-Werror>)

# Layers: core (src/rotproof) at the bottom; proofs, report and validate each on the core alone;
# the cli on top. Each layer hands out an include root that holds its own headers and nothing
# else, so including another layer's header fails to compile unless that layer is linked
# (tests/layers also catches what compiles only by luck: a layer reached through another one,
# a link nothing includes, a path climbing out with "..").
# The sources stay where they are: core, report and validate keep their "rotproof/", "report/"
# and "validate/" spellings through a per-layer root in the build tree holding one symbolic link
# to the layer's directory, and proofs/ and src/cli/ are roots already, included by bare name.
# Moving headers into per-layer include/ trees would have done the same at the price of moving
# every header and editing the paths in every file that includes one.
include(cmake/rotproof_layers.cmake)

configure_file(src/rotproof/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/rotproof/version.hpp @ONLY)

add_subdirectory(src/rotproof)
add_subdirectory(proofs)
add_subdirectory(src/report)
add_subdirectory(src/validate)
add_subdirectory(src/testing)
add_subdirectory(src/cli)
add_subdirectory(python)
include(cmake/rotproof_install.cmake)
# Unity builds for the targets whose files share heavy headers (CLI11 in every subcommand,
# GiNaC in the core and the proofs): about a minute less per build, and ./run test builds three
# times. A helper name defined in two files of one of these targets then clashes: keep such
# helpers distinct (or in a named namespace).
set_target_properties(rotproof rotproof_core rotproof_proofs PROPERTIES UNITY_BUILD ON)

if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  include(CTest)
  if(BUILD_TESTING)
    add_subdirectory(tests)
  endif()
endif()
