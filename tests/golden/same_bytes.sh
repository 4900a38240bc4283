#!/usr/bin/env bash
# Compares every output of two rotproof binaries byte for byte: a refactoring must change none.
# Usage: bash tests/golden/same_bytes.sh OLD_ROTPROOF NEW_ROTPROOF
#   Runs, with both binaries: prove (text and JSON) and table (md, json, csv, tex) for every one of
#   the 24 conventions, active and passive, at steps 90, 45 and 15; the handout (pdf, svg, tex,
#   html) for every convention and frame at step 90; vectors (csv, jsonl, with random rows) for
#   every convention and frame at step 45; prove and table --convention all at steps 90 and 15.
#   Prints each output that differs, then
#   "N passed, N failed"; exit 1 if any differs or any run fails differently. Not part of
#   ./run test (it needs a binary from before the change): run it by hand around a refactoring.
set -uo pipefail
old=${1:?usage: same_bytes.sh OLD_ROTPROOF NEW_ROTPROOF}
new=${2:?usage: same_bytes.sh OLD_ROTPROOF NEW_ROTPROOF}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
passed=0 failed=0

# same NAME ARGS...: both binaries' stdout and exit status must agree.
same() {
  local name=$1; shift
  "$old" "$@" >"$tmp/old" 2>/dev/null; local so=$?
  "$new" "$@" >"$tmp/new" 2>/dev/null; local sn=$?
  if [ "$so" -eq "$sn" ] && cmp -s "$tmp/old" "$tmp/new"; then
    passed=$((passed + 1))
  else
    failed=$((failed + 1))
    echo "DIFFERS: $name (exit $so -> $sn): rotproof $*"
  fi
}

conventions=$("$new" conventions | awk '/^(intrinsic|extrinsic)-/ {print $1}')
[ "$(echo "$conventions" | wc -w)" -eq 24 ] || { echo "same_bytes: expected 24 conventions from '$new conventions'"; exit 1; }
for c in $conventions; do
  for frame in "" --passive; do
    for step in 90 45 15; do
      same "prove $c $frame $step" prove --convention "$c" $frame --step "$step"
      same "prove json $c $frame $step" prove --convention "$c" $frame --step "$step" --format json
      for format in md json csv tex; do
        same "table $format $c $frame $step" table --convention "$c" $frame --step "$step" --format "$format"
      done
    done
    for format in pdf svg tex html; do
      "$old" handout --convention "$c" $frame --format "$format" -o "$tmp/h-old" >/dev/null 2>&1; so=$?
      "$new" handout --convention "$c" $frame --format "$format" -o "$tmp/h-new" >/dev/null 2>&1; sn=$?
      if [ "$so" -eq "$sn" ] && cmp -s "$tmp/h-old" "$tmp/h-new"; then passed=$((passed + 1))
      else failed=$((failed + 1)); echo "DIFFERS: handout $format $c $frame (exit $so -> $sn)"; fi
    done
    for format in csv jsonl; do
      same "vectors $format $c $frame" vectors --convention "$c" $frame --step 45 --random 50 --format "$format"
    done
  done
done
for frame in "" --passive; do
  for step in 90 15; do
    same "prove all $frame $step" prove --convention all $frame --step "$step"
    same "prove json all $frame $step" prove --convention all $frame --step "$step" --format json
    same "table json all $frame $step" table --convention all $frame --step "$step" --format json
    same "table md all $frame $step" table --convention all $frame --step "$step"
  done
done
echo "same bytes: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
