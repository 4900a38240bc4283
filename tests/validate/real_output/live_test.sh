#!/usr/bin/env bash
# Decodes rotproof's stress vectors with a real library built at test time (Eigen or glm) and validates its angles: every row must pass.
# Usage: bash live_test.sh ROTPROOF DECODER SEQ...
#   DECODER is eigen_decode or glm_decode built from this folder (it takes SEQ and reads
#   `rotproof vectors --stress --convention intrinsic-SEQ` on stdin); for each SEQ the decoded
#   angles must validate with exit 0 (`validate --convention intrinsic-SEQ --angles rad`).
set -uo pipefail
rotproof=${1:?usage: live_test.sh ROTPROOF DECODER SEQ...}
decoder=${2:?usage: live_test.sh ROTPROOF DECODER SEQ...}
shift 2
[ $# -gt 0 ] || { echo "usage: live_test.sh ROTPROOF DECODER SEQ..."; exit 2; }
name=$(basename "$decoder")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failed=0
for seq in "$@"; do
  convention=intrinsic-$seq
  if ! "$rotproof" vectors --stress --convention "$convention" -o "$tmp/in.csv" 2>"$tmp/err"; then
    echo "FAIL [$name $convention]: rotproof vectors --stress failed: $(cat "$tmp/err")"
    failed=1
    continue
  fi
  if ! "$decoder" "$seq" <"$tmp/in.csv" >"$tmp/out.csv" 2>"$tmp/err"; then
    echo "FAIL [$name $convention]: the decoder failed: $(cat "$tmp/err")"
    failed=1
    continue
  fi
  rows=$(($(wc -l <"$tmp/in.csv") - 1))
  if [ "$rows" -le 0 ] || [ "$(wc -l <"$tmp/out.csv")" -ne "$((rows + 1))" ]; then
    echo "FAIL [$name $convention]: $rows stress rows in, $(($(wc -l <"$tmp/out.csv") - 1)) decoded rows out"
    failed=1
    continue
  fi
  "$rotproof" validate --convention "$convention" --angles rad "$tmp/out.csv" >"$tmp/log" 2>&1
  status=$?
  if [ "$status" -ne 0 ]; then
    echo "FAIL [$name $convention]: validate exited $status, expected 0 (the library decodes every row correctly):"
    grep -v ': note: ' "$tmp/log" | head -n 30
    failed=1
    continue
  fi
  echo "PASS [$name $convention]: $(grep '^rows: ' "$tmp/log")"
done
exit "$failed"
