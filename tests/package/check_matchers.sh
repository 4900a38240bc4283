#!/usr/bin/env bash
# Matcher test: installs the build into a temporary prefix, then configures and builds a consumer
# project of the test matchers (matchers_gmock, matchers_catch2) against it with
# find_package(rotproof), and runs its test program, which tests Eigen and glm.
# check_matchers.sh BUILD_DIR CONSUMER_SOURCE_DIR PROGRAM CXX_COMPILER "EXTRA_CXX_FLAGS"
set -euo pipefail
build_dir=$1
consumer=$2
program=$3
cxx=$4
flags=$5
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

cmake --install "$build_dir" --prefix "$tmp/prefix" >"$tmp/install.log" || { cat "$tmp/install.log"; fail "cmake --install"; }
# No build type, so no optimisation: the programs' own code is a few calls per vector (the checks
# run in the installed library, optimised as this build is), and unoptimised they build fastest
# (g++: 18 s against 36 s at Release's -O3; clang with sanitizers: 14 s against 28 s at -O1).
cmake -S "$consumer" -B "$tmp/consumer" -G Ninja -DCMAKE_PREFIX_PATH="$tmp/prefix" \
      -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="$flags" \
      >"$tmp/configure.log" 2>&1 || { cat "$tmp/configure.log"; fail "configuring $(basename "$consumer")"; }
cmake --build "$tmp/consumer" >"$tmp/build.log" 2>&1 || { cat "$tmp/build.log"; fail "building $(basename "$consumer")"; }
# Its own output (each test, and the one meant to fail with the message a user sees) goes to the log.
"$tmp/consumer/$program" || fail "$program: a matcher test failed"
echo "matchers: $(basename "$consumer") installed, found, built and passed"
