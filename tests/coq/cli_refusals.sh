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
expect_refusal "does not state the encodings theorem" prove encodings --emit coq --step 45
expect_refusal "does not state the group theorem" prove group --emit coq --step 45
expect_refusal "one convention" prove --emit coq --convention all
expect_refusal "excludes" prove --emit coq --format json
"$rotproof" prove --help | grep -q "coq: a Coq proof" || { echo "FAIL: prove --help does not describe --emit coq"; status=1; }
[ $status -eq 0 ] && echo "prove --emit coq refuses what it cannot write"
exit $status
