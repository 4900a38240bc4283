#!/usr/bin/env bash
# prove --emit coq refuses what it cannot write, with exit 2 and a message naming the reason:
# cli_refusals.sh ROTPROOF.
set -uo pipefail
rotproof=$1
status=0
expect_refusal() {
  local want=$1; shift
  local err code
  err=$("$rotproof" "$@" 2>&1 >/dev/null); code=$?
  if [ "$code" -ne 2 ] || ! grep -q -- "$want" <<<"$err"; then
    echo "FAIL: rotproof $* gave exit $code and '$err' (expected 2 and '$want')"; status=1
  fi
}
expect_refusal "step-90, 45 and 30 grids only" prove --emit coq --step 15
expect_refusal "does not state the encodings theorem" prove encodings --emit coq --step 30
# At step 45 `encodings` states each orientation's quaternion and leaves the axis-angle pairs
# out (saying so); coqc checks the quaternion lemmas in coq:intrinsic-YZX:active:step45.
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
if "$rotproof" prove encodings --emit coq --step 45 -o "$tmp/enc.v"; then
  quaternions=$(grep -c '^Lemma quaternion_o[0-9]* : qmat ' "$tmp/enc.v" || true)
  [ "$quaternions" -eq 208 ] || { echo "FAIL: prove encodings --emit coq --step 45 states $quaternions quaternions, not 208"; status=1; }
  ! grep -q 'axis_angle_\|rodrigues' "$tmp/enc.v" || { echo "FAIL: the step-45 file states an axis-angle pair"; status=1; }
  grep -q 'Not stated at this step: the$' "$tmp/enc.v" && grep -q '^   axis-angle pairs (their axes need radicals' "$tmp/enc.v" ||
    { echo "FAIL: the step-45 file does not say that the axis-angle pairs are left out"; status=1; }
else
  echo "FAIL: prove encodings --emit coq --step 45 exited $?"; status=1
fi
expect_refusal "does not state the group theorem" prove group --emit coq --step 45
expect_refusal "one convention" prove --emit coq --convention all
expect_refusal "excludes" prove --emit coq --format json
"$rotproof" prove --help | grep -q "coq: a Coq proof" || { echo "FAIL: prove --help does not describe --emit coq"; status=1; }
[ $status -eq 0 ] && echo "prove --emit coq refuses what it cannot write"
exit $status
