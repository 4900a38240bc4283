#!/usr/bin/env bash
# Package test: installs the build into a temporary prefix, then configures, builds and runs
# the consumer project against it with find_package(rotproof).
# check_package.sh BUILD_DIR CONSUMER_SOURCE_DIR CXX_COMPILER "EXTRA_CXX_FLAGS" VERSION [headers|no-headers]
# (headers, the default: also compile every installed header on its own)
set -euo pipefail
build_dir=$1
consumer=$2
cxx=$3
flags=$4
version=$5
header_check=${6:-headers}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

cmake --install "$build_dir" --prefix "$tmp/prefix" >"$tmp/install.log" || { cat "$tmp/install.log"; fail "cmake --install"; }
for f in bin/rotproof include/rotproof/table_builder.hpp include/rotproof/version.hpp \
         include/rotproof_validate/validate/arrays.hpp include/rotproof_validate/validate/conformance.hpp \
         include/rotproof/testing/gmock.hpp include/rotproof/testing/catch2.hpp; do
  [ -e "$tmp/prefix/$f" ] || fail "$f is not installed"
done
# Each installed header compiles on its own against the prefix alone: whatever a public header
# includes of ours is installed too. The include roots are those the exported targets hand out:
# include/ (rotproof::core, rotproof::testing) and include/rotproof_validate/ (rotproof::validate).
# The matcher headers also include their framework's (gtest, gmock; Debian's, in /usr/include).
read -r -a ginac_flags <<<"$(pkg-config --cflags ginac)"
read -r -a extra_flags <<<"$flags"
headers=0
if [ "$header_check" = headers ]; then
  for header in "$tmp"/prefix/include/rotproof/*.hpp "$tmp"/prefix/include/rotproof/testing/*.hpp \
                "$tmp"/prefix/include/rotproof_validate/validate/*.hpp; do
    name=${header#"$tmp"/prefix/include/}
    name=${name#rotproof_validate/}
    echo "#include <$name>" | "$cxx" -std=c++17 -fsyntax-only "${extra_flags[@]}" -I"$tmp/prefix/include" \
        -I"$tmp/prefix/include/rotproof_validate" "${ginac_flags[@]}" -x c++ - \
      >"$tmp/header.log" 2>&1 || { cat "$tmp/header.log"; fail "the installed $name does not compile on its own"; }
    headers=$((headers + 1))
  done
  echo "package: $headers installed headers compile on their own"
else
  echo "package: the headers' one-at-a-time compile is left to another build"
fi
# The library directory is lib/ or lib/<multiarch>/, depending on the configured prefix.
config=$(find "$tmp/prefix" -name rotproofConfig.cmake)
[ -n "$config" ] || fail "rotproofConfig.cmake is not installed"
package_dir=$(dirname "$config")
for f in rotproofConfigVersion.cmake rotproofTargets.cmake; do
  [ -e "$package_dir/$f" ] || fail "$f is not installed beside rotproofConfig.cmake"
done
for lib in core validate; do
  [ -n "$(find "$tmp/prefix" -name "librotproof_$lib.*")" ] || fail "the library rotproof_$lib is not installed"
done
# Nothing of the build tree or of the private warning target leaks into the exported package.
! grep -q "rotproof_warnings\|$build_dir" "$package_dir"/*.cmake || fail "the export names build-only things"
[ "$("$tmp/prefix/bin/rotproof" --version)" = "rotproof $version" ] || fail "installed rotproof --version"

cmake -S "$consumer" -B "$tmp/consumer" -G Ninja -DCMAKE_PREFIX_PATH="$tmp/prefix" \
      -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="$flags" \
      >"$tmp/configure.log" 2>&1 || { cat "$tmp/configure.log"; fail "configuring the consumer"; }
cmake --build "$tmp/consumer" >"$tmp/build.log" 2>&1 || { cat "$tmp/build.log"; fail "building the consumer"; }
"$tmp/consumer/consumer" >"$tmp/out" || { cat "$tmp/out"; fail "the consumer exited non-zero"; }
expected="rotproof $version: 24 orientations
#4 q = (sqrt(2)/2, 0, -sqrt(2)/2, 0)"
[ "$(cat "$tmp/out")" = "$expected" ] || { diff <(echo "$expected") "$tmp/out"; fail "the consumer printed something else"; }
echo "package: installed, found, linked and run"
